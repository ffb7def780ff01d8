// Cost of a structured edit's text patch (core/text_patch, issue 10) on the GUI benchmarks' trees of 2,000
// and 20,000 nodes: adding a child, renaming a node with its references and deleting a subtree, each as a
// patch of the text, beside writing the whole edited document in the canonical style (what every edit did
// before). The document is read once; each iteration copies it, edits the copy and patches the text.
// tests/run_benchmarks.sh builds this in Release and prints the table.
#include "bench_trees.h"
#include "document_edit.h"
#include "document_io.h"
#include "text_patch.h"

#include <benchmark/benchmark.h>

#include <functional>
#include <string>

namespace {

struct Edited {
    std::string text;
    tp::Document before;
};

Edited readTree(int nodes) {
    Edited e;
    e.text = tp::benchtrees::templatedTree(nodes, false);
    tp::Diagnostics d;
    e.before = *tp::parseDocument(e.text, "/tmp/bench_patch.yaml", d);
    return e;
}

void run(benchmark::State& state, const std::function<bool(tp::Document&)>& edit, bool canonical) {
    const Edited e = readTree(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        tp::Document after = e.before;
        if (!edit(after)) {
            state.SkipWithError("the edit was refused");
            return;
        }
        if (canonical) {
            benchmark::DoNotOptimize(tp::saveDocument(after));
        } else {
            const std::optional<std::string> p = tp::patchDocument(e.text, e.before, after);
            if (!p) {
                state.SkipWithError("no patch");
                return;
            }
            benchmark::DoNotOptimize(*p);
        }
    }
}

bool addChild(tp::Document& d) {
    return tp::addNode(d.nodes, tp::newNode("added", "action"), "root");
}
bool rename(tp::Document& d) {
    return tp::renameNode(d, "c50_3", "renamed");
}
bool deleteOne(tp::Document& d) {
    return tp::deleteSubtree(d, "s50");
}

void BM_PatchAddChild(benchmark::State& s) {
    run(s, addChild, false);
}
void BM_PatchRename(benchmark::State& s) {
    run(s, rename, false);
}
void BM_PatchDelete(benchmark::State& s) {
    run(s, deleteOne, false);
}
void BM_CanonicalAddChild(benchmark::State& s) {
    run(s, addChild, true);
}

} // namespace

BENCHMARK(BM_PatchAddChild)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PatchRename)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PatchDelete)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CanonicalAddChild)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
