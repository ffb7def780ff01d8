#include "dot_writer.h"

#include "layout.h"
#include "state.h"

#include <sstream>

namespace tp {
namespace {

std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out + '"';
}

// The Groot colours users know (NOTES.md), and the ABTM viewer's template purple.
const char* stateColor(State s) {
    switch (s) {
    case State::Running:
        return "#dc8c14";
    case State::Success:
        return "#33c833";
    case State::Failure:
        return "#fa3232";
    case State::Undefined:
        break;
    }
    return "#9e9e9e";
}

std::string argsText(const Value& args) {
    std::string out;
    for (const auto& e : args.entries()) {
        std::string v;
        if (e.value.isList()) {
            for (const auto& i : e.value.items()) v += (v.empty() ? "" : ", ") + i.text();
            v = "[" + v + "]";
        } else {
            v = e.value.text();
        }
        out += "\n" + e.key + ": " + v;
    }
    return out;
}

} // namespace

std::vector<std::string> leafSummaryParts(const TreeNode& n) {
    std::vector<std::string> out;
    if (n.type == NodeType::Condition) {
        for (const char* k : {"S", "F", "R"})
            if (const Value* v = n.fields.find(k); v && v->isScalar())
                out.push_back(std::string(k) + ": " + v->text());
        if (const Value* x = n.fields.find("expr"); x && x->isScalar()) out.push_back(x->text());
    } else if (n.type == NodeType::Action) {
        if (const Value* a = n.fields.find("assign"); a && a->isMap())
            for (const auto& e : a->entries()) out.push_back(e.key + " = " + e.value.text());
        if (const Value* x = n.fields.find("expr"); x && x->isScalar()) out.push_back(x->text());
    }
    return out;
}

std::string leafSummary(const TreeNode& n) {
    std::string out;
    for (const std::string& part : leafSummaryParts(n)) out += (out.empty() ? "" : " | ") + part;
    return out;
}

std::string writeDot(const Tree& tree, const ViewTree& view, const DotOptions& opt) {
    std::ostringstream out;
    out << "digraph tree {\n"
        << "  graph [rankdir=TB, ordering=out];\n"
        << "  node [shape=box, style=\"rounded,filled\", fontname=\"Helvetica\", fillcolor=white];\n"
        << "  edge [arrowhead=none, tailport=s, headport=n];\n";
    LayoutResult lay;
    if (opt.positions) {
        LayoutInput in;
        in.nodes.resize(view.items.size());
        in.children.resize(view.items.size());
        for (std::size_t i = 0; i < view.items.size(); ++i) in.children[i] = view.items[i].children;
        lay = layoutTree(in);
    }
    for (std::size_t i = 0; i < view.items.size(); ++i) {
        const ViewItem& it = view.items[i];
        if (it.kind == ViewItem::Kind::Broken) { // a child that could not be made (the GUI's view only)
            const BrokenChild& b = tree.broken[it.index];
            out << "  n" << i << " [label=" << quote(b.name + "\n(error)") << ", tooltip=" << quote(b.problem)
                << ", fillcolor=\"#ffe4e4\", color=\"#fa3232\", style=\"rounded,filled,dashed\"];\n";
            continue;
        }
        const TreeNode& n = tree.nodes[it.node];
        std::string label, fill = "white", extra;
        if (it.kind == ViewItem::Kind::Instance) {
            const TemplateInstance& in = tree.instances[it.index];
            label = "<" + in.templateName + ">\n" + in.name + argsText(in.viewArgs);
            fill = "#e4d7f5"; // ABTM's template purple, lightened so the state border shows
        } else {
            std::string sym(nodeTypeSymbol(n.type));
            label = (sym.empty() ? "" : sym + "\n") + n.name;
            std::string leaf = leafSummary(n);
            if (!leaf.empty()) label += "\n" + leaf;
            if (n.type == NodeType::Action) fill = "#cdeccd";
            if (n.type == NodeType::Condition) fill = "#fde3c0";
            if (it.viewChild) fill = "#fde910";
        }
        if (it.collapsed) label += "\n(+" + std::to_string(it.hiddenCount) + " hidden)";
        out << "  n" << i << " [label=" << quote(label) << ", fillcolor=" << quote(fill);
        if (opt.memory) {
            State s = stateFromValue((*opt.memory)[it.node]);
            out << ", color=" << quote(stateColor(s)) << ", penwidth=3";
        }
        if (opt.positions && lay.ok)
            out << ", pos="
                << quote(std::to_string(lay.centers[i].x) + "," + std::to_string(-lay.centers[i].y) + "!");
        out << "];\n";
    }
    for (std::size_t i = 0; i < view.items.size(); ++i)
        for (int c : view.items[i].children) {
            out << "  n" << i << " -> n" << c;
            if (opt.memory && view.items[c].node >= 0)
                out << " [color=" << quote(stateColor(stateFromValue((*opt.memory)[view.items[c].node])))
                    << "]";
            out << ";\n";
        }
    out << "}\n";
    return out.str();
}

} // namespace tp
