// Cost of laying out behavior-tree-like trees with Graphviz dot and with the tidy tree.
#include "layout.h"

#include <benchmark/benchmark.h>

#include <random>

namespace {

// A random tree shaped like a behavior tree: a random node of the frontier gets 1..4 children, until `n`
// nodes. Boxes have varied sizes, as text labels give them. The seed is fixed so that runs compare.
tp::LayoutInput randomTree(int n) {
    std::mt19937 rng(20240611);
    tp::LayoutInput in;
    in.nodes.resize(n);
    in.children.resize(n);
    for (auto& node : in.nodes) {
        node.width = std::uniform_int_distribution<int>(40, 200)(rng);
        node.height = std::uniform_int_distribution<int>(24, 60)(rng);
    }
    std::vector<int> frontier{0};
    int next = 1;
    while (next < n) {
        const size_t pick = std::uniform_int_distribution<size_t>(0, frontier.size() - 1)(rng);
        const int v = frontier[pick];
        frontier[pick] = frontier.back();
        frontier.pop_back();
        const int k = std::uniform_int_distribution<int>(1, 4)(rng);
        for (int i = 0; i < k && next < n; ++i) {
            in.children[v].push_back(next);
            frontier.push_back(next++);
        }
    }
    return in;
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
