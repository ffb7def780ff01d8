#include "inspector_target.h"

#include "tree.h"

namespace tp::ui {

InspectorTarget inspectorTarget(const Tree& t, int node) {
    InspectorTarget out;
    if (node < 0 || node >= static_cast<int>(t.nodes.size())) return out;
    const TreeNode& n = t.nodes[static_cast<std::size_t>(node)];
    if (n.instance < 0) {
        out.declaration = n.name;
        return out;
    }
    for (int i : t.instancesRootedAt(node))
        if (t.instances[static_cast<std::size_t>(i)].parentInstance < 0) {
            out.declaration = t.instances[static_cast<std::size_t>(i)].name;
            return out;
        }
    out.member = n.name;
    int i = n.instance;
    while (t.instances[static_cast<std::size_t>(i)].parentInstance >= 0)
        i = t.instances[static_cast<std::size_t>(i)].parentInstance;
    out.owner = t.instances[static_cast<std::size_t>(i)].name;
    out.ownerTemplate = t.instances[static_cast<std::size_t>(i)].templateName;
    return out;
}

} // namespace tp::ui
