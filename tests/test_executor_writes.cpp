// How the executor writes memory: a node state is written only when it changes, yet every tick's changes
// come out as when every state was written each tick (same slots, same values, same first-write order), and
// a rewind forgets the first-write marks of the ticks it drops.
#include "engine_test_util.h"

#include <QtTest>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

using tp::Executor;
using tp::Trace;
using tp::test::mustBuild;

namespace {

// Slot positions in a tick's changes, -1 for a slot not among them.
int indexOf(const std::vector<Trace::Change>& changes, std::int32_t slot) {
    const auto it =
        std::find_if(changes.begin(), changes.end(), [&](const auto& c) { return c.first == slot; });
    return it == changes.end() ? -1 : static_cast<int>(it - changes.begin());
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace

class TestExecutorWrites : public QObject {
    Q_OBJECT
  private slots:
    void settledStatesAreNotChanges();
    void stateAssignedByAnActionKeepsItsFirstWritePlace();
    void rewindForgetsTheDroppedTicksFirstWrites();
    void everyTickRebuildsFromTheTrace();
};

// A tree that settles: after the first tick nothing changes, and the states read right.
void TestExecutorWrites::settledStatesAreNotChanges() {
    auto b = mustBuild("vars: {x: 1}\nnodes:\n  root: {type: parallel, children: [a, c]}\n"
                       "  a: {type: condition, S: x > 0, F: default}\n"
                       "  c: {type: condition, S: x < 0, F: default}\n");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    ex.tick();
    QCOMPARE(ex.lastChanges().size(), size_t(3)); // root, a, c: from UNDEFINED
    for (int t = 0; t < 5; ++t) {
        QCOMPARE(ex.tick(), tp::State::Failure);
        QVERIFY(ex.lastChanges().empty());
        QCOMPARE(ex.trace().changesAt(ex.tickCount()).size(), size_t(0));
    }
    QCOMPARE(ex.state(b->tree.find("a")), tp::State::Success);
    QCOMPARE(ex.state(b->tree.find("c")), tp::State::Failure);
}

// `c` succeeds every tick; at tick 3 an action later in the tick sets c's state. c's change is listed
// where its first write of the tick was (its own SUCCESS, before y's change), as when every state was
// written every tick; skipping c's unchanged write would list it after y.
void TestExecutorWrites::stateAssignedByAnActionKeepsItsFirstWritePlace() {
    auto b = mustBuild("vars: {t: 0, y: 0}\nnodes:\n"
                       "  root: {type: parallel, children: [c, count, late]}\n"
                       "  c: {type: condition, S: default}\n"
                       "  count: {type: action, assign: {t: t + 1, y: y + 1}}\n"
                       "  late: {type: sequence, children: [at3, set]}\n"
                       "  at3: {type: condition, S: t = 3, F: default}\n"
                       "  set: {type: action, assign: {__STATE__c: FAILURE}}\n");
    QVERIFY(b->runnable());
    const std::int32_t cSlot = b->program.nodes[static_cast<std::size_t>(b->tree.find("c"))].stateSlot;
    const std::int32_t ySlot = b->program.slot("y");
    QVERIFY(cSlot >= 0 && ySlot >= 0);
    Executor ex(b->program);
    for (int t = 1; t <= 3; ++t) ex.tick();
    const auto& changes = ex.lastChanges();
    QCOMPARE(ex.memory()[cSlot], static_cast<double>(tp::State::Failure));
    QVERIFY(indexOf(changes, cSlot) >= 0);
    QVERIFY(indexOf(changes, cSlot) < indexOf(changes, ySlot));
    QCOMPARE(ex.trace().changesAt(3), changes);
    ex.tick(); // c succeeds again: a change back
    QVERIFY(indexOf(ex.lastChanges(), cSlot) >= 0);
    QCOMPARE(ex.memory()[cSlot], static_cast<double>(tp::State::Success));
}

// x changes in tick 1 only. After going back to tick 0, the new tick 1 writes x again: its change must be
// recorded even though the dropped tick 1 had marked x as written in "tick 1".
void TestExecutorWrites::rewindForgetsTheDroppedTicksFirstWrites() {
    auto b = mustBuild("vars: {x: 0}\nnodes:\n  root: {type: condition, S: x > 0, F: default}\n");
    QVERIFY(b->runnable());
    const std::int32_t x = b->program.slot("x");
    for (std::size_t at : {std::size_t(0), std::size_t(4)}) {
        Executor ex(b->program);
        for (std::size_t t = 0; t < at; ++t) ex.tick();
        ex.queueWrite(x, 5);
        ex.tick();
        ex.tick();
        ex.rewindTo(at);
        ex.queueWrite(x, 7);
        ex.tick();
        QVERIFY2(indexOf(ex.lastChanges(), x) >= 0, qPrintable(QString("rewind to %1").arg(at)));
        QCOMPARE(ex.memory()[x], 7.0);
        QCOMPARE(ex.trace().memoryAt(at + 1)[x], 7.0);
        QCOMPARE(ex.trace().changesAt(at + 1), ex.lastChanges());
    }
}

// States that change now and then: the memory after every tick is what the trace rebuilds.
void TestExecutorWrites::everyTickRebuildsFromTheTrace() {
    auto b = mustBuild("vars: {x: 0.2, n: 0}\nnodes:\n  root: {type: parallel, children: [clock, s, p]}\n"
                       "  clock: {type: action, assign: {x: 3.9 * x * (1 - x), n: n + 1}}\n"
                       "  s: {type: sequence, children: [a, b]}\n"
                       "  p: {type: selector, children: [b2, a2]}\n"
                       "  a: {type: condition, S: x > 0.3, F: default}\n"
                       "  b: {type: condition, S: x < 0.8 & n > 2, F: x > 0.95, R: default}\n"
                       "  a2: {type: condition, S: x > 0.5, F: default}\n"
                       "  b2: {type: condition, F: x < 0.6 | n < 5, S: default}\n");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    std::vector<std::vector<double>> after{ex.memory()};
    int stateChanges = 0;
    for (int t = 0; t < 1500; ++t) {
        ex.tick();
        after.push_back(ex.memory());
        for (const auto& [slot, v] : ex.lastChanges())
            stateChanges += static_cast<std::size_t>(slot) < b->program.nodes.size();
    }
    // States do change, but not every one every tick.
    QVERIFY2(stateChanges > 300 && stateChanges < 1500 * 6, qPrintable(QString::number(stateChanges)));
    for (std::size_t t = 0; t < after.size(); ++t)
        QVERIFY2(sameBits(ex.trace().memoryAt(t), after[t]), qPrintable(QString("tick %1").arg(t)));
}

QTEST_APPLESS_MAIN(TestExecutorWrites)
#include "test_executor_writes.moc"
