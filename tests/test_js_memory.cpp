// ABTM-2's JavaScript memory (SPEC §9) end to end: the loose truth of conditions, JavaScript actions,
// node states written by actions, changes decided by JSON, step back over value texts, samples as whole
// values, the calculator dialect of the numeric memory, the memory choice, the built-in ROS message shapes,
// scripts, bad input (syntax errors, throws, endless loops), the sandbox, and ABTM-2's own example files.
// Cases that could hang or abort the process (endless loops, hostile getters) run in a child process with a
// time limit, so that a failure is reported instead of stopping the suite.
#include "engine_test_util.h"
#include "js_heap.h"
#include "js_memory.h"
#include "memory_choice.h"
#include "yaml_reader.h"

#include <QDir>
#include <QDirIterator>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace tp;
using namespace tp::test;

// QCOMPARE of two std::strings that prints both when they differ.
#define QCOMPARE_S(actual, expected)                                                                         \
    QCOMPARE(QString::fromStdString(actual), QString::fromStdString(expected))

namespace {

std::string shared(const std::string& rel) {
    return QFileInfo(QStringLiteral(TREEPLATE_RESOURCES "/../../shared/examples/abtm2/") +
                     QString::fromStdString(rel))
        .absoluteFilePath()
        .toStdString();
}

std::string resource(const std::string& rel) {
    return std::string(TREEPLATE_RESOURCES) + "/" + rel;
}

void writeFile(const QString& path, const std::string& text) {
    QDir().mkpath(QFileInfo(path).absolutePath());
    std::ofstream(path.toStdString(), std::ios::binary) << text;
}

// A YAML double-quoted scalar of `s`.
std::string yq(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

// The value text of variable `name` now.
std::string textOf(const Executor& ex, const Build& b, const std::string& name) {
    const std::int32_t s = b.program.slot(name);
    if (s < 0) return "<no slot " + name + ">";
    if (static_cast<std::size_t>(s) >= ex.texts().size()) return "<no text " + name + ">";
    return ex.texts()[static_cast<std::size_t>(s)];
}

char letter(const Executor& ex, const Build& b, const std::string& node) {
    const int n = b.tree.find(node);
    return n < 0 ? '?' : stateLetter(ex.state(n));
}

// Diagnostics whose message contains `text`.
std::vector<Diagnostic> mentioning(const Diagnostics& d, const std::string& text) {
    std::vector<Diagnostic> out;
    for (const auto& x : d.all())
        if (x.message.find(text) != std::string::npos) out.push_back(x);
    return out;
}

// The 1-based line of the first line of `yaml` containing `needle`, and the 1-based column just after
// `needle` (where the text following it starts).
std::pair<int, int> lineAndColumnAfter(const std::string& yaml, const std::string& needle) {
    int line = 1;
    std::size_t start = 0;
    while (start < yaml.size()) {
        std::size_t end = yaml.find('\n', start);
        if (end == std::string::npos) end = yaml.size();
        const std::string l = yaml.substr(start, end - start);
        if (std::size_t at = l.find(needle); at != std::string::npos)
            return {line, static_cast<int>(at + needle.size()) + 1};
        ++line;
        start = end + 1;
    }
    return {0, 0};
}

// Runs `fn` in a child process and says how it ended: "ok" (returned 0), "exit N", "signal N" or
// "timeout" (killed after `seconds`). The child prints its own reasons to stderr.
std::string inChild(const std::function<int()>& fn, double seconds) {
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) return "fork failed";
    if (pid == 0) {
        // The child reports through its exit status: not through Qt Test's crash handler.
        std::signal(SIGABRT, SIG_DFL);
        std::signal(SIGSEGV, SIG_DFL);
        std::signal(SIGBUS, SIG_DFL);
        std::signal(SIGFPE, SIG_DFL);
        const int rc = fn();
        std::fflush(nullptr);
        _exit(rc);
    }
    const auto start = std::chrono::steady_clock::now();
    int status = 0;
    for (;;) {
        if (waitpid(pid, &status, WNOHANG) == pid) break;
        if (std::chrono::steady_clock::now() - start > std::chrono::duration<double>(seconds)) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            return "timeout";
        }
        usleep(5000);
    }
    if (WIFEXITED(status))
        return WEXITSTATUS(status) == 0 ? "ok" : "exit " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
    return "unknown";
}

// A one-condition JavaScript document.
std::string conditionDoc(const std::string& expr, const std::string& states) {
    return "memory: javascript\nvars: {x: 0}\nnodes:\n  c:\n    type: condition\n    expr: " + yq(expr) +
           "\n" + states;
}

} // namespace

class TestJsMemory : public QObject {
    Q_OBJECT
  private slots:
    // Conditions
    void looseTruth_data();
    void looseTruth();
    void trueAndFalseStates();
    void abtm1RulesUnderJavaScript();
    // Actions and node states
    void multiStatementActions();
    void assignMapUnderJavaScript();
    void actionResetsLatchThroughState();
    void conditionsReadStatesWithDoubleEquals();
    // Changes, trace, step back
    void changesAreDecidedByJson();
    void rewindRestoresTexts();
    // Samples and user edits
    void samplesAreWholeValues();
    void queuedTextIsAppliedAndRecorded();
    void yamlToValueTextKinds();
    // The numeric memory's ABTM-2 dialect
    void calculatorDialect();
    // Memory choice
    void memoryKeyWinsOverDetection();
    void buildOptionOverridesKey();
    void importMemoryMeansJavaScript();
    void javaScriptOnlySyntax_data();
    void javaScriptOnlySyntax();
    void sharedSyntaxAloneIsJavaScript();
    void sharedSyntaxWithSingleEqualsIsNumeric();
    void abtm1FilesAreNumeric();
    void builtinTemplatesInJavaScriptDocument();
    void builtinTemplatesKeepNumericDocumentNumeric();
    void builtinLatchDoesNotDecideForUser();
    void describeMemoryNamesReasonAndPlace();
    // ROS
    void rosShapes_data();
    void rosShapes();
    void rosObjectsAreFresh();
    void unknownRosMessageWarnsOnce();
    // Scripts
    void scriptDefinesFunction();
    void missingScriptIsWarning();
    void throwingScriptIsReported();
    void scriptRosShapeWinsOverBuiltin();
    // Bad input
    void syntaxErrorInConditionIsLocated();
    void syntaxErrorOnSecondLineIsLocated();
    void referenceErrorDoesNotStopRun();
    void endlessLoopIsStopped();
    void endlessLoopWithCatchIsStopped();
    void catastrophicRegexIsStopped();
    void throwingInitialValueIsWarning();
    void hostileGetterDoesNotHang();
    void throwingGlobalGetterDoesNotAbort();
    // Sandbox
    void noFileOrProcessAccess();
    // ABTM-2's files
    void abtm2ExamplesValidateAndRun();
    void abtm2TestWithInputSamples();
    void abtm2Example1();
};

// ---- Conditions
// ---------------------------------------------------------------------------------------------

void TestJsMemory::looseTruth_data() {
    QTest::addColumn<QString>("expr");
    QTest::addColumn<QString>("state");
    const char* rows[][2] = {
        {"0", "F"},         {"''", "F"},     {"false", "F"}, {"'0'", "F"},     {"[]", "F"}, {"' '", "F"},
        {"undefined", "S"}, {"NaN", "S"},    {"{}", "S"},    {"'x'", "S"},     {"1", "S"},  {"null", "S"},
        {"true", "S"},      {"x > -1", "S"}, {"x", "F"},     {"'false'", "S"}, {"-1", "S"}, {"[1, 2]", "S"},
    };
    for (auto& r : rows) QTest::newRow(r[0]) << QString(r[0]) << QString(r[1]);
}

void TestJsMemory::looseTruth() {
    QFETCH(QString, expr);
    QFETCH(QString, state);
    auto b = mustBuild(conditionDoc(expr.toStdString(), "    true_state: S\n    false_state: F\n"));
    QVERIFY(b->runnable());
    QCOMPARE(b->memory.kind, MemoryKind::JavaScript);
    Executor ex(b->program);
    ex.tick();
    QVERIFY2(ex.errors().empty(), ex.errors().empty() ? "" : ex.errors()[0].message.c_str());
    QCOMPARE(QString(QChar(letter(ex, *b, "c"))), state);
}

void TestJsMemory::trueAndFalseStates() {
    struct Case {
        const char* expr;
        const char* states;
        char expect;
    } cases[] = {
        {"1", "    true_state: FAILURE\n    false_state: S\n", 'F'},
        {"0", "    true_state: F\n    false_state: SUCCESS\n", 'S'},
        {"1", "", 'S'}, // missing true_state: S
        {"0", "", 'R'}, // missing false_state: R
        {"0", "    true_state: F\n", 'R'},
        {"1", "    false_state: F\n", 'S'},
        {"default", "    true_state: F\n    false_state: S\n", 'F'}, // default is true
        {"default", "", 'S'},
        {"", "    true_state: S\n    false_state: F\n", 'F'}, // empty expression: false
        {"   ", "    true_state: S\n    false_state: F\n", 'F'},
    };
    for (const Case& c : cases) {
        auto b = mustBuild(conditionDoc(c.expr, c.states));
        QVERIFY2(b->runnable(), c.expr);
        Executor ex(b->program);
        ex.tick();
        QVERIFY2(ex.errors().empty(), c.expr);
        const std::string what = std::string("expr `") + c.expr + "` with\n" + c.states;
        QVERIFY2(letter(ex, *b, "c") == c.expect, what.c_str());
    }
}

void TestJsMemory::abtm1RulesUnderJavaScript() {
    auto b = mustBuild(R"Y(memory: javascript
vars: {x: 0}
nodes:
  c: {type: condition, F: "x < 0", S: "x > 1", R: default}
  d: {type: condition, S: "x > 0", F: "x > 1"}
  e: {type: condition, S: "x > 100", F: default}
  root: {type: parallel, children: [c, d, e]}
samples:
  - {x: 2}
  - {x: -1}
  - {x: 0.5}
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    std::string c, d, e;
    for (int i = 0; i < 3; ++i) {
        ex.tick();
        c += letter(ex, *b, "c");
        d += letter(ex, *b, "d");
        e += letter(ex, *b, "e");
    }
    QCOMPARE_S(c, std::string("SFR"));
    QCOMPARE_S(d, std::string("FRS")); // F is tried first; no default: R
    QCOMPARE_S(e, std::string("FFF"));
    QVERIFY(ex.errors().empty());
}

// ---- Actions and node states
// --------------------------------------------------------------------------------

void TestJsMemory::multiStatementActions() {
    auto b = mustBuild(R"Y(memory: javascript
vars:
  n: 0
  s: "''"
  o: "{a: 1, list: []}"
  total: 0
  f: 0
nodes:
  act:
    type: action
    expr: |
      n += 2; n++;
      for (var i = 0; i < 3; i++) { total += i; }
      f = Math.floor(7 / 2) + Math.floor(-0.5);
      s = s + 'ab' + n;
      o.a = o.a * 10; o.list.push(n); o.name = 'obj';
)Y");
    QVERIFY(b->runnable());
    QVERIFY2(b->program.slot("i") < 0, "a `var` local is not a memory variable");
    Executor ex(b->program);
    ex.tick();
    QVERIFY(ex.errors().empty());
    QCOMPARE(letter(ex, *b, "act"), 'S');
    QCOMPARE_S(textOf(ex, *b, "n"), std::string("3"));
    QCOMPARE_S(textOf(ex, *b, "total"), std::string("3"));
    QCOMPARE_S(textOf(ex, *b, "f"), std::string("2"));
    QCOMPARE_S(textOf(ex, *b, "s"), std::string("\"ab3\""));
    QCOMPARE_S(textOf(ex, *b, "o"), std::string(R"({"a":10,"list":[3],"name":"obj"})"));
    ex.tick();
    QCOMPARE_S(textOf(ex, *b, "n"), std::string("6"));
    QCOMPARE_S(textOf(ex, *b, "total"), std::string("6"));
    QCOMPARE_S(textOf(ex, *b, "s"), std::string("\"ab3ab6\""));
    QCOMPARE_S(textOf(ex, *b, "o"), std::string(R"({"a":100,"list":[3,6],"name":"obj"})"));
    QCOMPARE_S(ex.valueText(b->program.nodes[b->tree.find("act")].stateSlot), std::string("1"));
}

void TestJsMemory::assignMapUnderJavaScript() {
    auto b = mustBuild(R"Y(memory: javascript
vars: {x: 3, o: "{}"}
nodes:
  act:
    type: action
    assign:
      y: "x * 2 + 1"
      z: "y + 1"
      o.k: "'v' + z"
      w: default
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    ex.tick();
    QVERIFY2(ex.errors().empty(), ex.errors().empty() ? "" : ex.errors()[0].message.c_str());
    QCOMPARE_S(textOf(ex, *b, "y"), std::string("7"));
    QCOMPARE_S(textOf(ex, *b, "z"), std::string("8"));
    QCOMPARE_S(textOf(ex, *b, "o"), std::string(R"({"k":"v8"})"));
    QCOMPARE_S(textOf(ex, *b, "w"), std::string("1"));
}

void TestJsMemory::actionResetsLatchThroughState() {
    // r writes UNDEFINED into a's state when `reset` is set: the latch ticks a again on the next tick.
    auto b = mustBuild(R"Y(memory: javascript
vars: {n: 0, reset: false}
nodes:
  root: {type: sequence, children: [L, r]}
  L: {type: t/latch, child: a}
  a: {type: action, expr: "n++"}
  r: {type: action, expr: "if (reset) { __STATE__a = UNDEFINED; }"}
samples:
  - {reset: false}
  - {reset: false}
  - {reset: true}
  - {reset: false}
  - {reset: false}
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    std::string n, a;
    for (int i = 0; i < 5; ++i) {
        ex.tick();
        n += textOf(ex, *b, "n");
        a += letter(ex, *b, "a");
    }
    QVERIFY(ex.errors().empty());
    QCOMPARE_S(n, std::string("11122"));
    QCOMPARE_S(a, std::string("SSUSS"));
    // The trace has the state the action wrote.
    QCOMPARE(ex.trace().memoryAt(3)[b->program.nodes[b->tree.find("a")].stateSlot],
             static_cast<double>(State::Undefined));
}

void TestJsMemory::conditionsReadStatesWithDoubleEquals() {
    // ABTM-2's own latch (templates.yaml) is written with `==`.
    auto b = mustBuild(R"Y(memory: javascript
vars: {n: 0}
templates:
  mylatch:
    args: {required: [child]}
    nodes:
      $name: {type: skipper, children: [~mask, $child]}
      ~mask: {type: condition, S: "__STATE__$child == SUCCESS", F: "__STATE__$child == FAILURE"}
    children: [$child]
nodes:
  root: {type: parallel, children: [L, M]}
  L: {type: t/mylatch, child: a}
  a: {type: action, expr: "n++"}
  M: {type: t/mylatch, child: c}
  c: {type: condition, expr: "n > 100", true_state: S, false_state: F}
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    for (int i = 0; i < 4; ++i) ex.tick();
    QVERIFY(ex.errors().empty());
    QCOMPARE_S(textOf(ex, *b, "n"), std::string("1"));
    QCOMPARE(letter(ex, *b, "L"), 'S');
    QCOMPARE(letter(ex, *b, "M"), 'F');
    QVERIFY(!ex.tickedInLastTick(b->tree.find("a")));
    QVERIFY(!ex.tickedInLastTick(b->tree.find("c")));
}

// ---- Changes, trace, step back
// ------------------------------------------------------------------------------

void TestJsMemory::changesAreDecidedByJson() {
    auto b = mustBuild(R"Y(memory: javascript
vars: {o: "{x: 1}", e: "{x: 1}", n: 5, s: "'a'", k: 0}
nodes:
  a: {type: action, expr: "o.x++; e = {x: 1}; n = 2 + 3; s = 'a'; k = k"}
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    const std::int32_t o = b->program.slot("o");
    for (int t = 1; t <= 3; ++t) {
        ex.tick();
        const auto& ch = ex.textTrace().changesAt(static_cast<std::size_t>(t));
        QCOMPARE(ch.size(), std::size_t(1));
        QCOMPARE(ch[0].first, o);
        QCOMPARE(ch[0].second, "{\"x\":" + std::to_string(t + 1) + "}");
    }
    QCOMPARE_S(textOf(ex, *b, "e"), std::string("{\"x\":1}"));
    QCOMPARE_S(textOf(ex, *b, "n"), std::string("5"));
}

void TestJsMemory::rewindRestoresTexts() {
    // 600 ticks cross two checkpoints of the text trace (every 256 ticks).
    auto b = mustBuild(R"Y(memory: javascript
vars: {o: "{n: 0, hist: []}", s: "''", k: 0, u: 0}
nodes:
  a:
    type: action
    expr: |
      k++; o.n = k; if (k % 7 == 0) o.hist.push(k);
      s = s.length > 20 ? '' : s + 'x';
      u = k % 3 == 0 ? undefined : (k % 3 == 1 ? {k: k} : 'str' + k);
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    std::vector<std::vector<std::string>> saved{ex.texts()};
    for (int t = 1; t <= 600; ++t) {
        ex.tick();
        saved.push_back(ex.texts());
    }
    QCOMPARE_S(textOf(ex, *b, "k"), std::string("600"));
    QCOMPARE_S(textOf(ex, *b, "u"), std::string("undefined"));
    for (std::size_t t : {300u, 599u, 256u, 257u}) QVERIFY(ex.textTrace().textsAt(t) == saved[t]);
    for (std::size_t t : {555u, 513u, 512u, 300u, 256u, 255u, 100u, 1u, 0u}) {
        ex.rewindTo(t);
        QCOMPARE(ex.tickCount(), t);
        QVERIFY2(ex.texts() == saved[t], ("texts after rewindTo(" + std::to_string(t) + ")").c_str());
        QVERIFY(ex.textTrace().textsAt(t) == saved[t]);
        // The heap took the values back: the next tick continues from them.
        ex.tick();
        QVERIFY2(ex.texts() == saved[t + 1],
                 ("texts after rewindTo(" + std::to_string(t) + ") and a tick").c_str());
        QVERIFY(ex.textTrace().textsAt(t + 1) == saved[t + 1]);
    }
}

// ---- Samples and user edits
// ---------------------------------------------------------------------------------

void TestJsMemory::samplesAreWholeValues() {
    auto b = mustBuild(R"Y(memory: javascript
vars: {seen: "''"}
nodes:
  a:
    type: action
    expr: "seen = [typeof m, typeof l, typeof f, typeof n, typeof s, typeof q, m === null ? 'null' : 'x'].join()"
samples:
  - {m: {a: 1, b: [1, two]}, l: [1, 'x', true], f: true, n: 2.5, s: hello, q: '5', z: ~}
  - {m: {c: 3}}
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    ex.tick();
    QVERIFY(ex.errors().empty());
    // The heap has the values...
    QCOMPARE_S(textOf(ex, *b, "seen"), std::string("\"object,object,boolean,number,string,string,x\""));
    // ...and the memory shows them.
    QCOMPARE_S(textOf(ex, *b, "m"), std::string(R"({"a":1,"b":[1,"two"]})"));
    QCOMPARE_S(textOf(ex, *b, "l"), std::string(R"([1,"x",true])"));
    QCOMPARE_S(textOf(ex, *b, "f"), std::string("true"));
    QCOMPARE_S(textOf(ex, *b, "n"), std::string("2.5"));
    QCOMPARE_S(textOf(ex, *b, "s"), std::string("\"hello\""));
    QCOMPARE_S(textOf(ex, *b, "q"), std::string("\"5\""));
    QCOMPARE_S(textOf(ex, *b, "z"), std::string("null"));
    bool recorded = false;
    for (const auto& [slot, text] : ex.textTrace().changesAt(1)) recorded |= slot == b->program.slot("m");
    QVERIFY2(recorded, "a sample's value is a change of its tick");
    ex.tick();
    QCOMPARE_S(textOf(ex, *b, "m"), std::string(R"({"c":3})")); // the whole variable, not merged
    // Step back to before the samples: the heap has the initial values again (a variable only samples set
    // does not exist before its first sample, as in ABTM-2).
    ex.rewindTo(0);
    QCOMPARE_S(textOf(ex, *b, "m"), std::string("undefined"));
    ex.rewindTo(0);
    ex.tick();
    QCOMPARE_S(textOf(ex, *b, "m"), std::string(R"({"a":1,"b":[1,"two"]})"));
}

void TestJsMemory::queuedTextIsAppliedAndRecorded() {
    auto b = mustBuild(R"Y(memory: javascript
vars: {q: 0, copy: 0}
nodes:
  a: {type: action, expr: "copy = JSON.stringify(q)"}
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    ex.tick();
    ex.queueText(b->program.slot("q"), "[1,{\"a\":2}]");
    ex.tick();
    QCOMPARE_S(textOf(ex, *b, "copy"), std::string(R"("[1,{\"a\":2}]")"));
    QCOMPARE_S(textOf(ex, *b, "q"), std::string(R"([1,{"a":2}])"));
    bool recorded = false;
    for (const auto& [slot, text] : ex.textTrace().changesAt(2)) recorded |= slot == b->program.slot("q");
    QVERIFY2(recorded, "a queued write is recorded in its tick");
}

void TestJsMemory::yamlToValueTextKinds() {
    Diagnostics d;
    std::optional<Value> v = readYaml(R"Y(a: 12
b: '12'
c: "x"
d: ~
e: true
f: [1, 'a', ~]
g: {k: v, n: 1.50}
h: hello world
i: "~"
j: -3e2
k:
l: 'true'
m: 'a"b\c'
n: null
o: False
p: 0.1
)Y",
                                      "v.yaml", d);
    QVERIFY(v && v->isMap());
    const std::pair<const char*, const char*> expect[] = {
        {"a", "12"},
        {"b", "\"12\""},
        {"c", "\"x\""},
        {"d", "null"},
        {"e", "true"},
        {"f", "[1,\"a\",null]"},
        {"g", "{\"k\":\"v\",\"n\":1.5}"},
        {"h", "\"hello world\""},
        {"i", "\"~\""},
        {"j", "-300"},
        {"k", "null"},
        {"l", "\"true\""},
        {"m", R"("a\"b\\c")"},
        {"n", "null"},
        {"o", "false"},
        {"p", "0.1"},
    };
    for (const auto& [key, text] : expect) {
        const Value* x = v->find(key);
        QVERIFY2(x, key);
        QVERIFY2(yamlToValueText(*x) == text, (std::string(key) + ": " + yamlToValueText(*x)).c_str());
    }
}

// ---- The numeric memory's ABTM-2 dialect
// --------------------------------------------------------------------

void TestJsMemory::calculatorDialect() {
    auto b = mustBuild(R"Y(nodes:
  root: {type: parallel, children: [set, yes, no, d]}
  set: {type: action, expr: "c:= 1; e := c + 2"}
  yes: {type: condition, expr: "c = 1", true_state: S, false_state: F}
  no: {type: condition, expr: "c = 2", true_state: S, false_state: F}
  d: {type: condition, expr: default, true_state: S, false_state: F}
)Y");
    QVERIFY(b->runnable());
    QCOMPARE(b->memory.kind, MemoryKind::Numeric);
    Executor ex(b->program);
    ex.tick();
    QCOMPARE(ex.memory()[b->program.slot("c")], 1.0);
    QCOMPARE(ex.memory()[b->program.slot("e")], 3.0);
    QCOMPARE(letter(ex, *b, "yes"), 'S');
    QCOMPARE(letter(ex, *b, "no"), 'F');
    QCOMPARE(letter(ex, *b, "d"), 'S');
    QVERIFY(ex.texts().empty());
}

// ---- Memory choice
// ------------------------------------------------------------------------------------------

void TestJsMemory::memoryKeyWinsOverDetection() {
    auto js = buildFromText(R"Y(memory: javascript
nodes:
  c: {type: condition, S: "x = 1", F: default}
)Y",
                            "k.yaml");
    QCOMPARE(js->memory.kind, MemoryKind::JavaScript);
    QVERIFY2(js->memory.reason.find("memory: javascript") != std::string::npos, js->memory.reason.c_str());
    auto num = buildFromText(R"Y(memory: numeric
nodes:
  c: {type: condition, S: "x == 1 && y == 1", F: default}
)Y",
                             "k.yaml");
    QVERIFY(num->runnable());
    QCOMPARE(num->memory.kind, MemoryKind::Numeric);
    QVERIFY(num->program.memory == MemoryKind::Numeric);
}

void TestJsMemory::buildOptionOverridesKey() {
    BuildOptions opt;
    opt.memory = MemoryKind::Numeric;
    auto b = buildFromText("memory: javascript\nnodes:\n  c: {type: condition, S: \"x > 1\", F: default}\n",
                           "o.yaml", opt);
    QVERIFY(b->runnable());
    QCOMPARE(b->memory.kind, MemoryKind::Numeric);
    QVERIFY2(b->memory.reason.find("--memory") != std::string::npos, b->memory.reason.c_str());
    opt.memory = MemoryKind::JavaScript;
    auto c = buildFromText("memory: numeric\nnodes:\n  c: {type: condition, S: \"x > 1\", F: default}\n",
                           "o.yaml", opt);
    QCOMPARE(c->memory.kind, MemoryKind::JavaScript);
    QCOMPARE(c->program.memory, MemoryKind::JavaScript);
}

void TestJsMemory::importMemoryMeansJavaScript() {
    QTemporaryDir dir;
    writeFile(dir.filePath("lib.js"), "var fromScript = 1;\n");
    writeFile(dir.filePath("main.yaml"), R"Y(import:
  memory:
    scripts: [lib.js]
nodes:
  c: {type: condition, S: "x > 1", F: default}
)Y");
    auto b = buildFromFile(dir.filePath("main.yaml").toStdString());
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QCOMPARE(b->memory.kind, MemoryKind::JavaScript);
    QVERIFY2(b->memory.reason.find("import.memory") != std::string::npos, b->memory.reason.c_str());
    QVERIFY2(b->memory.loc.line == 2 || b->memory.loc.line == 3, describeMemory(b->memory).c_str());
}

void TestJsMemory::javaScriptOnlySyntax_data() {
    QTest::addColumn<QString>("yaml");
    QTest::addColumn<QString>("what");
    QTest::newRow("quote") << "nodes:\n  c: {type: condition, expr: \"mode == 'a'\"}\n"
                           << "'";
    QTest::newRow("+=") << "nodes:\n  a: {type: action, expr: \"n += 1\"}\n"
                        << "+=";
    QTest::newRow("call") << "nodes:\n  c: {type: condition, expr: \"Math.abs(x) > 1\"}\n"
                          << "Math.abs(";
    QTest::newRow("===") << "nodes:\n  c: {type: condition, S: \"x === 1\", F: default}\n"
                         << "===";
    QTest::newRow("++") << "nodes:\n  a: {type: action, expr: \"n++\"}\n"
                        << "++";
}

void TestJsMemory::javaScriptOnlySyntax() {
    QFETCH(QString, yaml);
    QFETCH(QString, what);
    auto b = buildFromText(yaml.toStdString(), "s.yaml");
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QCOMPARE(b->memory.kind, MemoryKind::JavaScript);
    QVERIFY2(b->memory.reason.find("`" + what.toStdString() + "`") != std::string::npos,
             b->memory.reason.c_str());
}

void TestJsMemory::sharedSyntaxAloneIsJavaScript() {
    for (const char* expr : {"x == 1", "x > 1 && y < 2", "x != 1", "x > 1 || y > 1"}) {
        auto b = buildFromText(
            std::string("nodes:\n  c: {type: condition, S: ") + yq(expr) + ", F: default}\n", "s.yaml");
        QVERIFY2(b->runnable(), expr);
        QVERIFY2(b->memory.kind == MemoryKind::JavaScript, expr);
    }
}

void TestJsMemory::sharedSyntaxWithSingleEqualsIsNumeric() {
    auto b = buildFromText(R"Y(nodes:
  root: {type: sequence, children: [c, d]}
  c: {type: condition, S: "x == 1", F: default}
  d: {type: condition, S: "y = 2", F: default}
)Y",
                           "s.yaml");
    QVERIFY(b->runnable());
    QCOMPARE(b->memory.kind, MemoryKind::Numeric);
    QVERIFY2(b->memory.reason.find("`=`") != std::string::npos, b->memory.reason.c_str());
    QCOMPARE(b->memory.loc.line, 4);
}

void TestJsMemory::abtm1FilesAreNumeric() {
    for (const char* f :
         {"examples/latch.yaml", "examples/sequence_star.yaml", "../../shared/examples/abtm/flight_test.yaml"}) {
        auto b = buildFromFile(resource(f));
        QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
        QVERIFY2(b->memory.kind == MemoryKind::Numeric,
                 (std::string(f) + ": " + describeMemory(b->memory)).c_str());
    }
}

void TestJsMemory::builtinTemplatesInJavaScriptDocument() {
    auto b = mustBuild(R"Y(memory: javascript
vars: {n: 0, go: false, x: 0}
nodes:
  root: {type: parallel, children: [L, star]}
  L: {type: t/latch, child: c}
  c: {type: condition, expr: "x > 0", true_state: S, false_state: F}
  star: {type: t/sequence_star, children: [a, g]}
  a: {type: action, expr: "n++"}
  g: {type: condition, expr: "go", true_state: S, false_state: R}
samples:
  - {x: 1}
  - {x: -1}
  - {go: true}
  - {go: false}
)Y");
    QVERIFY(b->runnable());
    QCOMPARE(b->memory.kind, MemoryKind::JavaScript);
    Executor ex(b->program);
    std::string l, star;
    for (int i = 0; i < 4; ++i) {
        ex.tick();
        l += letter(ex, *b, "L");
        star += letter(ex, *b, "star");
    }
    QVERIFY2(ex.errors().empty(), ex.errors().empty() ? "" : ex.errors()[0].message.c_str());
    QCOMPARE_S(l, std::string("SSSS")); // the latch holds c's S though x turned negative
    QCOMPARE_S(star, std::string("RRSS"));
    QCOMPARE_S(textOf(ex, *b, "n"), std::string("1")); // a ran once
    QCOMPARE(letter(ex, *b, "c"), 'S');
}

void TestJsMemory::builtinTemplatesKeepNumericDocumentNumeric() {
    auto b = mustBuild(R"Y(nodes:
  root: {type: parallel, children: [L, star]}
  L: {type: t/latch, child: c}
  c: {type: condition, S: "x > 0", F: default}
  star: {type: t/sequence_star, children: [a]}
  a: {type: action, assign: {n: n + 1}}
)Y");
    QVERIFY(b->runnable());
    QCOMPARE(b->memory.kind, MemoryKind::Numeric);
}

void TestJsMemory::builtinLatchDoesNotDecideForUser() {
    // The user wrote only `==` (JavaScript, which the calculator also reads); the `=` inside the built-in
    // latch is the template's, not the user's: it should not turn the document numeric.
    auto b = buildFromText(R"Y(nodes:
  root: {type: sequence, children: [L]}
  L: {type: t/latch, child: c}
  c: {type: condition, expr: "x == 1", true_state: S, false_state: F}
)Y",
                           "u.yaml");
    QVERIFY(b->runnable());
    QVERIFY2(b->memory.kind == MemoryKind::JavaScript, describeMemory(b->memory).c_str());
}

void TestJsMemory::describeMemoryNamesReasonAndPlace() {
    const std::string yaml =
        "nodes:\n  root: {type: sequence, children: [c]}\n  c: {type: condition, expr: \"m == 'a'\"}\n";
    auto b = buildFromText(yaml, "where.yaml");
    QVERIFY(b->runnable());
    const std::string d = describeMemory(b->memory);
    QVERIFY2(d.find("JavaScript") != std::string::npos, d.c_str());
    QVERIFY2(d.find("`'`") != std::string::npos, d.c_str());
    const auto [line, col] = lineAndColumnAfter(yaml, "expr: \"m == ");
    QVERIFY2(d.find("where.yaml:" + std::to_string(line) + ":" + std::to_string(col)) != std::string::npos,
             d.c_str());
    auto n = buildFromText("nodes:\n  c: {type: condition, S: \"x > 1\", F: default}\n", "plain.yaml");
    const std::string dn = describeMemory(n->memory);
    QVERIFY2(dn.find("numeric") != std::string::npos, dn.c_str());
}

// ---- ROS
// ----------------------------------------------------------------------------------------------------

void TestJsMemory::rosShapes_data() {
    QTest::addColumn<QString>("expr");
    QTest::addColumn<QString>("text");
    const std::string time = R"({"secs":0,"nsecs":0})";
    const std::string header = R"({"seq":0,"stamp":)" + time + R"(,"frame_id":""})";
    const std::string point = R"({"x":0,"y":0,"z":0})";
    const std::string quat = R"({"x":0,"y":0,"z":0,"w":0})";
    const std::string pose = R"({"position":)" + point + R"(,"orientation":)" + quat + "}";
    const std::string poseStamped = R"({"header":)" + header + R"(,"pose":)" + pose + "}";
    const std::string goalId = R"({"stamp":)" + time + R"(,"id":""})";
    const std::string goalStatus = R"({"goal_id":)" + goalId + R"(,"status":0,"text":""})";
    auto row = [](const char* name, const std::string& e, const std::string& t) {
        QTest::newRow(name) << QString::fromStdString(e) << QString::fromStdString(t);
    };
    row("Float32", "ROS.std_msgs.Float32()", R"({"data":0})");
    row("String", "ROS.std_msgs.String()", R"({"data":""})");
    row("Bool", "ROS.std_msgs.Bool()", R"({"data":false})");
    row("Header", "ROS.std_msgs.Header()", header);
    row("Point", "ROS.geometry_msgs.Point()", point);
    row("Quaternion", "ROS.geometry_msgs.Quaternion()", quat);
    row("Pose", "ROS.geometry_msgs.Pose()", pose);
    row("PoseStamped", "ROS.geometry_msgs.PoseStamped()", poseStamped);
    row("Twist", "ROS.geometry_msgs.Twist()", R"({"linear":)" + point + R"(,"angular":)" + point + "}");
    row("Vector3", "ROS.geometry_msgs.Vector3()", point);
    row("GoalID", "ROS.actionlib_msgs.GoalID()", goalId);
    row("GoalStatus", "ROS.actionlib_msgs.GoalStatus()", goalStatus);
    row("MoveBaseGoal", "ROS.move_base_msgs.MoveBaseGoal()", R"({"target_pose":)" + poseStamped + "}");
    row("MoveBaseActionGoal position",
        "ROS.move_base_msgs.MoveBaseActionGoal().goal.target_pose.pose.position", point);
    row("MoveBaseActionGoal goal_id", "ROS.move_base_msgs.MoveBaseActionGoal().goal_id", goalId);
    row("MoveBaseActionFeedback position",
        "ROS.move_base_msgs.MoveBaseActionFeedback().feedback.base_position.pose.position", point);
    row("MoveBaseActionFeedback status", "ROS.move_base_msgs.MoveBaseActionFeedback().status", goalStatus);
    row("MoveBaseActionResult", "Object.keys(ROS.move_base_msgs.MoveBaseActionResult()).sort()",
        R"(["header","result","status"])");
    row("MoveBaseActionResult status", "ROS.move_base_msgs.MoveBaseActionResult().status.status", "0");
    row("Clock", "ROS.rosgraph_msgs.Clock()", R"({"clock":)" + time + "}");
    row("Clock secs", "ROS.rosgraph_msgs.Clock().clock.secs", "0");
    row("unknown", "ROS.foo_msgs.Bar()", "{}");
    row("unknown in known package", "ROS.std_msgs.Nope()", "{}");
}

void TestJsMemory::rosShapes() {
    QFETCH(QString, expr);
    QFETCH(QString, text);
    std::string error;
    std::optional<std::string> v = evaluateJsLiteral(expr.toStdString(), error);
    QVERIFY2(v, error.c_str());
    QCOMPARE(QString::fromStdString(*v), text);
    // The same in a run's memory, as a variable's initial value.
    auto b = mustBuild("memory: javascript\nvars:\n  m: " + yq(expr.toStdString()) +
                       "\nnodes:\n  a: {type: action, expr: \"k = 1\"}\n");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    QCOMPARE(QString::fromStdString(textOf(ex, *b, "m")), text);
}

void TestJsMemory::rosObjectsAreFresh() {
    auto b = mustBuild(R"Y(memory: javascript
vars:
  a: ROS.std_msgs.Float32()
  b: ROS.std_msgs.Float32()
  h1: ROS.std_msgs.Header()
  h2: ROS.std_msgs.Header()
nodes:
  act: {type: action, expr: "a.data = 5; h1.stamp.secs = 9"}
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    ex.tick();
    QCOMPARE_S(textOf(ex, *b, "a"), std::string(R"({"data":5})"));
    QCOMPARE_S(textOf(ex, *b, "b"), std::string(R"({"data":0})"));
    QCOMPARE_S(textOf(ex, *b, "h2"), std::string(R"({"seq":0,"stamp":{"secs":0,"nsecs":0},"frame_id":""})"));
    std::string error;
    auto v =
        evaluateJsLiteral("(function () { var x = ROS.geometry_msgs.PoseStamped(); x.pose.position.x = 3; "
                          "return ROS.geometry_msgs.PoseStamped().pose.position.x; })()",
                          error);
    QVERIFY2(v, error.c_str());
    QCOMPARE_S(*v, std::string("0"));
}

void TestJsMemory::unknownRosMessageWarnsOnce() {
    auto b = buildFromText(R"Y(memory: javascript
vars:
  u1: ROS.foo_msgs.Bar()
  u2: ROS.foo_msgs.Bar()
  ok: ROS.std_msgs.Float32()
nodes:
  act: {type: action, expr: "k = 1"}
)Y",
                           "ros.yaml");
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    const auto w = mentioning(b->diags, "foo_msgs/Bar");
    QCOMPARE(w.size(), std::size_t(1));
    QCOMPARE(w[0].severity, Severity::Warning);
    QCOMPARE(w[0].loc.line, 3);
    QVERIFY(mentioning(b->diags, "std_msgs/Float32").empty());
    Executor ex(b->program);
    QCOMPARE_S(textOf(ex, *b, "u1"), std::string("{}"));
    QCOMPARE_S(textOf(ex, *b, "u2"), std::string("{}"));
}

// ---- Scripts
// ------------------------------------------------------------------------------------------------

void TestJsMemory::scriptDefinesFunction() {
    QTemporaryDir dir;
    writeFile(dir.filePath("lib.js"), "function twice(v) { return v * 2; }\nvar offset = 1;\n");
    writeFile(dir.filePath("main.yaml"), R"Y(import: {memory: {scripts: [lib.js]}}
vars: {n: 3}
nodes:
  a: {type: action, expr: "n = twice(n) + offset"}
)Y");
    auto b = buildFromFile(dir.filePath("main.yaml").toStdString());
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QCOMPARE(b->diags.errorCount(), 0);
    Executor ex(b->program);
    ex.tick();
    ex.tick();
    QVERIFY2(ex.errors().empty(), ex.errors().empty() ? "" : ex.errors()[0].message.c_str());
    QCOMPARE_S(textOf(ex, *b, "n"), std::string("15"));
}

void TestJsMemory::missingScriptIsWarning() {
    QTemporaryDir dir;
    writeFile(dir.filePath("main.yaml"), R"Y(import: {memory: {scripts: [nope.js]}}
vars: {n: 3}
nodes:
  a: {type: action, expr: "n = n + 1"}
)Y");
    auto b = buildFromFile(dir.filePath("main.yaml").toStdString());
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    const auto w = mentioning(b->diags, "nope.js");
    QVERIFY2(!w.empty(), b->diags.formatAll().c_str());
    QCOMPARE(w[0].severity, Severity::Warning);
    QCOMPARE(w[0].loc.line, 1);
    QCOMPARE(b->memory.kind, MemoryKind::JavaScript);
}

void TestJsMemory::throwingScriptIsReported() {
    QTemporaryDir dir;
    writeFile(dir.filePath("bad.js"), "var a = 1;\nthrow new Error('bad script here');\n");
    writeFile(dir.filePath("main.yaml"), R"Y(import: {memory: {scripts: [bad.js]}}
nodes:
  a: {type: action, expr: "n = 1"}
)Y");
    auto b = buildFromFile(dir.filePath("main.yaml").toStdString());
    const auto d = mentioning(b->diags, "bad script here");
    QVERIFY2(!d.empty(), b->diags.formatAll().c_str());
    QVERIFY2(d[0].message.find("bad.js") != std::string::npos ||
                 d[0].loc.fileName().find("bad.js") != std::string::npos,
             d[0].format().c_str());
    QCOMPARE(d[0].loc.line, 2);
}

void TestJsMemory::scriptRosShapeWinsOverBuiltin() {
    QTemporaryDir dir;
    writeFile(dir.filePath("ros.js"),
              "var ROS = {std_msgs: {Float32: function () { return {data: 42, mine: true}; }}};\n");
    writeFile(dir.filePath("main.yaml"), R"Y(import: {memory: {scripts: [ros.js]}}
vars:
  f: ROS.std_msgs.Float32()
  s: ROS.std_msgs.String()
nodes:
  a: {type: action, expr: "f.data += 1"}
)Y");
    auto b = buildFromFile(dir.filePath("main.yaml").toStdString());
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    Executor ex(b->program);
    QCOMPARE_S(textOf(ex, *b, "f"), std::string(R"({"data":42,"mine":true})"));
    QCOMPARE_S(textOf(ex, *b, "s"), std::string(R"({"data":""})")); // the other shapes are still there
    ex.tick();
    QCOMPARE_S(textOf(ex, *b, "f"), std::string(R"({"data":43,"mine":true})"));
}

// ---- Bad input
// ----------------------------------------------------------------------------------------------

void TestJsMemory::syntaxErrorInConditionIsLocated() {
    const std::string yaml = "memory: javascript\nnodes:\n  root: {type: sequence, children: [c]}\n  c:\n"
                             "    type: condition\n    expr: \"x > (1 +\"\n    true_state: S\n";
    auto b = buildFromText(yaml, "syn.yaml");
    QVERIFY(!b->runnable());
    QVERIFY(b->diags.hasErrors());
    const auto [line, col] = lineAndColumnAfter(yaml, "expr: \"");
    const Diagnostic* err = nullptr;
    for (const auto& d : b->diags.all())
        if (d.severity == Severity::Error) err = err ? err : &d;
    QVERIFY(err);
    QVERIFY2(err->message.find("SyntaxError") != std::string::npos, err->format().c_str());
    QCOMPARE(err->loc.line, line);
    QVERIFY2(err->loc.column >= col && err->loc.column <= col + 8, err->format().c_str());
}

void TestJsMemory::syntaxErrorOnSecondLineIsLocated() {
    const std::string yaml = "memory: javascript\nnodes:\n  a:\n    type: action\n    expr: |\n      x = 1;\n"
                             "      y = = 2;\n      z = 3;\n";
    auto b = buildFromText(yaml, "syn2.yaml");
    QVERIFY(!b->runnable());
    const Diagnostic* err = nullptr;
    for (const auto& d : b->diags.all())
        if (d.severity == Severity::Error) err = err ? err : &d;
    QVERIFY(err);
    QCOMPARE(err->loc.line, 7);
    QVERIFY2(err->loc.column >= 7 && err->loc.column <= 14, err->format().c_str());
}

void TestJsMemory::referenceErrorDoesNotStopRun() {
    const std::string yaml = R"Y(memory: javascript
vars: {n: 0}
nodes:
  root: {type: parallel, children: [c, a, ok]}
  c:
    type: condition
    expr: "nosuch > 1"
    true_state: S
    false_state: R
  a: {type: action, expr: "y = nosuch2 + 1"}
  ok: {type: action, expr: "n++"}
)Y";
    auto b = mustBuild(yaml);
    QVERIFY(b->runnable());
    Executor ex(b->program);
    for (int i = 0; i < 3; ++i) ex.tick();
    QCOMPARE_S(textOf(ex, *b, "n"), std::string("3"));
    QCOMPARE(letter(ex, *b, "c"), 'R'); // its false state
    QCOMPARE(letter(ex, *b, "a"), 'F');
    QCOMPARE(letter(ex, *b, "ok"), 'S');
    QCOMPARE(ex.errors().size(), std::size_t(6));
    const EvalError& e = ex.errors()[0];
    QCOMPARE(e.tick, std::size_t(1));
    QCOMPARE(e.node, b->tree.find("c"));
    QVERIFY2(e.message.find("ReferenceError") != std::string::npos &&
                 e.message.find("nosuch") != std::string::npos,
             e.message.c_str());
    QCOMPARE(e.loc.line, lineAndColumnAfter(yaml, "expr: \"nosuch >").first);
    QCOMPARE(ex.errors()[1].node, b->tree.find("a"));
    QVERIFY(ex.errors()[1].message.find("nosuch2") != std::string::npos);
    QCOMPARE(ex.errors()[5].tick, std::size_t(3));
    // Stepping back forgets the errors of the ticks it undoes.
    ex.rewindTo(1);
    QCOMPARE(ex.errors().size(), std::size_t(2));
}

namespace {

// The child's part of the endless-loop cases: ticks twice, checks the errors and the time.
int endlessLoopChild(const Build& b) {
    Executor ex(b.program);
    const auto t0 = std::chrono::steady_clock::now();
    ex.tick();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (ex.errors().size() != 1) {
        std::fprintf(stderr, "expected 1 EvalError, got %zu\n", ex.errors().size());
        return 2;
    }
    const EvalError& e = ex.errors()[0];
    if (e.node != b.tree.find("loop") || e.tick != 1) {
        std::fprintf(stderr, "wrong node/tick %d/%zu\n", e.node, e.tick);
        return 3;
    }
    if (e.message.find("stopped after") == std::string::npos) {
        std::fprintf(stderr, "message: %s\n", e.message.c_str());
        return 4;
    }
    if (stateLetter(ex.state(b.tree.find("loop"))) != 'F') return 5;
    if (s > 3.0) {
        std::fprintf(stderr, "took %.2f s\n", s);
        return 6;
    }
    ex.tick(); // the heap still works after a stop
    if (ex.errors().size() != 2 || ex.valueText(b.program.slot("n")) != "2") {
        std::fprintf(stderr, "second tick: %zu errors, n = %s\n", ex.errors().size(),
                     ex.valueText(b.program.slot("n")).c_str());
        return 7;
    }
    return 0;
}

std::string loopDoc(const std::string& body) {
    return "memory: javascript\nvars: {n: 0}\nnodes:\n  root: {type: parallel, children: [loop, after]}\n"
           "  loop: {type: action, expr: " +
           yq(body) + "}\n  after: {type: action, expr: \"n++\"}\n";
}

} // namespace

void TestJsMemory::endlessLoopIsStopped() {
    auto b = mustBuild(loopDoc("while (true) {}"));
    QVERIFY(b->runnable());
    const std::string r = inChild([&] { return endlessLoopChild(*b); }, 20);
    QCOMPARE_S(r, std::string("ok"));
}

void TestJsMemory::endlessLoopWithCatchIsStopped() {
    for (const char* body :
         {"for(;;){ try { while(true){} } catch(e) {} }",
          "for(;;){ try { for(;;){ try { while(true){} } catch(e) {} } } finally { n = n; } }"}) {
        auto b = mustBuild(loopDoc(body));
        QVERIFY(b->runnable());
        const std::string r = inChild([&] { return endlessLoopChild(*b); }, 20);
        QVERIFY2(r == "ok", (std::string(body) + ": " + r).c_str());
    }
}

void TestJsMemory::catastrophicRegexIsStopped() {
    // Backtracking runs inside Duktape's regular-expression engine, not in bytecode: the call's time limit
    // must reach it too (within a few seconds, not Duktape's own step limit of 10^9 steps).
    auto b = mustBuild(loopDoc("r = /(a+)+b/.test('aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa')"));
    QVERIFY(b->runnable());
    const std::string r = inChild(
        [&] {
            Executor ex(b->program);
            ex.tick();
            return ex.errors().size() == 1 ? 0 : 2;
        },
        5);
    QCOMPARE_S(r, std::string("ok"));
}

void TestJsMemory::throwingInitialValueIsWarning() {
    auto b = buildFromText(R"Y(memory: javascript
vars:
  good: 1
  v: "nosuch.x"
nodes:
  a: {type: action, expr: "good++"}
)Y",
                           "init.yaml");
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    const auto w = mentioning(b->diags, "initial value");
    QCOMPARE(w.size(), std::size_t(1));
    QCOMPARE(w[0].severity, Severity::Warning);
    QVERIFY(w[0].message.find("`v`") != std::string::npos);
    QCOMPARE(w[0].loc.line, 4);
    Executor ex(b->program);
    QCOMPARE_S(textOf(ex, *b, "v"), std::string("undefined"));
    ex.tick();
    QCOMPARE_S(textOf(ex, *b, "good"), std::string("2"));
}

void TestJsMemory::hostileGetterDoesNotHang() {
    // Reading a variable back as JSON runs its getters and toJSON: they must be under the time limit too.
    for (const char* body : {"o = {get x() { for (;;) {} }}", "o = {toJSON: function () { for (;;) {} }}"}) {
        auto b = mustBuild("memory: javascript\nvars: {o: 0}\nnodes:\n  a: {type: action, expr: " + yq(body) +
                           "}\n");
        QVERIFY(b->runnable());
        const std::string r = inChild(
            [&] {
                Executor ex(b->program);
                ex.tick();
                return 0;
            },
            10);
        QVERIFY2(r == "ok", (std::string(body) + ": " + r).c_str());
    }
}

void TestJsMemory::throwingGlobalGetterDoesNotAbort() {
    // A variable turned into a throwing accessor: reading it back must not be an uncaught Duktape error.
    auto b = mustBuild(R"Y(memory: javascript
vars: {v: 0}
nodes:
  a:
    type: action
    expr: "v = 1; Object.defineProperty(this, 'v', {get: function () { throw new Error('boom'); }, configurable: true})"
)Y");
    QVERIFY(b->runnable());
    const std::string r = inChild(
        [&] {
            Executor ex(b->program);
            ex.tick();
            ex.tick();
            return 0;
        },
        10);
    QCOMPARE_S(r, std::string("ok"));
}

// ---- Sandbox
// ------------------------------------------------------------------------------------------------

void TestJsMemory::noFileOrProcessAccess() {
    JsHeap heap;
    JsError e;
    auto eval = [&](const std::string& src) {
        std::optional<std::string> v = heap.evaluate(src, e);
        return v ? *v : "<error " + e.message + ">";
    };
    for (const char* name :
         {"require", "print", "alert", "process", "module", "exports", "load", "readFile", "writeFile",
          "loadFile", "system", "os", "fs", "XMLHttpRequest", "fetch", "setTimeout"})
        QVERIFY2(eval(std::string("typeof ") + name) == "\"undefined\"", name);
    QCOMPARE_S(eval("typeof Duktape"), std::string("\"object\""));
    for (const char* name : {"fileio", "modSearch", "modLoaded", "readfile", "loadFile"})
        QVERIFY2(eval(std::string("typeof Duktape.") + name) == "\"undefined\"", name);
    // Every global is a standard built-in or Duktape's own object (none of which reads files).
    const std::string globals = eval("Object.getOwnPropertyNames(this).sort().join(' ')");
    const std::vector<std::string> allowed = {"Array",          "ArrayBuffer",
                                              "Boolean",        "DataView",
                                              "Date",           "Duktape",
                                              "Error",          "EvalError",
                                              "Float32Array",   "Float64Array",
                                              "Function",       "Infinity",
                                              "Int16Array",     "Int32Array",
                                              "Int8Array",      "JSON",
                                              "Math",           "NaN",
                                              "Number",         "Object",
                                              "Proxy",          "RangeError",
                                              "ReferenceError", "Reflect",
                                              "RegExp",         "String",
                                              "Symbol",         "SyntaxError",
                                              "TextDecoder",    "TextEncoder",
                                              "TypeError",      "URIError",
                                              "Uint16Array",    "Uint32Array",
                                              "Uint8Array",     "Uint8ClampedArray",
                                              "decodeURI",      "decodeURIComponent",
                                              "encodeURI",      "encodeURIComponent",
                                              "escape",         "eval",
                                              "globalThis",     "isFinite",
                                              "isNaN",          "parseFloat",
                                              "parseInt",       "undefined",
                                              "unescape",       "Promise",
                                              "performance",    "CBOR",
                                              "Buffer"};
    std::size_t start = 0;
    while (start < globals.size()) {
        std::size_t end = globals.find(' ', start);
        if (end == std::string::npos) end = globals.size();
        std::string g = globals.substr(start, end - start);
        if (!g.empty() && g.front() == '"') g.erase(0, 1);
        if (!g.empty() && g.back() == '"') g.pop_back();
        QVERIFY2(std::find(allowed.begin(), allowed.end(), g) != allowed.end(),
                 ("unexpected global " + g).c_str());
        start = end + 1;
    }
    // The same in a run's memory.
    auto b = mustBuild(R"Y(memory: javascript
nodes:
  c: {type: condition, expr: "typeof require === 'undefined' && typeof print === 'undefined' && typeof Duktape.fileio === 'undefined'", true_state: S, false_state: F}
)Y");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    ex.tick();
    QCOMPARE(letter(ex, *b, "c"), 'S');
}

// ---- ABTM-2's files
// -----------------------------------------------------------------------------------------

void TestJsMemory::abtm2ExamplesValidateAndRun() {
    const QString root = QString::fromStdString(shared(""));
    QVERIFY2(QFileInfo(root).isDir(), qPrintable(root));
    QDirIterator it(root, {QStringLiteral("*.yaml")}, QDir::Files, QDirIterator::Subdirectories);
    int files = 0, ran = 0;
    while (it.hasNext()) {
        const std::string path = it.next().toStdString();
        ++files;
        auto b = buildFromFile(path);
        QVERIFY2(b->diags.errorCount() == 0, (path + ":\n" + b->diags.formatAll()).c_str());
        const std::string base = QFileInfo(QString::fromStdString(path)).fileName().toStdString();
        if (base == "input.yaml" || base == "output.yaml") continue;
        if (!b->document || !b->document->hasNodes) continue; // a template library
        QVERIFY2(b->runnable(), path.c_str());
        Executor ex(b->program);
        for (int i = 0; i < 20; ++i) ex.tick();
        QVERIFY2(ex.errors().empty(),
                 (path + ": " + (ex.errors().empty() ? "" : ex.errors()[0].message)).c_str());
        ++ran;
    }
    QVERIFY(files >= 7);
    QVERIFY(ran >= 4);
}

void TestJsMemory::abtm2TestWithInputSamples() {
    BuildOptions opt;
    opt.samplesFile = shared("test/io/input.yaml");
    auto b = buildFromFile(shared("test/io/test.yaml"), opt);
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QCOMPARE(b->diags.errorCount(), 0);
    QCOMPARE(b->memory.kind, MemoryKind::Numeric);
    Executor ex(b->program);
    const std::int32_t a = b->program.slot("a"), bb = b->program.slot("b"), c = b->program.slot("c");
    const double expectB[] = {1, 0, 3}, expectA[] = {0, 0, 2};
    for (int t = 0; t < 3; ++t) {
        ex.tick();
        QCOMPARE(ex.memory()[bb], expectB[t]);
        QCOMPARE(ex.memory()[a], expectA[t]);
        QCOMPARE(letter(ex, *b, "A"), 'R'); // a > b never holds
        QCOMPARE(ex.memory()[c], 0.0);
    }
    QCOMPARE(ex.samplesLeft(), std::size_t(0));
    QVERIFY(ex.errors().empty());
}

void TestJsMemory::abtm2Example1() {
    auto b = buildFromFile(shared("examples/1.yaml"));
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QCOMPARE(b->memory.kind, MemoryKind::JavaScript);
    Executor ex(b->program);
    QCOMPARE_S(textOf(ex, *b, "c"), std::string(R"({"data":0})"));
    ex.tick();
    QVERIFY(ex.errors().empty());
    QCOMPARE_S(textOf(ex, *b, "c"), std::string(R"({"data":5})"));
    QCOMPARE(letter(ex, *b, "sum"), 'S');
    bool recorded = false;
    for (const auto& [slot, text] : ex.textTrace().changesAt(1)) recorded |= slot == b->program.slot("c");
    QVERIFY(recorded);
}

QTEST_MAIN(TestJsMemory)
#include "test_js_memory.moc"
