// Which nodes a change of the document renamed, so that what the user attached to a node by its name
// (breakpoints, expanded and collapsed nodes, the selection) follows it into the rebuilt tree: a rename
// (F2), its undo, a name typed anew in the text, a reload of a file renamed elsewhere.
#pragma once

#include "tree.h"

#include <string>
#include <unordered_map>

namespace tp {

// Pairs the nodes of `before` and `after` by their place (the same child of the same parent, from the
// root, then the unreachable top nodes in order); a pair of the same type where the old name is gone
// from `after` and the new name is not in `before` is a rename: old name -> new name.
std::unordered_map<std::string, std::string> renamedNodes(const Tree& before, const Tree& after);

} // namespace tp
