// Random layout inputs shaped like behavior trees, shared by the layout tests and benchmarks: a random node
// of the frontier gets 1..maxKids children until there are `n` nodes; boxes have varied sizes, as text
// labels give them. The same seed gives the same tree, so runs compare.
#pragma once

#include "layout.h"

#include <random>
#include <vector>

namespace tp::testing {

inline LayoutInput randomLayoutTree(int n, unsigned seed, int maxKids = 4, int minWidth = 40) {
    std::mt19937 rng(seed);
    LayoutInput in;
    in.nodes.resize(n);
    in.children.resize(n);
    for (auto& node : in.nodes) {
        node.width = std::uniform_int_distribution<int>(minWidth, 200)(rng);
        node.height = std::uniform_int_distribution<int>(24, 60)(rng);
    }
    std::vector<int> frontier{0};
    int next = 1;
    while (next < n) {
        const size_t pick = std::uniform_int_distribution<size_t>(0, frontier.size() - 1)(rng);
        const int v = frontier[pick];
        frontier[pick] = frontier.back();
        frontier.pop_back();
        const int k = std::uniform_int_distribution<int>(1, maxKids)(rng);
        for (int i = 0; i < k && next < n; ++i) {
            in.children[v].push_back(next);
            frontier.push_back(next++);
        }
    }
    return in;
}

} // namespace tp::testing
