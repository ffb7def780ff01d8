#include "layout.h"

#include <graphviz/gvc.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <mutex>
#include <span>

namespace tp {
namespace {

constexpr double kPointsPerInch = 72.0;

// ---------------------------------------------------------------------------------------------------------------
// Input checking, shared by both algorithms.

// The checked shape of the input: every node has at most one parent and is reachable from a root.
struct Forest {
    std::vector<int> parent; // -1 for a root
    std::vector<int> roots;  // in index order: that is the left-to-right order of the trees
};

// `children` may be shorter than `nodes`: the missing lists are leaves.
const std::vector<int>& childrenOf(const LayoutInput& in, int v) {
    static const std::vector<int> none;
    return static_cast<size_t>(v) < in.children.size() ? in.children[v] : none;
}

bool finiteNonNegative(double d) {
    return std::isfinite(d) && d >= 0;
}

std::string checkSizes(const LayoutInput& in) {
    if (!finiteNonNegative(in.rankSep) || !finiteNonNegative(in.nodeSep))
        return "rankSep and nodeSep must be finite and not negative";
    for (size_t i = 0; i < in.nodes.size(); ++i)
        if (!finiteNonNegative(in.nodes[i].width) || !finiteNonNegative(in.nodes[i].height))
            return "node " + std::to_string(i) + ": width and height must be finite and not negative";
    return {};
}

std::string checkParents(const LayoutInput& in, Forest& f) {
    const int n = static_cast<int>(in.nodes.size());
    f.parent.assign(n, -1);
    for (int i = 0; i < static_cast<int>(in.children.size()); ++i) {
        for (int c : in.children[i]) {
            // The message is built only for a bad child: this loop runs over every edge of large trees.
            const auto where = [&] { return "node " + std::to_string(i) + ": child " + std::to_string(c); };
            if (c < 0 || c >= n) return where() + " is out of range";
            if (c == i) return where() + " is the node itself";
            if (f.parent[c] != -1) return where() + " already has the parent " + std::to_string(f.parent[c]);
            f.parent[c] = i;
        }
    }
    for (int i = 0; i < n; ++i)
        if (f.parent[i] == -1) f.roots.push_back(i);
    return {};
}

// With one parent per node, a node unreachable from every root lies on a cycle (or below one).
std::string checkReachable(const LayoutInput& in, const Forest& f) {
    const int n = static_cast<int>(in.nodes.size());
    std::vector<char> seen(n, 0);
    std::vector<int> stack(f.roots.begin(), f.roots.end());
    while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        seen[v] = 1;
        for (int c : childrenOf(in, v)) stack.push_back(c);
    }
    for (int i = 0; i < n; ++i)
        if (!seen[i]) return "node " + std::to_string(i) + " is on a cycle";
    return {};
}

std::string checkForest(const LayoutInput& in, Forest& f) {
    if (in.children.size() > in.nodes.size())
        return "more child lists (" + std::to_string(in.children.size()) + ") than nodes (" +
               std::to_string(in.nodes.size()) + ")";
    std::string error = checkSizes(in);
    if (error.empty()) error = checkParents(in, f);
    if (error.empty()) error = checkReachable(in, f);
    return error;
}

LayoutResult failure(std::string error) {
    LayoutResult r;
    r.error = std::move(error);
    return r;
}

// A straight segment as a cubic bezier (its control points at thirds), so every edge of either algorithm
// can be drawn the same way: 3k+1 points.
std::vector<LayoutPoint> straightBezier(LayoutPoint a, LayoutPoint b) {
    const double dx = (b.x - a.x) / 3, dy = (b.y - a.y) / 3;
    return {a, {a.x + dx, a.y + dy}, {a.x + 2 * dx, a.y + 2 * dy}, b};
}

// ---------------------------------------------------------------------------------------------------------------
// Graphviz dot.

// Graphviz 2.42 takes `char*` everywhere but does not write through these.
char* gvStr(const char* s) {
    return const_cast<char*>(s);
}

// Numbers for Graphviz attributes. std::to_chars ignores the C locale (Qt sets it from the environment), and
// Graphviz parses the attributes under the "C" locale during gvLayout.
std::string number(double d) {
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, d, std::chars_format::fixed, 4).ptr;
    return std::string(buf, end);
}

std::string inches(double points) {
    return number(points / kPointsPerInch);
}

// The one context of the process and the lock that serialises every cgraph call made here. The context is
// never freed: it lives as long as the process and freeing it during static destruction gains nothing.
struct Graphviz {
    std::mutex mutex;
    GVC_t* gvc = nullptr;
    std::string* messages = nullptr; // where Graphviz's messages go during a layout (guarded by mutex)
};

Graphviz& graphviz() {
    static Graphviz gv;
    return gv;
}

// Graphviz reports through a global C callback; keep its messages for the error instead of printing them.
int collectMessage(char* message) {
    if (std::string* out = graphviz().messages) out->append(message);
    return 0;
}

// Redirects Graphviz's messages into `out` for one scope (the lock must be held).
class MessageCapture {
  public:
    explicit MessageCapture(std::string& out) {
        graphviz().messages = &out;
        previous_ = agseterrf(collectMessage);
    }
    ~MessageCapture() {
        agseterrf(previous_);
        graphviz().messages = nullptr;
    }
    MessageCapture(const MessageCapture&) = delete;
    MessageCapture& operator=(const MessageCapture&) = delete;

  private:
    agusererrf previous_;
};

// Owns a graph: frees the layout (if any) and closes the graph on every path out.
class DotGraph {
  public:
    DotGraph(GVC_t* gvc, Agraph_t* g) : gvc_(gvc), g_(g) {}
    ~DotGraph() {
        if (laidOut_) gvFreeLayout(gvc_, g_);
        agclose(g_);
    }
    DotGraph(const DotGraph&) = delete;
    DotGraph& operator=(const DotGraph&) = delete;

    Agraph_t* get() const { return g_; }
    bool layout() {
        laidOut_ = gvLayout(gvc_, g_, "dot") == 0;
        return laidOut_;
    }

  private:
    GVC_t* gvc_;
    Agraph_t* g_;
    bool laidOut_ = false;
};

void setGraphAttributes(Agraph_t* g, const LayoutInput& in) {
    agattr(g, AGRAPH, gvStr("rankdir"), gvStr("TB"));
    agattr(g, AGRAPH, gvStr("ordering"), gvStr("out")); // children keep their input order
    // Curved splines follow the edge ports and cost little more than straight lines here (see the benchmark).
    agattr(g, AGRAPH, gvStr("splines"), gvStr("spline"));
    agattr(g, AGRAPH, gvStr("nodesep"), gvStr(inches(in.nodeSep).c_str()));
    agattr(g, AGRAPH, gvStr("ranksep"), gvStr(inches(in.rankSep).c_str()));
    agattr(g, AGRAPH, gvStr("rank"), gvStr("")); // declared for the roots' subgraph
}

// Fixed-size, unlabelled boxes: the caller measured the text, Graphviz must not.
std::vector<Agnode_t*> addNodes(Agraph_t* g, const LayoutInput& in) {
    agattr(g, AGNODE, gvStr("shape"), gvStr("box"));
    agattr(g, AGNODE, gvStr("fixedsize"), gvStr("true"));
    agattr(g, AGNODE, gvStr("label"), gvStr(""));
    Agsym_t* width = agattr(g, AGNODE, gvStr("width"), gvStr("0.75"));
    Agsym_t* height = agattr(g, AGNODE, gvStr("height"), gvStr("0.5"));
    std::vector<Agnode_t*> nodes;
    nodes.reserve(in.nodes.size());
    for (size_t i = 0; i < in.nodes.size(); ++i) {
        std::string name(1, 'n');
        name += std::to_string(i);
        Agnode_t* n = agnode(g, gvStr(name.c_str()), 1);
        agxset(n, width, gvStr(inches(in.nodes[i].width).c_str()));
        agxset(n, height, gvStr(inches(in.nodes[i].height).c_str()));
        nodes.push_back(n);
    }
    return nodes;
}

// Edges leave the bottom of the parent and enter the top of the child, without arrowheads, so the bezier ends
// exactly on the boxes (an arrowhead would shorten it).
std::vector<Agedge_t*> addEdges(Agraph_t* g, const LayoutInput& in, const std::vector<Agnode_t*>& nodes) {
    agattr(g, AGEDGE, gvStr("tailport"), gvStr("s"));
    agattr(g, AGEDGE, gvStr("headport"), gvStr("n"));
    agattr(g, AGEDGE, gvStr("dir"), gvStr("none"));
    std::vector<Agedge_t*> edges;
    for (size_t i = 0; i < in.children.size(); ++i)
        for (int c : in.children[i]) edges.push_back(agedge(g, nodes[i], nodes[c], nullptr, 1));
    return edges;
}

// dot ranks every tree on its own and does not order separate trees. Putting the roots on one rank, chained
// left to right by invisible flat edges, keeps the roots on the top rank and in input order. (With weight 0,
// dot ignores a flat edge's direction, so the chain keeps the default weight and pulls the roots together a
// little.) The chain's edges have no ports: dot routes a flat edge with ports between neighbours through an
// auxiliary graph whose layout record Graphviz 2.42 never frees (cloneGraph in dotsplines.c, 104 bytes per
// edge and layout), and ports do not move nodes nor the tree's edges (the same layouts, byte for byte).
void orderRoots(Agraph_t* g, const Forest& f, const std::vector<Agnode_t*>& nodes) {
    if (f.roots.size() < 2) return;
    Agraph_t* top = agsubg(g, gvStr("roots"), 1);
    agxset(top, agattr(g, AGRAPH, gvStr("rank"), nullptr), gvStr("same"));
    Agsym_t* style = agattr(g, AGEDGE, gvStr("style"), gvStr(""));
    Agsym_t* tailport = agattr(g, AGEDGE, gvStr("tailport"), nullptr);
    Agsym_t* headport = agattr(g, AGEDGE, gvStr("headport"), nullptr);
    for (size_t k = 0; k < f.roots.size(); ++k) {
        agsubnode(top, nodes[f.roots[k]], 1);
        if (k == 0) continue;
        Agedge_t* e = agedge(g, nodes[f.roots[k - 1]], nodes[f.roots[k]], nullptr, 1);
        agxset(e, style, gvStr("invis"));
        agxset(e, tailport, gvStr(""));
        agxset(e, headport, gvStr(""));
    }
}

// Graphviz has y up and its bounding box anywhere; the scene has y down and the box at (0,0).
struct SceneTransform {
    boxf bb;
    LayoutPoint operator()(pointf p) const { return {p.x - bb.LL.x, bb.UR.y - p.y}; }
};

// All the beziers of an edge, joined: where one starts at the end of the previous one, the shared point is
// kept once, so the result stays 3k+1 points.
std::vector<LayoutPoint> edgePoints(Agedge_t* e, const SceneTransform& toScene) {
    std::vector<LayoutPoint> points;
    const splines* spl = ED_spl(e);
    if (!spl) return points;
    for (int b = 0; b < spl->size; ++b) {
        const bezier& bz = spl->list[b];
        for (int k = 0; k < bz.size; ++k) {
            const LayoutPoint p = toScene(bz.list[k]);
            const bool joint = k == 0 && !points.empty() && points.back().x == p.x && points.back().y == p.y;
            if (!joint) points.push_back(p);
        }
    }
    return points;
}

LayoutResult readLayout(Agraph_t* g, const LayoutInput& in, const std::vector<Agnode_t*>& nodes,
                        const std::vector<Agedge_t*>& edges) {
    LayoutResult r;
    const SceneTransform toScene{GD_bb(g)};
    r.width = toScene.bb.UR.x - toScene.bb.LL.x;
    r.height = toScene.bb.UR.y - toScene.bb.LL.y;
    r.centers.reserve(nodes.size());
    for (Agnode_t* n : nodes) r.centers.push_back(toScene(ND_coord(n)));
    r.edges.reserve(edges.size());
    size_t k = 0;
    for (size_t i = 0; i < in.children.size(); ++i) {
        for (int c : in.children[i]) {
            std::vector<LayoutPoint> points = edgePoints(edges[k++], toScene);
            // Should dot give no spline, a straight edge still joins the boxes.
            if (points.size() < 4) {
                const LayoutPoint p = r.centers[i], q = r.centers[c];
                points =
                    straightBezier({p.x, p.y + in.nodes[i].height / 2}, {q.x, q.y - in.nodes[c].height / 2});
            }
            r.edges.push_back(std::move(points));
        }
    }
    r.ok = true;
    return r;
}

LayoutResult runDot(GVC_t* gvc, const LayoutInput& in, const Forest& f) {
    DotGraph graph(gvc, agopen(gvStr("tree"), Agdirected, nullptr));
    Agraph_t* g = graph.get();
    setGraphAttributes(g, in);
    const std::vector<Agnode_t*> nodes = addNodes(g, in);
    const std::vector<Agedge_t*> edges = addEdges(g, in, nodes);
    orderRoots(g, f, nodes);
    if (!graph.layout()) return failure("dot layout failed");
    return readLayout(g, in, nodes, edges);
}

// ---------------------------------------------------------------------------------------------------------------
// Tidy tree: Walker's algorithm in the linear-time form of Buchheim, Jünger and Leipert (2002), "Improving
// Walker's algorithm to run in linear time", with variable node widths. The separation of two neighbours on a
// level is half of each width plus nodeSep. The recursive walks of the paper run here as loops over a
// preorder (children before parents when read backwards), because trees may be chains of tens of thousands of
// nodes.
//
// A virtual root (width 0) sits above the forest's roots, so that separate trees are packed by their
// contours like siblings. It is dropped from the result.
//
// The walks run on the nodes renumbered in preorder (the virtual root is 0), with every child list in one
// array: the first walk then reads its arrays backwards in order and the contour walks stay near each other,
// where the input's numbering and its list per node would make most reads of a large tree a cache miss.
// Every value is computed as on the input's numbering, by the same operations in the same order.
// The walks' arrays, kept from one layout to the next on the thread: relaying out a large tree after an edit
// then reuses their memory instead of faulting in ~100 bytes a node again (on this project's VMs, page faults
// of fresh memory cost more than the walks themselves).
struct TidyScratch {
    std::vector<int> node, childStart, childList, position, parent, number, depth, thread, ancestor, counts,
        stack;
    std::vector<double> width, prelim, mod, shift, change, x, sum;
};

class TidyLayout {
  public:
    TidyLayout(const LayoutInput& in, const Forest& f, TidyScratch& s)
        : in_(in), f_(f), n_(static_cast<int>(in.nodes.size())), s_(s) {}

    LayoutResult run() {
        init();
        for (int v = n_; v >= 0; --v) firstWalk(v);
        secondWalk();
        return result();
    }

  private:
    const LayoutInput& in_;
    const Forest& f_;
    const int n_;
    TidyScratch& s_;
    // By preorder position: the input node (n_ for the virtual root), its children's positions; by input
    // node: its position.
    std::vector<int>&node_ = s_.node, &childStart_ = s_.childStart, &childList_ = s_.childList,
    &position_ = s_.position;
    std::vector<int>&parent_ = s_.parent, &number_ = s_.number, &depth_ = s_.depth;
    std::vector<int>&thread_ = s_.thread, &ancestor_ = s_.ancestor;
    std::vector<double>&width_ = s_.width, &prelim_ = s_.prelim, &mod_ = s_.mod, &shift_ = s_.shift,
    &change_ = s_.change, &x_ = s_.x;

    std::span<const int> kids(int v) const {
        return {childList_.data() + childStart_[v], static_cast<size_t>(childStart_[v + 1] - childStart_[v])};
    }
    bool isLeaf(int v) const { return childStart_[v] == childStart_[v + 1]; }
    double width(int v) const { return width_[v]; }
    double distance(int left, int right) const { return (width(left) + width(right)) / 2 + in_.nodeSep; }
    int leftSibling(int v) const { return number_[v] > 0 ? kids(parent_[v])[number_[v] - 1] : -1; }
    int leftmostSibling(int v) const { return kids(parent_[v]).front(); }
    int nextLeft(int v) const { return isLeaf(v) ? thread_[v] : kids(v).front(); }
    int nextRight(int v) const { return isLeaf(v) ? thread_[v] : kids(v).back(); }

    void init() {
        const int total = n_ + 1;
        buildPreorder();
        thread_.assign(total, -1);
        ancestor_.resize(total);
        for (int v = 0; v < total; ++v) ancestor_[v] = v;
        prelim_.assign(total, 0);
        mod_.assign(total, 0);
        shift_.assign(total, 0);
        change_.assign(total, 0);
        x_.assign(total, 0);
    }

    const std::vector<int>& inputKids(int v) const { return v == n_ ? f_.roots : childrenOf(in_, v); }

    // Positions in preorder; a node's children get theirs when it is numbered, so its list is contiguous.
    void buildPreorder() {
        const int total = n_ + 1;
        node_.assign(total, -1);
        position_.assign(total, -1);
        parent_.assign(total, -1);
        number_.assign(total, 0);
        depth_.assign(total, -1);
        width_.assign(total, 0.0);
        childStart_.assign(total + 1, 0);
        std::vector<int>& counts = s_.counts;
        counts.assign(total, 0);
        std::vector<int>& stack = s_.stack;
        stack.assign(1, n_);
        int next = 0;
        while (!stack.empty()) {
            const int v = stack.back();
            stack.pop_back();
            const int p = next++;
            node_[p] = v;
            position_[v] = p;
            width_[p] = v == n_ ? 0.0 : in_.nodes[v].width;
            const std::vector<int>& c = inputKids(v);
            counts[p] = static_cast<int>(c.size());
            for (int i = static_cast<int>(c.size()) - 1; i >= 0; --i) stack.push_back(c[i]);
        }
        for (int p = 0; p < total; ++p) childStart_[p + 1] = childStart_[p] + counts[p];
        childList_.assign(childStart_[total], 0);
        depth_[0] = -1;
        for (int p = 0; p < total; ++p) {
            const std::vector<int>& c = inputKids(node_[p]);
            for (size_t i = 0; i < c.size(); ++i) {
                const int q = position_[c[i]];
                childList_[childStart_[p] + static_cast<int>(i)] = q;
                parent_[q] = p;
                number_[q] = static_cast<int>(i);
                depth_[q] = depth_[p] + 1;
            }
        }
    }

    // The paper's FIRSTWALK for an inner node, its children's subtrees being done. A node's prelim is first
    // its own midpoint; its parent then moves it beside its left sibling (a child's placement needs the left
    // sibling's final prelim, hence done here, in order, just before APPORTION).
    void firstWalk(int v) {
        if (isLeaf(v)) return; // prelim 0, placed by its parent
        const std::span<const int> c = kids(v);
        int defaultAncestor = c.front();
        for (size_t i = 0; i < c.size(); ++i) {
            if (i > 0) placeBeside(c[i - 1], c[i]);
            defaultAncestor = apportion(c[i], defaultAncestor);
        }
        executeShifts(v);
        prelim_[v] = (prelim_[c.front()] + prelim_[c.back()]) / 2;
    }

    void placeBeside(int left, int v) {
        const double midpoint = prelim_[v];
        prelim_[v] = prelim_[left] + distance(left, v);
        if (!isLeaf(v)) mod_[v] = prelim_[v] - midpoint;
    }

    // Walks the right contour of the left siblings' subtrees and the left contour of v's subtree level by
    // level, moves v's subtree right where they come closer than `distance`, and threads the shorter contour
    // on.
    int apportion(int v, int defaultAncestor) {
        const int w = leftSibling(v);
        if (w < 0) return defaultAncestor;
        int vip = v, vop = v, vim = w, vom = leftmostSibling(v);
        double sip = mod_[vip], sop = mod_[vop], sim = mod_[vim], som = mod_[vom];
        while (nextRight(vim) >= 0 && nextLeft(vip) >= 0) {
            vim = nextRight(vim);
            vip = nextLeft(vip);
            vom = nextLeft(vom);
            vop = nextRight(vop);
            ancestor_[vop] = v;
            const double shift = (prelim_[vim] + sim) - (prelim_[vip] + sip) + distance(vim, vip);
            if (shift > 0) {
                moveSubtree(ancestorOf(vim, v, defaultAncestor), v, shift);
                sip += shift;
                sop += shift;
            }
            sim += mod_[vim];
            sip += mod_[vip];
            som += mod_[vom];
            sop += mod_[vop];
        }
        if (nextRight(vim) >= 0 && nextRight(vop) < 0) {
            thread_[vop] = nextRight(vim);
            mod_[vop] += sim - sop;
        }
        if (nextLeft(vip) >= 0 && nextLeft(vom) < 0) {
            thread_[vom] = nextLeft(vip);
            mod_[vom] += sip - som;
            defaultAncestor = v;
        }
        return defaultAncestor;
    }

    int ancestorOf(int vim, int v, int defaultAncestor) const {
        return parent_[ancestor_[vim]] == parent_[v] ? ancestor_[vim] : defaultAncestor;
    }

    // Moves wr's subtree right by `shift` and records, for EXECUTESHIFTS, that the siblings between wl and wr
    // move by equal fractions of it (so the space is spread evenly instead of all ending up on one side).
    void moveSubtree(int wl, int wr, double shift) {
        const double subtrees = number_[wr] - number_[wl];
        change_[wr] -= shift / subtrees;
        shift_[wr] += shift;
        change_[wl] += shift / subtrees;
        prelim_[wr] += shift;
        mod_[wr] += shift;
    }

    void executeShifts(int v) {
        double shift = 0, change = 0;
        const std::span<const int> c = kids(v);
        for (auto it = c.rbegin(); it != c.rend(); ++it) {
            prelim_[*it] += shift;
            mod_[*it] += shift;
            change += change_[*it];
            shift += shift_[*it] + change;
        }
    }

    // x = prelim + the sum of the ancestors' mods, summed from the root down (a parent precedes its
    // children).
    void secondWalk() {
        std::vector<double>& sum = s_.sum;
        sum.assign(static_cast<size_t>(n_) + 1, 0.0);
        for (int v = 0; v <= n_; ++v) {
            x_[v] = prelim_[v] + sum[v];
            for (int c : kids(v)) sum[c] = sum[v] + mod_[v];
        }
    }

    // Levels are stacked with rankSep between the tallest boxes of neighbouring levels; the boxes of one
    // level share a centre line.
    std::vector<double> levelCentres(double& bottom) const {
        std::vector<double> heights;
        for (int v = 0; v < n_; ++v) {
            const int d = depth_[position_[v]];
            if (static_cast<size_t>(d) >= heights.size()) heights.resize(d + 1, 0.0);
            heights[d] = std::max(heights[d], in_.nodes[v].height);
        }
        std::vector<double> centres(heights.size());
        double top = 0;
        for (size_t d = 0; d < heights.size(); ++d) {
            centres[d] = top + heights[d] / 2;
            top += heights[d] + in_.rankSep;
        }
        bottom = heights.empty() ? 0 : top - in_.rankSep;
        return centres;
    }

    LayoutResult result() const {
        LayoutResult r;
        r.ok = true;
        if (n_ == 0) return r;
        const auto x = [&](int v) { return x_[position_[v]]; };
        const auto w = [&](int v) { return in_.nodes[v].width; };
        double left = x(0) - w(0) / 2, right = x(0) + w(0) / 2;
        for (int v = 1; v < n_; ++v) {
            left = std::min(left, x(v) - w(v) / 2);
            right = std::max(right, x(v) + w(v) / 2);
        }
        const std::vector<double> centres = levelCentres(r.height);
        r.width = right - left;
        r.centers.resize(n_);
        for (int v = 0; v < n_; ++v) r.centers[v] = {x(v) - left, centres[depth_[position_[v]]]};
        r.edges.reserve(static_cast<size_t>(n_ - static_cast<int>(f_.roots.size())));
        for (int v = 0; v < n_; ++v) {
            const LayoutPoint p = r.centers[v];
            for (int c : childrenOf(in_, v)) {
                const LayoutPoint q = r.centers[c];
                r.edges.push_back(straightBezier({p.x, p.y + in_.nodes[v].height / 2},
                                                 {q.x, q.y - in_.nodes[c].height / 2}));
            }
        }
        return r;
    }
};

} // namespace

LayoutResult layoutWithDot(const LayoutInput& in) {
    Forest f;
    if (std::string error = checkForest(in, f); !error.empty()) return failure(std::move(error));
    LayoutResult empty;
    empty.ok = true;
    if (in.nodes.empty()) return empty; // nothing for Graphviz to do

    Graphviz& gv = graphviz();
    std::lock_guard lock(gv.mutex);
    if (!gv.gvc) gv.gvc = gvContext();
    if (!gv.gvc) return failure("cannot create a Graphviz context");
    std::string messages;
    LayoutResult r;
    {
        MessageCapture capture(messages);
        r = runDot(gv.gvc, in, f);
    }
    if (!r.ok && !messages.empty()) r.error += ": " + messages;
    return r;
}

LayoutResult layoutTidy(const LayoutInput& in) {
    Forest f;
    if (std::string error = checkForest(in, f); !error.empty()) return failure(std::move(error));
    thread_local TidyScratch scratch;
    return TidyLayout(in, f, scratch).run();
}

std::string checkLayoutInput(const LayoutInput& in) {
    Forest f;
    return checkForest(in, f);
}

LayoutResult layoutTree(const LayoutInput& in, int dotLimit) {
    if (static_cast<long long>(in.nodes.size()) > dotLimit) return layoutTidy(in);
    LayoutResult r = layoutWithDot(in);
    // A valid tree always gets a layout: should Graphviz fail (say, its plugins are not configured on this
    // machine), the tidy layout stands in. An invalid input fails in both, with the same message.
    if (!r.ok) {
        LayoutResult tidy = layoutTidy(in);
        if (tidy.ok) return tidy;
    }
    return r;
}

} // namespace tp
