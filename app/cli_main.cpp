// treeplate-cli: validate, expand, run and draw behavior-tree files from the command line.
#include "build.h"
#include "document_edit.h"
#include "document_io.h"
#include "dot_writer.h"
#include "executor.h"
#include "input_limits.h"
#include "js_heap.h"
#include "samples_reader.h"
#include "text_patch.h"
#include "version_info.h"
#include "view_tree.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#ifdef __GLIBC__
#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>
#endif

using namespace tp;

namespace {

constexpr const char* kUsage = R"(Usage: treeplate-cli COMMAND FILE [OPTIONS]

Behavior trees with memory and node templates (ABTM-1 and ABTM-2 YAML).

Commands:
  validate FILE    list every error and warning as file:line:col: message (exit 1 on errors)
  expand FILE      print the template-free (expanded) YAML
  run FILE         tick the tree and print each tick
  dot FILE         print Graphviz DOT of the tree
  format FILE      rewrite FILE in the canonical style (--check: only say whether it is)
  rename FILE OLD NEW   rename a node (--template: a template) and every reference to it
  delete FILE NODE      delete a node and its subtree (--keep-children: only the node)

Run `treeplate-cli COMMAND --help` for a command's options; `treeplate-cli --version` prints the
version and the libraries'.

Limits (every command; a file that passes one is refused with a message naming it; sizes take K, M, G):
  --max-file-size SIZE      largest file, import or samples file read (default 256M)
  --max-nodes N             most nodes of the expanded tree (default 1000000)
  --max-alias-nodes N       most values YAML aliases may copy into one file (default 1000000)
  --max-expansion-text SIZE most text template substitution may produce (default 128M)

Exit status (every command): 0 success, 1 the file has errors (or cannot be read), 2 bad command line,
3 out of memory (the input is too big for this machine), 4 an unexpected failure (a bug: please report it).
)";

constexpr const char* kValidateHelp =
    R"(Usage: treeplate-cli validate FILE [--samples S.yaml] [--strict] [--memory M]

Loads FILE, its imports and templates, expands and compiles it, and prints every error and warning
as `file:line:col: severity: message`, then which memory it runs on and why, then a summary line.
An input file (only `samples:`, or a plain list of samples) is checked as `run --samples` reads it.
  --samples S.yaml   check the input samples S.yaml too, as `run FILE --samples S.yaml` reads them
  --strict           a variable that is read but declared nowhere is an error (default: a warning)
  --memory M         javascript or numeric, instead of the document's choice
Exit status: 0 no errors, 1 errors, 2 bad command line, 3 out of memory.
)";

constexpr const char* kExpandHelp = R"(Usage: treeplate-cli expand FILE [-o OUT] [--strict]

Prints FILE with every templated node replaced by the primary nodes it expands to (no templates, no
imports). The result loads and runs with the same trace.
  -o, --output OUT   write to OUT (atomically) instead of standard output
  --strict           undeclared variables are errors
  --memory M         javascript or numeric, instead of the document's choice
)";

constexpr const char* kRunHelp =
    R"(Usage: treeplate-cli run FILE [--samples S.yaml] [--ticks N] [--format text|yaml|jsonl] [--states]

Ticks the tree: each tick applies the next input sample, ticks the root once, and prints the tick
number, the root's state and the variables that changed (on the JavaScript memory their values are
JSON). A condition or action that throws is reported on standard error with its node and tick; the
node returns its false state and the run goes on.
  --samples S.yaml   input samples (a `samples:` list or a plain list) instead of the file's own
  --ticks N          number of ticks (default: one per sample, or 1 without samples; at most 10^18)
  --format F         text (default), yaml, or jsonl (one JSON object per line)
  --states           also print every node's state after each tick
  --strict           undeclared variables are errors
  --memory M         javascript or numeric, instead of the document's choice
)";

constexpr const char* kFormatHelp = R"(Usage: treeplate-cli format FILE [-o OUT] [--check]

Rewrites FILE in Treeplate's canonical style (the style of Edit > Format Document): the same document,
sections in the order read, flow-style leaves, quoting only where YAML needs it. Comments other than a
template's are not kept. Without -o, FILE is replaced atomically.
  -o, --output OUT   write to OUT instead of FILE ("-" for standard output)
  --check            write nothing; exit 1 when FILE is not in the canonical style (for CI)
Exit status: 0 formatted (or already so), 1 the file does not read as YAML or is not formatted (--check).
)";

constexpr const char* kRenameHelp = R"(Usage: treeplate-cli rename FILE OLD NEW [--template] [-o OUT]

Renames node OLD to NEW with every reference to it (children lists, the root, arguments, `__STATE__OLD`
in expressions, samples), as F2 in the app does; with --template, template OLD and every `t/OLD`. When
only names change, only the places where they are written are rewritten: comments, style and layout stay.
Without -o, FILE is replaced atomically.
  --template         rename a template instead of a node
  -o, --output OUT   write to OUT instead of FILE ("-" for standard output)
Exit status: 0 renamed, 1 the file does not read or the rename is refused (the reason is printed).
)";

constexpr const char* kDeleteHelp = R"(Usage: treeplate-cli delete FILE NODE [--keep-children] [-o OUT]

Deletes node NODE and its subtree, and every `children` item naming a deleted node, as Delete in the app
does; with --keep-children only NODE goes and its children take its place in its parent's children. Only
the deleted nodes' lines (with the comment lines directly above them) and the parent's `children` change:
comments, style and layout elsewhere stay (an edit the text cannot take is written in the canonical style).
Without -o, FILE is replaced atomically.
  --keep-children    delete NODE only; its children take its place
  -o, --output OUT   write to OUT instead of FILE ("-" for standard output)
Exit status: 0 deleted, 1 the file does not read or the delete is refused (the reason is printed).
)";

constexpr const char* kDotHelp =
    R"(Usage: treeplate-cli dot FILE [--expanded] [--states-at TICK] [--positions] [-o OUT]

Prints Graphviz DOT of the tree as Treeplate shows it: templated nodes hidden (one node with the
template's name and arguments) unless --expanded.
  --expanded         draw every templated node's members instead
  --states-at TICK   colour nodes and edges by their state after tick TICK (runs the tree; at most 10^18)
  --positions        include node positions from Treeplate's layout (pos="x,y!")
  -o, --output OUT   write to OUT instead of standard output
)";

struct Args {
    std::string command, file, output, samples, format = "text";
    std::vector<std::string> names; // rename: OLD NEW; delete: NODE
    std::optional<MemoryKind> memory;
    long ticks = -1, statesAt = -1;
    bool strict = false, states = false, expanded = false, positions = false, help = false, check = false,
         templ = false, keepChildren = false;
};

int usageError(const std::string& msg, const std::string& command = {}) {
    std::cerr << "treeplate-cli: " << msg << "\n";
    std::cerr << "See `treeplate-cli " << (command.empty() ? "" : command + " ") << "--help`.\n";
    return 2;
}

// The largest --ticks and --states-at: a tick a nanosecond for 31 years, and it fits a long.
constexpr long kMaxCount = 1'000'000'000'000'000'000;
constexpr const char* kMaxCountText = "10^18 (1000000000000000000)";

enum class Count { Ok, NotANumber, TooLarge };

Count parseCount(const std::string& s, long& out) {
    if (s.empty()) return Count::NotANumber;
    for (char c : s)
        if (c < '0' || c > '9') return Count::NotANumber;
    const std::size_t digits = s.size() - std::min(s.find_first_not_of('0'), s.size() - 1);
    if (digits > 19) return Count::TooLarge;
    const unsigned long long n = std::stoull(s);
    if (n > static_cast<unsigned long long>(kMaxCount)) return Count::TooLarge;
    out = static_cast<long>(n);
    return Count::Ok;
}

// What the CLI was doing, for the message when it runs out of memory or fails.
std::string g_doing = "starting";

const char* helpFor(const std::string& cmd) {
    if (cmd == "validate") return kValidateHelp;
    if (cmd == "expand") return kExpandHelp;
    if (cmd == "run") return kRunHelp;
    if (cmd == "dot") return kDotHelp;
    if (cmd == "format") return kFormatHelp;
    if (cmd == "rename") return kRenameHelp;
    if (cmd == "delete") return kDeleteHelp;
    return nullptr;
}

// Parses argv; returns an exit code when the command line is wrong, nullopt when it is fine.
// The --max-* options, which set the process-wide input limits. nullopt: `s` is not one; -1: it was read.
template <typename Next>
std::optional<int> parseLimit(const std::string& s, Next&& value, const std::string& command) {
    std::uint64_t InputLimits::*bytes = nullptr;
    std::size_t InputLimits::*count = nullptr;
    if (s == "--max-file-size")
        bytes = &InputLimits::maxFileBytes;
    else if (s == "--max-expansion-text")
        bytes = &InputLimits::maxExpansionBytes;
    else if (s == "--max-nodes")
        count = &InputLimits::maxNodes;
    else if (s == "--max-alias-nodes")
        count = &InputLimits::maxAliasNodes;
    else
        return std::nullopt;
    const std::optional<std::string> x = value("limit");
    if (!x) return usageError("option " + s + " needs a value", command);
    std::uint64_t v = 0;
    if (!parseSize(*x, v) || (count && v > SIZE_MAX))
        return usageError(s + " needs a number > 0 (or a size such as 512M or 2G), not `" + *x + "`",
                          command);
    if (bytes)
        inputLimits().*bytes = v;
    else
        inputLimits().*count = static_cast<std::size_t>(v);
    return -1;
}

std::optional<int> parseArgs(int argc, char** argv, Args& a) {
    std::vector<std::string> v(argv + 1, argv + argc);
    if (v.empty()) return usageError("no command given");
    if (v[0] == "--help" || v[0] == "-h" || v[0] == "help") {
        a.help = true;
        return std::nullopt;
    }
    if (v[0] == "--version") {
        std::cout << "treeplate-cli " << treeplateVersion() << "\n" << engineLibraryVersions() << "\n";
        return 0;
    }
    a.command = v[0];
    const char* help = helpFor(a.command);
    if (!help)
        return usageError("unknown command `" + a.command +
                          "` (expected validate, expand, run, dot, format, rename or delete)");
    for (std::size_t i = 1; i < v.size(); ++i) {
        const std::string& s = v[i];
        auto value = [&](const char* what) -> std::optional<std::string> {
            if (i + 1 >= v.size()) return std::nullopt;
            (void)what;
            return v[++i];
        };
        auto need = [&](const std::string& opt) {
            return usageError("option " + opt + " needs a value", a.command);
        };
        if (std::optional<int> rc = parseLimit(s, value, a.command); rc && *rc >= 0)
            return *rc;
        else if (rc)
            continue;
        if (s == "--help" || s == "-h")
            a.help = true;
        else if (s == "--strict")
            a.strict = true;
        else if (s == "--states" && a.command == "run")
            a.states = true;
        else if (s == "--expanded" && a.command == "dot")
            a.expanded = true;
        else if (s == "--positions" && a.command == "dot")
            a.positions = true;
        else if (s == "--check" && a.command == "format")
            a.check = true;
        else if (s == "--template" && a.command == "rename")
            a.templ = true;
        else if (s == "--keep-children" && a.command == "delete")
            a.keepChildren = true;
        else if ((s == "-o" || s == "--output") &&
                 (a.command == "expand" || a.command == "dot" || a.command == "format" ||
                  a.command == "rename" || a.command == "delete")) {
            auto x = value("file");
            if (!x) return need(s);
            a.output = *x;
        } else if (s == "--memory" && a.command != "dot") {
            auto x = value("memory");
            if (!x) return need(s);
            a.memory = parseMemoryKind(*x);
            if (!a.memory)
                return usageError("--memory must be javascript or numeric, not `" + *x + "`", a.command);
        } else if (s == "--samples" && (a.command == "run" || a.command == "validate")) {
            auto x = value("file");
            if (!x) return need(s);
            a.samples = *x;
        } else if (s == "--format" && a.command == "run") {
            auto x = value("format");
            if (!x) return need(s);
            if (*x != "text" && *x != "yaml" && *x != "jsonl")
                return usageError("--format must be text, yaml or jsonl, not `" + *x + "`", a.command);
            a.format = *x;
        } else if (s == "--ticks" && a.command == "run") {
            auto x = value("count");
            if (!x) return need(s);
            const Count c = parseCount(*x, a.ticks);
            if (c == Count::NotANumber)
                return usageError("--ticks needs a whole number >= 0, not `" + *x + "`", a.command);
            if (c == Count::TooLarge)
                return usageError(
                    "--ticks can be at most " + std::string(kMaxCountText) + ", not `" + *x + "`", a.command);
        } else if (s == "--states-at" && a.command == "dot") {
            auto x = value("tick");
            if (!x) return need(s);
            const Count c = parseCount(*x, a.statesAt);
            if (c == Count::NotANumber)
                return usageError("--states-at needs a tick number >= 0, not `" + *x + "`", a.command);
            if (c == Count::TooLarge)
                return usageError("--states-at can be at most " + std::string(kMaxCountText) + ", not `" +
                                      *x + "`",
                                  a.command);
        } else if (!s.empty() && s[0] == '-' && s != "-") {
            return usageError("unknown option `" + s + "` for " + a.command, a.command);
        } else if (a.file.empty()) {
            a.file = s;
        } else if ((a.command == "rename" && a.names.size() < 2) ||
                   (a.command == "delete" && a.names.empty())) {
            a.names.push_back(s);
        } else if (a.command == "rename" || a.command == "delete") {
            return usageError("unexpected argument `" + s + "` (" + a.command + " takes one FILE)",
                              a.command);
        } else {
            return usageError("more than one FILE given (`" + a.file + "` and `" + s + "`)", a.command);
        }
    }
    if (a.help) return std::nullopt;
    if (a.file.empty()) return usageError(a.command + " needs a FILE", a.command);
    if (a.command == "rename" && a.names.size() != 2)
        return usageError("rename needs FILE OLD NEW", a.command);
    if (a.command == "delete" && a.names.size() != 1) return usageError("delete needs FILE NODE", a.command);
    if (!std::filesystem::exists(a.file)) {
        std::cerr << a.file << ": error: no such file\n";
        return 1;
    }
    return std::nullopt;
}

void printDiagnostics(const Diagnostics& d, std::ostream& os) {
    for (const auto& x : d.all()) os << x.format() << "\n";
}

// Writes through a temporary file and a rename, so a failed write never leaves half a file.
bool writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
    std::string tmp = path + ".tmp-treeplate";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return false;
        try { // the output is made as it is written (expand): what fails on the way leaves no file
            write(out);
        } catch (...) {
            out.close();
            std::remove(tmp.c_str());
            throw;
        }
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            return false;
        }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) std::remove(tmp.c_str());
    return !ec;
}

bool writeFileAtomically(const std::string& path, const std::string& text) {
    return writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

// Writes to -o's file (atomically) or to standard output.
int emit(const Args& a, const std::function<void(std::ostream&)>& write) {
    g_doing = "writing " + (a.output.empty() ? std::string("the output") : a.output);
    if (a.output.empty()) {
        write(std::cout);
        return 0;
    }
    if (!writeFileAtomically(a.output, write)) {
        std::cerr << a.output << ": error: cannot write the file\n";
        return 1;
    }
    return 0;
}

int emit(const Args& a, const std::string& text) {
    return emit(a, [&](std::ostream& out) { out << text; });
}

// The command's build lives to the end of the process and is never destroyed: the operating system takes
// a million-node tree back at once, where destroying it costs a few million frees (5 % of `validate`).
// It stays reachable from here, so a leak checker does not count it.
Build* g_build = nullptr;

// `keepNodeDecls` false: the command never reads the document's node declarations after the build;
// `keepChildLists` false: nor the `children` fields of the tree's nodes; `keepCode` false: it never
// runs the tree.
Build* load(const Args& a, bool keepNodeDecls = true, bool keepChildLists = true, bool keepCode = true) {
    g_doing = "reading " + a.file + (a.samples.empty() ? "" : " and the samples file " + a.samples);
    BuildOptions opt;
    opt.strict = a.strict;
    opt.samplesFile = a.samples;
    opt.memory = a.memory;
    opt.keepNodeDecls = keepNodeDecls;
    opt.keepChildLists = keepChildLists;
    opt.keepCode = keepCode;
    g_build = buildFromFile(a.file, opt).release();
    return g_build;
}

// A file with only `samples:` (or a plain list) is an input file, such as ABTM-1's flight_input.yaml.
bool isInputFile(const Build& b) {
    const auto& d = b.document;
    return d && !d->hasNodes && d->templates.empty() && !d->samples.isNull();
}

int cmdValidate(const Args& a) {
    auto b = load(a, false, false, false);
    if (isInputFile(*b)) {
        if (!a.samples.empty()) {
            std::cerr << a.file << ": error: this is an input-samples file, not a tree: --samples goes with "
                      << "a tree\n";
            return 1;
        }
        // Checked as `run TREE --samples FILE` reads it: every variable a new slot of its memory.
        Program p;
        p.memory = b->memory.kind;
        Diagnostics d;
        const SampleRows samples =
            compileSamplesFile(a.file, p, d, [&p](const std::string& key, const SourceLoc&) {
                const std::int32_t s = p.slot(key);
                return s >= 0 ? s : p.appendSlotName(key);
            });
        printDiagnostics(d, std::cout);
        std::cout << a.file << ": " << d.errorCount() << (d.errorCount() == 1 ? " error" : " errors")
                  << "; an input file with " << samples.size() << " samples (use it with `run TREE --samples "
                  << a.file << "`)\n";
        return d.hasErrors() ? 1 : 0;
    }
    printDiagnostics(b->diags, std::cout);
    if (b->document) std::cout << a.file << ": " << describeMemory(b->memory) << "\n";
    int errors = b->diags.errorCount();
    int warnings = static_cast<int>(b->diags.all().size()) - errors;
    std::cout << a.file << ": " << errors << (errors == 1 ? " error, " : " errors, ") << warnings
              << (warnings == 1 ? " warning" : " warnings");
    if (!errors)
        std::cout << "; " << b->tree.nodes.size() << " nodes, " << b->tree.instances.size()
                  << " templated nodes";
    std::cout << "\n";
    return errors ? 1 : 0;
}

int cmdExpand(const Args& a) {
    auto b = load(a, false, true, false); // the nodes are written from the tree; nothing runs
    printDiagnostics(b->diags, std::cerr);
    if (b->diags.hasErrors()) return 1;
    return emit(a, [&](std::ostream& out) { writeExpandedDocument(*b, out); });
}

std::string jsonString(const std::string& s) {
    return jsonQuote(s);
}

std::string jsonNumberText(const std::string& s) {
    return (s == "nan" || s == "inf" || s == "-inf") ? jsonString(s) : s;
}

// A JavaScript value text as JSON: the values JSON cannot write become strings naming them.
std::string jsonValue(const std::string& text) {
    return isSpecialValueText(text) ? jsonString(text) : text;
}

// JSON is YAML's flow style, except for the names JSON cannot write; those are quoted.
std::string yamlFlow(const std::string& text) {
    return isSpecialValueText(text) ? "'" + text + "'" : text;
}

std::string locText(const SourceLoc& l, const std::string& file) {
    if (!l.known()) return file;
    return l.fileName() + ":" + std::to_string(l.line) + ":" + std::to_string(l.column);
}

int cmdRun(const Args& a) {
    auto b = load(a, false, false);
    if (isInputFile(*b)) {
        std::cerr << a.file
                  << ": error: this is an input-samples file, not a tree: use `treeplate-cli run TREE "
                  << "--samples " << a.file << "`\n";
        return 1;
    }
    printDiagnostics(b->diags, std::cerr);
    if (!b->runnable()) {
        std::cerr << a.file << ": cannot run: " << (b->diags.hasErrors() ? "the file has errors" : "no root")
                  << "\n";
        return 1;
    }
    const Program& p = b->program;
    const Tree& t = b->tree;
    g_doing = "running " + a.file;
    Executor ex(p);
    ex.setRecording(false); // only the last tick's changes are printed: nothing of a run is kept
    long ticks = a.ticks >= 0 ? a.ticks : (p.samples.empty() ? 1 : static_cast<long>(p.samples.size()));
    const std::size_t nodeSlots = t.nodes.size(); // slots [0, n) are __STATE__ of the nodes
    std::string out;
    std::size_t reported = 0; // evaluation errors already printed
    for (long k = 0; k < ticks; ++k) {
        State root = ex.tick();
        // (name, value text, whether the text is JSON already)
        std::vector<std::tuple<std::string, std::string, bool>> changed;
        for (const auto& [slot, v] : ex.lastChanges())
            if (static_cast<std::size_t>(slot) >= nodeSlots)
                changed.emplace_back(p.slotNames[slot], formatNumber(v), false);
        for (const auto& [slot, text] : ex.lastTextChanges())
            changed.emplace_back(p.slotNames[slot], text, true);
        for (; reported < ex.errorTotal(); ++reported) {
            // errors() keeps the latest ones; the ones not printed yet are at its end.
            const std::size_t back = ex.errorTotal() - reported;
            if (back > ex.errors().size()) continue;
            const EvalError& e = ex.errors()[ex.errors().size() - back];
            std::cerr << locText(e.loc, a.file) << ": error: tick " << e.tick << ": node `"
                      << t.nodes[e.node].name << "`: " << e.message << "\n";
        }
        const std::size_t tickNo = ex.tickCount();
        if (a.format == "text") {
            out += "tick " + std::to_string(tickNo) + ": " + t.nodes[t.root].name + " = " +
                   std::string(stateName(root));
            if (!changed.empty()) {
                out += "  |";
                for (const auto& [n, v, json] : changed) out += " " + n + "=" + v;
            }
            out += "\n";
            if (a.states) {
                out += "  states:";
                for (std::size_t i = 0; i < t.nodes.size(); ++i)
                    out +=
                        std::string(" ") + t.nodes[i].name + "=" + stateLetter(ex.state(static_cast<int>(i)));
                out += "\n";
            }
        } else if (a.format == "yaml") {
            out += "- tick: " + std::to_string(tickNo) + "\n  root: " + std::string(stateName(root)) +
                   "\n  changed:";
            if (changed.empty())
                out += " {}\n";
            else {
                out += "\n";
                for (const auto& [n, v, json] : changed)
                    out += "    " + n + ": " + (json ? yamlFlow(v) : v) + "\n";
            }
            if (a.states) {
                out += "  states:\n";
                for (std::size_t i = 0; i < t.nodes.size(); ++i)
                    out += "    " + t.nodes[i].name + ": " +
                           std::string(1, stateLetter(ex.state(static_cast<int>(i)))) + "\n";
            }
        } else {
            out += "{\"tick\":" + std::to_string(tickNo) +
                   ",\"root\":" + jsonString(std::string(stateName(root))) + ",\"changed\":{";
            for (std::size_t i = 0; i < changed.size(); ++i)
                out += (i ? "," : "") + jsonString(std::get<0>(changed[i])) + ":" +
                       (std::get<2>(changed[i]) ? jsonValue(std::get<1>(changed[i]))
                                                : jsonNumberText(std::get<1>(changed[i])));
            out += "}";
            if (a.states) {
                out += ",\"states\":{";
                for (std::size_t i = 0; i < t.nodes.size(); ++i)
                    out += (i ? "," : "") + jsonString(t.nodes[i].name) + ":\"" +
                           stateLetter(ex.state(static_cast<int>(i))) + "\"";
                out += "}";
            }
            out += "}\n";
        }
        if (out.size() > (1u << 20)) {
            std::cout << out;
            out.clear();
        }
    }
    std::cout << out;
    return 0;
}

// Reads FILE as text and as a document; nullopt (with the reason printed) when it does not read.
std::optional<std::pair<std::string, Document>> readDocument(const Args& a) {
    g_doing = "reading " + a.file;
    std::ifstream in(a.file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
        std::cerr << a.file << ": error: cannot read the file\n";
        return std::nullopt;
    }
    Diagnostics d;
    std::optional<Document> doc = parseDocument(text, a.file, d);
    if (!doc || d.hasErrors()) {
        printDiagnostics(d, std::cerr);
        std::cerr << a.file << ": the file does not read\n";
        return std::nullopt;
    }
    return std::make_pair(std::move(text), std::move(*doc));
}

// Writes `text` where -o says (FILE itself without it, atomically; "-" is standard output).
int writeResult(const Args& a, const std::string& text, const std::string& unchanged) {
    if (a.output == "-") {
        std::cout << text;
        return 0;
    }
    const std::string target = a.output.empty() ? a.file : a.output;
    if (target == a.file && text == unchanged) return 0;
    if (!writeFileAtomically(target, text)) {
        std::cerr << target << ": error: cannot write the file\n";
        return 1;
    }
    return 0;
}

// Applies `edit` (rename, delete) to FILE's document and writes the result as a patch of the text, as the
// app does: only the lines that hold what changed. When the patch cannot be placed or does not read as the
// edit (anchors and aliases, for one) the canonical style is written, and a note says so.
int cmdEdit(const Args& a, const char* verb, const std::function<bool(Document&, std::string&)>& edit) {
    auto read = readDocument(a);
    if (!read) return 1;
    auto& [text, before] = *read;
    Document after = before;
    std::string why;
    if (!edit(after, why)) {
        std::cerr << a.file << ": error: cannot " << verb << " `" << a.names[0] << "`: " << why << "\n";
        return 1;
    }
    bool patched = false;
    const std::string written = editedText(text, before, after, &patched);
    if (!patched)
        std::cerr << a.file << ": note: the edit could not be written as a patch of the text; the file is "
                  << "written in the canonical style (comments are not kept)\n";
    return writeResult(a, written, text);
}

int cmdRename(const Args& a) {
    return cmdEdit(a, "rename", [&](Document& d, std::string& why) {
        return a.templ ? renameTemplate(d, a.names[0], a.names[1], &why)
                       : renameNode(d, a.names[0], a.names[1], &why);
    });
}

int cmdDelete(const Args& a) {
    return cmdEdit(a, "delete", [&](Document& d, std::string& why) {
        return a.keepChildren ? deleteKeepChildren(d, a.names[0], &why) : deleteSubtree(d, a.names[0], &why);
    });
}

int cmdFormat(const Args& a) {
    auto read = readDocument(a);
    if (!read) return 1;
    const auto& [text, doc] = *read;
    const std::string formatted = saveDocument(doc);
    if (a.check) {
        if (formatted == text) return 0;
        std::cout << a.file << ": not in the canonical style (`treeplate-cli format " << a.file
                  << "` rewrites it)\n";
        return 1;
    }
    return writeResult(a, formatted, text);
}

int cmdDot(const Args& a) {
    auto b = load(a);
    printDiagnostics(b->diags, std::cerr);
    if (b->tree.root < 0) {
        std::cerr << a.file << ": cannot draw: the tree has no root\n";
        return 1;
    }
    ViewOptions vo = ViewOptions::initial(b->tree);
    vo.expandAll = a.expanded;
    std::vector<double> memory;
    DotOptions dopt;
    dopt.positions = a.positions;
    if (a.statesAt >= 0) {
        if (!b->runnable()) {
            std::cerr << a.file << ": cannot run to tick " << a.statesAt << ": the file has errors\n";
            return 1;
        }
        g_doing = "running " + a.file;
        Executor ex(b->program);
        ex.setRecording(false); // only the states after the last tick are drawn
        for (long k = 0; k < a.statesAt; ++k) ex.tick();
        memory = ex.memory();
        dopt.memory = &memory;
    }
    g_doing = "drawing " + a.file;
    ViewTree view = buildViewTree(b->tree, vo, dopt.memory);
    return emit(a, writeDot(b->tree, view, dopt));
}

// A big file is millions of small allocations and a few big vectors: the heap grows 64 MB at a time (fewer
// brk calls), and vectors up to 32 MB come from the heap, where a freed one is used again, rather than
// from fresh pages of their own (fewer page faults). About 8 % of `validate` on a million nodes.
// Not under a tight address-space limit (ulimit -v): there a 64 MB step fails where the few KB asked for
// would fit, and glibc then fails the allocation instead of taking less.
void tuneAllocator() {
#ifdef __GLIBC__
    constexpr rlim_t kRoomNeeded = rlim_t(1) << 30;
    rlimit as{};
    if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY && as.rlim_cur < kRoomNeeded) return;
    mallopt(M_TOP_PAD, 64 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

} // namespace

#if defined(__SANITIZE_ADDRESS__)
#define TREEPLATE_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TREEPLATE_ASAN 1
#endif
#endif

// Transparent huge pages for a big input. glibc's malloc asks the kernel for them only when its tunable
// says so (`glibc.malloc.hugetlb=1`), and it reads its tunables only when a process starts: so, given a
// file of 16 MB or more, the CLI starts itself once more with the tunable set. On a 48 MB file of a
// million nodes that is a sixth less CPU time (fewer TLB misses and page faults); a smaller file, a
// GLIBC_TUNABLES that already names hugetlb (set it to 0 to turn this off), valgrind and the sanitizer
// builds go on as they are.
void restartWithHugePagesForBigInput(char** argv) {
#if defined(__linux__) && defined(__GLIBC__) && !defined(TREEPLATE_ASAN)
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")) return;
    if (const char* pre = std::getenv("LD_PRELOAD"); pre && std::strstr(pre, "vgpreload")) return;
    bool big = false;
    for (char** arg = argv + 1; *arg && !big; ++arg) {
        std::error_code ec;
        const auto size = std::filesystem::file_size(*arg, ec);
        big = !ec && size >= (16u << 20);
    }
    if (!big) return;
    const std::string value =
        std::string(tunables && *tunables ? std::string(tunables) + ":" : "") + "glibc.malloc.hugetlb=1";
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv); // returns only when it failed (no /proc): then this process goes on
#else
    (void)argv;
#endif
}

int main(int argc, char** argv) {
    restartWithHugePagesForBigInput(argv);
    tuneAllocator();
    Args a;
    if (std::optional<int> rc = parseArgs(argc, argv, a)) return *rc;
    if (a.help) {
        const char* h = helpFor(a.command);
        std::cout << (h ? h : kUsage);
        return 0;
    }
    try {
        if (a.command == "validate") return cmdValidate(a);
        if (a.command == "expand") return cmdExpand(a);
        if (a.command == "run") return cmdRun(a);
        if (a.command == "format") return cmdFormat(a);
        if (a.command == "rename") return cmdRename(a);
        if (a.command == "delete") return cmdDelete(a);
        return cmdDot(a);
    } catch (const std::bad_alloc&) {
        std::cerr << a.file << ": error: out of memory while " << g_doing
                  << ": the input is too big for this machine\n";
        return 3;
    } catch (const std::length_error&) { // a container asked for more than it can hold
        std::cerr << a.file << ": error: out of memory while " << g_doing
                  << ": the input is too big for this machine\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << a.file << ": error: treeplate-cli failed while " << g_doing << ": " << e.what()
                  << " (a bug: please report it)\n";
        return 4;
    }
}
