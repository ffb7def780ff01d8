// Runs a Program tick by tick (SPEC §2): apply the next input sample and any queued writes, tick the root
// once top-down, record the tick in the trace.
#pragma once

#include "expression_lowering.h"
#include "js_memory.h"
#include "program.h"
#include "text_trace.h"
#include "trace.h"

#include <bit>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tp {

// A condition or action that threw while ticking (JavaScript memory): the node returned its false state.
struct EvalError {
    std::size_t tick = 0;
    int node = -1;
    std::string message;
    SourceLoc loc; // the line of the expression where it was thrown
};

class Executor {
  public:
    // `storeTickedSets`: the trace stores every tick's ticked nodes and the executor marks them as it
    // ticks, even where they follow from the states after the tick (see impliedWalk; tests compare both).
    explicit Executor(const Program& program, bool storeTickedSets = false);

    // Back to the initial memory, before tick 1; the trace is cleared.
    void reset();
    // One tick. Returns the root's state.
    State tick();
    // Queues a write applied at the start of the next tick (recorded as part of it).
    void queueWrite(std::int32_t slot, double value);
    // The same for a variable of the JavaScript memory: a value text (evaluateJsLiteral makes one).
    void queueText(std::int32_t slot, std::string valueText);
    // Goes back to the state after `tick`, forgetting the ticks after it (the next tick() is tick + 1).
    void rewindTo(std::size_t tick);
    // Whether ticking records into the trace and the text trace (on by default: the app steps back through
    // them). Off, a run of any length holds no more than its first tick did (the CLI prints each tick's
    // changes from lastChanges() and keeps nothing).
    void setRecording(bool on) { recording_ = on; }

    std::size_t tickCount() const { return tickCount_; }
    const std::vector<double>& memory() const { return memory_; }
    State state(int node) const { return stateFromValue(memory_[program_.nodes[node].stateSlot]); }
    // Whether the last tick ticked `node`. Where the ticked nodes follow from the states, they are read off
    // the memory by the walk at the first question after a tick (not from two threads at once).
    bool tickedInLastTick(int node) const;
    const Trace& trace() const { return trace_; }
    // JavaScript memory: every variable slot's value text now (state slots: use valueText), and their
    // record (empty on the numeric memory).
    const std::vector<std::string>& texts() const { return texts_; }
    const TextTrace& textTrace() const { return textTrace_; }
    // What the last tick changed, recorded or not (as trace().changesAt(tickCount()) and
    // textTrace().changesAt(tickCount()) when recording).
    const std::vector<Trace::Change>& lastChanges() const { return changes_; }
    const std::vector<TextTrace::Change>& lastTextChanges() const { return textChanges_; }
    // A slot's value now as text: a number, or a JavaScript value text.
    std::string valueText(std::int32_t slot) const;
    // Conditions and actions that threw, in tick order (the last ones: at most kMaxErrors are kept).
    const std::vector<EvalError>& errors() const { return errors_; }
    // How many threw in the run so far (errors() may have let the oldest go).
    std::size_t errorTotal() const { return errorTotal_; }
    static constexpr std::size_t kMaxErrors = 10000;
    const Program& program() const { return program_; }
    std::size_t samplesLeft() const {
        return tickCount_ < program_.samples.size() ? program_.samples.size() - tickCount_ : 0;
    }

  private:
    // What ticking a node reads, in one record of the walk's own array (built once from the program):
    // its children, rules, assignments or code behind one pointer, and its state slot's write rule. A
    // numeric condition of one rule whose expression has lowered code (most leaves) is a Test: its code
    // and the rule's state are here, so a leaf costs one record read before its code runs (issue 13's
    // dense tick). Other numeric conditions are Rules; a Condition is one on the JavaScript memory.
    enum class Kind : std::uint8_t { Sequence, Selector, Skipper, Parallel, Action, Condition, Test, Rules };
    struct RunNode {
        union {
            const std::uint32_t* children;
            const ConditionRule* rules;
            const Assignment* assigns;
            const FastInstr* code; // Test
        };
        std::uint32_t count = 0;
        std::int32_t stateSlot = 0;
        Kind kind = Kind::Sequence;
        State fallback = State::Running; // a condition's state when no rule fires
        State onTrue = State::Running;   // a Test's state when its code is not 0
        bool everyWrite = false;         // the state slot is assigned by code too (see finish)
    };
    void buildRunNodes();
    // The walk that gives each tick's ticked nodes from the states after it, when it gives them exactly:
    // numeric memory, every node ticked from one parent at most, and no state slot that code assigns too
    // (its value after the tick need not be the state its node returned). Else null: the trace stores
    // them.
    std::shared_ptr<const TickWalk> impliedWalk(const std::vector<std::uint8_t>& assignedByCode) const;

    // `Mark`: each ticked node is marked in ticked_ (when the record stores the sets; else the walk gives
    // them, and a tick is spared a store a node).
    template <bool Mark> void mark(std::uint32_t node) {
        if constexpr (Mark) ticked_[node / 64] |= std::uint64_t(1) << (node % 64);
    }
    template <bool Mark> State tickNode(std::uint32_t node);
    // A child is ticked here: a Test inline, other numeric conditions through tickRules, anything else
    // through tickNode. Half or more of a tree's nodes are leaves, and a call of tickNode costs about as
    // much as the condition's own evaluation.
    template <bool Mark> State tickChild(std::uint32_t node) {
        const RunNode& n = run_[node];
        if (n.kind == Kind::Test) {
            mark<Mark>(node);
            return finish(n, runLowered(n.code, memory_.data()) != 0.0 ? n.onTrue : n.fallback);
        }
        return n.kind == Kind::Rules ? tickRules<Mark>(node) : tickNode<Mark>(node);
    }
    // Out of line: a call of it saves fewer registers than one of tickNode (a latch's mask is one).
    template <bool Mark> State tickRules(std::uint32_t node);
    double eval(std::int32_t expr) const; // a numeric expression of the program on the memory now
    void write(std::int32_t slot, double value);
    // A node's state is written only when it changes (most stay the same tick after tick). Skipping the
    // write keeps the record exact when nothing else writes that slot later in the tick: samples and queued
    // writes come first, and a node is ticked once a tick. A state slot that actions or JavaScript code also
    // assign takes every write, so that its change keeps its place (first write) in the tick's changes.
    State finish(const RunNode& n, State s) {
        const double value = static_cast<double>(s);
        if (!n.everyWrite &&
            std::bit_cast<std::uint64_t>(memory_[n.stateSlot]) == std::bit_cast<std::uint64_t>(value))
            return s;
        write(n.stateSlot, value);
        if (js_) mirrorState(n.stateSlot);
        return s;
    }
    // JavaScript memory: calls a function, keeps the node states it assigned, records what it threw.
    bool callJs(std::uint32_t node, std::int32_t fn, bool* truthy);
    void mirrorState(std::int32_t slot) {
        if (jsStates_[slot] != memory_[slot]) {
            jsStates_[slot] = memory_[slot];
            js_->setState(slot, memory_[slot]);
        }
    }
    void recordJsChanges();

    const Program& program_;
    std::vector<double> memory_;
    std::vector<double> before_;           // value of a slot at its first write in this tick
    std::vector<std::uint64_t> stamp_;     // tick of a slot's first write
    std::vector<std::int32_t> dirty_;      // slots written in this tick
    std::vector<RunNode> run_;             // per node, as Program::nodes
    std::shared_ptr<const TickWalk> walk_; // see impliedWalk
    bool storeTickedSets_ = false;
    mutable std::vector<char> walked_;   // with a walk: the last tick's ticked nodes, once asked
    mutable bool walkedValid_ = false;   // ... for the memory now
    std::vector<const FastInstr*> code_; // per expression: its lowered code, or null
    std::vector<std::uint64_t> ticked_;
    std::vector<Trace::Change> changes_; // the last tick's
    std::vector<TextTrace::Change> textChanges_;
    std::string sampleText_; // scratch: a sample's value text, for the heap
    std::vector<std::pair<std::int32_t, double>> queued_;
    std::size_t tickCount_ = 0;
    bool recording_ = true;
    Trace trace_;
    // The JavaScript memory, when the program runs on it.
    std::unique_ptr<JsMemory> js_;
    std::vector<double> jsStates_; // per state slot: the value the heap's __STATE__ global holds
    std::vector<std::string> texts_;
    TextTrace textTrace_;
    std::vector<std::pair<std::int32_t, std::string>> queuedTexts_;
    std::vector<EvalError> errors_;
    std::size_t errorTotal_ = 0;
};

} // namespace tp
