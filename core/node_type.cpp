#include "node_type.h"

#include "tree.h"

namespace tp {

std::optional<NodeType> parseNodeType(std::string_view t) {
    if (t == "sequence") return NodeType::Sequence;
    if (t == "selector" || t == "fallback") return NodeType::Selector;
    if (t == "skipper" || t == "rssequence") return NodeType::Skipper;
    if (t == "parallel") return NodeType::Parallel;
    if (t == "action") return NodeType::Action;
    if (t == "condition") return NodeType::Condition;
    return std::nullopt;
}

std::string_view nodeTypeName(NodeType t) {
    switch (t) {
    case NodeType::Sequence:
        return "sequence";
    case NodeType::Selector:
        return "selector";
    case NodeType::Skipper:
        return "skipper";
    case NodeType::Parallel:
        return "parallel";
    case NodeType::Action:
        return "action";
    case NodeType::Condition:
        break;
    }
    return "condition";
}

std::string_view nodeTypeSymbol(NodeType t) {
    switch (t) {
    case NodeType::Sequence:
        return "->";
    case NodeType::Selector:
        return "?";
    case NodeType::Skipper:
        return "=>";
    case NodeType::Parallel:
        return "=";
    default:
        return "";
    }
}

std::vector<int> Tree::instancesRootedAt(int node) const {
    std::vector<int> out;
    if (node < 0) return out;
    // Walk from the innermost generating instance outwards; those rooted here are nested $name chains.
    for (int i = nodes[node].instance; i >= 0; i = instances[i].parentInstance)
        if (instances[i].rootNode == node) out.insert(out.begin(), i);
    return out;
}

} // namespace tp
