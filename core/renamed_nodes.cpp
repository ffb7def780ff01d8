#include "renamed_nodes.h"

#include <vector>

namespace tp {

namespace {

std::vector<int> tops(const Tree& t) {
    std::vector<int> out;
    if (t.root >= 0) out.push_back(t.root);
    for (std::size_t i = 0; i < t.nodes.size(); ++i)
        if (t.nodes[i].parent < 0 && static_cast<int>(i) != t.root) out.push_back(static_cast<int>(i));
    return out;
}

} // namespace

std::unordered_map<std::string, std::string> renamedNodes(const Tree& before, const Tree& after) {
    std::unordered_map<std::string, std::string> renamed;
    std::vector<std::pair<int, int>> todo;
    const std::vector<int> a = tops(before), b = tops(after);
    for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) todo.emplace_back(a[i], b[i]);
    // A broken file may make a cycle: each node of `before` is paired once.
    std::vector<char> seen(before.nodes.size(), 0);
    while (!todo.empty()) {
        const auto [o, n] = todo.back();
        todo.pop_back();
        if (o < 0 || n < 0 || o >= static_cast<int>(before.nodes.size()) ||
            n >= static_cast<int>(after.nodes.size()) || seen[o])
            continue;
        seen[o] = 1;
        const TreeNode& was = before.nodes[o];
        const TreeNode& now = after.nodes[n];
        if (was.name != now.name && was.type == now.type && after.find(was.name) < 0 &&
            before.find(now.name) < 0)
            renamed.emplace(was.name, now.name);
        for (std::size_t i = 0; i < was.children.size() && i < now.children.size(); ++i)
            todo.emplace_back(was.children[i], now.children[i]);
    }
    return renamed;
}

} // namespace tp
