// Which declaration of the file a selected tree node is, for editing it: a node of the file is itself; the
// `$name` node of a templated node the file declares is that templated node; any other member of a
// templated node is made by its template, so it is not editable here and the templated node is named.
#pragma once

#include <string>

namespace tp {
struct Tree;
}

namespace tp::ui {

struct InspectorTarget {
    std::string declaration;   // the file's node to edit ("" when none)
    std::string member;        // a template member's name (then `declaration` is "")
    std::string owner;         // the templated node of the file that made the member
    std::string ownerTemplate; // and its template
    bool empty() const { return declaration.empty() && member.empty(); }
};

InspectorTarget inspectorTarget(const Tree& tree, int node);

} // namespace tp::ui
