// The six primary node types (SPEC §2).
#pragma once

#include <optional>
#include <string_view>

namespace tp {

enum class NodeType { Sequence, Selector, Skipper, Parallel, Action, Condition };

// Accepts the type names and their aliases (fallback, rssequence).
std::optional<NodeType> parseNodeType(std::string_view text);
std::string_view nodeTypeName(NodeType t);
// `->`, `?`, `=>`, `=`, and "" for leaves.
std::string_view nodeTypeSymbol(NodeType t);
inline bool isControl(NodeType t) {
    return t != NodeType::Action && t != NodeType::Condition;
}

} // namespace tp
