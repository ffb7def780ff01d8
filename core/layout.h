// Top-down layered layout of a tree through Graphviz `dot` (cgraph), children kept in order.
// Graphviz is not thread-safe: every call runs under one process-wide lock.
#pragma once

#include <string>
#include <vector>

namespace tp {

struct LayoutPoint {
    double x = 0, y = 0; // scene units (points), y grows downwards
    bool operator==(const LayoutPoint&) const = default;
};

struct LayoutInput {
    struct Node {
        double width = 120, height = 40; // points (1/72 in)
    };
    std::vector<Node> nodes;
    // For each node, its children in order (indices into `nodes`). Must form a forest.
    std::vector<std::vector<int>> children;
    double rankSep = 40; // vertical gap between levels, points
    double nodeSep = 16; // horizontal gap between siblings, points
};

struct LayoutResult {
    std::vector<LayoutPoint> centers;            // per node, its centre
    std::vector<std::vector<LayoutPoint>> edges; // per (parent, child) edge in input order: bezier points
    // Lines shared by the edges of a wrapped wide node (layoutWrapped): its trunk, lane and row lines, each
    // a straight segment as bezier points. The edges of its children start on them.
    std::vector<std::vector<LayoutPoint>> buses;
    double width = 0, height = 0;                // bounding box
    bool ok = false;
    std::string error;
};

// Graphviz dot. Cost grows fast with size (~0.3 s at 2,000 nodes, > 1 min at 20,000).
LayoutResult layoutWithDot(const LayoutInput& in);
// A linear tidy-tree layout (Reingold-Tilford/Walker) with the same conventions, for large trees.
LayoutResult layoutTidy(const LayoutInput& in);
// dot below `dotLimit` nodes, tidy above it.
LayoutResult layoutTree(const LayoutInput& in, int dotLimit = 2500);
// Why `in` is not a forest both layouts accept (a cycle, a second parent, a bad size), or "".
std::string checkLayoutInput(const LayoutInput& in);

} // namespace tp
