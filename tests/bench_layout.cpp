// Cost of laying out behavior-tree-like trees with Graphviz dot and with the tidy tree.
#include "layout.h"
#include "layout_test_trees.h"

#include <benchmark/benchmark.h>


namespace {

// The seed is fixed so that runs compare.
tp::LayoutInput randomTree(int n) {
    return tp::testing::randomLayoutTree(n, 20240611);
}

template <tp::LayoutResult (*Layout)(const tp::LayoutInput&)> void layoutBench(benchmark::State& state) {
    const tp::LayoutInput in = randomTree(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        tp::LayoutResult r = Layout(in);
        if (!r.ok) state.SkipWithError(r.error.c_str());
        benchmark::DoNotOptimize(r);
    }
    // Linear time shows as the same rate at every size.
    state.counters["nodes/s"] = benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)),
                                                   benchmark::Counter::kIsRate);
}

void BM_Dot(benchmark::State& state) {
    layoutBench<tp::layoutWithDot>(state);
}
void BM_Tidy(benchmark::State& state) {
    layoutBench<tp::layoutTidy>(state);
}

} // namespace

BENCHMARK(BM_Dot)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Tidy)->Arg(500)->Arg(2000)->Arg(20000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
