// Cost of ABTM-2's JavaScript memory: a tick of 1,000 JavaScript conditions under one parallel, each
// compiled once into a Duktape function (the executor's way), against the same 1,000 condition texts
// evaluated from source on every tick (JsHeap::evaluate: the "eval per tick" baseline), and a tick of a
// numeric tree of 1,000 conditions for comparison. The compiled row's label carries the ratio, measured in
// the same run. The target: compiled under 0.6 ms a tick and at least 20x faster than eval.
// tests/run_benchmarks.sh builds this in Release and prints the table.
#include "build.h"
#include "executor.h"
#include "js_heap.h"
#include "js_prelude.h"

#include "bench_text.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

using tp::benchtext::cat;
using tp::benchtext::thousands;

namespace {

// This thread's CPU time in seconds: what Google Benchmark's CPU column reports, so that the ratio in the
// label does not depend on how loaded the machine is.
double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

std::string fixed(double v, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

constexpr const char* kJsVars =
    "mode: \"'moving'\", pose: \"{x: 10.2, y: 3.5, z: 0}\", limit: 0.5, speed: 1.5";
constexpr const char* kJsGlobals =
    "var mode = 'moving', pose = {x: 10.2, y: 3.5, z: 0}, limit = 0.5, speed = 1.5;\n";

// Condition k's JavaScript expression: a string comparison, a call, property reads, a few variables.
std::string jsCondition(int k) {
    const int target = k % 20, alt = (k * 7) % 11;
    switch (k % 4) {
    case 0:
        return cat("mode === 'moving' && Math.abs(pose.x - ", std::to_string(target), ") < 0.5");
    case 1:
        return cat("mode === 'moving' && Math.abs(pose.y - ", std::to_string(alt), ") < limit");
    case 2:
        return cat("mode !== 'stopped' && speed > ", std::to_string(alt), " * 0.25 && pose.z < 1");
    default:
        return cat("Math.abs(pose.x - ", std::to_string(target), ") + Math.abs(pose.y - 3) < limit * 4");
    }
}

// The numeric memory's counterpart: the same shape in the calculator grammar.
std::string numericCondition(int k) {
    const std::string t = std::to_string(k % 20), a = std::to_string((k * 7) % 11);
    switch (k % 4) {
    case 0:
        return cat("mode = 1 & px - ", t, " < 0.5 & ", t, " - px < 0.5");
    case 1:
        return cat("mode = 1 & py - ", a, " < limit & ", a, " - py < limit");
    case 2:
        return cat("mode ! 2 & speed > ", a, " * 0.25 & pz < 1");
    default:
        return cat("px - ", t, " + py - 3 < limit * 4");
    }
}

std::string parallelTree(int count, const std::string& head, bool js) {
    std::string y = cat(head, "nodes:\n  root:\n    type: parallel\n    children: [");
    for (int k = 0; k < count; ++k) y += cat(k ? ", c" : "c", std::to_string(k));
    y += "]\n";
    for (int k = 0; k < count; ++k) {
        const std::string K = std::to_string(k);
        if (js)
            y += cat("  c", K, ": {type: condition, expr: \"", jsCondition(k),
                     "\", true_state: S, false_state: F}\n");
        else
            y += cat("  c", K, ": {type: condition, S: \"", numericCondition(k), "\", F: default}\n");
    }
    return y;
}

std::string jsTree(int count) {
    return parallelTree(count, cat("memory: javascript\nvars: {", kJsVars, "}\n"), true);
}
std::string numericTree(int count) {
    return parallelTree(count, "vars: {mode: 1, px: 10.2, py: 3.5, pz: 0, limit: 0.5, speed: 1.5}\n", false);
}

// The baseline's heap: the same globals and constants; each condition's text as the executor would test it.
struct EvalBaseline {
    tp::JsHeap heap;
    std::vector<std::string> sources;
    bool ok = true;
    std::string error;

    explicit EvalBaseline(int count) {
        tp::JsError e;
        ok = heap.runScript(tp::jsConstantsPrelude(), "<constants>", e) &&
             heap.runScript(kJsGlobals, "<vars>", e);
        if (!ok) error = e.message;
        for (int k = 0; k < count; ++k) sources.push_back(cat("(", jsCondition(k), "\n) != false"));
    }
    // One "tick": every condition compiled and run from its source. Returns how many were true.
    int tick() {
        int trues = 0;
        tp::JsError e;
        for (const std::string& s : sources) {
            std::optional<std::string> v = heap.evaluate(s, e);
            if (!v) {
                ok = false;
                error = e.message;
                return -1;
            }
            trues += *v == "true";
        }
        return trues;
    }
};

// Seconds per tick of the eval baseline, measured once per process (used by the compiled row's ratio).
double evalSecondsPerTick(int count) {
    static double cached = -1;
    if (cached < 0) {
        EvalBaseline base(count);
        base.tick(); // warm-up
        int rounds = 0;
        const double t0 = cpuSeconds();
        double elapsed = 0;
        while (rounds < 5 || elapsed < 0.5) {
            base.tick();
            ++rounds;
            elapsed = cpuSeconds() - t0;
        }
        cached = base.ok ? elapsed / rounds : 0;
    }
    return cached;
}

std::unique_ptr<tp::Build> build(const std::string& text, benchmark::State& state, tp::MemoryKind kind) {
    auto b = tp::buildFromText(text, "bench_js.yaml");
    if (!b->runnable())
        state.SkipWithError(cat("not runnable: ", b->diags.formatAll()).c_str());
    else if (b->memory.kind != kind)
        state.SkipWithError(cat("wrong memory: ", tp::describeMemory(b->memory)).c_str());
    return b;
}

// (a) Executor::tick over compiled functions, the trace recording.
void BM_JsTickCompiled(benchmark::State& state) {
    const int count = static_cast<int>(state.range(0));
    auto b = build(jsTree(count), state, tp::MemoryKind::JavaScript);
    if (!b->runnable() || b->memory.kind != tp::MemoryKind::JavaScript) return;
    tp::Executor ex(b->program);
    ex.tick();
    if (!ex.errors().empty()) {
        state.SkipWithError(cat("condition threw: ", ex.errors()[0].message).c_str());
        return;
    }
    std::size_t ticks = 0;
    const double t0 = cpuSeconds();
    for (auto _ : state) {
        benchmark::DoNotOptimize(ex.tick());
        if (++ticks == 100000) {
            state.PauseTiming();
            ex.reset(); // keeps the trace from growing without bound
            state.ResumeTiming();
            ticks = 0;
        }
    }
    const double compiled = (cpuSeconds() - t0) / static_cast<double>(state.iterations());
    const double eval = evalSecondsPerTick(count);
    state.counters["ticks/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["eval/compiled"] = compiled > 0 ? eval / compiled : 0;
    state.SetLabel(cat(
        "tick, ", thousands(count), " JS conditions under a parallel, compiled: ", fixed(compiled * 1e3, 3),
        " ms/tick (CPU) vs eval per tick ", fixed(eval * 1e3, 2),
        " ms = ", fixed(compiled > 0 ? eval / compiled : 0, 1), "x faster (target < 0.6 ms, >= 20x)"));
}

// (b) The same condition texts evaluated from source every tick.
void BM_JsTickEval(benchmark::State& state) {
    const int count = static_cast<int>(state.range(0));
    EvalBaseline base(count);
    if (!base.ok) {
        state.SkipWithError(cat("baseline set-up failed: ", base.error).c_str());
        return;
    }
    int trues = 0;
    for (auto _ : state) benchmark::DoNotOptimize(trues = base.tick());
    if (!base.ok) {
        state.SkipWithError(cat("baseline threw: ", base.error).c_str());
        return;
    }
    state.counters["ticks/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["true"] = trues;
    state.SetLabel(
        cat("eval per tick baseline: ", thousands(count), " JS condition texts via JsHeap::evaluate"));
}

// A numeric tree of as many conditions, for comparison.
void BM_NumericTick(benchmark::State& state) {
    const int count = static_cast<int>(state.range(0));
    auto b = build(numericTree(count), state, tp::MemoryKind::Numeric);
    if (!b->runnable() || b->memory.kind != tp::MemoryKind::Numeric) return;
    tp::Executor ex(b->program);
    std::size_t ticks = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(ex.tick());
        if (++ticks == 1000000) {
            state.PauseTiming();
            ex.reset();
            state.ResumeTiming();
            ticks = 0;
        }
    }
    state.counters["ticks/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.SetLabel(cat("tick, ", thousands(count), " numeric conditions under a parallel"));
}

} // namespace

BENCHMARK(BM_JsTickCompiled)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_JsTickEval)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NumericTick)->Arg(1000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
