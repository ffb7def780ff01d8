#include "program.h"

#include "expression_cache.h"
#include "js_memory.h"
#include "js_prelude.h"
#include "js_scan.h"
#include "samples_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <set>

namespace tp {

// The whole of `s` as a double, whatever the C locale says (Qt sets it from the environment, and a German
// one would read `1.5` as 1 with strtod). A leading `+` is accepted, as strtod did.
bool readDouble(std::string_view s, double& out) {
    if (!s.empty() && s[0] == '+') s.remove_prefix(1);
    if (s.empty() || s[0] == '+' || s[0] == ' ') return false;
    const bool negative = s[0] == '-';
    std::string_view body = negative ? s.substr(1) : s;
    if (body.size() > 2 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X')) { // hexadecimal, as strtod
        body.remove_prefix(2);
        const auto r = std::from_chars(body.data(), body.data() + body.size(), out, std::chars_format::hex);
        if (negative) out = -out;
        return r.ec == std::errc() && r.ptr == body.data() + body.size();
    }
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

std::optional<double> parseNumber(const std::string& raw) {
    std::string text = raw;
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    std::size_t start = text.find_first_not_of(" \t");
    if (start == std::string::npos)
        return text.empty() && raw.empty() ? std::optional<double>(0.0) : std::nullopt;
    text = text.substr(start);
    double v = 0;
    if (readDouble(text, v) && !std::isnan(v)) return v;
    if (text == "true" || text == "True" || text == "TRUE" || text == "yes") return 1.0;
    if (text == "false" || text == "False" || text == "FALSE" || text == "no") return 0.0;
    if (std::optional<State> s = parseState(text)) return static_cast<double>(*s);
    bool readsVariable = false;
    ExprResult r = compileExpression(text, [&](std::string_view, int) {
        readsVariable = true;
        return 0;
    });
    if (r.expr && !readsVariable)
        if (std::optional<double> c = r.expr->constant()) return c;
    return std::nullopt;
}

std::uint32_t SlotScopes::id(std::string_view scope) {
    if (ids_.size() > 0 && names_[ids_.back()] == scope) return ids_.back(); // slots come in runs
    auto [it, added] = idOf_.try_emplace(std::string(scope), static_cast<std::uint32_t>(names_.size()));
    if (added) names_.push_back(it->first);
    return it->second;
}

namespace {

constexpr std::size_t kMaxJsHeld = 900000;

bool isIdentifier(std::string_view s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
    return true;
}

std::string_view trimmed(std::string_view s) {
    std::size_t a = s.find_first_not_of(" \t\r\n");
    if (a == std::string_view::npos) return {};
    std::size_t b = s.find_last_not_of(" \t\r\n");
    return s.substr(a, b - a + 1);
}

std::string trim(std::string_view s) {
    return std::string(trimmed(s));
}

// The text on one line, for a message: a block or multi-line scalar's line breaks become spaces.
std::string oneLine(const std::string& s) {
    if (s.find_first_of("\r\n") == std::string::npos) return s;
    std::string out = trim(s);
    for (char& c : out)
        if (c == '\n' || c == '\r') c = ' ';
    return out;
}

// One `target = expression` of an action: an `assign` entry, or a part of an ABTM-2 `expr:`. The
// expression is the text of `source` from `exprOffset` on (for locations).
struct RawAssign {
    std::string target, expr;
    SourceLoc targetLoc;
    const Value* source = nullptr;
    int exprOffset = 0;
};

// At most how many assignments collectAssignments finds in action `n`: one an `assign` entry, one an
// `expr` part between semicolons.
std::size_t assignmentBound(const TreeNode& n) {
    std::size_t bound = 0;
    if (const Value* a = n.fields.find("assign")) bound += a->entries().size();
    if (const Value* x = n.fields.find("expr"); x && x->isScalar())
        bound += 1 + static_cast<std::size_t>(std::count(x->text().begin(), x->text().end(), ';'));
    return bound;
}

class Compiler {
  public:
    Compiler(const Tree& tree, Diagnostics& diags, const CompileOptions& opt)
        : tree_(tree), diags_(diags), opt_(opt) {}
    Program run();

  private:
    std::int32_t slotFor(const std::string& name, const std::string& scope = {});
    std::int32_t compile(const Value& v, const std::string& text, int offset);
    // Adds a compiled expression to the program, returning its index; without CompileOptions::keepCode it
    // is checked (its messages given) and not kept, and the index is 0: the program never runs.
    std::int32_t keep(CompiledExpr e);
    // Appends the assignments of action `n` to `out`; `report`: give their errors (the first pass does).
    void collectAssignments(const TreeNode& n, std::vector<RawAssign>& out, bool report = true);
    void buildCondition(const TreeNode& n, ExecNode& e);
    void buildAction(const TreeNode& n, ExecNode& e, const std::vector<RawAssign>& assigns);
    // The JavaScript memory's form of an expression, and of an action: each becomes one compiled function.
    std::int32_t jsFunction(const TreeNode& n, const Value& v, std::string text, bool condition,
                            const std::string& lead = {});
    void buildJsAction(const TreeNode& n, ExecNode& e);
    void declareJsVariables();
    void compileTheSamples();
    bool js() const { return opt_.memory == MemoryKind::JavaScript; }
    // Where the character at `offset` of the scalar's text was written: through escapes, block and
    // multi-line scalars and template substitutions (a character of an argument: its `$arg`).
    static SourceLoc locate(const Value& v, int offset) { return v.locate(offset); }

    const Tree& tree_;
    Diagnostics& diags_;
    CompileOptions opt_;
    Program p_;
    bool failed_ = false;
};

std::int32_t Compiler::slotFor(const std::string& name, const std::string& scope) {
    std::int32_t s = p_.slot(name);
    if (s < 0) {
        s = p_.appendSlotName(name);
        p_.initial.push_back(0.0);
        p_.slotScope.push_back(scope);
    } else if (!scope.empty() && p_.slotScope[s].empty()) {
        p_.slotScope.set(static_cast<std::size_t>(s), scope);
    }
    return s;
}

std::int32_t Compiler::compile(const Value& v, const std::string& text, int offset) {
    const SlotResolver resolve = [&](std::string_view name, int column) {
        if (const std::int32_t s = p_.slot(name); s >= 0) return s;
        std::string n(name);
        SourceLoc at = locate(v, offset + column - 1);
        std::string msg = "variable `" + n + "` is read but declared nowhere (it starts at 0)";
        if (opt_.strict) {
            diags_.error(at, msg);
            failed_ = true;
        } else {
            diags_.warning(at, msg);
        }
        return slotFor(n);
    };
    ExprResult r = opt_.cache ? opt_.cache->compile(text, resolve) : compileExpression(text, resolve);
    for (const auto& d : r.diags) {
        SourceLoc at = locate(v, offset + d.column - 1);
        if (d.error)
            diags_.error(at, d.message + " in `" + oneLine(text) + "`");
        else
            diags_.warning(at, d.message);
    }
    if (!r.expr) {
        failed_ = true;
        return -1;
    }
    return keep(std::move(*r.expr));
}

std::int32_t Compiler::keep(CompiledExpr e) {
    if (!opt_.keepCode) return 0;
    e.dropPostfix(); // the executor runs the lowered form only
    p_.exprs.push_back(std::move(e));
    return static_cast<std::int32_t>(p_.exprs.size() - 1);
}

void Compiler::collectAssignments(const TreeNode& n, std::vector<RawAssign>& out, bool report) {
    const auto fail = [&](const SourceLoc& at, const std::string& msg) {
        if (!report) return;
        diags_.error(at, msg);
        failed_ = true;
    };
    if (const Value* a = n.fields.find("assign")) {
        if (!a->isMap()) {
            fail(a->loc, "`assign` of `" + n.name + "` must be a map {variable: expression}");
        } else {
            for (const auto& e : a->entries()) {
                if (!e.value.isScalar()) {
                    fail(e.value.loc, "the value assigned to `" + e.key + "` must be an expression");
                    continue;
                }
                out.push_back({e.key, e.value.text(), e.keyLoc, &e.value, 0});
            }
        }
    }
    if (const Value* x = n.fields.find("expr")) {
        if (!x->isScalar()) {
            fail(x->loc, "`expr` of action `" + n.name + "` must be `variable = expression; ...`");
            return;
        }
        const std::string& s = x->text();
        std::size_t pos = 0;
        while (pos <= s.size()) {
            std::size_t end = s.find(';', pos);
            if (end == std::string::npos) end = s.size();
            std::string part = s.substr(pos, end - pos);
            std::size_t lead = part.find_first_not_of(" \t\r\n");
            if (lead != std::string::npos) {
                // ABTM-2's calculator writes `VAR := EXPRESSION`.
                std::size_t walrus = part.find(":=");
                if (walrus != std::string::npos) part[walrus] = ' ';
                std::size_t eq = walrus != std::string::npos ? walrus + 1 : part.find('=');
                bool isCompare = eq != std::string::npos && eq + 1 < part.size() && part[eq + 1] == '=';
                if (eq == std::string::npos || isCompare ||
                    (eq > 0 && std::string("!<>").find(part[eq - 1]) != std::string::npos)) {
                    fail(locate(*x, static_cast<int>(pos + lead)),
                         "expected `variable = expression` in action `" + n.name + "`: `" +
                             oneLine(trim(part)) + "`");
                } else {
                    out.push_back({trim(part.substr(0, eq)), part.substr(eq + 1),
                                   locate(*x, static_cast<int>(pos + lead)), x,
                                   static_cast<int>(pos + eq + 1)});
                }
            }
            pos = end + 1;
        }
    }
}

void Compiler::buildAction(const TreeNode& n, ExecNode& e, const std::vector<RawAssign>& assigns) {
    e.first = static_cast<std::uint32_t>(p_.assigns.size());
    for (const auto& a : assigns) {
        if (!isIdentifier(a.target)) {
            diags_.error(a.targetLoc, "cannot assign to `" + a.target + "`: not a variable name");
            failed_ = true;
            continue;
        }
        std::int32_t slot = slotFor(a.target);
        std::string rhs = trim(a.expr);
        std::int32_t expr;
        if (rhs == "default") {
            expr = keep(*compileExpression("1", {}).expr);
        } else {
            int lead = static_cast<int>(a.expr.find_first_not_of(" \t\r\n")); // as trim() does
            expr = compile(*a.source, rhs, a.exprOffset + (lead < 0 ? 0 : lead));
        }
        if (expr >= 0) p_.assigns.push_back({slot, expr});
    }
    e.count = static_cast<std::uint32_t>(p_.assigns.size()) - e.first;
    if (assigns.empty() && !n.fields.find("assign") && !n.fields.find("expr"))
        diags_.warning(n.loc,
                       "action `" + n.name + "` has no `assign` (or `expr`): it does nothing and returns S");
}

void Compiler::buildCondition(const TreeNode& n, ExecNode& e) {
    e.first = static_cast<std::uint32_t>(p_.rules.size());
    // One rule's expression: compiled for the memory the program runs on (-1: no rule). On the JavaScript
    // memory an empty expression is false, so it is no rule at all.
    auto rule = [&](const Value& v) -> std::int32_t {
        if (!js()) return compile(v, v.text(), 0);
        return trimmed(v.text()).empty() ? -1 : jsFunction(n, v, v.text(), true);
    };
    const Value* x = n.fields.find("expr");
    bool abtm1 = n.fields.find("S") || n.fields.find("F") || n.fields.find("R");
    auto stateField = [&](const char* key, State dflt) {
        const Value* v = n.fields.find(key);
        if (!v) return dflt;
        if (v->isScalar())
            if (std::optional<State> s = parseState(v->text())) return *s;
        diags_.error(v->loc, std::string("`") + key + "` of `" + n.name + "` must be a state (S, F, R)");
        failed_ = true;
        return dflt;
    };
    if (abtm1) {
        if (x)
            diags_.warning(x->loc, "condition `" + n.name + "` has both S/F/R and `expr`: `expr` is ignored");
        bool haveDefault = false;
        for (const auto& [key, st] :
             {std::pair{"F", State::Failure}, {"S", State::Success}, {"R", State::Running}}) {
            const Value* v = n.fields.find(key);
            if (!v) continue;
            if (!v->isScalar()) {
                diags_.error(v->loc, std::string("`") + key + "` of `" + n.name +
                                         "` must be an expression or `default`");
                failed_ = true;
                continue;
            }
            if (trimmed(v->text()) == "default") {
                if (!haveDefault) e.fallback = st;
                haveDefault = true;
                continue;
            }
            if (std::int32_t ex = rule(*v); ex >= 0) p_.rules.push_back({ex, st});
        }
        if (!haveDefault) e.fallback = State::Running;
    } else if (x) {
        State t = stateField("true_state", State::Success);
        State f = stateField("false_state", State::Running);
        if (!x->isScalar()) {
            diags_.error(x->loc, "`expr` of condition `" + n.name + "` must be an expression");
            failed_ = true;
        } else if (trimmed(x->text()) == "default") {
            e.fallback = t;
        } else {
            if (std::int32_t ex = rule(*x); ex >= 0) p_.rules.push_back({ex, t});
            e.fallback = f;
        }
    } else {
        diags_.error(n.loc, "condition `" + n.name + "` has neither S/F/R nor `expr`");
        failed_ = true;
    }
    e.count = static_cast<std::uint32_t>(p_.rules.size()) - e.first;
}

namespace {

// The built-in templates are written in the numeric grammar; on the JavaScript memory their expressions
// are read with the same meaning: `=` compares, binary `!` is `!=`, `&` and `|` are logical.
std::string numericToJs(const std::string& text) {
    std::string out;
    bool operand = false; // the previous token ends an operand (so a `!` after it is binary)
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const char next = i + 1 < text.size() ? text[i + 1] : '\0';
        if (std::isspace(static_cast<unsigned char>(c))) {
            out += c;
            continue;
        }
        if (c == '=' || c == '!' || c == '<' || c == '>') {
            if (next == '=') {
                out += text.substr(i, 2);
                ++i;
            } else if (c == '=') {
                out += "==";
            } else if (c == '!' && operand) {
                out += "!=";
            } else {
                out += c;
            }
            operand = false;
        } else if ((c == '&' || c == '|')) {
            out += std::string(2, c);
            if (next == c) ++i;
            operand = false;
        } else {
            out += c;
            operand = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == ')';
        }
    }
    return out;
}

} // namespace

std::int32_t Compiler::jsFunction(const TreeNode& n, const Value& v, std::string text, bool condition,
                                  const std::string& lead) {
    if (fromBuiltinTemplate(n.loc)) text = numericToJs(text);
    JsFunction f;
    f.node = static_cast<std::int32_t>(&n - tree_.nodes.data());
    // The expression starts on the function's first line, so a line inside it is a line of the source.
    // `lead` (an assignment's `target = (`) comes before it on that line and is not the user's text.
    const std::string head = (condition ? "function () { return (" : "function () {") + lead;
    f.source = head + text + (condition ? "\n) != false; }" : lead.empty() ? "\n}" : "\n); }");
    f.textBegin = head.size();
    f.textSize = text.size();
    f.where = v;
    f.lines.push_back(v.locate(0));
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') f.lines.push_back(v.locate(static_cast<int>(i + 1)));
    if (mayAssign(lead + text))
        for (const std::string& name : stateMentions(lead + text))
            if (std::int32_t slot = p_.slot(name); slot >= 0 && slot < p_.js.firstVariable)
                f.stateSlots.push_back(slot);
    p_.js.functions.push_back(std::move(f));
    return static_cast<std::int32_t>(p_.js.functions.size() - 1);
}

void Compiler::buildJsAction(const TreeNode& n, ExecNode& e) {
    e.first = static_cast<std::uint32_t>(p_.assigns.size());
    if (const Value* a = n.fields.find("assign")) {
        if (!a->isMap()) {
            diags_.error(a->loc, "`assign` of `" + n.name + "` must be a map {variable: expression}");
            failed_ = true;
        } else {
            for (const auto& en : a->entries()) {
                if (!en.value.isScalar()) {
                    diags_.error(en.value.loc,
                                 "the value assigned to `" + en.key + "` must be an expression");
                    failed_ = true;
                    continue;
                }
                std::string rhs = trimmed(en.value.text()) == "default" ? std::string("1") : en.value.text();
                p_.assigns.push_back({-1, jsFunction(n, en.value, rhs, false, en.key + " = (")});
            }
        }
    }
    if (const Value* x = n.fields.find("expr")) {
        if (!x->isScalar()) {
            diags_.error(x->loc, "`expr` of action `" + n.name + "` must be JavaScript statements");
            failed_ = true;
        } else if (!trimmed(x->text()).empty()) {
            p_.assigns.push_back({-1, jsFunction(n, *x, x->text(), false)});
        }
    }
    e.count = static_cast<std::uint32_t>(p_.assigns.size()) - e.first;
    if (!n.fields.find("assign") && !n.fields.find("expr"))
        diags_.warning(n.loc,
                       "action `" + n.name + "` has no `expr` (or `assign`): it does nothing and returns S");
}

// The globals the memory keeps and shows: declared ones, sample keys, and what actions assign.
void Compiler::declareJsVariables() {
    p_.js.firstVariable = static_cast<std::int32_t>(tree_.nodes.size());
    std::set<std::string> warnedRos;
    const bool haveScripts = !opt_.scripts.empty();
    std::vector<std::int32_t> withoutValue; // declared, no value given: 0 (SPEC §3) unless given later
    for (const auto& v : tree_.variables) {
        std::int32_t s = slotFor(v.name, v.scope);
        if (v.initial.empty()) {
            withoutValue.push_back(s);
            continue;
        }
        if (s < p_.js.firstVariable) { // a node's state: a number, as on the numeric memory
            if (std::optional<double> num = parseNumber(v.initial))
                p_.initial[s] = *num;
            else
                diags_.warning(v.loc, "initial state `" + v.initial + "` of `" + v.name +
                                          "` is not a state; ∅ is used");
            continue;
        }
        if (p_.js.initial.size() <= static_cast<std::size_t>(s)) {
            p_.js.initial.resize(s + 1);
            p_.js.initialLoc.resize(s + 1);
        }
        if (!p_.js.initial[s].empty()) continue; // the first declaration counts (ABTM-2)
        p_.js.initial[s] = v.initial;
        p_.js.initialLoc[s] = v.loc;
        if (!haveScripts)
            for (const RosReference& r : unknownRosMessages(v.initial))
                if (warnedRos.insert(r.message).second)
                    diags_.warning(
                        v.loc, "ROS message `" + r.message +
                                   "` has no built-in shape and no script defines it: it is an empty object");
    }
    for (std::int32_t s : withoutValue) {
        if (p_.js.declared.size() <= static_cast<std::size_t>(s)) p_.js.declared.resize(s + 1);
        p_.js.declared[s] = 1;
    }
    // Variables only a sample sets or an action assigns are not created before that, as in ABTM-2: until
    // then reading one is a ReferenceError.
    compileTheSamples();
    for (const auto& n : tree_.nodes) {
        if (n.type != NodeType::Action) continue;
        if (const Value* x = n.fields.find("expr"); x && x->isScalar())
            for (const std::string& g : assignedGlobals(x->text())) slotFor(g);
        if (const Value* a = n.fields.find("assign"); a && a->isMap())
            for (const auto& en : a->entries())
                if (en.key.find_first_of(".[") == std::string::npos) slotFor(en.key);
    }
}

// The tree's samples, or those of the samples file, each given a slot for every variable it sets (before
// any expression compiles, so that a variable only samples set is declared by them).
void Compiler::compileTheSamples() {
    auto slot = [&](const std::string& key, const SourceLoc&) { return slotFor(key, js() ? "input" : ""); };
    if (!opt_.samplesFile.empty()) {
        p_.samples = compileSamplesFile(opt_.samplesFile, p_, diags_, slot);
        return;
    }
    SampleCompiler c(p_, diags_, slot);
    c.addList(tree_.samples);
    p_.samples = c.finish();
}

Program Compiler::run() {
    const auto& nodes = tree_.nodes;
    p_.memory = opt_.memory;
    // About one rule and one expression per leaf: no doubling of the biggest vectors while they fill.
    // Actions may name variables declared nowhere (a template's `~mem`): at most one slot an assignment.
    std::size_t leaves = 0, assignments = 0;
    for (const auto& n : nodes) {
        leaves += isControl(n.type) ? 0 : 1;
        if (n.type == NodeType::Action) assignments += assignmentBound(n);
    }
    // Slot i is __STATE__ of node i: a node's state is its memory slot, nothing is kept twice.
    const std::size_t slots = nodes.size() + tree_.variables.size() + assignments;
    // The index's table is filled when reserved: it is not sized for assignments to declared variables.
    p_.slotIndex.reserve(nodes.size() + tree_.variables.size());
    p_.slotNames.reserve(slots);
    p_.initial.reserve(slots);
    p_.slotScope.reserve(slots);
    p_.childIndex.reserve(nodes.size());
    if (opt_.keepCode) p_.exprs.reserve(leaves);
    p_.rules.reserve(leaves);
    // Node names are unique, so their state slots are added without looking each one up first.
    for (const auto& n : nodes) {
        p_.appendSlotName("__STATE__" + n.name);
        p_.initial.push_back(0.0);
        p_.slotScope.push_back({});
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) p_.initial[i] = static_cast<double>(State::Undefined);
    // One action's assignments at a time: the first pass makes the slots they assign (so that an
    // expression reading one is compiled after it exists) and gives their errors, the node loop reads
    // them again; a hundred thousand actions' are not held at once.
    std::vector<RawAssign> assigns;
    if (js()) {
        declareJsVariables();
        p_.js.scripts = opt_.scripts;
    } else {
        for (const auto& v : tree_.variables) {
            if (!isIdentifier(v.name)) {
                diags_.warning(v.loc, "`" + v.name + "` is not a valid variable name for expressions");
            }
            std::int32_t s = slotFor(v.name, v.scope);
            if (v.initial.empty()) continue;
            if (std::optional<double> num = parseNumber(v.initial))
                p_.initial[s] = *num;
            else
                diags_.warning(v.loc, "initial value `" + v.initial + "` of `" + v.name +
                                          "` is not a number; 0 is used");
        }
        compileTheSamples();
        for (const auto& n : nodes)
            if (n.type == NodeType::Action) {
                assigns.clear();
                collectAssignments(n, assigns);
                for (const auto& a : assigns)
                    if (isIdentifier(a.target)) slotFor(a.target);
            }
    }

    p_.nodes.resize(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const TreeNode& n = nodes[i];
        ExecNode& e = p_.nodes[i];
        e.type = n.type;
        e.stateSlot = static_cast<std::int32_t>(i);
        if (isControl(n.type)) {
            e.first = static_cast<std::uint32_t>(p_.childIndex.size());
            for (int c : n.children) p_.childIndex.push_back(static_cast<std::uint32_t>(c));
            e.count = static_cast<std::uint32_t>(n.children.size());
        } else if (n.type == NodeType::Condition) {
            buildCondition(n, e);
        } else if (js()) {
            buildJsAction(n, e);
        } else {
            assigns.clear();
            collectAssignments(n, assigns, false);
            buildAction(n, e, assigns);
        }
    }
    if (js()) {
        p_.js.initial.resize(p_.slotNames.size());
        p_.js.initialLoc.resize(p_.slotNames.size());
    }
    if (js()) {
        p_.js.initial.resize(p_.slotNames.size());
        p_.js.initialLoc.resize(p_.slotNames.size());
        p_.js.declared.resize(p_.slotNames.size());
        // Every name and compiled function holds a slot of Duktape's value stack, which stops at 1,000,000.
        const std::size_t held = p_.slotNames.size() + p_.js.functions.size();
        if (held > kMaxJsHeld) {
            diags_.error({tree_.root >= 0 ? tree_.nodes[tree_.root].loc : SourceLoc{}},
                         "the tree is too large for the JavaScript memory: " + std::to_string(held) +
                             " variables, node states and expressions (at most " +
                             std::to_string(kMaxJsHeld) + ")");
            failed_ = true;
        } else {
            // Sets a heap up once: syntax errors in every function, scripts and initial values that throw.
            JsMemory check(p_, &diags_);
            if (!check.ready()) failed_ = true;
        }
    }
    p_.root = tree_.root;
    if (failed_ || diags_.hasErrors()) p_.root = -1;
    p_.codeKept = opt_.keepCode || p_.memory == MemoryKind::JavaScript; // its functions are kept
    return std::move(p_);
}

} // namespace

std::string jsonQuote(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += static_cast<char>(c);
        } else if (c < 0x20) {
            static const char* hex = "0123456789abcdef";
            out += "\\u00";
            out += hex[c >> 4];
            out += hex[c & 15];
        } else {
            out += static_cast<char>(c);
        }
    }
    return out + "\"";
}

std::string yamlToValueText(const Value& v) {
    switch (v.kind()) {
    case Value::Kind::Null:
        return "null";
    case Value::Kind::Scalar: {
        const std::string& t = v.text();
        if (v.quoted) return jsonQuote(t);
        if (t == "true" || t == "True" || t == "TRUE") return "true";
        if (t == "false" || t == "False" || t == "FALSE") return "false";
        if (t == "null" || t == "Null" || t == "NULL" || t == "~" || t.empty()) return "null";
        double d = 0;
        if (readDouble(t, d) && std::isfinite(d)) return numberText(d);
        if (t == ".inf" || t == ".Inf") return "Infinity";
        if (t == "-.inf" || t == "-.Inf") return "-Infinity";
        return jsonQuote(t);
    }
    case Value::Kind::List: {
        std::string out = "[";
        for (std::size_t i = 0; i < v.items().size(); ++i)
            out += (i ? "," : "") + yamlToValueText(v.items()[i]);
        return out + "]";
    }
    case Value::Kind::Map: {
        std::string out = "{";
        for (std::size_t i = 0; i < v.entries().size(); ++i)
            out +=
                (i ? "," : "") + jsonQuote(v.entries()[i].key) + ":" + yamlToValueText(v.entries()[i].value);
        return out + "}";
    }
    }
    return "null";
}

SampleRows compileSamples(const Value& samples, Program& p, Diagnostics& diags) {
    const bool js = p.memory == MemoryKind::JavaScript;
    SampleCompiler c(p, diags, [&](const std::string& key, const SourceLoc& keyLoc) {
        std::int32_t slot = p.slot(key);
        if (slot >= 0) return slot;
        slot = p.appendSlotName(key);
        p.initial.push_back(0.0);
        p.slotScope.push_back("input");
        if (js) {
            p.js.initial.resize(p.slotNames.size());
            p.js.initialLoc.resize(p.slotNames.size());
        }
        diags.warning(keyLoc, "sample variable `" + key + "` is used by no node");
        return slot;
    });
    c.addList(samples);
    return c.finish();
}

Program compileProgram(const Tree& tree, Diagnostics& diags, const CompileOptions& opt) {
    Compiler c(tree, diags, opt);
    return c.run();
}

} // namespace tp
