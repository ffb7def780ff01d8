// The executable form of a Tree: memory slots, compiled expressions, flat node arrays (SPEC §2-§4).
// Built once; the executor ticks it without any string work or look-ups.
#pragma once

#include "diagnostics.h"
#include "expression.h"
#include "js_program.h"
#include "memory_choice.h"
#include "name_index.h"
#include "node_type.h"
#include "sample_rows.h"
#include "state.h"
#include "tree.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace tp {

class ExpressionCache;

struct ConditionRule {
    std::int32_t expr = -1; // index into Program::exprs (js.functions on the JavaScript memory)
    State state = State::Running;
};

struct Assignment {
    std::int32_t slot = 0; // -1 on the JavaScript memory: the statement assigns what it assigns
    std::int32_t expr = 0; // index into Program::exprs, or into js.functions on the JavaScript memory
};

struct ExecNode {
    NodeType type = NodeType::Sequence;
    std::uint32_t first = 0; // children: Program::childIndex[first, first + count); rules/assigns likewise
    std::uint32_t count = 0;
    std::int32_t stateSlot = 0;
    State fallback = State::Running; // condition: the state when no rule fires
};

// The ABTM-1 scope of each memory slot ("" if none): a handful of scope names and an index per slot, as a
// tree of a hundred thousand slots has a few scopes.
class SlotScopes {
  public:
    const std::string& operator[](std::size_t slot) const {
        static const std::string none;
        return slot < ids_.size() ? names_[ids_[slot]] : none;
    }
    std::size_t size() const { return ids_.size(); }
    void reserve(std::size_t n) { ids_.reserve(n); }
    void push_back(std::string_view scope) { ids_.push_back(id(scope)); }
    void set(std::size_t slot, std::string_view scope) { ids_[slot] = id(scope); }

  private:
    std::uint32_t id(std::string_view scope);
    std::vector<std::uint32_t> ids_;
    std::vector<std::string> names_{std::string()};
    std::unordered_map<std::string, std::uint32_t> idOf_{{std::string(), 0}}; // a file may write many
};

struct Program {
    MemoryKind memory = MemoryKind::Numeric;
    // Memory: one slot per variable; __STATE__N slots included. On the JavaScript memory the variables'
    // values live in the heap (js_memory.h) and `initial`/`samples` hold only the node states'.
    std::vector<std::string> slotNames;
    NameIndex slotIndex; // finds a slot by its name in slotNames (a million `__STATE__` names not twice)
    std::vector<double> initial;
    SlotScopes slotScope;

    std::vector<ExecNode> nodes; // same indices as Tree::nodes
    std::vector<std::uint32_t> childIndex;
    std::vector<ConditionRule> rules;
    std::vector<Assignment> assigns;
    std::vector<CompiledExpr> exprs;
    int root = -1;
    JsProgram js; // the JavaScript memory's sources, initial values and samples

    // Samples: one row of (slot, value) per tick (the JavaScript memory's variables: js.samples).
    SampleRows samples;

    // The slot named `name`, or -1.
    std::int32_t slot(std::string_view name) const {
        return static_cast<std::int32_t>(
            slotIndex.find(name, [this](std::size_t k) -> const std::string& { return slotNames[k]; }));
    }
    // Adds `name` as the next slot and returns it; the caller extends the other per-slot vectors.
    std::int32_t appendSlotName(std::string name) {
        slotNames.push_back(std::move(name));
        slotIndex.add(static_cast<std::uint32_t>(slotNames.size() - 1),
                      [this](std::size_t k) -> const std::string& { return slotNames[k]; });
        return static_cast<std::int32_t>(slotNames.size() - 1);
    }
    bool runnable() const { return root >= 0 && codeKept; }
    // False when compiled with CompileOptions::keepCode off: every expression was checked, none kept.
    bool codeKept = true;
};

struct CompileOptions {
    bool strict = false; // a variable read but declared nowhere is an error (else a warning)
    // False: each numeric expression is compiled for its messages and then dropped (the rules' and
    // assignments' expression indices point nowhere), and the program does not run: validate and expand,
    // which never tick, then hold no code for a million conditions.
    bool keepCode = true;
    MemoryKind memory = MemoryKind::Numeric;
    std::vector<JsScript> scripts; // JavaScript memory: run in order before the variables are set
    // An input file whose samples replace the tree's: compiled as it is read, one sample at a time
    // (samples_reader.h), never held as a located tree.
    std::string samplesFile;
    // The last build's compiled expressions, taken instead of compiling the same texts again (the app's
    // edits; expression_cache.h). Null: every expression is compiled.
    ExpressionCache* cache = nullptr;
};

// Compiles conditions, actions, initial values and samples. On any error the program is not runnable.
Program compileProgram(const Tree& tree, Diagnostics& diags, const CompileOptions& opt = {});

// Reads a sample list ({variable: value} maps) of a program already compiled (the app's edited samples)
// into (slot, value) rows; a variable no node uses gets a new slot and a warning. On the JavaScript memory
// a variable's value may be any YAML value (a map is an object, a list an array) and goes to
// program.js.samples as a value text; node states stay numbers (sample_compiler.h).
SampleRows compileSamples(const Value& samples, Program& program, Diagnostics& diags);

// `s` as a JSON string ("..." with \" \\ and control characters escaped).
std::string jsonQuote(const std::string& s);

// A sample value as a JavaScript value text (JSON): numbers, true/false, null, strings, maps, lists.
std::string yamlToValueText(const Value& v);

// The whole of `s` as a double (locale-independent); false when it is not exactly one.
bool readDouble(std::string_view s, double& out);

// A number as written in a file: 12, -1.5, 1e3, true/false, a state name, or a constant expression.
std::optional<double> parseNumber(const std::string& text);

} // namespace tp
