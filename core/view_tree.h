// The tree as shown (SPEC §7): each templated node hidden (one item with edges to its view children) or
// expanded (its members drawn in place), and any node collapsed (nothing below it drawn). The GUI and
// the DOT writer both draw from this.
#pragma once

#include "state.h"
#include "tree.h"

#include <array>
#include <vector>

namespace tp {

struct ViewItem {
    // Broken: a child that could not be made (Tree::broken), drawn where it would be (with showBroken).
    enum class Kind { Node, Instance, Broken };
    Kind kind = Kind::Node;
    int index = -1;  // Tree node index (Node), instance index (Instance) or index into Tree::broken (Broken)
    int node = -1;   // the primary node whose state it shows (the instance's `$name` node; -1: Broken)
    int parent = -1; // parent item
    std::vector<int> children;
    bool collapsed = false;
    int hiddenCount = 0;               // collapsed: nodes below it that are not drawn
    std::array<int, 4> hiddenStates{}; // ... how many in each state (indexed by State)
    bool viewChild = false;            // a view child of an expanded instance (the paper's yellow)
    int frame = -1;                    // innermost expanded instance it belongs to (-1: none)
};

struct ViewOptions {
    std::vector<char> expanded;  // per instance; missing = hidden
    std::vector<char> collapsed; // per tree node; missing = not collapsed
    bool expandAll = false;
    bool showBroken = false; // draw Tree::broken children (the GUI does, DOT export does not)

    // Hidden instances, and the nodes the file marks `hide:` collapsed.
    static ViewOptions initial(const Tree& tree);
    bool isExpanded(int instance) const {
        return expandAll ||
               (instance >= 0 && instance < static_cast<int>(expanded.size()) && expanded[instance]);
    }
    bool isCollapsed(int node) const {
        return node >= 0 && node < static_cast<int>(collapsed.size()) && collapsed[node];
    }
};

struct ViewTree {
    std::vector<ViewItem> items; // items[0] is the root (when the tree has one)
};

// `memory` (optional) gives node states for the collapsed nodes' counts.
ViewTree buildViewTree(const Tree& tree, const ViewOptions& opt, const std::vector<double>* memory = nullptr);

} // namespace tp
