// DocumentSession, the GUI's model: loading, the view state, stepping through history, run with
// breakpoints, variable writes and sample edits.
#include "document_session.h"
#include "gui_test_util.h"

#include <QSignalSpy>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using namespace tp::testutil;

namespace {
int node(const DocumentSession& s, const char* name) {
    return s.tree().find(name);
}
} // namespace

class TestGuiSession : public QObject {
    Q_OBJECT
  private slots:
    void opensAndSignals();
    void stepsAndStatesFollowTheLatch();
    void stepBackAndJumpShowHistory();
    void stepReplaysHistoryBeforeTicking();
    void toggleAndReveal();
    void writeVariableAppliesNextTick();
    void breakpointStopsRunAtTheRightTick();
    void runAtFullSpeedStopsAtBreakpoint();
    void editingSamplesChangesTheRun();
    void brokenFileOpensButCannotRun();
    void stateHistoryOfANode();
};

void TestGuiSession::opensAndSignals() {
    DocumentSession s;
    QSignalSpy doc(&s, &DocumentSession::documentChanged);
    QVERIFY(s.open(example("latch.yaml")));
    QCOMPARE(doc.count(), 1);
    QVERIFY(s.runnable());
    QCOMPARE(s.notRunnableReason(), QString());
    QCOMPARE(s.viewTree().items.size(), std::size_t(2)); // hidden latch + c
    QCOMPARE(s.shownTick(), std::size_t(0));
    QCOMPARE(s.shownState(node(s, "example")), State::Undefined);
    QVERIFY(!s.open(example("does-not-exist.yaml")));
    QVERIFY(!s.runnable());
    QVERIFY(s.diagnostics().hasErrors());
}

void TestGuiSession::stepsAndStatesFollowTheLatch() {
    DocumentSession s;
    s.open(example("latch.yaml"));
    QSignalSpy ticks(&s, &DocumentSession::tickChanged);
    QString states;
    for (int i = 0; i < 5; ++i) {
        s.step();
        states += stateLetter(s.shownState(node(s, "example")));
    }
    QCOMPARE(states, QString("RRSSS"));
    QCOMPARE(ticks.count(), 5);
    QCOMPARE(s.recordedTicks(), std::size_t(5));
    QVERIFY(!s.tickedInShownTick(node(s, "c"))); // tick 5: the latch holds, c is not ticked
    QVERIFY(s.tickedInShownTick(node(s, "_example_mask")));
}

void TestGuiSession::stepBackAndJumpShowHistory() {
    DocumentSession s;
    s.open(example("latch.yaml"));
    for (int i = 0; i < 5; ++i) s.step();
    const int x = s.build()->program.slot("x");
    s.stepBack();
    QCOMPARE(s.shownTick(), std::size_t(4));
    QCOMPARE(s.shownMemory()[x], 2.0);
    s.jumpTo(3);
    QCOMPARE(s.shownMemory()[x], 1.0);
    QCOMPARE(s.shownState(node(s, "c")), State::Success);
    QVERIFY(s.tickedInShownTick(node(s, "c")));
    s.jumpTo(1);
    QCOMPARE(s.shownState(node(s, "example")), State::Running);
    QCOMPARE(s.shownSampleIndex(), 0);
    s.jumpTo(99);
    QCOMPARE(s.shownTick(), std::size_t(5)); // clamped to what is recorded
    s.reset();
    QCOMPARE(s.shownTick(), std::size_t(0));
    QCOMPARE(s.recordedTicks(), std::size_t(0));
}

void TestGuiSession::stepReplaysHistoryBeforeTicking() {
    DocumentSession s;
    s.open(example("latch.yaml"));
    for (int i = 0; i < 4; ++i) s.step();
    s.jumpTo(1);
    s.step();
    QCOMPARE(s.shownTick(), std::size_t(2));
    QCOMPARE(s.recordedTicks(), std::size_t(4)); // replayed, not ticked again
    s.jumpTo(4);
    s.step();
    QCOMPARE(s.recordedTicks(), std::size_t(5));
}

void TestGuiSession::toggleAndReveal() {
    DocumentSession s;
    s.open(example("sequence_star.yaml"));
    QSignalSpy view(&s, &DocumentSession::viewChanged);
    const std::size_t hidden = s.viewTree().items.size();
    QCOMPARE(hidden, std::size_t(4)); // <sequence_star> mission + its three children
    int mask = node(s, "__mission_latch_1_mask");
    QVERIFY(mask >= 0);
    s.reveal(mask); // a member of a nested instance: both instances expand
    QVERIFY(view.count() >= 1);
    bool drawn = false;
    for (const auto& it : s.viewTree().items) drawn |= it.kind == ViewItem::Kind::Node && it.node == mask;
    QVERIFY(drawn);
    s.collapseAll();
    QCOMPARE(s.viewTree().items.size(), hidden);
    s.expandAll();
    QCOMPARE(s.viewTree().items.size(), std::size_t(10));
    int mission = s.tree().instanceByName.at("mission");
    s.toggleInstance(mission);
    QVERIFY(!s.isInstanceExpanded(mission));
    s.setCollapsed(node(s, "mission"), true);
    QCOMPARE(s.viewTree().items.size(), std::size_t(1));
    QCOMPARE(s.viewTree().items[0].hiddenCount, 9);
}

void TestGuiSession::writeVariableAppliesNextTick() {
    DocumentSession s;
    s.open(example("latch.yaml"));
    s.step();
    s.step();
    s.step(); // x = 1: example S
    s.jumpTo(1);
    const int x = s.build()->program.slot("x");
    s.writeVariable(x, 2);
    QCOMPARE(s.recordedTicks(), std::size_t(1)); // the future after tick 1 is gone
    QCOMPARE(s.pendingWrites().size(), std::size_t(1));
    s.step();
    QCOMPARE(s.shownTick(), std::size_t(2));
    QCOMPARE(s.shownMemory()[x], 2.0); // the user's write wins over the tick's sample (x = 0)
    QCOMPARE(s.shownState(node(s, "example")), State::Failure);
    QVERIFY(s.pendingWrites().empty());
    bool recorded = false;
    for (auto [slot, v] : s.shownChanges()) recorded |= slot == x;
    QVERIFY(recorded);
}

void TestGuiSession::breakpointStopsRunAtTheRightTick() {
    DocumentSession s;
    s.open(example("latch.yaml"));
    QSignalSpy hit(&s, &DocumentSession::breakpointHit);
    s.addBreakpoint({node(s, "c"), Breakpoint::Kind::BecomesFailure});
    s.addBreakpoint({node(s, "c"), Breakpoint::Kind::BecomesFailure}); // no duplicates
    QCOMPARE(s.breakpoints().size(), std::size_t(1));
    s.addBreakpoint({node(s, "example"), Breakpoint::Kind::BecomesSuccess});
    s.setRate(200);
    s.setRunning(true);
    QTRY_VERIFY_WITH_TIMEOUT(!s.isRunning(), 5000);
    QCOMPARE(hit.count(), 1);
    QCOMPARE(hit.at(0).at(0).toInt(), node(s, "example"));
    QCOMPARE(hit.at(0).at(1).toULongLong(), 3ull);
    QCOMPARE(s.shownTick(), std::size_t(3));
    QCOMPARE(s.selectedNode(), node(s, "example"));
    s.removeBreakpoint(1);
    QCOMPARE(s.breakpoints().size(), std::size_t(1));
}

void TestGuiSession::runAtFullSpeedStopsAtBreakpoint() {
    DocumentSession s;
    s.loadText(R"(
nodes:
  count: {type: action, assign: {n: n + 1}}
  root: {type: sequence, children: [count, big]}
  big: {type: condition, S: n > 999, R: default}
)");
    QVERIFY(s.runnable());
    s.addBreakpoint({node(s, "big"), Breakpoint::Kind::Changes});
    s.setRate(0);
    s.setRunning(true);
    QTRY_VERIFY_WITH_TIMEOUT(!s.isRunning(), 5000);
    QCOMPARE(s.shownTick(), std::size_t(1)); // U -> R on the first tick
    s.setRunning(true);
    QTRY_VERIFY_WITH_TIMEOUT(!s.isRunning(), 5000);
    QCOMPARE(s.shownTick(), std::size_t(1000)); // R -> S when n reaches 1000
}

void TestGuiSession::editingSamplesChangesTheRun() {
    DocumentSession s;
    s.open(example("latch.yaml"));
    QSignalSpy changed(&s, &DocumentSession::samplesChanged);
    Value samples = Value::list();
    Value first = Value::map();
    first.set("x", Value::scalar("2"));
    samples.push(first);
    s.setSamples(samples);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(s.samples().items().size(), std::size_t(1));
    s.step();
    QCOMPARE(s.shownState(node(s, "example")), State::Failure);
}

void TestGuiSession::brokenFileOpensButCannotRun() {
    DocumentSession s;
    QVERIFY(
        s.loadText("nodes:\n  r: {type: sequence, children: [a, ghost]}\n  a: {type: condition, S: 1}\n"));
    QVERIFY(!s.runnable());
    QVERIFY(s.notRunnableReason().contains("error"));
    QCOMPARE(s.tree().nodes.size(), std::size_t(2)); // shown as far as it could be read
    QCOMPARE(s.viewTree().items.size(), std::size_t(3)); // ghost too, as a broken child
    QCOMPARE(s.viewTree().items.back().kind, ViewItem::Kind::Broken);
    s.step(); // does nothing, does not crash
    QCOMPARE(s.shownTick(), std::size_t(0));
}

void TestGuiSession::stateHistoryOfANode() {
    DocumentSession s;
    s.open(example("latch.yaml"));
    for (int i = 0; i < 5; ++i) s.step();
    std::vector<State> h = s.stateHistory(node(s, "example"), 20);
    QCOMPARE(h.size(), std::size_t(5));
    QString letters;
    for (State st : h) letters += stateLetter(st);
    QCOMPARE(letters, QString("RRSSS"));
    QCOMPARE(s.stateHistory(node(s, "example"), 2).size(), std::size_t(2));
}

QTEST_GUILESS_MAIN(TestGuiSession)
#include "gui_test_util.h"
#include "test_gui_session.moc"
