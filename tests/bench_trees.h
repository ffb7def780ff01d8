// The trees the GUI benchmarks measure on, generated as YAML.
#pragma once

#include <algorithm>
#include <string>

namespace tp::benchtrees {

// About `nodes` primary nodes: a parallel of sequence_star instances over conditions, so it has templated
// nodes to toggle and changes state every tick. Each instance of k children makes 3k + 1 nodes. With
// `clock`, an action first counts the ticks in `t`.
inline std::string templatedTree(int nodes, bool clock) {
    const int perStar = 6;
    const int stars = std::max(1, nodes / (3 * perStar + 1));
    std::string y = "nodes:\n  root:\n    type: parallel\n    children: [";
    if (clock) y += "clock, ";
    for (int s = 0; s < stars; ++s) y += (s ? ", s" : "s") + std::to_string(s);
    y += "]\n";
    for (int s = 0; s < stars; ++s) {
        y += "  s" + std::to_string(s) + ":\n    type: t/sequence_star\n    children: [";
        for (int k = 0; k < perStar; ++k)
            y += (k ? ", c" : "c") + std::to_string(s) + "_" + std::to_string(k);
        y += "]\n";
        for (int k = 0; k < perStar; ++k)
            y += "  c" + std::to_string(s) + "_" + std::to_string(k) + ": {type: condition, S: t > " +
                 std::to_string(k + s % 5) + ", R: default}\n";
    }
    if (clock) y += "  clock: {type: action, assign: {t: t + 1}}\n";
    return y;
}

} // namespace tp::benchtrees
