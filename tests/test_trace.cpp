// The trace (core/trace.h): step back rebuilds every tick's memory exactly, the ticked sets read back as
// the executor saw them whether stored as index lists or bitsets, truncation, the value encoding, and
// that sparse ticks cost little however big the tree is.
#include "engine_test_util.h"
#include "trace.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace tp;
using namespace tp::test;

namespace {

// A tree that ticks a few nodes a tick: a counter, a branch ticked every other tick, and a chain of four
// gates on x that stops at the first failing one. The chain ends in `big`, a parallel of `hidden`
// conditions, ticked only when x > 3.
std::string sparseTree(int hidden) {
    std::string y = "vars: {x: 0, n: 0, f: 0, w: 0}\nnodes:\n"
                    "  root: {type: parallel, children: [count, toggle, odd, chain]}\n"
                    "  count: {type: action, assign: {n: n + 1}}\n"
                    "  toggle: {type: action, assign: {f: 1 - f}}\n"
                    "  odd: {type: sequence, children: [isOdd, work]}\n"
                    "  isOdd: {type: condition, S: f = 1, F: default}\n"
                    "  work: {type: action, assign: {w: w + 1}}\n"
                    "  chain: {type: sequence, children: [g0, g1, g2, g3, big]}\n";
    for (int k = 0; k < 4; ++k)
        y +=
            "  g" + std::to_string(k) + ": {type: condition, S: x > " + std::to_string(k) + ", F: default}\n";
    y += "  big: {type: parallel, children: [";
    for (int k = 0; k < hidden; ++k) y += (k ? ", h" : "h") + std::to_string(k);
    y += "]}\n";
    for (int k = 0; k < hidden; ++k)
        y += "  h" + std::to_string(k) + ": {type: condition, S: x > 3.5, F: x < 3.2, R: default}\n";
    return y;
}

// A tree that ticks (nearly) everything every tick: parallels of conditions on x, plus the every-other-tick
// branch so that consecutive ticks differ.
std::string denseTree(int groups, int perGroup) {
    std::string y = "vars: {x: 0, f: 0, w: 0}\nnodes:\n  root: {type: parallel, children: [toggle, odd";
    for (int g = 0; g < groups; ++g) y += ", p" + std::to_string(g);
    y += "]}\n"
         "  toggle: {type: action, assign: {f: 1 - f}}\n"
         "  odd: {type: sequence, children: [isOdd, work]}\n"
         "  isOdd: {type: condition, S: f = 1, F: default}\n"
         "  work: {type: action, assign: {w: w + 1}}\n";
    for (int g = 0; g < groups; ++g) {
        const std::string G = std::to_string(g);
        y += "  p" + G + ": {type: parallel, children: [";
        for (int k = 0; k < perGroup; ++k) y += (k ? ", d" : "d") + G + "_" + std::to_string(k);
        y += "]}\n";
        for (int k = 0; k < perGroup; ++k)
            y += "  d" + G + "_" + std::to_string(k) +
                 ": {type: condition, S: x > 0.5, F: x < 0.2, R: default}\n";
    }
    return y;
}

// A random tree of every control node kind over conditions on x that end in any of the three states, and
// a toggle that others read: each tick stops somewhere else in it.
std::string mixedTree(std::uint32_t seed) {
    std::mt19937 rng(seed);
    const char* const kinds[] = {"sequence", "selector", "skipper", "parallel"};
    std::string nodes;
    int named = 0;
    const auto make = [&](auto&& self, int depth) -> std::string {
        const std::string name = "n" + std::to_string(named++);
        if (depth >= 4 || (depth > 0 && rng() % 3 == 0)) {
            if (rng() % 7 == 0) {
                nodes += "  " + name + ": {type: action, assign: {f: 1 - f}}\n";
            } else {
                const int a = static_cast<int>(rng() % 10), b = static_cast<int>(rng() % 10);
                nodes += "  " + name + ": {type: condition, S: x > 0." + std::to_string(std::max(a, b)) +
                         " & f = " + std::to_string(rng() % 2) + ", F: x < 0." +
                         std::to_string(std::min(a, b)) + ", R: default}\n";
            }
            return name;
        }
        std::string children;
        const int count = 2 + static_cast<int>(rng() % 3);
        for (int k = 0; k < count; ++k) children += (k ? ", " : "") + self(self, depth + 1);
        nodes += "  " + name + ": {type: " + kinds[rng() % 4] + ", children: [" + children + "]}\n";
        return name;
    };
    make(make, 0);
    return "vars: {x: 0, f: 0}\nnodes:\n" + nodes;
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameBits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

// What the executor showed after every tick: memory (index 0 = before tick 1) and ticked flags.
struct Seen {
    std::vector<std::vector<double>> memory;
    std::vector<std::vector<char>> ticked; // [t - 1] = tick t
};

// Ticks `ticks` times; before tick t (1-based) queues x = input(t) unless it is NaN. The ticked flags are
// an executor's that marks every node as it ticks it (storeTickedSets), run beside `ex` on the same inputs
// (from tick 1: input(t) must give what `ex` was given so far), so that a record that reads them off the
// states is checked against what was ticked. `ex` must show the same flags and memory.
template <class Input> void runAndWatch(Executor& ex, Seen& seen, int ticks, Input input) {
    const std::int32_t x = ex.program().slot("x");
    Executor marked(ex.program(), true);
    const auto step = [&](Executor& e, std::size_t t) {
        const double v = input(t);
        if (!std::isnan(v)) e.queueWrite(x, v);
        e.tick();
    };
    for (std::size_t t = 1; t <= ex.tickCount(); ++t) step(marked, t);
    if (seen.memory.empty()) seen.memory.push_back(ex.memory());
    for (int i = 0; i < ticks; ++i) {
        const std::size_t t = ex.tickCount() + 1;
        step(ex, t);
        step(marked, t);
        seen.memory.push_back(ex.memory());
        QVERIFY(std::memcmp(ex.memory().data(), marked.memory().data(),
                            ex.memory().size() * sizeof(double)) == 0);
        std::vector<char> flags(ex.program().nodes.size());
        for (std::size_t n = 0; n < flags.size(); ++n) {
            flags[n] = marked.tickedInLastTick(static_cast<int>(n));
            QCOMPARE(ex.tickedInLastTick(static_cast<int>(n)), flags[n] != 0);
        }
        seen.ticked.push_back(std::move(flags));
    }
}

// Every tick's ticked set, three ways, against the executor's flags.
void compareTicked(const Trace& trace, const Seen& seen) {
    QCOMPARE(trace.tickCount(), seen.ticked.size());
    for (std::size_t t = 1; t <= trace.tickCount(); ++t) {
        const std::vector<char>& want = seen.ticked[t - 1];
        QCOMPARE(trace.tickedAt(t), want);
        std::vector<int> nodes;
        for (std::size_t n = 0; n < want.size(); ++n)
            if (want[n]) nodes.push_back(static_cast<int>(n));
        QCOMPARE(trace.tickedNodesAt(t), nodes);
        for (std::size_t n = 0; n < want.size(); ++n)
            if (trace.wasTicked(t, n) != (want[n] != 0))
                QFAIL(qPrintable(QStringLiteral("wasTicked(%1, %2) is wrong").arg(t).arg(n)));
        QVERIFY(!trace.wasTicked(t, want.size())); // past the last node
    }
    const std::size_t nodes = trace.nodeCount();
    QCOMPARE(trace.tickedAt(0), std::vector<char>(nodes, 0));
    QVERIFY(trace.tickedNodesAt(0).empty());
    QVERIFY(trace.tickedNodesAt(trace.tickCount() + 1).empty());
    QVERIFY(!trace.wasTicked(0, 0));
    QVERIFY(!trace.wasTicked(trace.tickCount() + 1, 0));
}

// x in [0, top) at random, the same for a given (seed, tick).
auto randomX(std::uint32_t seed, double top) {
    return [seed, top](std::size_t tick) {
        std::mt19937 rng(seed + static_cast<std::uint32_t>(tick) * 7919u);
        return std::uniform_real_distribution<double>(0.0, top)(rng);
    };
}

// Trace::record takes the ticked set as a bitset.
std::vector<std::uint64_t> bitsOf(const std::vector<std::uint32_t>& nodes, std::size_t nodeCount) {
    std::vector<std::uint64_t> bits((nodeCount + 63) / 64);
    for (std::uint32_t n : nodes) bits[n / 64] |= std::uint64_t(1) << (n % 64);
    return bits;
}

void record(Trace& trace, const std::vector<Trace::Change>& changes, const std::vector<std::uint32_t>& nodes,
            const std::vector<double>& memory) {
    trace.record(changes, bitsOf(nodes, trace.nodeCount()), memory);
}

// A model of the trace for the direct tests: what was recorded, tick by tick.
struct Model {
    std::vector<std::vector<double>> memory;             // [t] = after tick t
    std::vector<std::vector<Trace::Change>> changes;     // [t - 1]
    std::vector<std::vector<std::uint32_t>> tickedNodes; // [t - 1], sorted
};

} // namespace

class TestTrace : public QObject {
    Q_OBJECT
  private slots:
    void memoryAtEveryTick_data();
    void memoryAtEveryTick();
    void tickedMatchesExecutorSparse();
    void tickedMatchesExecutorDense();
    void rewindThenRecordAgain();
    void tickedReadOffStatesOfEveryKind();
    void tickedStoredWhenCodeWritesAState();
    void nonStateDoublesDecodeExactly();
    void directRecordAgainstModel_data();
    void directRecordAgainstModel();
    void repeatedSetsAreStoredOnce();
    void wideListsSplitFullGroups();
    void memoryGrowsSublinearlyForSparseTicks();
    void longRecordCutAndGrownAgain();
};

void TestTrace::memoryAtEveryTick_data() {
    QTest::addColumn<int>("hidden");
    QTest::addColumn<int>("inputEvery"); // x is written every this many ticks
    // Small memory: a checkpoint at every multiple of kCheckpointEvery.
    QTest::newRow("small tree, input every tick") << 20 << 1;
    // Large memory changing little: checkpoints are skipped, step back replays several intervals.
    QTest::newRow("large tree, rare input") << 6000 << 64;
}

void TestTrace::memoryAtEveryTick() {
    QFETCH(int, hidden);
    QFETCH(int, inputEvery);
    auto b = mustBuild(sparseTree(hidden));
    QVERIFY(b->runnable());
    Executor ex(b->program);
    Seen seen;
    const auto x = randomX(11, 4.0);
    const int ticks = 3 * static_cast<int>(Trace::kCheckpointEvery) + 77;
    runAndWatch(ex, seen, ticks, [&](std::size_t t) {
        return t % static_cast<std::size_t>(inputEvery) == 1 || inputEvery == 1
                   ? x(t)
                   : std::numeric_limits<double>::quiet_NaN();
    });
    const Trace& trace = ex.trace();
    QCOMPARE(trace.tickCount(), std::size_t(ticks));
    for (std::size_t t = 0; t <= trace.tickCount(); ++t)
        if (!sameBits(trace.memoryAt(t), seen.memory[t]))
            QFAIL(qPrintable(QStringLiteral("memoryAt(%1) differs").arg(t)));
    QVERIFY(sameBits(trace.memoryAt(trace.tickCount() + 5), seen.memory.back())); // clamped to the end
    // Each tick's changes, applied to the memory before it, give the memory after it.
    for (std::size_t t = 1; t <= trace.tickCount(); ++t) {
        std::vector<double> m = seen.memory[t - 1];
        for (const auto& [slot, v] : trace.changesAt(t)) m[static_cast<std::size_t>(slot)] = v;
        if (!sameBits(m, seen.memory[t])) QFAIL(qPrintable(QStringLiteral("changesAt(%1) differs").arg(t)));
    }
}

void TestTrace::tickedMatchesExecutorSparse() {
    auto b = mustBuild(sparseTree(400));
    QVERIFY(b->runnable());
    Executor ex(b->program);
    Seen seen;
    runAndWatch(ex, seen, 1200, randomX(5, 3.6));
    compareTicked(ex.trace(), seen);
    // Both kinds of tick happened: `big` (400 nodes, a bitset) and ticks stopping early (index lists).
    const auto big = static_cast<std::size_t>(b->tree.find("big"));
    const auto bigTicks = std::count_if(seen.ticked.begin(), seen.ticked.end(),
                                        [&](const std::vector<char>& f) { return f[big] != 0; });
    QVERIFY(bigTicks > 10);
    QVERIFY(bigTicks < 1100);
    // The chain stops early (x <= 2: g3 is not reached) in some ticks.
    const auto g3 = static_cast<std::size_t>(b->tree.find("g3"));
    const auto chain = static_cast<std::size_t>(b->tree.find("chain"));
    QVERIFY(std::any_of(seen.ticked.begin(), seen.ticked.end(),
                        [&](const std::vector<char>& f) { return f[chain] && !f[g3]; }));
}

void TestTrace::tickedMatchesExecutorDense() {
    auto b = mustBuild(denseTree(8, 40));
    QVERIFY(b->runnable());
    Executor ex(b->program);
    Seen seen;
    runAndWatch(ex, seen, 700, randomX(6, 1.0));
    compareTicked(ex.trace(), seen);
    const auto work = static_cast<std::size_t>(b->tree.find("work"));
    QVERIFY(seen.ticked[0][work] != seen.ticked[1][work]); // consecutive ticks differ
    QVERIFY(std::count(seen.ticked[5].begin(), seen.ticked[5].end(), 1) >= 320);
}

// A record of the numeric memory keeps no ticked sets: they are read off the node states after each tick,
// and must be the executor's own in every tick, over trees of every control node kind.
void TestTrace::tickedReadOffStatesOfEveryKind() {
    std::size_t ranOn = 0, stoppedEarly = 0;
    for (std::uint32_t seed = 1; seed <= 24; ++seed) {
        auto b = mustBuild(mixedTree(seed));
        QVERIFY(b->runnable());
        Executor ex(b->program);
        QVERIFY(ex.trace().readsTickedOffStates());
        Seen seen;
        runAndWatch(ex, seen, 300, randomX(seed, 1.0));
        compareTicked(ex.trace(), seen);
        for (const auto& f : seen.ticked) {
            const auto n = static_cast<std::size_t>(std::count(f.begin(), f.end(), 1));
            stoppedEarly += n < f.size();
            ranOn += n > 1;
        }
        // The executor's own flags after stepping back come from the record too.
        ex.rewindTo(123);
        for (std::size_t n = 0; n < b->program.nodes.size(); ++n)
            QCOMPARE(ex.tickedInLastTick(static_cast<int>(n)), seen.ticked[122][n] != 0);
    }
    QVERIFY(stoppedEarly > 1000); // the trees do stop part way
    QVERIFY(ranOn > 1000);
}

// A state slot that an action assigns after its node ran: the state after the tick is not what the node
// returned (c succeeds, then `set` makes it FAILURE), so the sets are stored and still read back exactly.
void TestTrace::tickedStoredWhenCodeWritesAState() {
    auto b = mustBuild("vars: {x: 0}\nnodes:\n"
                       "  root: {type: sequence, children: [c, set]}\n"
                       "  c: {type: condition, S: x > 0.5, F: default}\n"
                       "  set: {type: action, assign: {__STATE__c: FAILURE}}\n");
    QVERIFY(b->runnable());
    Executor ex(b->program);
    QVERIFY(!ex.trace().readsTickedOffStates());
    QVERIFY(!Executor(mustBuild(mixedTree(1))->program, true).trace().readsTickedOffStates());
    Seen seen;
    runAndWatch(ex, seen, 200, randomX(3, 1.0));
    compareTicked(ex.trace(), seen);
    const auto set = static_cast<std::size_t>(b->tree.find("set"));
    QVERIFY(std::any_of(seen.ticked.begin(), seen.ticked.end(), [&](const auto& f) { return f[set] != 0; }));
}

void TestTrace::rewindThenRecordAgain() {
    auto b = mustBuild(sparseTree(300));
    QVERIFY(b->runnable());
    const auto first = randomX(21, 3.8), second = randomX(22, 3.8);
    // Rewind points: inside an interval, on a checkpoint, at the start.
    for (std::size_t at : {std::size_t(700), Trace::kCheckpointEvery, std::size_t(0)}) {
        Executor ex(b->program);
        Seen ignored;
        runAndWatch(ex, ignored, 1300, first);
        ex.rewindTo(at);
        QCOMPARE(ex.tickCount(), at);
        QCOMPARE(ex.trace().tickCount(), at);
        QVERIFY(sameBits(ex.memory(), ignored.memory[at]));
        // tickedInLastTick is restored from the trace.
        for (std::size_t n = 0; n < b->program.nodes.size(); ++n)
            QCOMPARE(ex.tickedInLastTick(static_cast<int>(n)), at > 0 && ignored.ticked[at - 1][n] != 0);
        auto input = [&](std::size_t t) { return t <= at ? first(t) : second(t); };
        Seen after;
        after.memory.assign(ignored.memory.begin(),
                            ignored.memory.begin() + static_cast<std::ptrdiff_t>(at) + 1);
        after.ticked.assign(ignored.ticked.begin(), ignored.ticked.begin() + static_cast<std::ptrdiff_t>(at));
        runAndWatch(ex, after, 900, input);

        // The same as a fresh run of the spliced inputs.
        Executor fresh(b->program);
        Seen want;
        runAndWatch(fresh, want, static_cast<int>(at) + 900, input);
        QCOMPARE(ex.trace().tickCount(), fresh.trace().tickCount());
        for (std::size_t t = 0; t <= ex.trace().tickCount(); ++t) {
            if (!sameBits(ex.trace().memoryAt(t), want.memory[t]))
                QFAIL(qPrintable(QStringLiteral("rewind %1: memoryAt(%2) differs").arg(at).arg(t)));
            if (t > 0 && ex.trace().changesAt(t) != fresh.trace().changesAt(t))
                QFAIL(qPrintable(QStringLiteral("rewind %1: changesAt(%2) differs").arg(at).arg(t)));
        }
        compareTicked(ex.trace(), want);
        compareTicked(ex.trace(), after);
        QVERIFY(ex.trace().memoryBytes() <= fresh.trace().memoryBytes() + 64 * 1024);
    }
}

void TestTrace::nonStateDoublesDecodeExactly() {
    auto b = mustBuild("vars: {v: 0}\nnodes:\n  root: {type: condition, S: v > 0, F: default}\n");
    QVERIFY(b->runnable());
    const std::int32_t v = b->program.slot("v");
    QVERIFY(v >= static_cast<std::int32_t>(b->program.nodes.size())); // not a state slot
    double payloadNaN, negativeNaN;
    const std::uint64_t payloadBits = 0x7ff8000000001234ull, negativeBits = 0xfff8000000000000ull;
    std::memcpy(&payloadNaN, &payloadBits, sizeof payloadNaN);
    std::memcpy(&negativeNaN, &negativeBits, sizeof negativeNaN);
    const double inf = std::numeric_limits<double>::infinity();
    const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                             -0.0,
                             1e300,
                             3.0,
                             0.0,
                             -0.0,
                             -5.0,
                             0.1,
                             inf,
                             -inf,
                             9007199254740992.0,  // 2^53: the largest integer sent as one
                             9007199254740994.0,  // 2^53 + 2: sent raw
                             -9007199254740992.0, // -2^53
                             std::numeric_limits<double>::denorm_min(),
                             -1.0,
                             2.0,
                             1.0,
                             4.0,
                             123456789.0,
                             payloadNaN,
                             negativeNaN,
                             -1e-300,
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::lowest()};
    Executor ex(b->program);
    std::vector<std::vector<double>> seen{ex.memory()};
    for (double value : values) {
        ex.queueWrite(v, value);
        ex.tick();
        seen.push_back(ex.memory());
    }
    for (std::size_t t = 1; t <= std::size(values); ++t) {
        int found = 0;
        for (const auto& [slot, got] : ex.trace().changesAt(t))
            if (slot == v) {
                ++found;
                if (!sameBits(got, values[t - 1]))
                    QFAIL(qPrintable(
                        QStringLiteral("tick %1: %2 read back as %3").arg(t).arg(values[t - 1]).arg(got)));
            }
        QCOMPARE(found, 1);
        QVERIFY(sameBits(ex.trace().memoryAt(t), seen[t]));
        QVERIFY(sameBits(ex.trace().memoryAt(t)[static_cast<std::size_t>(v)], values[t - 1]));
    }
    // Writing the same bits again is no change.
    ex.queueWrite(v, values[std::size(values) - 1]);
    ex.tick();
    for (const auto& [slot, got] : ex.trace().changesAt(ex.tickCount())) QVERIFY(slot != v);
}

void TestTrace::directRecordAgainstModel_data() {
    QTest::addColumn<int>("nodes");
    QTest::newRow("20,000 nodes: lists, sparse bitsets, bitsets") << 20000;
    QTest::newRow("100,000 nodes: grouped lists, bitsets") << 100000;
}

// Trace alone against a model: sets of every size around the cuts between the forms, scattered and in runs
// (as a branch's nodes are), changes crossing the 64 KiB blocks, truncation to any tick.
void TestTrace::directRecordAgainstModel() {
    QFETCH(int, nodes);
    const auto kNodes = static_cast<std::size_t>(nodes);
    constexpr std::size_t kSlots = 300;
    std::mt19937 rng(99);
    std::vector<double> memory(kSlots);
    for (std::size_t s = 0; s < kSlots; ++s) memory[s] = static_cast<double>(s % 4);
    Trace trace;
    trace.begin(memory, kNodes);
    Model model{{memory}, {}, {}};
    std::vector<std::uint32_t> all(kNodes);
    std::iota(all.begin(), all.end(), 0u);
    std::vector<std::uint32_t> slotOrder(kSlots);
    std::iota(slotOrder.begin(), slotOrder.end(), 0u);

    auto recordOne = [&]() {
        // Ticked: scattered sets of a random size (empty, a few, around kNodes / 16 where a list stops
        // being smallest, up to all), runs of neighbouring nodes, or a repeat of the last tick's set.
        std::vector<std::uint32_t> ticked;
        const std::size_t sizes[] = {0,          3,          200,   kNodes / 16 - 8, kNodes / 16 + 1,
                                     kNodes / 8, kNodes / 4, kNodes};
        const int kind = std::uniform_int_distribution<int>(0, 9)(rng);
        if (kind == 9 && !model.tickedNodes.empty()) {
            ticked = model.tickedNodes.back();
        } else if (kind == 8) {
            std::vector<char> in(kNodes, 0);
            for (int r = std::uniform_int_distribution<int>(1, 40)(rng); r > 0; --r) {
                const std::size_t at = std::uniform_int_distribution<std::size_t>(0, kNodes - 1)(rng);
                const std::size_t len = std::uniform_int_distribution<std::size_t>(1, 60)(rng);
                for (std::size_t n = at; n < std::min(kNodes, at + len); ++n) in[n] = 1;
            }
            for (std::size_t n = 0; n < kNodes; ++n)
                if (in[n]) ticked.push_back(static_cast<std::uint32_t>(n));
        } else {
            std::shuffle(all.begin(), all.end(), rng);
            ticked.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(sizes[kind]));
        }
        // Changes: distinct slots, states, integers and arbitrary doubles.
        std::shuffle(slotOrder.begin(), slotOrder.end(), rng);
        const std::size_t n = std::uniform_int_distribution<std::size_t>(0, 120)(rng);
        std::vector<Trace::Change> changes;
        for (std::size_t i = 0; i < n; ++i) {
            const int vk = std::uniform_int_distribution<int>(0, 3)(rng);
            double value = vk == 0 ? static_cast<double>(std::uniform_int_distribution<int>(0, 3)(rng))
                           : vk == 1
                               ? static_cast<double>(std::uniform_int_distribution<int>(-100000, 100000)(rng))
                               : std::uniform_real_distribution<double>(-1e6, 1e6)(rng);
            changes.emplace_back(static_cast<std::int32_t>(slotOrder[i]), value);
            memory[slotOrder[i]] = value;
        }
        std::vector<std::uint32_t> sorted = ticked;
        std::sort(sorted.begin(), sorted.end());
        record(trace, changes, ticked, memory);
        model.memory.push_back(memory);
        model.changes.push_back(changes);
        model.tickedNodes.push_back(sorted);
    };
    auto check = [&]() {
        QCOMPARE(trace.tickCount(), model.changes.size());
        for (std::size_t t = 0; t <= trace.tickCount(); ++t) {
            if (!sameBits(trace.memoryAt(t), model.memory[t]))
                QFAIL(qPrintable(QStringLiteral("memoryAt(%1) differs").arg(t)));
            if (t == 0) continue;
            if (trace.changesAt(t) != model.changes[t - 1])
                QFAIL(qPrintable(QStringLiteral("changesAt(%1) differs").arg(t)));
            const auto& want = model.tickedNodes[t - 1];
            const std::vector<int> got = trace.tickedNodesAt(t);
            if (!std::equal(got.begin(), got.end(), want.begin(), want.end()))
                QFAIL(qPrintable(QStringLiteral("tickedNodesAt(%1) differs").arg(t)));
            // Members (including the largest index) and random nodes.
            for (std::size_t i = 0; i < want.size(); i += 1 + want.size() / 50)
                QVERIFY(trace.wasTicked(t, want[i]));
            for (int i = 0; i < 50; ++i) {
                const std::uint32_t node = std::uniform_int_distribution<std::uint32_t>(0, kNodes - 1)(rng);
                QCOMPARE(trace.wasTicked(t, node), std::binary_search(want.begin(), want.end(), node));
            }
        }
    };

    for (int i = 0; i < 700; ++i) recordOne();
    check();
    for (std::size_t to :
         {std::size_t(650), std::size_t(512), std::size_t(513), std::size_t(3), std::size_t(0)}) {
        trace.truncate(to);
        model.memory.resize(to + 1);
        model.changes.resize(to);
        model.tickedNodes.resize(to);
        memory = model.memory.back();
        check();
        for (int i = 0; i < 80; ++i) recordOne();
        check();
    }
    trace.truncate(trace.tickCount() + 10); // past the end: nothing to forget
    QCOMPARE(trace.tickCount(), model.changes.size());
}

void TestTrace::repeatedSetsAreStoredOnce() {
    // 2,000 ticks of all 100,000 nodes: 25 MB if each tick kept its 12.5 KB bitset.
    constexpr std::size_t kNodes = 100000;
    Trace trace;
    trace.begin(std::vector<double>(4, 0.0), kNodes);
    std::vector<std::uint32_t> all(kNodes);
    std::iota(all.begin(), all.end(), 0u);
    const std::vector<std::uint64_t> allBits = bitsOf(all, kNodes);
    for (int t = 0; t < 2000; ++t) trace.record({}, allBits, std::vector<double>(4, 0.0));
    QVERIFY2(trace.memoryBytes() < 1024 * 1024, qPrintable(QString::number(trace.memoryBytes())));
    QCOMPARE(trace.tickedNodesAt(1234).size(), kNodes);
    QVERIFY(trace.wasTicked(2000, kNodes - 1));
    // After truncating, a repeat of the last kept set still reads back right.
    trace.truncate(10);
    const std::vector<std::uint32_t> few{70000, 5, 99999};
    record(trace, {}, all, std::vector<double>(4, 0.0));
    record(trace, {}, few, std::vector<double>(4, 0.0));
    record(trace, {}, few, std::vector<double>(4, 0.0));
    QCOMPARE(trace.tickedNodesAt(11).size(), kNodes);
    QCOMPARE(trace.tickedNodesAt(13), (std::vector<int>{5, 70000, 99999}));
    QVERIFY(!trace.wasTicked(13, 6));
    // Truncating to tick 11 (all nodes) forgets tick 13's `few`: recorded again, it must be stored again,
    // not taken for a repeat of the set it was last compared with.
    trace.truncate(11);
    record(trace, {}, few, std::vector<double>(4, 0.0));
    QCOMPARE(trace.tickedNodesAt(12), (std::vector<int>{5, 70000, 99999}));
    QVERIFY(!trace.wasTicked(12, 6));
    record(trace, {}, all, std::vector<double>(4, 0.0));
    QCOMPARE(trace.tickedNodesAt(13).size(), kNodes);
}

void TestTrace::wideListsSplitFullGroups() {
    // Over a million nodes a list can hold all 65,536 indices sharing their high bits: more than a group's
    // 16-bit length can count, so the group is split. These sets are listed (65,550 units, under the
    // 68,750 of a bitset).
    constexpr std::size_t kNodes = 1100000;
    std::vector<std::uint32_t> first{3, 65535};
    for (std::uint32_t n = 65536; n < 131072; ++n) first.push_back(n);
    first.push_back(131072);
    first.push_back(kNodes - 1);
    std::vector<std::uint32_t> second = first;
    second[0] = 4;
    Trace trace;
    trace.begin({0.0}, kNodes);
    record(trace, {}, first, {0.0});
    record(trace, {}, second, {0.0});
    record(trace, {}, {}, {0.0});
    for (std::size_t t : {1, 2}) {
        const std::vector<std::uint32_t>& want = t == 1 ? first : second;
        const std::vector<int> got = trace.tickedNodesAt(t);
        QVERIFY(std::equal(got.begin(), got.end(), want.begin(), want.end()));
        for (std::uint32_t n : {65535u, 65536u, 100000u, 131070u, 131071u, 131072u, 1099999u})
            QVERIFY(trace.wasTicked(t, n));
        for (std::uint32_t n : {0u, 2u, 65534u, 131073u, 1099998u}) QVERIFY(!trace.wasTicked(t, n));
        QCOMPARE(trace.wasTicked(t, 3), t == 1);
        QCOMPARE(trace.wasTicked(t, 4), t == 2);
    }
    QVERIFY(trace.tickedNodesAt(3).empty());
    QVERIFY(!trace.wasTicked(3, 65536));
}

void TestTrace::memoryGrowsSublinearlyForSparseTicks() {
    // The same ticks (x < 3: `big` is never ticked) with 1,000 and 16,000 nodes behind the chain.
    constexpr int kTicks = 20000;
    auto bytesFor = [&](int hidden, std::size_t& nodes) {
        auto b = mustBuild(sparseTree(hidden));
        if (!b->runnable()) return std::size_t(0);
        nodes = b->program.nodes.size();
        Executor ex(b->program);
        const auto x = randomX(31, 3.0);
        for (int i = 0; i < kTicks; ++i) {
            ex.queueWrite(b->program.slot("x"), x(ex.tickCount() + 1));
            ex.tick();
        }
        return ex.trace().memoryBytes();
    };
    std::size_t smallNodes = 0, largeNodes = 0;
    const std::size_t small = bytesFor(1000, smallNodes), large = bytesFor(16000, largeNodes);
    QVERIFY(small > 0 && large > 0);
    const double nodeRatio = static_cast<double>(largeNodes) / static_cast<double>(smallNodes);
    const double byteRatio = static_cast<double>(large) / static_cast<double>(small);
    qInfo("sparse ticks, %d ticks: %zu nodes -> %zu bytes, %zu nodes -> %zu bytes", kTicks, smallNodes, small,
          largeNodes, large);
    // A bitset per tick would make it ~nodeRatio (15.8); checkpoints taken regardless of change ~7.
    QVERIFY2(byteRatio < nodeRatio / 5, qPrintable(QString::number(byteRatio)));
    // Per tick, well under the 2 KB a bitset over the large tree would take.
    QVERIFY2(large / kTicks < 200, qPrintable(QString::number(large / kTicks)));
}

// Past 2 MiB a record's blocks come from 2 MiB chunks (huge pages where the system has them): a record of
// about 9 MB of changes, cut back into its first 2 MiB, grown again, cut inside its chunks and grown again,
// reads back every tick as it was recorded last.
void TestTrace::longRecordCutAndGrownAgain() {
    constexpr std::size_t kSlots = 200, kNodes = 1000;
    // Tick t's changes under `pattern`: mostly non-integer values, nine or more bytes each.
    const auto changesOf = [](std::size_t t, int pattern) {
        std::vector<Trace::Change> out;
        for (std::size_t s = (t + static_cast<std::size_t>(pattern)) % 5; s < kSlots; s += 2)
            out.emplace_back(static_cast<std::int32_t>(s), static_cast<double>(t) * 0.25 + pattern + 0.1 * s);
        return out;
    };
    const auto tickedOf = [](std::size_t t) {
        std::vector<std::uint64_t> bits((kNodes + 63) / 64, 0);
        for (std::size_t n = t % 3; n < kNodes; n += 1 + t % 7) bits[n / 64] |= std::uint64_t(1) << (n % 64);
        return bits;
    };
    Trace trace;
    std::vector<std::vector<double>> memory{std::vector<double>(kSlots, 0.0)}; // after each tick
    std::vector<int> patternAt{0};
    trace.begin(memory[0], kNodes);
    const auto grow = [&](std::size_t to, int pattern) {
        for (std::size_t t = trace.tickCount() + 1; t <= to; ++t) {
            std::vector<double> m = memory.back();
            const auto changes = changesOf(t, pattern);
            for (const auto& [slot, v] : changes) m[static_cast<std::size_t>(slot)] = v;
            trace.record(changes, tickedOf(t), m);
            memory.push_back(std::move(m));
            patternAt.push_back(pattern);
        }
    };
    const auto cut = [&](std::size_t to) {
        trace.truncate(to);
        memory.resize(to + 1);
        patternAt.resize(to + 1);
    };
    const auto check = [&](const char* when) {
        QCOMPARE(trace.tickCount(), memory.size() - 1);
        for (std::size_t t = 1; t < memory.size(); t += 37) {
            if (trace.changesAt(t) != changesOf(t, patternAt[t]))
                QFAIL(qPrintable(QStringLiteral("%1: changesAt(%2) differs").arg(when).arg(t)));
            if (trace.memoryAt(t) != memory[t])
                QFAIL(qPrintable(QStringLiteral("%1: memoryAt(%2) differs").arg(when).arg(t)));
            const std::vector<std::uint64_t> bits = tickedOf(t);
            const std::vector<char> ticked = trace.tickedAt(t);
            for (std::size_t n = 0; n < kNodes; ++n)
                if ((ticked[n] != 0) != (((bits[n / 64] >> (n % 64)) & 1) != 0))
                    QFAIL(qPrintable(QStringLiteral("%1: tickedAt(%2)[%3] differs").arg(when).arg(t).arg(n)));
        }
    };
    grow(9000, 0);
    QVERIFY2(trace.memoryBytes() > 8 * (std::size_t(1) << 20),
             qPrintable(QString::number(trace.memoryBytes())));
    check("grown");
    cut(1500); // inside the first 2 MiB of changes
    grow(4000, 1);
    check("cut into the first blocks, grown");
    cut(3100); // inside the chunks
    grow(7000, 2);
    check("cut inside the chunks, grown");
    cut(0);
    grow(10, 3);
    check("cut to nothing, grown");
    // Cut back, the record holds only what ten ticks need: no chunk is left behind.
    QVERIFY2(trace.memoryBytes() < std::size_t(1) << 20, qPrintable(QString::number(trace.memoryBytes())));
}

QTEST_APPLESS_MAIN(TestTrace)
#include "test_trace.moc"
