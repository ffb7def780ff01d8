// Cost of the engine: loading (parse, expand, compile) a large templated tree, ticking random trees of
// 1k-100k nodes with the trace recording, and the trace's memory and step back. The trees are generated
// as YAML text so that the real loader is measured; every random number comes from a fixed seed.
// tests/run_benchmarks.sh builds this in Release and prints the table.
#include "build.h"
#include "document_io.h"
#include "executor.h"
#include "trace.h"

#include "bench_text.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

using tp::benchtext::cat;
using tp::benchtext::thousands;

namespace {

constexpr std::uint32_t kSeed = 20240611;

// `count` latches under one parallel root: root -> l<K> (t/latch) -> c<K> (a condition on x).
std::string latchText(int count) {
    std::mt19937 rng(kSeed);
    std::uniform_int_distribution<int> pct(1, 99);
    std::string text = "vars: {x: 0}\nnodes:\n  root:\n    type: parallel\n    children: [";
    for (int k = 0; k < count; ++k) {
        if (k > 0) text += ", ";
        text += cat("l", std::to_string(k));
    }
    text += "]\n";
    for (int k = 0; k < count; ++k) {
        const std::string K = std::to_string(k);
        text += cat("  l", K, ": {type: t/latch, child: c", K, "}\n");
        text += cat("  c", K, ": {type: condition, S: \"x > 0.", std::to_string(pct(rng)), "\", F: \"x < -0.",
                    std::to_string(pct(rng)), "\", R: default}\n");
    }
    return text;
}

// A random tree as in ABTM-1's test_speed: control nodes (sequence, selector, skipper, parallel) with 2-4
// children, exactly `leaves` leaves: conditions over x1..x3 (S/F/R rules) and some actions on x4.
struct RandomTree {
    std::string text;
    int nodes = 0;
};

// The shape of TreeWriter's trees: ABTM-1's mix, or the issue 13 trees whose every leaf is a condition
// of 4 comparisons under only parallels (every leaf ticked every tick) or only sequences and selectors.
enum class Shape { Mixed, DenseParallel, SequencesSelectors };

class TreeWriter {
  public:
    explicit TreeWriter(std::uint32_t seed, Shape shape = Shape::Mixed) : rng_(seed), shape_(shape) {}

    RandomTree make(int leaves) {
        out_ = "vars: {x1: 0, x2: 0, x3: 0, x4: 0}\nnodes:\n";
        count_ = 0;
        node(leaves);
        return {out_, count_};
    }

  private:
    std::string threshold() {
        return cat("0.", std::to_string(std::uniform_int_distribution<int>(1, 9)(rng_)));
    }
    std::string var() { return cat("x", std::to_string(std::uniform_int_distribution<int>(1, 3)(rng_))); }

    // Writes a subtree with `leaves` leaves; returns its root's name.
    std::string node(int leaves) {
        const std::string name = cat("n", std::to_string(count_++));
        if (leaves == 1) {
            out_ += cat("  ", name, ": ", leaf(), "\n");
            return name;
        }
        static constexpr std::array<const char*, 4> kControl{"sequence", "selector", "skipper", "parallel"};
        const char* type = shape_ == Shape::DenseParallel ? "parallel"
                           : shape_ == Shape::SequencesSelectors
                               ? kControl[std::uniform_int_distribution<std::size_t>(0, 1)(rng_)]
                               : kControl[std::uniform_int_distribution<std::size_t>(0, 3)(rng_)];
        const int branching = std::uniform_int_distribution<int>(2, std::min(4, leaves))(rng_);
        // Split `leaves` into `branching` positive parts at random cut points.
        std::vector<int> parts(static_cast<std::size_t>(branching), 1);
        for (int rest = leaves - branching; rest > 0; --rest)
            ++parts[std::uniform_int_distribution<std::size_t>(0, parts.size() - 1)(rng_)];
        std::vector<std::string> children;
        for (int p : parts) children.push_back(node(p));
        std::string line = cat("  ", name, ": {type: ", type, ", children: [");
        for (std::size_t i = 0; i < children.size(); ++i) line += cat(i ? ", " : "", children[i]);
        out_ += cat(line, "]}\n");
        return name;
    }

    // The random draws are made one statement at a time: the order of a call's arguments is unspecified.
    std::string leaf() {
        if (shape_ != Shape::Mixed) return fourComparisons();
        const int kind = std::uniform_int_distribution<int>(0, 9)(rng_);
        if (kind < 2) return "{type: action, assign: {x4: x4 + 1}}";
        const std::string a = var(), b = var(), c = var();
        const std::string t = threshold(), u = threshold();
        if (kind < 5)
            return cat("{type: condition, S: \"", a, " > ", t, " & ", b, " < ", u, "\", F: \"", c,
                       " > 0.9\", R: default}");
        if (kind < 7) return cat("{type: condition, S: \"", a, " < ", t, "\", F: default}");
        if (kind < 8) return cat("{type: condition, F: \"", a, " > ", t, " | ", b, " < 0.1\", S: default}");
        return cat("{type: condition, S: \"", a, " + ", b, " > 1\", R: default}");
    }

    std::string fourComparisons() {
        const std::string a = var(), b = var(), c = var(), d = var();
        const std::string t = threshold(), u = threshold(), v = threshold(), w = threshold();
        return cat("{type: condition, S: \"", a, " > ", t, " & ", b, " < ", u, " & ", c, " > ", v, " & ", d,
                   " < ", w, "\", F: default}");
    }

    std::mt19937 rng_;
    Shape shape_;
    std::string out_;
    int count_ = 0;
};

std::unique_ptr<tp::Build> build(const std::string& text, benchmark::State& state) {
    auto b = tp::buildFromText(text, "bench.yaml");
    if (!b->runnable()) state.SkipWithError(cat("not runnable: ", b->diags.formatAll()).c_str());
    return b;
}

// Random input samples for x1..x3, cycled through.
struct Inputs {
    std::array<std::int32_t, 3> slots{};
    std::vector<std::array<double, 3>> samples;

    Inputs(const tp::Program& p, std::uint32_t seed) : samples(4096) {
        for (int i = 0; i < 3; ++i)
            slots[static_cast<std::size_t>(i)] = p.slot(cat("x", std::to_string(i + 1)));
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (auto& s : samples)
            for (double& v : s) v = u(rng);
    }
    void queue(tp::Executor& ex, std::size_t i) const {
        const auto& s = samples[i % samples.size()];
        for (std::size_t k = 0; k < 3; ++k) ex.queueWrite(slots[k], s[k]);
    }
};

// ---- Loading --------------------------------------------------------------------------------------------

void BM_BuildLatches(benchmark::State& state) {
    const int count = static_cast<int>(state.range(0));
    const std::string text = latchText(count);
    std::size_t nodes = 0;
    for (auto _ : state) {
        auto b = tp::buildFromText(text, "latches.yaml");
        if (!b->runnable()) {
            state.SkipWithError(cat("not runnable: ", b->diags.formatAll()).c_str());
            break;
        }
        nodes = b->program.nodes.size();
        benchmark::DoNotOptimize(b);
    }
    state.counters["nodes"] = static_cast<double>(nodes);
    state.counters["builds/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.SetLabel(cat("load+expand+compile, ", thousands(count), " latches (",
                       thousands(static_cast<long long>(nodes)), " nodes, ",
                       thousands(static_cast<long long>(text.size() / 1024)), " KiB)"));
}

// One sequence over `count` conditions, as test_hostile_input's million-node test and
// `tests/gen_big_trees.py flat N` write it (issue 11: 999,999 of them load in under 10 s and 1 GB).
std::string flatText(int count) {
    std::string text = "vars: {x: 0}\nnodes:\n  root: {type: sequence, children: [";
    for (int i = 0; i < count; ++i) text += cat(i ? ", c" : "c", std::to_string(i));
    text += "]}\n";
    for (int i = 0; i < count; ++i) text += cat("  c", std::to_string(i), ": {type: condition, S: x = 0}\n");
    return text;
}

// Builds `text` (load, expand, compile) once an iteration; stops with the diagnostics when it cannot run.
void buildEach(benchmark::State& state, const std::string& text, const char* file) {
    for (auto _ : state) {
        auto b = tp::buildFromText(text, file);
        if (!b->runnable()) {
            state.SkipWithError(cat("not runnable: ", b->diags.formatAll()).c_str());
            break;
        }
        benchmark::DoNotOptimize(b);
    }
    state.counters["builds/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_BuildFlat(benchmark::State& state) {
    const int count = static_cast<int>(state.range(0));
    const std::string text = flatText(count);
    buildEach(state, text, "flat.yaml");
    state.SetLabel(cat("load+expand+compile, one sequence of ", thousands(count), " conditions (",
                       thousands(static_cast<long long>(text.size() / 1024)), " KiB)"));
}

void BM_ParseLatches(benchmark::State& state) {
    const int count = static_cast<int>(state.range(0));
    const std::string text = latchText(count);
    for (auto _ : state) {
        tp::Diagnostics diags;
        auto doc = tp::parseDocument(text, "latches.yaml", diags);
        if (!doc || diags.hasErrors()) {
            state.SkipWithError(cat("parse failed: ", diags.formatAll()).c_str());
            break;
        }
        benchmark::DoNotOptimize(doc);
    }
    state.counters["parses/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.SetLabel(cat("parse only (tp::parseDocument), ", thousands(count), " latches"));
}

void BM_BuildRandom(benchmark::State& state) {
    const RandomTree tree = TreeWriter(kSeed).make(static_cast<int>(state.range(0)));
    buildEach(state, tree.text, "random.yaml");
    state.SetLabel(cat("load+compile, random tree of ", thousands(tree.nodes), " nodes"));
}

// ---- Ticking --------------------------------------------------------------------------------------------

// Ticks with a new random sample of x1..x3 before each tick. A trace that grows past 512 MB is dropped
// (outside the timing) and a fresh executor goes on, so that each measured tick includes the cost of a
// trace growing from empty, as in the debugger, while long runs of large trees stay in memory.
void tickLoop(benchmark::State& state, const tp::Program& program, const Inputs& in, bool recording) {
    constexpr std::size_t kTraceCap = std::size_t(512) << 20;
    std::optional<tp::Executor> ex(std::in_place, program);
    ex->setRecording(recording);
    std::size_t i = 0;
    std::uint64_t ticked = 0, changes = 0, sampledTicks = 0;
    for (auto _ : state) {
        in.queue(*ex, i);
        benchmark::DoNotOptimize(ex->tick());
        if ((++i & 1023) == 0) {
            state.PauseTiming();
            for (std::size_t n = 0; n < program.nodes.size(); ++n)
                ticked += ex->tickedInLastTick(static_cast<int>(n));
            if (recording) changes += ex->trace().changesAt(ex->trace().tickCount()).size();
            ++sampledTicks;
            if (ex->trace().memoryBytes() > kTraceCap) {
                ex.emplace(program);
                ex->setRecording(recording);
            }
            state.ResumeTiming();
        }
    }
    state.counters["ticks/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    if (sampledTicks > 0) {
        state.counters["ticked/tick"] = static_cast<double>(ticked) / static_cast<double>(sampledTicks);
        if (recording)
            state.counters["changes/tick"] = static_cast<double>(changes) / static_cast<double>(sampledTicks);
    }
    if (recording && ex->trace().tickCount() > 0)
        state.counters["trace B/tick"] =
            static_cast<double>(ex->trace().memoryBytes()) / static_cast<double>(ex->trace().tickCount());
}

void tickRandom(benchmark::State& state, bool recording, Shape shape = Shape::Mixed) {
    const int leaves = static_cast<int>(state.range(0));
    const RandomTree tree = TreeWriter(kSeed, shape).make(leaves);
    auto b = build(tree.text, state);
    if (!b->runnable()) return;
    tickLoop(state, b->program, Inputs(b->program, kSeed + 1), recording);
    state.counters["nodes"] = static_cast<double>(tree.nodes);
    const char* kind = shape == Shape::DenseParallel        ? "all parallel, "
                       : shape == Shape::SequencesSelectors ? "sequences/selectors, "
                                                            : "";
    state.SetLabel(cat("tick, random tree of ", thousands(leaves), " leaves (", kind, thousands(tree.nodes),
                       " nodes)", shape == Shape::Mixed ? "" : ", conditions of 4 comparisons",
                       recording ? "" : ", trace off"));
}

void BM_TickRandom(benchmark::State& state) {
    tickRandom(state, true);
}
void BM_TickRandomNoTrace(benchmark::State& state) {
    tickRandom(state, false);
}

// Every leaf ticked every tick: parallels only, each leaf a condition of 4 comparisons (issue 13's dense
// tree), and the same conditions under sequences and selectors (a typical tree, few leaves ticked).
void BM_TickDense(benchmark::State& state) {
    tickRandom(state, true, Shape::DenseParallel);
}
void BM_TickTypical(benchmark::State& state) {
    tickRandom(state, true, Shape::SequencesSelectors);
}

// The latch tree: every tick visits every latch (a parallel root), most of them already latched.
void BM_TickLatches(benchmark::State& state) {
    const int count = static_cast<int>(state.range(0));
    auto b = build(latchText(count), state);
    if (!b->runnable()) return;
    Inputs in(b->program, kSeed + 2);
    in.slots = {b->program.slot("x"), b->program.slot("x"), b->program.slot("x")};
    for (auto& s : in.samples) s[0] = s[1] = s[2] = s[0] * 2.2 - 1.1; // x in [-1.1, 1.1]
    tickLoop(state, b->program, in, true);
    state.SetLabel(cat("tick, ", thousands(count), " latches (",
                       thousands(static_cast<long long>(b->program.nodes.size())), " nodes)"));
}

// ---- Trace ----------------------------------------------------------------------------------------------

constexpr int kTraceLeaves = 667; // about 1,000 nodes
constexpr std::size_t kTraceTicks = 100000;

// 100,000 ticks of a ~1,000-node tree, recorded; the trace's size is the counter.
void BM_TraceMemory(benchmark::State& state) {
    const RandomTree tree = TreeWriter(kSeed).make(kTraceLeaves);
    auto b = build(tree.text, state);
    if (!b->runnable()) return;
    const Inputs in(b->program, kSeed + 3);
    std::size_t bytes = 0;
    for (auto _ : state) {
        tp::Executor ex(b->program);
        for (std::size_t i = 0; i < kTraceTicks; ++i) {
            in.queue(ex, i);
            ex.tick();
        }
        bytes = ex.trace().memoryBytes();
        benchmark::DoNotOptimize(bytes);
    }
    state.counters["trace_bytes"] = static_cast<double>(bytes);
    state.counters["bytes/tick"] = static_cast<double>(bytes) / static_cast<double>(kTraceTicks);
    state.counters["ticks/s"] = benchmark::Counter(static_cast<double>(state.iterations() * kTraceTicks),
                                                   benchmark::Counter::kIsRate);
    state.SetLabel(
        cat(thousands(kTraceTicks), " ticks of a ", thousands(tree.nodes), "-node tree, recorded"));
}

// Step back: the memory after a random past tick of that record.
void BM_TraceMemoryAt(benchmark::State& state) {
    const RandomTree tree = TreeWriter(kSeed).make(kTraceLeaves);
    auto b = build(tree.text, state);
    if (!b->runnable()) return;
    const Inputs in(b->program, kSeed + 3);
    tp::Executor ex(b->program);
    for (std::size_t i = 0; i < kTraceTicks; ++i) {
        in.queue(ex, i);
        ex.tick();
    }
    std::mt19937 rng(kSeed + 4);
    std::uniform_int_distribution<std::size_t> pick(0, kTraceTicks);
    std::vector<std::size_t> ticks(4096);
    for (auto& t : ticks) t = pick(rng);
    std::size_t i = 0;
    for (auto _ : state) {
        std::vector<double> memory = ex.trace().memoryAt(ticks[i++ % ticks.size()]);
        benchmark::DoNotOptimize(memory);
    }
    state.counters["steps/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.SetLabel(cat("step back: Trace::memoryAt(random tick of ", thousands(kTraceTicks), ")"));
}

} // namespace

// Loading allocates a lot (~100 MB peak for the latch file): a warm-up keeps the first run's page faults
// out of the figure.
BENCHMARK(BM_ParseLatches)->Arg(10000)->MinWarmUpTime(0.5)->MinTime(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildLatches)->Arg(10000)->MinWarmUpTime(0.5)->MinTime(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildFlat)->Arg(100000)->MinWarmUpTime(0.5)->MinTime(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildRandom)->Arg(8192)->Arg(65536)->MinWarmUpTime(0.5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TickRandom)->Arg(1024)->Arg(8192)->Arg(65536)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickRandomNoTrace)->Arg(1024)->Arg(8192)->Arg(65536)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickDense)->Arg(1024)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickTypical)->Arg(1024)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TickLatches)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TraceMemory)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TraceMemoryAt)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
