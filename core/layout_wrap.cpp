#include "layout_wrap.h"

#include <algorithm>
#include <cmath>

namespace tp {
namespace {

// Every part is laid out in a frame of its own (one layoutTree or layoutTidy call, or one wide node's block);
// a frame sits at an offset in its parent frame. Offsets are summed once at the end, so nesting costs
// nothing.
struct Frame {
    int parent = -1;
    double x = 0, y = 0;
};

// A wide node's children, packed: their subtrees' frames sit at offsets in the block's frame; the bus is
// drawn when the block is placed under its node.
struct Block {
    int frame = -1;
    double width = 0, height = 0;
    double laneX = 0;                // the vertical run of the bus, left of the rows
    std::vector<LayoutPoint> kidTop; // each child's top centre, block coordinates
    std::vector<double> busY;        // per child: the bus line above its row
};

struct Part {
    int frame = -1;
    double width = 0, height = 0;
};

class Wrapper {
  public:
    Wrapper(const LayoutInput& in, const WideNodes& wide, int dotLimit)
        : in_(in), wide_(wide), dotLimit_(dotLimit), n_(static_cast<int>(in.nodes.size())) {}

    LayoutResult run() {
        frameOf_.assign(n_, -1);
        edgeFrame_.assign(n_, -1);
        local_.assign(n_, {});
        edgeInto_.assign(n_, {});
        blocks_.resize(n_);
        placeholderHeight_ = 0;
        for (const LayoutInput::Node& node : in_.nodes)
            placeholderHeight_ = std::max(placeholderHeight_, node.height);
        if (placeholderHeight_ <= 0) placeholderHeight_ = 1;

        std::vector<int> roots, preorder;
        forestOrder(roots, preorder);
        // Deepest first: a block is packed before the part that holds its node is laid out.
        for (auto it = preorder.rbegin(); it != preorder.rend(); ++it)
            if (isWide(*it)) packBlock(*it);
        Part top = layOut(roots, true);
        if (!ok_) return failure();
        return result(top);
    }

  private:
    const LayoutInput& in_;
    const WideNodes& wide_;
    const int dotLimit_;
    const int n_;
    double placeholderHeight_ = 1;
    bool ok_ = true;
    std::string error_;
    std::vector<Frame> frames_;
    std::vector<int> frameOf_, edgeFrame_;           // per node: the frame of its centre, of the edge into it
    std::vector<LayoutPoint> local_;                 // per node: its centre in its frame
    std::vector<std::vector<LayoutPoint>> edgeInto_; // per node: the edge from its parent, in edgeFrame_
    std::vector<Block> blocks_;                      // per wide node
    std::vector<std::vector<LayoutPoint>> buses_;    // bus lines, each in busFrame_
    std::vector<int> busFrame_;

    const std::vector<int>& kids(int v) const {
        static const std::vector<int> none;
        return static_cast<size_t>(v) < in_.children.size() ? in_.children[v] : none;
    }
    bool isWide(int v) const {
        return wide_.mode != WideNodes::Mode::Strip &&
               static_cast<int>(kids(v).size()) > std::max(1, wide_.threshold);
    }

    LayoutResult failure() const {
        LayoutResult r;
        r.error = error_;
        return r;
    }

    void forestOrder(std::vector<int>& roots, std::vector<int>& preorder) const {
        std::vector<char> hasParent(n_, 0);
        for (int v = 0; v < n_; ++v)
            for (int c : kids(v)) hasParent[c] = 1;
        for (int v = 0; v < n_; ++v)
            if (!hasParent[v]) roots.push_back(v);
        std::vector<int> stack(roots.rbegin(), roots.rend());
        while (!stack.empty()) {
            const int v = stack.back();
            stack.pop_back();
            preorder.push_back(v);
            for (auto it = kids(v).rbegin(); it != kids(v).rend(); ++it) stack.push_back(*it);
        }
    }

    int newFrame() {
        frames_.push_back({});
        return static_cast<int>(frames_.size()) - 1;
    }

    // Lays out the subtrees under `roots` in a new frame: a wide node's children are replaced by a column of
    // placeholders that reserves its block, which is then placed over them.
    Part layOut(const std::vector<int>& roots, bool top) {
        LayoutInput sub;
        sub.rankSep = in_.rankSep;
        sub.nodeSep = in_.nodeSep;
        std::vector<int> original;               // by local index; -1 for a placeholder
        std::vector<std::pair<int, int>> placed; // (wide node, its first placeholder), local indices
        auto add = [&](int v, double w, double h) {
            sub.nodes.push_back({w, h});
            sub.children.emplace_back();
            original.push_back(v);
            return static_cast<int>(sub.nodes.size()) - 1;
        };
        // Preorder: a node's local index is taken before its children's, so roots keep their order.
        std::vector<std::pair<int, int>> work; // (node, local parent)
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) work.push_back({*it, -1});
        while (!work.empty()) {
            const auto [v, parent] = work.back();
            work.pop_back();
            const int me = add(v, in_.nodes[v].width, in_.nodes[v].height);
            if (parent >= 0) sub.children[parent].push_back(me);
            if (isWide(v)) {
                const Block& b = blocks_[v];
                const int levels = static_cast<int>(
                    std::ceil((b.height + in_.rankSep) / (placeholderHeight_ + in_.rankSep)));
                int above = me;
                for (int k = 0; k < std::max(1, levels); ++k) {
                    const int p = add(-1, b.width, placeholderHeight_);
                    sub.children[above].push_back(p);
                    if (k == 0) placed.push_back({v, p});
                    above = p;
                }
            } else {
                for (auto it = kids(v).rbegin(); it != kids(v).rend(); ++it) work.push_back({*it, me});
            }
        }
        const LayoutResult r = top ? layoutTree(sub, dotLimit_) : layoutTidy(sub);
        Part part;
        if (!r.ok) {
            ok_ = false;
            error_ = r.error;
            return part;
        }
        part.frame = newFrame();
        part.width = r.width;
        part.height = r.height;
        std::size_t edge = 0;
        for (int i = 0; i < static_cast<int>(sub.nodes.size()); ++i) {
            const int v = original[i];
            if (v >= 0) {
                local_[v] = r.centers[i];
                frameOf_[v] = part.frame;
            }
            for (int c : sub.children[i]) {
                const int cv = original[c];
                if (v >= 0 && cv >= 0) {
                    edgeInto_[cv] = r.edges[edge];
                    edgeFrame_[cv] = part.frame;
                }
                ++edge;
            }
        }
        for (const auto& [v, first] : placed)
            placeBlock(v, part.frame, r.centers[first].x, r.centers[first].y - placeholderHeight_ / 2);
        return part;
    }

    // Packs wide node w's children's subtrees: rows of at most `threshold` (balanced, so the last row is not
    // a stub), or one column; left-aligned, so equal children form a grid. A lane at the left carries the
    // bus.
    void packBlock(int w) {
        Block& b = blocks_[w];
        b.frame = newFrame();
        const std::vector<int>& c = kids(w);
        const int k = static_cast<int>(c.size());
        const int rows = wide_.mode == WideNodes::Mode::Column
                             ? k
                             : (k + std::max(1, wide_.threshold) - 1) / std::max(1, wide_.threshold);
        const int perRow = (k + rows - 1) / rows;
        const double lane = 2 * in_.nodeSep;
        b.laneX = lane / 2;
        double y = 0;
        for (int first = 0; first < k && ok_; first += perRow) {
            double x = lane, rowHeight = 0;
            for (int i = first; i < std::min(k, first + perRow); ++i) {
                const Part p = layOut({c[i]}, false);
                if (!ok_) return;
                frames_[p.frame] = {b.frame, x, y};
                const LayoutPoint centre = local_[c[i]];
                b.kidTop.push_back({x + centre.x, y + centre.y - in_.nodes[c[i]].height / 2});
                b.busY.push_back(y - in_.rankSep / 2);
                x += p.width + in_.nodeSep;
                rowHeight = std::max(rowHeight, p.height);
                b.width = std::max(b.width, x - in_.nodeSep);
            }
            y += rowHeight + in_.rankSep;
        }
        b.height = std::max(0.0, y - in_.rankSep);
    }

    // Puts w's block with its top left at (left, top) of `frame` (w's own frame) and draws its bus: the trunk
    // from w down to the first row's line, the lane down the block's left, a line over each row; each child's
    // edge drops from its row's line.
    void placeBlock(int w, int frame, double centreX, double top) {
        Block& b = blocks_[w];
        const double left = centreX - b.width / 2;
        frames_[b.frame] = {frame, left, top};
        const LayoutPoint from{local_[w].x, local_[w].y + in_.nodes[w].height / 2};
        const std::vector<int>& c = kids(w);
        const double laneX = left + b.laneX, firstBus = top + b.busY.front(), lastBus = top + b.busY.back();
        addBus(frame, from, {from.x, firstBus});
        if (lastBus > firstBus) addBus(frame, {laneX, firstBus}, {laneX, lastBus});
        for (std::size_t i = 0; i < c.size(); ++i) {
            const LayoutPoint to{left + b.kidTop[i].x, top + b.kidTop[i].y};
            const double bus = top + b.busY[i];
            // A row's line runs from the lane (the first row's from the trunk too) to its last child.
            if (i + 1 == c.size() || b.busY[i + 1] != b.busY[i]) {
                const double x0 = bus == firstBus ? std::min(laneX, from.x) : laneX;
                addBus(frame, {x0, bus}, {std::max(to.x, bus == firstBus ? from.x : to.x), bus});
            }
            edgeInto_[c[i]] = segment({to.x, bus}, to);
            edgeFrame_[c[i]] = frame;
        }
    }

    // A straight segment as a cubic bezier, its control points at thirds.
    static std::vector<LayoutPoint> segment(LayoutPoint a, LayoutPoint b) {
        const double dx = (b.x - a.x) / 3, dy = (b.y - a.y) / 3;
        return {a, {a.x + dx, a.y + dy}, {a.x + 2 * dx, a.y + 2 * dy}, b};
    }
    void addBus(int frame, LayoutPoint a, LayoutPoint b) {
        buses_.push_back(segment(a, b));
        busFrame_.push_back(frame);
    }

    LayoutResult result(const Part& top) {
        // Each frame's offset from the top: its parent's first (walked up without recursion).
        std::vector<LayoutPoint> at(frames_.size());
        std::vector<char> done(frames_.size(), 0);
        std::vector<int> chain;
        for (int f = 0; f < static_cast<int>(frames_.size()); ++f) {
            for (int g = f; g >= 0 && !done[g]; g = frames_[g].parent) chain.push_back(g);
            for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
                const Frame& fr = frames_[*it];
                const LayoutPoint base = fr.parent >= 0 ? at[fr.parent] : LayoutPoint{};
                at[*it] = {base.x + fr.x, base.y + fr.y};
                done[*it] = 1;
            }
            chain.clear();
        }
        LayoutResult r;
        r.ok = true;
        r.width = top.width;
        r.height = top.height;
        r.centers.resize(n_);
        for (int v = 0; v < n_; ++v) {
            const LayoutPoint o = at[frameOf_[v]];
            r.centers[v] = {local_[v].x + o.x, local_[v].y + o.y};
        }
        auto moved = [&](std::vector<LayoutPoint>&& line, int frame) {
            const LayoutPoint o = at[frame];
            for (LayoutPoint& p : line) p = {p.x + o.x, p.y + o.y};
            return std::move(line);
        };
        for (int v = 0; v < n_; ++v)
            for (int c : kids(v)) r.edges.push_back(moved(std::move(edgeInto_[c]), edgeFrame_[c]));
        for (std::size_t i = 0; i < buses_.size(); ++i)
            r.buses.push_back(moved(std::move(buses_[i]), busFrame_[i]));
        return r;
    }
};

} // namespace

LayoutResult layoutWrapped(const LayoutInput& in, const WideNodes& wide, int dotLimit) {
    bool anyWide = false;
    if (wide.mode != WideNodes::Mode::Strip)
        for (const std::vector<int>& c : in.children)
            anyWide |= static_cast<int>(c.size()) > std::max(1, wide.threshold);
    if (!anyWide) return layoutTree(in, dotLimit);
    if (std::string error = checkLayoutInput(in); !error.empty()) {
        LayoutResult r;
        r.error = std::move(error);
        return r;
    }
    return Wrapper(in, wide, dotLimit).run();
}

} // namespace tp
