// The engine end to end: node rules, conditions and actions, memory, templates, the SPEC §8 examples,
// the bundled ABTM files, the trace, imports, and the hidden/expanded view.
#include "document_io.h"
#include "engine_test_util.h"
#include "input_limits.h"
#include "sample_compiler.h"
#include "samples_reader.h"
#include "view_tree.h"

#include <QDirIterator>
#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <random>
#include <sstream>

using namespace tp;
using namespace tp::test;

namespace {

std::string resource(const std::string& rel) {
    return std::string(TREEPLATE_RESOURCES) + "/" + rel;
}

// A root of `type` over three leaves whose states are given by `kids` (S, F or R each).
std::string controlTree(const std::string& type, const std::string& kids) {
    std::string y = "nodes:\n  root: {type: " + type + ", children: [k0, k1, k2]}\n";
    for (int i = 0; i < 3; ++i) {
        std::string rule = kids[i] == 'S' ? "S: 1" : kids[i] == 'F' ? "F: 1" : "R: default";
        y += "  k" + std::to_string(i) + ": {type: condition, " + rule + "}\n";
    }
    return y;
}

void writeFile(const QString& path, const std::string& text) {
    std::ofstream(path.toStdString()) << text;
}

// `count` samples cycling through the latch's five values (SPEC §8: the root is R, R, S, S, S over them).
std::string latchSamples(int count) {
    static const char* const x[] = {"0", "0", "1", "2", "0"};
    std::string text = "samples:\n";
    for (int i = 0; i < count; ++i) text += std::string("- {x: ") + x[i % 5] + "}\n";
    return text;
}

// A program's sample rows as plain lists, to compare.
std::vector<std::vector<std::pair<std::int32_t, double>>> rows(const SampleRows& r) {
    std::vector<std::vector<std::pair<std::int32_t, double>>> out(r.size());
    for (std::size_t i = 0; i < r.size(); ++i)
        for (const auto& [slot, v] : r[i]) out[i].emplace_back(slot, v);
    return out;
}
std::vector<std::vector<std::pair<std::int32_t, std::string>>> rows(const SampleTextRows& r) {
    std::vector<std::vector<std::pair<std::int32_t, std::string>>> out(r.size());
    for (std::size_t i = 0; i < r.size(); ++i)
        for (const auto& [slot, text] : r[i]) out[i].emplace_back(slot, std::string(text));
    return out;
}

// A sample's variable gets the next slot: a program of nothing but samples.
SampleCompiler::SlotFor newSlots(Program& p) {
    return [&p](const std::string& key, const SourceLoc&) {
        const std::int32_t s = p.slot(key);
        return s >= 0 ? s : p.appendSlotName(key);
    };
}

} // namespace

class TestEngine : public QObject {
    Q_OBJECT
  private slots:
    void controlRules_data();
    void controlRules();
    void conditionRules_data();
    void conditionRules();
    void actionsAssignInOrder();
    void stateVariablesReadAndWrite();
    void untickedNodeKeepsState();
    void latchTraceFromSpec();
    void sequenceStarSkipsFinishedChildren();
    void selectorStar();
    void resettableLatch();
    void nestedTemplatesStackNames();
    void substitutionEdgeCases();
    void constructAndUnpack();
    void abtm2Dialect();
    void flightExampleWithInputSamples();
    void everyBundledExampleLoads_data();
    void everyBundledExampleLoads();
    void roundTripIsExactAndDeterministic_data();
    void roundTripIsExactAndDeterministic();
    void expandedExportRunsTheSame_data();
    void expandedExportRunsTheSame();
    void streamedExpansionIsTheSavedOne_data();
    void streamedExpansionIsTheSavedOne();
    void buildWithoutCodeSaysTheSame_data();
    void buildWithoutCodeSaysTheSame();
    void traceRebuildsEveryTick();
    void rewindThenTickAgain();
    void queuedWritesAreRecorded();
    void importsAndPrecedence();
    void importCycleIsAnError();
    void viewTreeHiddenAndExpanded();
    void collapsedNodeCountsWhatItHides();
    void templateCommentsAreKept();
    // Issue 11: hostile and huge input
    void samplesFileIsCompiledCompactly();
    void samplesFileReadsAsTheWholeFile_data();
    void samplesFileReadsAsTheWholeFile();
    void runWithoutRecordingKeepsNothing();
};

void TestEngine::controlRules_data() {
    QTest::addColumn<QString>("type");
    QTest::addColumn<QString>("kids");
    QTest::addColumn<QString>("state");  // the root's state
    QTest::addColumn<QString>("ticked"); // which children were ticked
    QTest::newRow("sequence all S") << "sequence"
                                    << "SSS"
                                    << "S"
                                    << "111";
    QTest::newRow("sequence stops at F") << "sequence"
                                         << "SFS"
                                         << "F"
                                         << "110";
    QTest::newRow("sequence stops at R") << "sequence"
                                         << "RSS"
                                         << "R"
                                         << "100";
    QTest::newRow("selector all F") << "selector"
                                    << "FFF"
                                    << "F"
                                    << "111";
    QTest::newRow("selector stops at S") << "selector"
                                         << "FSF"
                                         << "S"
                                         << "110";
    QTest::newRow("selector stops at R") << "selector"
                                         << "FRS"
                                         << "R"
                                         << "110";
    QTest::newRow("fallback alias") << "fallback"
                                    << "FFS"
                                    << "S"
                                    << "111";
    QTest::newRow("skipper all R") << "skipper"
                                   << "RRR"
                                   << "R"
                                   << "111";
    QTest::newRow("skipper stops at S") << "skipper"
                                        << "RSF"
                                        << "S"
                                        << "110";
    QTest::newRow("skipper stops at F") << "skipper"
                                        << "FSS"
                                        << "F"
                                        << "100";
    QTest::newRow("rssequence alias") << "rssequence"
                                      << "RRF"
                                      << "F"
                                      << "111";
    QTest::newRow("parallel any F") << "parallel"
                                    << "SRF"
                                    << "F"
                                    << "111";
    QTest::newRow("parallel any R") << "parallel"
                                    << "SRS"
                                    << "R"
                                    << "111";
    QTest::newRow("parallel all S") << "parallel"
                                    << "SSS"
                                    << "S"
                                    << "111";
}

void TestEngine::controlRules() {
    QFETCH(QString, type);
    QFETCH(QString, kids);
    QFETCH(QString, state);
    QFETCH(QString, ticked);
    auto b = mustBuild(controlTree(type.toStdString(), kids.toStdString()));
    QVERIFY(b->runnable());
    Executor ex(b->program);
    State s = ex.tick();
    QCOMPARE(QString(stateLetter(s)), state);
    for (int i = 0; i < 3; ++i) {
        int k = b->tree.find("k" + std::to_string(i));
        QCOMPARE(ex.tickedInLastTick(k), ticked[i] == '1');
        // A child that was not ticked keeps its initial UNDEFINED.
        if (ticked[i] == '0') QCOMPARE(ex.state(k), State::Undefined);
    }
}

void TestEngine::conditionRules_data() {
    QTest::addColumn<QString>("fields");
    QTest::addColumn<QString>("state");
    QTest::newRow("F before S") << "S: 1, F: 1"
                                << "F";
    QTest::newRow("S before R") << "S: 1, R: 1"
                                << "S";
    QTest::newRow("zero does not decide") << "S: 0, F: 0, R: 1"
                                          << "R";
    QTest::newRow("first default in F,S,R order") << "S: default, F: default, R: 0"
                                                  << "F";
    QTest::newRow("S default") << "S: default, R: default, F: 0"
                               << "S";
    QTest::newRow("nothing fires, no default") << "S: 0, F: 0"
                                               << "R";
    QTest::newRow("abtm2 true") << "expr: 1 = 1, true_state: FAILURE, false_state: S"
                                << "F";
    QTest::newRow("abtm2 false") << "expr: 1 = 2, true_state: S, false_state: F"
                                 << "F";
    QTest::newRow("abtm2 missing false_state is R") << "expr: 0, true_state: S"
                                                    << "R";
    QTest::newRow("abtm2 expr default") << "expr: default, true_state: F"
                                        << "F";
    QTest::newRow("constants") << "S: SUCCESS = 1 & UNDEFINED = 3"
                               << "S";
    QTest::newRow("not-equal bang") << "S: 2 ! 3"
                                    << "S";
}

void TestEngine::conditionRules() {
    QFETCH(QString, fields);
    QFETCH(QString, state);
    auto b = mustBuild("nodes:\n  c: {type: condition, " + fields.toStdString() + "}\n");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    QCOMPARE(QString(stateLetter(ex.tick())), state);
}

void TestEngine::actionsAssignInOrder() {
    auto b = mustBuild(R"(
nodes:
  a: {type: action, assign: {x: 1, y: x + 1, x2: default, z: -y * 2}}
)");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    QCOMPARE(ex.tick(), State::Success);
    const auto& m = ex.memory();
    QCOMPARE(m[b->program.slot("x")], 1.0);
    QCOMPARE(m[b->program.slot("y")], 2.0);
    QCOMPARE(m[b->program.slot("x2")], 1.0);
    QCOMPARE(m[b->program.slot("z")], -4.0);
    QVERIFY(b->diags.empty());
}

void TestEngine::stateVariablesReadAndWrite() {
    // `reset` writes UNDEFINED into the latched child's state, so the latch ticks it again.
    auto b = mustBuild(R"(
nodes:
  root: {type: sequence, children: [reset_if, l]}
  reset_if: {type: selector, children: [no_reset, do_reset]}
  no_reset: {type: condition, S: r = 0, F: default}
  do_reset: {type: action, assign: {__STATE__c: UNDEFINED, r: 0}}
  l: {type: t/latch, child: c}
  c: {type: condition, S: x = 1, F: x = 2, R: default}
samples: [{x: 1}, {x: 2}, {r: 1, x: 2}, {x: 0}]
)");
    QVERIFY(b->runnable());
    QCOMPARE(stateHistory(*b, "l", 4), std::string("SSFF"));
    QCOMPARE(stateHistory(*b, "c", 4), std::string("SSFF"));
}

void TestEngine::untickedNodeKeepsState() {
    auto b = mustBuild(R"(
nodes:
  root: {type: selector, children: [gate, body]}
  gate: {type: condition, S: g = 1, F: default}
  body: {type: condition, S: v = 1, F: default}
samples: [{v: 1}, {g: 1, v: 0}, {g: 0}]
)");
    Executor ex(b->program);
    int body = b->tree.find("body");
    ex.tick();
    QCOMPARE(ex.state(body), State::Success);
    ex.tick(); // gate succeeds: body is not ticked and keeps S although v is now 0
    QVERIFY(!ex.tickedInLastTick(body));
    QCOMPARE(ex.state(body), State::Success);
    ex.tick();
    QCOMPARE(ex.state(body), State::Failure);
}

void TestEngine::latchTraceFromSpec() {
    auto b = buildFromFile(resource("examples/latch.yaml"));
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QVERIFY(b->diags.empty());
    QCOMPARE(b->tree.nodes.size(), std::size_t(3));
    QVERIFY(b->tree.find("_example_mask") >= 0);
    QCOMPARE(stateHistory(*b, "example", 5), std::string("RRSSS"));
    Executor ex(b->program);
    for (int i = 0; i < 4; ++i) ex.tick();
    int c = b->tree.find("c");
    QVERIFY(!ex.tickedInLastTick(c)); // tick 4: the mask returns S, c is not ticked
    QCOMPARE(ex.state(c), State::Success);
    QCOMPARE(ex.state(b->tree.find("_example_mask")), State::Success);
}

void TestEngine::sequenceStarSkipsFinishedChildren() {
    auto b = mustBuild(R"(
nodes:
  task: {type: t/sequence_star, children: [a, b, c]}
  a: {type: condition, S: x > 0, R: default}
  b: {type: condition, S: y = 1, F: y = 2, R: default}
  c: {type: action, assign: {done: 1}}
samples: [{x: 1}, {x: 0}, {y: 2}, {y: 1}, {}]
)");
    QVERIFY(b->runnable());
    QCOMPARE(stateHistory(*b, "task", 5), std::string("RRFFF"));
    QCOMPARE(stateHistory(*b, "a", 5), std::string("SSSSS")); // latched: x = 0 on tick 2 changes nothing
    Executor ex(b->program);
    int a = b->tree.find("a"), bb = b->tree.find("b"), c = b->tree.find("c");
    ex.tick();
    QVERIFY(ex.tickedInLastTick(a));
    ex.tick();
    QVERIFY(!ex.tickedInLastTick(a));
    ex.tick(); // b fails
    QCOMPARE(ex.state(bb), State::Failure);
    ex.tick(); // y = 1 now, but b is latched F and is not ticked
    QVERIFY(!ex.tickedInLastTick(bb));
    QCOMPARE(ex.state(c), State::Undefined);
    QCOMPARE(ex.memory()[b->program.slot("done")], 0.0);
    const TemplateInstance& in = b->tree.instances[b->tree.instanceByName.at("task")];
    QCOMPARE(in.templateName, std::string("sequence_star"));
    QCOMPARE(in.viewChildren.size(), std::size_t(3));
    QCOMPARE(in.childInstances.size(), std::size_t(3));
    QCOMPARE(in.members.size(), std::size_t(7)); // task + 3 latches + 3 masks
}

void TestEngine::selectorStar() {
    auto b = mustBuild(R"(
nodes:
  try: {type: t/selector_star, children: [a, b]}
  a: {type: condition, S: x = 1, F: x = 2, R: default}
  b: {type: condition, S: x = 3, R: default}
samples: [{x: 2}, {x: 1}, {x: 3}]
)");
    QVERIFY(b->runnable());
    // a fails on tick 1 (latched F), b runs until x = 3.
    QCOMPARE(stateHistory(*b, "try", 3), std::string("RRS"));
    QCOMPARE(stateHistory(*b, "a", 3), std::string("FFF"));
}

void TestEngine::resettableLatch() {
    auto b = mustBuild(R"(
nodes:
  l: {type: t/latch_reset, child: c, reset: again}
  c: {type: condition, S: x = 1, F: x = 2, R: default}
samples: [{x: 1}, {x: 2}, {again: 1}, {again: 0, x: 0}, {x: 1}]
)");
    QVERIFY(b->runnable());
    QCOMPARE(stateHistory(*b, "l", 5), std::string("SSFFF"));
}

void TestEngine::nestedTemplatesStackNames() {
    auto b = buildFromFile(resource("../../shared/examples/abtm/test_template_parser.yaml"));
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    const Tree& t = b->tree;
    QVERIFY(t.find("seq_latches") >= 0);
    QVERIFY(t.find("_seq_latches_latch1") >= 0);
    QVERIFY(t.find("__seq_latches_latch1_cond") >= 0);
    QVERIFY(t.find("__seq_latches_latch2_remember_S") >= 0);
    const TemplateInstance& outer = t.instances[t.instanceByName.at("seq_latches")];
    QCOMPARE(outer.childInstances.size(), std::size_t(2));
    QCOMPARE(outer.members.size(), std::size_t(1 + 2 * 6));
    const TemplateInstance& inner = t.instances[t.instanceByName.at("_seq_latches_latch1")];
    QCOMPARE(inner.parentInstance, t.instanceByName.at("seq_latches"));
    QCOMPARE(t.nodes[inner.viewChildren.at(0)].name, std::string("on_go_act1"));
    // The optional `mem: ~mem` default is the inner instance's own variable.
    QVERIFY(b->program.slot("__seq_latches_latch1_mem") >= 0);
}

void TestEngine::substitutionEdgeCases() {
    auto b = mustBuild(R"(
templates:
  pair:
    args:
      required: [child, children, id]
      optional: {flag: $name_flag, note: ~, label: "$id_f_w_t"}
    nodes:
      $name: {type: sequence, children: [~first, $children]}
      ~first: {type: action, assign: {$flag: 1, $label: 2, $child_seen: 3}}
    children: $children
nodes:
  p: {type: t/pair, child: one, children: [a, b], id: x}
  a: {type: action, assign: {ra: 1}}
  b: {type: action, assign: {rb: 1}}
)");
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    const Tree& t = b->tree;
    int p = t.find("p");
    QCOMPARE(t.nodes[p].children.size(), std::size_t(3)); // [~first, $children] spliced
    QCOMPARE(t.nodes[t.nodes[p].children[1]].name, std::string("a"));
    QVERIFY(t.find("_p_first") >= 0);
    // $child never corrupts $children; $name in a default; prefix match $id_f_w_t -> x_f_w_t.
    QVERIFY(b->program.slot("p_flag") >= 0);
    QVERIFY(b->program.slot("x_f_w_t") >= 0);
    QVERIFY(b->program.slot("one_seen") >= 0);
    // A lone `~` (null) default stays null, it is not `_p_`.
    const Value* note = t.instances[0].args.find("note");
    QVERIFY(note == nullptr);
    QCOMPARE(t.instances[0].viewChildren.size(), std::size_t(2));
}

void TestEngine::constructAndUnpack() {
    auto b = mustBuild(R"(
templates:
  fanout:
    args:
      required: [targets]
      construct:
        setters: {from: targets, V: "~set_$K"}
    nodes:
      $name: {type: sequence, children: $setters}
    unpack:
      targets:
        nodes:
          ~set_$K: {type: action, assign: {$V: $K + 10}}
        vars:
          ~seen_$K: 5
    children: []
nodes:
  f: {type: t/fanout, targets: [u, v, w]}
)");
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QCOMPARE(b->tree.nodes.size(), std::size_t(4));
    QVERIFY(b->tree.find("_f_set_2") >= 0);
    Executor ex(b->program);
    ex.tick();
    QCOMPARE(ex.memory()[b->program.slot("u")], 10.0);
    QCOMPARE(ex.memory()[b->program.slot("w")], 12.0);
    QCOMPARE(ex.memory()[b->program.slot("_f_seen_1")], 5.0);
}

void TestEngine::abtm2Dialect() {
    auto b = mustBuild(R"(
vars: {count: 2, SUCCESS: 1}
nodes:
  side: {type: action, parent: top, expr: "count = count + 1; twice = count * 2"}
  top: {type: sequence, parent: "", children: [check, side]}
  check: {type: condition, parent: top, expr: count < 10, true_state: S, false_state: F}
)");
    QVERIFY(b->runnable());
    QCOMPARE(b->tree.nodes[b->tree.root].name, std::string("top"));
    Executor ex(b->program);
    ex.tick();
    QCOMPARE(ex.memory()[b->program.slot("count")], 3.0);
    QCOMPARE(ex.memory()[b->program.slot("twice")], 6.0);
}

void TestEngine::flightExampleWithInputSamples() {
    BuildOptions opt;
    opt.samplesFile = resource("../../shared/examples/abtm/flight_input.yaml");
    auto b = buildFromFile(resource("../../shared/examples/abtm/flight_test.yaml"), opt);
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QCOMPARE(b->tree.nodes[b->tree.root].name, std::string("main"));
    QCOMPARE(b->program.samples.size(), std::size_t(2));
    QCOMPARE(b->program.initial[b->program.slot("START_FLIGHT_ERROR")], 5.0); // `set` is applied
    QCOMPARE(b->program.slotScope[b->program.slot("cmd_flight_start")], std::string("output_no_send_zero"));
    // start_tree = 1: waiting (R); start_tree = -1: on_start_tree fails, main fails.
    QCOMPARE(stateHistory(*b, "main", 2), std::string("RF"));
    QCOMPARE(stateHistory(*b, "on_start_tree", 2), std::string("RF"));
    QCOMPARE(stateHistory(*b, "error_handler", 2), std::string("RR"));
}

void TestEngine::everyBundledExampleLoads_data() {
    QTest::addColumn<QString>("file");
    for (const char* f :
         {"examples/latch.yaml", "examples/sequence_star.yaml", "../../shared/examples/abtm/flight_test.yaml",
          "../../shared/examples/abtm/test_template_parser.yaml"})
        QTest::newRow(f) << QString(f);
}

void TestEngine::everyBundledExampleLoads() {
    QFETCH(QString, file);
    auto b = buildFromFile(resource(file.toStdString()));
    QVERIFY2(!b->diags.hasErrors(), b->diags.formatAll().c_str());
    QVERIFY(b->runnable());
    Executor ex(b->program);
    for (int i = 0; i < 20; ++i) ex.tick();
    QCOMPARE(ex.tickCount(), std::size_t(20));
}

void TestEngine::roundTripIsExactAndDeterministic_data() {
    everyBundledExampleLoads_data();
}

void TestEngine::roundTripIsExactAndDeterministic() {
    QFETCH(QString, file);
    Diagnostics d;
    auto doc = loadDocumentFile(resource(file.toStdString()), d);
    QVERIFY(doc);
    std::string once = saveDocument(*doc);
    QCOMPARE(saveDocument(*doc), once); // same document, same bytes
    Diagnostics d2;
    auto again = parseDocument(once, "again.yaml", d2);
    QVERIFY(again);
    QVERIFY2(*again == *doc, once.c_str()); // load(save(d)) == d
    QCOMPARE(saveDocument(*again), once);   // and saving it again changes nothing
}

void TestEngine::expandedExportRunsTheSame_data() {
    everyBundledExampleLoads_data();
}

void TestEngine::expandedExportRunsTheSame() {
    QFETCH(QString, file);
    auto original = buildFromFile(resource(file.toStdString()));
    QVERIFY(original->runnable());
    std::string text = saveDocument(expandedDocument(*original));
    QVERIFY(text.find("t/") == std::string::npos);
    auto expanded = buildFromText(text, "expanded.yaml");
    QVERIFY2(expanded->runnable(), (expanded->diags.formatAll() + text).c_str());
    QVERIFY(expanded->tree.instances.empty());
    QCOMPARE(expanded->tree.nodes.size(), original->tree.nodes.size());
    Executor a(original->program), b(expanded->program);
    for (int tick = 1; tick <= 12; ++tick) {
        QCOMPARE(a.tick(), b.tick());
        for (std::size_t slot = 0; slot < original->program.slotNames.size(); ++slot) {
            const std::string& name = original->program.slotNames[slot];
            std::int32_t other = expanded->program.slot(name);
            QVERIFY2(other >= 0, name.c_str());
            QCOMPARE(b.memory()[other], a.memory()[slot]);
        }
    }
}

void TestEngine::streamedExpansionIsTheSavedOne_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("yaml");
    // Every example file: ours, ABTM-1's and ABTM-2's (template libraries and input files included).
    for (const char* root : {"examples", "../../shared/examples"}) {
        QDirIterator it(QString::fromStdString(resource(root)), {QStringLiteral("*.yaml")}, QDir::Files,
                        QDirIterator::Subdirectories);
        while (it.hasNext()) {
            const QString path = it.next();
            QTest::newRow(qPrintable(path)) << path << QString();
        }
    }
    // What the examples lack: types written as aliases (the expansion spells them its way), no nodes, a
    // key too long for an implicit key, sections the document keeps, variables only a template declares.
    QTest::newRow("aliases") << QString() << QString(R"(nodes:
  root: {type: fallback, children: [a, b]}
  a: {type: rssequence, children: [c]}
  b: {type: condition, S: x > 1, F: default}
  c: {type: condition, S: x > 2, F: default}
)");
    QTest::newRow("no nodes") << QString() << QString("vars: {x: 0}\nnodes: {}\n");
    QTest::newRow("long key") << QString()
                              << QString("nodes:\n  root: {type: sequence, children: [%1]}\n  ? %1\n  : "
                                         "{type: condition, S: x > 1, F: default}\n")
                                     .arg(QString(1200, QChar('n')));
    QTest::newRow("sections and template vars") << QString() << QString(R"(# a comment
vars: {x: 0}
extra_section: {kept: [1, 2]}
templates:
  count:
    vars: {$name_n: 0}
    nodes:
      $name: {type: action, assign: {$name_n: $name_n + 1}}
nodes:
  root: {type: parallel, children: [k, l]}
  k: {type: t/count}
  l: {type: t/latch, child: c}
  c: {type: condition, S: x > 0.5, F: x < -0.5, R: default}
samples:
  - {x: 1}
)");
}

// `expand` streams its output a node at a time (writeExpandedDocument); what it writes is the saved
// expanded document, byte for byte.
void TestEngine::streamedExpansionIsTheSavedOne() {
    QFETCH(QString, file);
    QFETCH(QString, yaml);
    auto b =
        file.isEmpty() ? buildFromText(yaml.toStdString(), "inline.yaml") : buildFromFile(file.toStdString());
    QVERIFY2(b->document, b->diags.formatAll().c_str()); // errors.yaml and "no nodes" are compared too
    const std::string saved = saveDocument(expandedDocument(*b));
    std::ostringstream streamed;
    writeExpandedDocument(*b, streamed);
    QCOMPARE(streamed.str(), saved);
    if (!file.isEmpty() || b->diags.hasErrors()) return;
    // Ours read back as the same tree, types spelled the expansion's way.
    QVERIFY(saved.find("t/") == std::string::npos);
    QVERIFY(saved.find("fallback") == std::string::npos && saved.find("rssequence") == std::string::npos);
    auto again = buildFromText(saved, "again.yaml");
    QVERIFY2(!again->diags.hasErrors(), (again->diags.formatAll() + saved).c_str());
    QCOMPARE(again->tree.nodes.size(), b->tree.nodes.size());
}

void TestEngine::buildWithoutCodeSaysTheSame_data() {
    streamedExpansionIsTheSavedOne_data();
    QTest::newRow("expression errors") << QString() << QString(R"(vars: {x: 0}
nodes:
  root: {type: sequence, children: [a, b, c]}
  a: {type: condition, S: "x > ", F: default}
  b: {type: action, assign: {x: y + (1}}
  c: {type: condition, S: "u < 1 & x = 2 | v", R: default}
)");
    // The root named by a templated node's `parent: ""` (its fields are dropped once it is expanded).
    QTest::newRow("templated root by parent") << QString() << QString(R"(templates:
  pair:
    args: {required: [first]}
    nodes:
      $name: {type: sequence, children: [$first, $name_b]}
      $name_b: {type: condition, S: default}
nodes:
  other: {type: condition, S: default}
  top: {type: t/pair, first: leaf, parent: ""}
  leaf: {type: condition, F: default}
)");
}

// What validate and expand build (no node declarations or numeric code kept): the same messages, the same
// tree and the same expansion as a full build, and a program that does not run.
void TestEngine::buildWithoutCodeSaysTheSame() {
    QFETCH(QString, file);
    QFETCH(QString, yaml);
    BuildOptions lean;
    lean.keepNodeDecls = false;
    lean.keepCode = false;
    const auto make = [&](const BuildOptions& opt) {
        return file.isEmpty() ? buildFromText(yaml.toStdString(), "inline.yaml", opt)
                              : buildFromFile(file.toStdString(), opt);
    };
    auto full = make({}), checked = make(lean);
    QCOMPARE(checked->diags.formatAll(), full->diags.formatAll());
    // A program on the JavaScript memory keeps its functions (checking them is setting a heap up).
    QCOMPARE(checked->runnable(), full->runnable() && full->program.memory == MemoryKind::JavaScript);
    if (checked->program.memory != MemoryKind::JavaScript) QVERIFY(checked->program.exprs.empty());
    QCOMPARE(checked->tree.nodes.size(), full->tree.nodes.size());
    QCOMPARE(checked->tree.root, full->tree.root);
    QCOMPARE(checked->program.nodes.size(), full->program.nodes.size());
    if (!full->document) return;
    std::ostringstream a, b;
    writeExpandedDocument(*full, a);
    writeExpandedDocument(*checked, b);
    QCOMPARE(b.str(), a.str());
    // A hidden instance's view usually shows all its arguments: it shares them instead of copying.
    for (const TemplateInstance& inst : full->tree.instances)
        if (inst.viewArgs == inst.args && !inst.args.entries().empty())
            QVERIFY2(inst.viewArgs.sharesItemsWith(inst.args), inst.name.c_str());
}

void TestEngine::traceRebuildsEveryTick() {
    auto b = mustBuild(R"(
nodes:
  root: {type: parallel, children: [count, odd, big]}
  count: {type: action, assign: {n: n + 1, half: n / 2}}
  odd: {type: condition, S: n - 2 * (half - half % 1) = 1, F: default}
  big: {type: condition, S: n > 700, R: default}
)");
    // `%` is not in the grammar: the build must fail clearly rather than misread it.
    QVERIFY(!b->runnable());
    auto ok = mustBuild(R"(
nodes:
  root: {type: parallel, children: [count, big, flip]}
  count: {type: action, assign: {n: n + 1, half: n / 2}}
  big: {type: condition, S: n > 700, R: default}
  flip: {type: selector, children: [even, set]}
  even: {type: condition, S: f = 1, F: default}
  set: {type: action, assign: {f: 1 - f}}
)");
    QVERIFY(ok->runnable());
    Executor ex(ok->program);
    std::vector<std::vector<double>> seen{ex.memory()};
    for (int i = 0; i < 1500; ++i) {
        ex.tick();
        seen.push_back(ex.memory());
    }
    for (std::size_t t : {std::size_t(0), std::size_t(1), std::size_t(511), std::size_t(512),
                          std::size_t(513), std::size_t(1024), std::size_t(1499), std::size_t(1500)})
        QCOMPARE(ex.trace().memoryAt(t), seen[t]);
    QCOMPARE(ex.trace().tickCount(), std::size_t(1500));
    QVERIFY(ex.trace().wasTicked(1, ok->tree.find("count")));
}

void TestEngine::rewindThenTickAgain() {
    auto b = buildFromFile(resource("examples/sequence_star.yaml"));
    QVERIFY(b->runnable());
    Executor ex(b->program);
    std::vector<std::vector<double>> seen;
    for (int i = 0; i < 5; ++i) {
        ex.tick();
        seen.push_back(ex.memory());
    }
    ex.rewindTo(2);
    QCOMPARE(ex.tickCount(), std::size_t(2));
    QCOMPARE(ex.memory(), seen[1]);
    ex.tick();
    ex.tick();
    QCOMPARE(ex.memory(), seen[3]); // the same samples apply again
    QCOMPARE(ex.trace().tickCount(), std::size_t(4));
}

void TestEngine::queuedWritesAreRecorded() {
    auto b = mustBuild("nodes:\n  c: {type: condition, S: x = 5, R: default}\n");
    Executor ex(b->program);
    QCOMPARE(ex.tick(), State::Running);
    ex.queueWrite(b->program.slot("x"), 5);
    QCOMPARE(ex.tick(), State::Success);
    auto changes = ex.trace().changesAt(2);
    bool found = false;
    for (auto [slot, v] : changes) found |= slot == b->program.slot("x") && v == 5.0;
    QVERIFY(found);
}

void TestEngine::importsAndPrecedence() {
    QTemporaryDir dir;
    writeFile(dir.filePath("lib.yaml"), R"(
vars: {speed: 3}
templates:
  invert:
    args: {required: [child]}
    nodes:
      $name: {type: sequence, children: [$child, ~fail]}
      ~fail: {type: condition, F: default}
    children: [$child]
  shadowed:
    args: {required: [child]}
    nodes: {$name: {type: sequence, children: [$child]}}
)");
    writeFile(dir.filePath("main.yaml"), R"(
import: [lib.yaml]
templates:
  shadowed:
    args: {required: [child]}
    nodes: {$name: {type: selector, children: [$child]}}
nodes:
  root: {type: sequence, children: [n, s]}
  n: {type: t/invert, child: c}
  c: {type: condition, S: speed = 3, F: default}
  s: {type: t/shadowed, child: d}
  d: {type: condition, S: 1}
)");
    auto b = buildFromFile(dir.filePath("main.yaml").toStdString());
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QCOMPARE(b->program.initial[b->program.slot("speed")], 3.0);
    QCOMPARE(stateHistory(*b, "n", 1), std::string("F")); // c succeeds, then the template's own ~fail
    QCOMPARE(b->tree.nodes[b->tree.find("s")].type, NodeType::Selector); // own template wins
    bool warned = false;
    for (const auto& d : b->diags.all())
        warned |= d.message.find("overrides the one imported") != std::string::npos;
    QVERIFY(warned);
}

void TestEngine::importCycleIsAnError() {
    QTemporaryDir dir;
    writeFile(dir.filePath("a.yaml"), "import: [b.yaml]\nnodes:\n  x: {type: condition, S: 1}\n");
    writeFile(dir.filePath("b.yaml"), "import: [a.yaml]\ntemplates: {}\n");
    writeFile(dir.filePath("c.yaml"), "import: [missing.yaml]\nnodes:\n  x: {type: condition, S: 1}\n");
    auto b = buildFromFile(dir.filePath("a.yaml").toStdString());
    QVERIFY(b->diags.hasErrors());
    QVERIFY2(b->diags.formatAll().find("import cycle") != std::string::npos, b->diags.formatAll().c_str());
    auto c = buildFromFile(dir.filePath("c.yaml").toStdString());
    QVERIFY(c->diags.hasErrors());
    QVERIFY2(c->diags.formatAll().find("c.yaml:1:10: error: cannot import") != std::string::npos,
             c->diags.formatAll().c_str());
}

void TestEngine::viewTreeHiddenAndExpanded() {
    auto b = buildFromFile(resource("examples/latch.yaml"));
    const Tree& t = b->tree;
    ViewOptions opt = ViewOptions::initial(t);
    ViewTree hidden = buildViewTree(t, opt);
    QCOMPARE(hidden.items.size(), std::size_t(2)); // <latch> example -> c
    QCOMPARE(hidden.items[0].kind, ViewItem::Kind::Instance);
    QCOMPARE(hidden.items[0].node, t.find("example"));
    QCOMPARE(t.nodes[hidden.items[1].node].name, std::string("c"));
    QVERIFY(!hidden.items[1].viewChild);
    opt.expanded[0] = 1;
    ViewTree shown = buildViewTree(t, opt);
    QCOMPARE(shown.items.size(), std::size_t(3));
    QCOMPARE(shown.items[0].kind, ViewItem::Kind::Node);
    QCOMPARE(shown.items[0].frame, 0);
    QCOMPARE(t.nodes[shown.items[2].node].name, std::string("c"));
    QVERIFY(shown.items[2].viewChild); // the paper's yellow
    QVERIFY(!shown.items[1].viewChild);
}

void TestEngine::collapsedNodeCountsWhatItHides() {
    auto b = buildFromFile(resource("../../shared/examples/abtm/flight_test.yaml"));
    const Tree& t = b->tree;
    ViewOptions opt = ViewOptions::initial(t);
    opt.collapsed[t.find("main_sequence")] = 1;
    Executor ex(b->program);
    ex.tick();
    ViewTree v = buildViewTree(t, opt, &ex.memory());
    const ViewItem* ms = nullptr;
    for (const auto& it : v.items)
        if (it.node == t.find("main_sequence")) ms = &it;
    QVERIFY(ms);
    QVERIFY(ms->collapsed);
    QVERIFY(ms->children.empty());
    QCOMPARE(ms->hiddenCount, 16);
    QCOMPARE(ms->hiddenStates[static_cast<int>(State::Running)], 1); // on_start_tree
    QCOMPARE(ms->hiddenStates[static_cast<int>(State::Undefined)], 15);
}

void TestEngine::templateCommentsAreKept() {
    const TemplateDecl* builtin = builtinTemplates().find("sequence_star");
    QVERIFY(builtin);
    QVERIFY(builtin->builtin);
    QVERIFY2(builtin->comment.find("does not tick again a child") != std::string::npos,
             builtin->comment.c_str());
    Diagnostics d;
    auto doc = loadDocumentFile(resource("examples/latch.yaml"), d);
    QVERIFY(doc);
    QCOMPARE(doc->templates.at(0).comment, std::string("remembers the first S or F of its child"));
}

// A samples file is compiled as it is read, into a few bytes a sample (a vector per tick took over 70), and
// a bad value on its last line is located.
void TestEngine::samplesFileIsCompiledCompactly() {
    constexpr int kSamples = 200000;
    QTemporaryDir dir;
    const QString input = dir.filePath("input.yaml");
    writeFile(input, latchSamples(kSamples));
    BuildOptions opt;
    opt.samplesFile = input.toStdString();
    auto b = buildFromFile(resource("examples/latch.yaml"), opt);
    QVERIFY2(b->runnable(), b->diags.formatAll().c_str());
    QVERIFY(b->tree.samples.isNull()); // no located tree of the file is kept
    QCOMPARE(b->program.samples.size(), std::size_t(kSamples));
    QVERIFY2(b->program.samples.memoryBytes() <= std::size_t(kSamples) * 6,
             std::to_string(b->program.samples.memoryBytes()).c_str());
    const std::int32_t x = b->program.slot("x");
    QCOMPARE(rows(b->program.samples)[kSamples - 2],
             (std::vector<std::pair<std::int32_t, double>>{{x, 2.0}}));
    QCOMPARE(stateHistory(*b, "example", 6), std::string("RRSSSS"));

    // On the JavaScript memory the values are texts, as compact.
    opt.memory = MemoryKind::JavaScript;
    auto js = buildFromFile(resource("examples/latch.yaml"), opt);
    QVERIFY2(js->runnable(), js->diags.formatAll().c_str());
    QCOMPARE(js->program.js.samples.size(), std::size_t(kSamples));
    QVERIFY(js->program.js.samples.memoryBytes() <= std::size_t(kSamples) * 8);
    BuildOptions own;
    own.memory = MemoryKind::JavaScript; // the same five samples, the file's own
    QCOMPARE(stateHistory(*js, "example", 5),
             stateHistory(*buildFromFile(resource("examples/latch.yaml"), own), "example", 5));
    Executor ex(js->program);
    ex.tick();
    ex.tick();
    ex.tick();
    QCOMPARE(ex.lastTextChanges(), (std::vector<TextTrace::Change>{{js->program.slot("x"), "1"}}));

    writeFile(input, latchSamples(kSamples) + "- {x: one}\n");
    opt.memory.reset();
    auto bad = buildFromFile(resource("examples/latch.yaml"), opt);
    QVERIFY(!bad->runnable());
    QCOMPARE(bad->diags.formatAll(), input.toStdString() + ":" + std::to_string(kSamples + 2) +
                                         ":7: error: sample value of `x` must be a number\n");
}

void TestEngine::samplesFileReadsAsTheWholeFile_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::newRow("plain list") << QByteArray("- {x: 1, y: -2.5}\n- {}\n- ~\n- {x: 0x1F, y: 1e3}\n");
    QTest::newRow("samples section") << QByteArray(
        "vars: {a: 1}\nsamples:\n  - x: 1\n    y: abc\n  - {z: [1, 2]}\n");
    QTest::newRow("not maps") << QByteArray("samples: [5, [1], {x: 1}, abc]\n");
    QTest::newRow("duplicate keys") << QByteArray(
        "samples:\n- {x: 1, x: 2}\n- {y: {a: 1, a: 2}}\nother: {k: 1, k: 2}\n");
    QTest::newRow("duplicate samples") << QByteArray("samples: [{x: 1}]\nsamples: [{x: 2}]\n");
    QTest::newRow("bad keys") << QByteArray("samples:\n- {[k]: 1, x: 1}\n- {? {a: 1} : 2, y: 3}\n- {: 4}\n");
    QTest::newRow("aliases") << QByteArray(
        "base: &b {x: 3, y: 4}\none: &o 1\nsamples: [*b, {x: *o}, &c {y: 5}, *c]\n");
    QTest::newRow("alias of the list") << QByteArray("list: &l [{x: 7}, {x: 8}]\nsamples: *l\n");
    QTest::newRow("anchored list") << QByteArray("samples: &s [{x: 1}, {x: 2}]\nagain: *s\n");
    QTest::newRow("alias as a key") << QByteArray("k: &k x\nsamples: [{*k : 1}]\n");
    QTest::newRow("alias inside itself") << QByteArray("samples: &s [{x: 1}, *s]\n");
    QTest::newRow("quoted and typed")
        << QByteArray("- {x: '1', y: \"2\", z: !!str 3, w: .inf, v: true, u: null, t: 'a b'}\n");
    QTest::newRow("samples: a scalar") << QByteArray("samples: 5\n");
    QTest::newRow("samples: a map") << QByteArray("samples: {x: 1}\n");
    QTest::newRow("samples: null") << QByteArray("samples:\nvars: {}\n");
    QTest::newRow("no samples") << QByteArray("vars: {x: 1}\n");
    QTest::newRow("a scalar") << QByteArray("hello\n");
    QTest::newRow("empty") << QByteArray("");
    QTest::newRow("syntax error") << QByteArray("samples:\n- {x: 1}\n- {x: [}\n");
    QTest::newRow("unknown anchor") << QByteArray("samples: [{x: 1, y: *nope}]\n");
    // Ten aliases of the level below, five levels deep: 10^5 values, over the limit of 1,000 set below.
    QByteArray bomb = "l0: &l0 [{x: 1}]\n";
    for (int i = 1; i <= 5; ++i) {
        bomb += "l" + QByteArray::number(i) + ": &l" + QByteArray::number(i) + " [";
        for (int k = 0; k < 10; ++k) bomb += (k ? ", *l" : "*l") + QByteArray::number(i - 1);
        bomb += "]\n";
    }
    QTest::newRow("alias bomb outside the samples") << bomb + "samples: [{x: 1}, *l0]\n";
    QTest::newRow("alias bomb in the samples") << bomb + "samples: *l5\n";
}

// The streaming reader of a samples file gives what reading the whole file as a located tree and compiling
// it gives: the same rows, the same messages at the same places, on either memory.
void TestEngine::samplesFileReadsAsTheWholeFile() {
    QFETCH(QByteArray, text);
    struct Limit { // lowered for the alias bombs, restored after the row
        std::size_t saved = inputLimits().maxAliasNodes;
        ~Limit() { inputLimits().maxAliasNodes = saved; }
    } limit;
    inputLimits().maxAliasNodes = 1000;
    QTemporaryDir dir;
    const QString input = dir.filePath("input.yaml");
    writeFile(input, text.toStdString());
    for (MemoryKind memory : {MemoryKind::Numeric, MemoryKind::JavaScript}) {
        Program whole, streamed;
        whole.memory = streamed.memory = memory;
        Diagnostics wholeDiags, streamedDiags;
        {
            std::optional<Value> v = loadSamplesFile(input.toStdString(), wholeDiags);
            SampleCompiler c(whole, wholeDiags, newSlots(whole));
            if (v) c.addList(*v);
            whole.samples = c.finish();
        }
        {
            Diagnostics values;
            SampleCompiler c(streamed, values, newSlots(streamed));
            const bool read = readSamplesFile(input.toStdString(), c, streamedDiags);
            streamed.samples = c.finish();
            if (read) streamedDiags.append(values);
        }
        QCOMPARE(streamedDiags.formatAll(), wholeDiags.formatAll());
        if (wholeDiags.hasErrors() && whole.samples.empty()) continue; // nothing read (a syntax error)
        QCOMPARE(streamed.slotNames, whole.slotNames);
        QCOMPARE(rows(streamed.samples), rows(whole.samples));
        QCOMPARE(rows(streamed.js.samples), rows(whole.js.samples));
    }
}

// Without recording (the CLI) a run keeps only the last tick's changes: the trace stays as it began however
// long the run, and what each tick changed is what a recording run records.
void TestEngine::runWithoutRecordingKeepsNothing() {
    auto b = mustBuild(R"(
nodes:
  root: {type: parallel, children: [count, big, flip]}
  count: {type: action, assign: {n: n + 1, half: n / 2}}
  big: {type: condition, S: n > 700, R: default}
  flip: {type: selector, children: [even, set]}
  even: {type: condition, S: f = 1, F: default}
  set: {type: action, assign: {f: 1 - f}}
samples: [{f: 1}, {n: 5}]
)");
    QVERIFY(b->runnable());
    Executor recorded(b->program), off(b->program);
    off.setRecording(false);
    const std::size_t start = off.trace().memoryBytes();
    for (std::size_t t = 1; t <= 100000; ++t) {
        recorded.tick();
        off.tick();
        if (off.lastChanges() != recorded.trace().changesAt(t) || recorded.lastChanges() != off.lastChanges())
            QFAIL(qPrintable(QStringLiteral("tick %1: the last changes differ").arg(t)));
    }
    QCOMPARE(off.memory(), recorded.memory());
    QCOMPARE(off.trace().tickCount(), std::size_t(0));
    QCOMPARE(off.trace().memoryBytes(), start);
    QCOMPARE(recorded.trace().tickCount(), std::size_t(100000));

    // The JavaScript memory's value texts likewise.
    auto js = buildFromFile(resource("examples/delivery_js.yaml"));
    QVERIFY2(js->runnable(), js->diags.formatAll().c_str());
    Executor jsRecorded(js->program), jsOff(js->program);
    jsOff.setRecording(false);
    for (std::size_t t = 1; t <= 30; ++t) {
        jsRecorded.tick();
        jsOff.tick();
        QCOMPARE(jsOff.lastTextChanges(), jsRecorded.textTrace().changesAt(t));
        QCOMPARE(jsOff.lastChanges(), jsRecorded.trace().changesAt(t));
    }
    QCOMPARE(jsOff.textTrace().tickCount(), std::size_t(0));
    QVERIFY(!jsRecorded.textTrace().changesAt(1).empty());
}

QTEST_APPLESS_MAIN(TestEngine)
#include "test_engine.moc"
