// Wide nodes: a node with more children than a threshold gets them in wrapped rows (or one column) below it
// instead of one strip thousands of boxes wide. The children's subtrees are packed as rigid blocks, row after
// row, reached by a bus: a trunk down from the parent, a lane at the block's left, a line above each row
// (LayoutResult::buses); each child's edge drops from its row's line to the child, so an edge is as short
// as in a plain layout and a repaint near one row touches only that row's edges. The rest of the tree is
// laid out by layoutTree, which sees each block as a column of placeholder boxes as wide as the block, so
// nothing else is drawn over it.
#pragma once

#include "layout.h"

namespace tp {

struct WideNodes {
    enum class Mode { Strip, Rows, Column };
    Mode mode = Mode::Rows;
    int threshold = 30; // more children than this make a node wide; a row holds at most this many
};

// layoutTree with the wide nodes wrapped. Same conventions and result order; with no wide node (or Strip) it
// is layoutTree itself. The edge to a wrapped child starts on its row's bus line, not at the parent.
LayoutResult layoutWrapped(const LayoutInput& in, const WideNodes& wide, int dotLimit = 2500);

} // namespace tp
