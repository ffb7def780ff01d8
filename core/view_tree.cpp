#include "view_tree.h"

#include <unordered_map>

namespace tp {

ViewOptions ViewOptions::initial(const Tree& tree) {
    ViewOptions o;
    o.expanded.assign(tree.instances.size(), 0);
    o.collapsed.assign(tree.nodes.size(), 0);
    for (std::size_t i = 0; i < tree.nodes.size(); ++i) o.collapsed[i] = tree.nodes[i].hide;
    return o;
}

namespace {

class Builder {
  public:
    Builder(const Tree& t, const ViewOptions& o, const std::vector<double>* m)
        : tree_(t), opt_(o), memory_(m), onPath_(t.nodes.size(), 0) {
        if (opt_.showBroken)
            for (int b = 0; b < static_cast<int>(t.broken.size()); ++b)
                brokenOf_[t.broken[b].parent].push_back(b);
    }

    int visit(int node, int parent) {
        // A broken file (a templated node passing itself as its child, two nodes naming each other) can make
        // a cycle; the loader reports it, and here the node that comes back is drawn once more, as a leaf.
        if (onPath_[node]) return add(ViewItem::Kind::Node, node, node, parent);
        onPath_[node] = 1;
        const int id = visitOnce(node, parent);
        onPath_[node] = 0;
        return id;
    }

    std::vector<ViewItem> take() { return std::move(items_); }

  private:
    int visitOnce(int node, int parent) {
        for (int inst : tree_.instancesRootedAt(node))
            if (!opt_.isExpanded(inst)) return addInstance(inst, node, parent);
        int id = add(ViewItem::Kind::Node, node, node, parent);
        items_[id].viewChild = isViewChildOfExpanded(node);
        items_[id].frame = frameOf(node);
        if (opt_.isCollapsed(node)) {
            collapse(id, node);
            return id;
        }
        const auto broken = brokenOf_.find(node);
        if (broken == brokenOf_.end()) {
            for (int c : tree_.nodes[node].children) link(id, visit(c, id));
            return id;
        }
        // The children that could not be made, each where the file lists it.
        const std::vector<int>& kids = tree_.nodes[node].children;
        std::size_t next = 0;
        for (int b : broken->second) {
            for (; next < kids.size() && static_cast<int>(next) < tree_.broken[b].position; ++next)
                link(id, visit(kids[next], id));
            const int item = add(ViewItem::Kind::Broken, b, -1, id);
            items_[item].frame = items_[id].frame;
            link(id, item);
        }
        for (; next < kids.size(); ++next) link(id, visit(kids[next], id));
        return id;
    }

    int add(ViewItem::Kind k, int index, int node, int parent) {
        ViewItem it;
        it.kind = k;
        it.index = index;
        it.node = node;
        it.parent = parent;
        items_.push_back(std::move(it));
        return static_cast<int>(items_.size() - 1);
    }
    void link(int parent, int child) { items_[parent].children.push_back(child); }

    int addInstance(int inst, int node, int parent) {
        int id = add(ViewItem::Kind::Instance, inst, node, parent);
        const TemplateInstance& in = tree_.instances[inst];
        items_[id].frame = in.parentInstance >= 0 ? frameOf(node, in.parentInstance) : -1;
        items_[id].viewChild = isViewChildOfExpanded(node);
        if (opt_.isCollapsed(node)) {
            collapse(id, node);
            return id;
        }
        for (int c : in.viewChildren) link(id, visit(c, id));
        return id;
    }

    // Counts what a collapsed item hides: every node below `node` in the running tree.
    void collapse(int id, int node) {
        ViewItem& it = items_[id];
        it.collapsed = true;
        std::vector<int> stack(tree_.nodes[node].children.begin(), tree_.nodes[node].children.end());
        std::vector<char> seen(tree_.nodes.size(), 0);
        while (!stack.empty()) {
            int n = stack.back();
            stack.pop_back();
            if (seen[n]) continue; // a cycle of a broken file
            seen[n] = 1;
            ++it.hiddenCount;
            if (memory_) ++it.hiddenStates[static_cast<int>(stateFromValue((*memory_)[n]))];
            for (int c : tree_.nodes[n].children) stack.push_back(c);
        }
    }

    // The innermost instance containing `node` (from `start` outwards) that is expanded.
    int frameOf(int node, int start = -2) const {
        int i = start == -2 ? tree_.nodes[node].instance : start;
        for (; i >= 0; i = tree_.instances[i].parentInstance)
            if (opt_.isExpanded(i)) return i;
        return -1;
    }

    bool isViewChildOfExpanded(int node) const {
        int p = tree_.nodes[node].parent;
        if (p < 0) return false;
        for (int i = tree_.nodes[p].instance; i >= 0; i = tree_.instances[i].parentInstance) {
            if (!opt_.isExpanded(i)) continue;
            for (int vc : tree_.instances[i].viewChildren)
                if (vc == node) return true;
        }
        return false;
    }

    const Tree& tree_;
    const ViewOptions& opt_;
    const std::vector<double>* memory_;
    std::vector<ViewItem> items_;
    std::vector<char> onPath_; // nodes on the path from the root to the one being visited
    std::unordered_map<int, std::vector<int>> brokenOf_; // parent node -> its broken children (Tree::broken)
};

} // namespace

ViewTree buildViewTree(const Tree& tree, const ViewOptions& opt, const std::vector<double>* memory) {
    ViewTree v;
    if (tree.root < 0) return v;
    Builder b(tree, opt, memory);
    b.visit(tree.root, -1);
    v.items = b.take();
    return v;
}

} // namespace tp
