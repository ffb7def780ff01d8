// Graphviz DOT text of the tree as shown (hidden or expanded templated nodes), optionally coloured by the
// node states of one tick and with positions from the layout.
#pragma once

#include "tree.h"
#include "view_tree.h"

#include <string>
#include <vector>

namespace tp {

struct DotOptions {
    const std::vector<double>* memory = nullptr; // node states to colour by (nullptr: no states)
    bool positions = false;                      // run the layout and write `pos` attributes
};

std::string writeDot(const Tree& tree, const ViewTree& view, const DotOptions& opt = {});

// A short label of a leaf: "S: x = 1 | F: x = 2" or "go = 1"; "" for control nodes.
std::string leafSummary(const TreeNode& node);
// Its parts, one a rule, assignment or `expr` ("S: x = 1", "F: x = 2"): the lines the canvas draws. An
// expression with ` | ` in it stays one part.
std::vector<std::string> leafSummaryParts(const TreeNode& node);

} // namespace tp
