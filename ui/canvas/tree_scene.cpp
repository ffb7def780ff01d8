#include "tree_scene.h"

#include "bus_item.h"
#include "document_session.h"
#include "dot_writer.h"
#include "edge_item.h"
#include "frame_item.h"
#include "layout.h"
#include <optional>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QGraphicsSceneHelpEvent>
#include <QGraphicsSceneMouseEvent>
#include <QHash>
#include <QToolTip>

#include <algorithm>
#include <string>
#include <unordered_map>
#include <utility>

namespace tp::ui {

namespace {
constexpr int kDotLayoutLimit = 400; // visible items
} // namespace
namespace {

constexpr double kFramePad = 8; // a frame's margin per nesting level
constexpr double kContentMargin = 24;
constexpr double kRankSep = 40, kNodeSep = 18;

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

QString valueText(const Value& v) {
    if (v.isScalar()) return qs(v.text());
    if (v.isList()) {
        QStringList items;
        for (const Value& i : v.items()) items << valueText(i);
        return QLatin1Char('[') + items.join(QStringLiteral(", ")) + QLatin1Char(']');
    }
    if (v.isMap()) {
        QStringList entries;
        for (const auto& e : v.entries()) entries << qs(e.key) + QStringLiteral(": ") + valueText(e.value);
        return QLatin1Char('{') + entries.join(QStringLiteral(", ")) + QLatin1Char('}');
    }
    return QStringLiteral("~");
}

QStringList argumentLines(const Value& args) {
    QStringList out;
    for (const auto& e : args.entries()) out << qs(e.key) + QStringLiteral(": ") + valueText(e.value);
    return out;
}

QString frameLabel(const TemplateInstance& in) {
    return QLatin1Char('<') + qs(in.templateName) + QStringLiteral(">  ") + qs(in.name);
}

} // namespace

// The frame labels of the last rebuilds by instance name: 7,364 labels made at every edit of a 20,000-node
// tree were a tenth of its frame work; a lookup costs a hash of the name.
class FrameLabels {
  public:
    const QString& of(const TemplateInstance& in) {
        auto [it, added] = labels_.try_emplace(in.name);
        if (added || it->second.templateName != in.templateName)
            it->second = {in.templateName, frameLabel(in)};
        return it->second.label;
    }
    // Forgets the labels of instances gone, once they outnumber those drawn.
    void endRebuild(std::size_t drawn) {
        if (labels_.size() > 2 * drawn + 64) labels_.clear();
    }

  private:
    struct Entry {
        std::string templateName;
        QString label;
    };
    std::unordered_map<std::string, Entry> labels_;
};

namespace {

NodeItem::Content contentOf(const Tree& tree, const ViewItem& v, int viewIndex) {
    NodeItem::Content c;
    c.viewIndex = viewIndex;
    c.treeNode = v.node;
    c.viewChild = v.viewChild;
    c.collapsed = v.collapsed;
    c.hiddenCount = v.hiddenCount;
    if (v.kind == ViewItem::Kind::Broken) {
        // A leaf with the reason as its one detail line; the tooltip has it whole.
        const BrokenChild& b = tree.broken[v.index];
        c.broken = true;
        c.type = NodeType::Condition;
        c.name = qs(b.name);
        c.details = {b.problem.rfind("unknown template", 0) == 0    ? QObject::tr("unknown template")
                     : b.problem.rfind("unknown node type", 0) == 0 ? QObject::tr("unknown type")
                     : b.problem.find("is not declared") != std::string::npos
                         ? QObject::tr("not declared")
                         : QObject::tr("not made: see Errors")};
        return c;
    }
    const TreeNode& n = tree.nodes[v.node];
    c.type = n.type;
    if (v.kind == ViewItem::Kind::Instance) {
        const TemplateInstance& in = tree.instances[v.index];
        c.kind = NodeItem::Kind::Instance;
        c.instance = v.index;
        c.name = qs(in.name);
        c.templateName = qs(in.templateName);
        c.details = argumentLines(in.viewArgs);
    } else {
        c.name = qs(n.name);
        const std::vector<std::string> parts = leafSummaryParts(n);
        c.details.reserve(static_cast<qsizetype>(parts.size()));
        if (parts.size() != 1 || !parts[0].empty()) // an empty `expr` alone shows no line
            for (const std::string& part : parts) c.details << qs(part);
        const Value* cls = n.fields.find("class");
        c.placeholder = cls && cls->isScalar() && cls->text() == "placeholder"; // see TemplateTab
    }
    return c;
}

// Keeps on `item` what contentOf reads of view item `v` (besides the view's own flags).
void keepSource(NodeItem& item, const Tree& tree, const ViewItem& v) {
    static const std::string none;
    if (v.kind == ViewItem::Kind::Broken) {
        item.setSource(none, none, Value());
    } else if (v.kind == ViewItem::Kind::Instance) {
        const TemplateInstance& in = tree.instances[v.index];
        item.setSource(in.name, in.templateName, in.viewArgs);
    } else {
        item.setSource(tree.nodes[v.node].name, none, tree.nodes[v.node].fields);
    }
}

// `item` was made from what view item `v` shows now: the same kind, type, name (and template) and equal
// fields (or shown arguments). Fields a build did not touch share their items, so most take one compare.
bool madeFrom(const NodeItem& item, const Tree& tree, const ViewItem& v) {
    if (v.kind == ViewItem::Kind::Broken || item.isBroken()) return false;
    const NodeItem::Source& s = item.source();
    const TreeNode& n = tree.nodes[v.node];
    if (item.nodeType() != n.type) return false;
    const auto same = [](const Value& a, const Value& b) { return a.sharesItemsWith(b) || a == b; };
    if (v.kind == ViewItem::Kind::Instance) {
        const TemplateInstance& in = tree.instances[v.index];
        return item.kind() == NodeItem::Kind::Instance && s.name == in.name &&
               s.templateName == in.templateName && same(s.fields, in.viewArgs);
    }
    return item.kind() == NodeItem::Kind::Node && s.name == n.name && same(s.fields, n.fields);
}

// The content of view item `viewIndex`: copied from an item of the last rebuild made from the same node,
// looked for from `cursor` in drawing order (an edit moves what follows it by a few places), else made.
NodeItem::Content contentNear(const std::vector<NodeItem*>& last, std::size_t& cursor, const Tree& tree,
                              const ViewItem& v, int viewIndex) {
    constexpr std::size_t kLookAhead = 8;
    for (std::size_t k = cursor; k < std::min(last.size(), cursor + kLookAhead); ++k) {
        if (!madeFrom(*last[k], tree, v)) continue;
        cursor = k + 1;
        NodeItem::Content c = last[k]->content();
        c.viewIndex = viewIndex;
        c.treeNode = v.node;
        c.instance = v.kind == ViewItem::Kind::Instance ? v.index : -1;
        c.viewChild = v.viewChild;
        c.collapsed = v.collapsed;
        c.hiddenCount = v.hiddenCount;
        return c;
    }
    return contentOf(tree, v, viewIndex);
}

// The expanded instances drawn, as a forest of frames, and which items each one holds: its members (nested
// instances' included) and its view children, the nodes of the file plugged into it.
struct FramePlan {
    struct Frame {
        int instance = -1;
        int parent = -1; // index into frames
        int height = 1;  // nesting levels at and below it (1: no frame inside)
        QString label;
        double labelWidth = 0;
        std::vector<QRectF> rects;
    };
    std::vector<Frame> frames;
    std::vector<int> byInstance; // instance -> frame index, -1
    std::vector<int> memberOf;   // view item -> innermost frame it is a member of, -1
    std::vector<int> childOf;    // view item -> innermost frame it is a view child of, -1
    int maxHeight = 0;

    FramePlan(const Tree& tree, const ViewOptions& opt, const ViewTree& view, const NodeStyle& style,
              FrameLabels& labels)
        : labels_(labels) {
        byInstance.assign(tree.instances.size(), -1);
        memberOf.assign(view.items.size(), -1);
        childOf.assign(view.items.size(), -1);
        for (std::size_t i = 0; i < view.items.size(); ++i)
            memberOf[i] = frameOf(tree, opt, view.items[i].frame);
        std::vector<int> itemOfNode(tree.nodes.size(), -1);
        for (std::size_t i = 0; i < view.items.size(); ++i)
            if (view.items[i].node >= 0) itemOfNode[view.items[i].node] = static_cast<int>(i);
        for (std::size_t f = 0; f < frames.size(); ++f) {
            frames[f].labelWidth = FrameItem::labelWidth(style, frames[f].label);
            for (int vc : tree.instances[frames[f].instance].viewChildren)
                if (const int i = itemOfNode[vc]; i >= 0 && (childOf[i] < 0 || depth(childOf[i]) < depth(f)))
                    childOf[i] = static_cast<int>(f);
            int h = 1;
            for (int p = frames[f].parent; p >= 0; p = frames[p].parent)
                frames[p].height = std::max(frames[p].height, ++h);
        }
        for (const Frame& f : frames) maxHeight = std::max(maxHeight, f.height);
    }

    double side(int f) const { return kFramePad * frames[f].height; }

    // Every frame holding item `i`, each once.
    template <typename Fn> void forEachFrameOf(int i, Fn fn) const {
        for (int f = memberOf[i]; f >= 0; f = frames[f].parent) fn(f);
        for (int f = childOf[i]; f >= 0 && !holds(memberOf[i], f); f = frames[f].parent) fn(f);
    }

    // The widest margin around item `i`: what the layout must leave free beside it.
    double outerSide(int i) const {
        double s = 0;
        forEachFrameOf(i, [&](int f) { s = std::max(s, side(f)); });
        return s;
    }

  private:
    int frameOf(const Tree& tree, const ViewOptions& opt, int instance) {
        if (instance < 0) return -1;
        if (byInstance[instance] >= 0) return byInstance[instance];
        int parentInstance = tree.instances[instance].parentInstance;
        while (parentInstance >= 0 && !opt.isExpanded(parentInstance))
            parentInstance = tree.instances[parentInstance].parentInstance;
        const int parent = frameOf(tree, opt, parentInstance);
        frames.push_back({instance, parent, 1, labels_.of(tree.instances[instance]), 0, {}});
        byInstance[instance] = static_cast<int>(frames.size() - 1);
        return byInstance[instance];
    }
    int depth(int f) const {
        int d = 0;
        for (; f >= 0; f = frames[f].parent) ++d;
        return d;
    }
    FrameLabels& labels_;
    // Whether the chain from `inner` outwards reaches `f`.
    bool holds(int inner, int f) const {
        for (; inner >= 0; inner = frames[inner].parent)
            if (inner == f) return true;
        return false;
    }
};

bool isRootOf(const Tree& tree, const FramePlan& plan, int frame, int node) {
    return tree.instances[plan.frames[frame].instance].rootNode == node;
}

// The layout's boxes: the items' sizes, widened where frames need room the layout does not know about (the
// margin of the outermost frame around an item, a frame's label above its root).
LayoutInput layoutInputFor(const std::vector<NodeItem*>& items, const ViewTree& view, const Tree& tree,
                           const FramePlan& plan, double labelHeight) {
    const int n = static_cast<int>(items.size());
    LayoutInput in;
    in.nodes.resize(n);
    in.children.resize(n);
    for (int i = 0; i < n; ++i) {
        const QRectF r = items[i]->rect();
        double w = r.width();
        plan.forEachFrameOf(i, [&](int f) {
            if (isRootOf(tree, plan, f, view.items[i].node)) w = std::max(w, plan.frames[f].labelWidth);
        });
        in.nodes[i] = {w + 2 * plan.outerSide(i), r.height()};
        in.children[i] = view.items[i].children;
    }
    in.nodeSep = kNodeSep;
    in.rankSep = kRankSep + plan.maxHeight * (labelHeight + kFramePad);
    return in;
}

// Gives every frame the scene rects of what it holds. A root counts as wide as the labels of the frames
// rooted at it, so that the frames around those enclose the labels too.
void collectFrameRects(FramePlan& plan, const std::vector<NodeItem*>& items, const ViewTree& view,
                       const Tree& tree) {
    for (int i = 0; i < static_cast<int>(items.size()); ++i) {
        QRectF r = items[i]->mapRectToScene(items[i]->rect());
        plan.forEachFrameOf(i, [&](int f) {
            const double lw = plan.frames[f].labelWidth;
            if (isRootOf(tree, plan, f, view.items[i].node) && lw > r.width())
                r = QRectF(r.center().x() - lw / 2, r.top(), lw, r.height());
        });
        plan.forEachFrameOf(i, [&](int f) { plan.frames[f].rects.push_back(r); });
    }
}

} // namespace

// The items of the last rebuild while the next one runs: it keeps the item of a node or instance still drawn
// (found in drawing order, else by name; a few moved nodes may be drawn afresh instead), of every frame
// still drawn (by label) and the edge to every kept child; what is left over is deleted.
struct TreeScene::Reuse {
    // The drawn node items in their drawing order (by view index), null once taken. An edit changes a few
    // nodes of a big tree, so most are drawn again in the same order: each is matched with the item after
    // the last one taken, or one a few further on (nodes removed). A node found nowhere near is new (added
    // or renamed) until there are more such than an edit makes; then the index by kind and name is built
    // and asked (a subtree moved, an instance expanded). Issue 13: hashing 20,000 names at every edit was
    // a tenth of its canvas work.
    std::vector<NodeItem*> nodes;
    qsizetype left = 0;                     // items not taken
    std::vector<EdgeItem*> edges;           // by the child's drawing index, as nodes; null once taken
    QMultiHash<QString, FrameItem*> frames; // by label

    static QString key(NodeItem::Kind kind, const QString& name) {
        return (kind == NodeItem::Kind::Instance ? QLatin1Char('<') : QLatin1Char(' ')) + name;
    }
    // The kept item for `c` (one that looks the same when a name is drawn twice), nullptr when none.
    NodeItem* take(const NodeItem::Content& c) {
        const auto same = [&](const NodeItem* item) {
            return item && item->kind() == c.kind && item->name() == c.name;
        };
        for (std::size_t i = next_; i < std::min(nodes.size(), next_ + kLookAhead); ++i)
            if (same(nodes[i])) return takeAt(i, c);
        if (!indexed_ && ++misses_ <= kNewBeforeIndex) return nullptr;
        if (!indexed_) {
            for (std::size_t i = 0; i < nodes.size(); ++i)
                if (nodes[i]) byName_.insert(key(nodes[i]->kind(), nodes[i]->name()), i);
            indexed_ = true;
        }
        const QString k = key(c.kind, c.name);
        std::size_t found = nodes.size();
        for (auto it = byName_.constFind(k); it != byName_.cend() && it.key() == k; ++it) {
            if (!nodes[it.value()]) continue; // taken in order since
            found = it.value();
            if (nodes[found]->looksLike(c)) break;
        }
        return found < nodes.size() ? takeAt(found, c) : nullptr;
    }
    // The kept edge into the child drawn at `child` now, if that child's item was kept.
    EdgeItem* takeEdge(NodeItem* from, int child) {
        const std::size_t was = child < static_cast<int>(wasAt_.size()) ? wasAt_[child] : kNone;
        if (was >= edges.size() || !edges[was]) return nullptr;
        EdgeItem* e = std::exchange(edges[was], nullptr);
        e->setFrom(from);
        return e;
    }
    FrameItem* takeFrame(const QString& label) {
        const auto it = frames.find(label);
        if (it == frames.end()) return nullptr;
        FrameItem* f = it.value();
        frames.erase(it);
        return f;
    }
    // Deletes what was not kept (the edges first: they point at nodes). They are few (see rebuildItems):
    // no need to deliver the scene's queued calls first as clearItems does, which would repaint here.
    void destroy() {
        for (EdgeItem* e : edges) delete e;
        qDeleteAll(frames);
        for (NodeItem* item : nodes) delete item;
        forget();
    }
    void forget() {
        edges.clear();
        frames.clear();
        nodes.clear();
        byName_.clear();
        wasAt_.clear();
        left = 0;
        next_ = 0;
        misses_ = 0;
        indexed_ = false;
    }

  private:
    static constexpr std::size_t kNone = ~std::size_t(0);
    static constexpr std::size_t kLookAhead = 8; // items tried in order
    static constexpr int kNewBeforeIndex = 8;    // nodes taken for new before the index is built
    NodeItem* takeAt(std::size_t i, const NodeItem::Content& c) {
        NodeItem* item = nodes[i];
        nodes[i] = nullptr;
        --left;
        next_ = i + 1;
        if (c.viewIndex >= 0) {
            if (static_cast<std::size_t>(c.viewIndex) >= wasAt_.size()) wasAt_.resize(c.viewIndex + 1, kNone);
            wasAt_[c.viewIndex] = i;
        }
        item->setContent(c);
        return item;
    }
    std::size_t next_ = 0;                    // where the next node is looked for first
    int misses_ = 0;                          // nodes found nowhere near the order
    bool indexed_ = false;                    // byName_ is built
    QMultiHash<QString, std::size_t> byName_; // kind and name -> index into nodes
    std::vector<std::size_t> wasAt_;          // drawing index now -> before, for the items kept
};

TreeScene::TreeScene(DocumentSession* session, QObject* parent)
    : QGraphicsScene(parent), session_(session), style_(std::make_unique<NodeStyle>(font())),
      frameLabels_(std::make_unique<FrameLabels>()) {
    // Items never move between rebuilds and a tick only repaints, so the BSP index is built once per
    // rebuild; it finds the exposed items 2-4x faster than NoIndex on 20,000 nodes (measured).
    setItemIndexMethod(QGraphicsScene::BspTreeIndex);
    // An edit rebuilds like a new file but keeps the view where it is.
    connect(session_, &DocumentSession::documentChanged, this,
            [this] { rebuildItems(!session_->isEditing()); });
    connect(session_, &DocumentSession::viewChanged, this, [this] { rebuildItems(false); });
    connect(session_, &DocumentSession::tickChanged, this, &TreeScene::updateStates);
    connect(session_, &DocumentSession::selectionChanged, this, &TreeScene::updateHighlight);
    if (session_->hasDocument()) rebuildItems(true);
}

TreeScene::~TreeScene() = default;

NodeItem* TreeScene::itemForNode(int treeNode) const {
    return treeNode >= 0 && treeNode < static_cast<int>(byNode_.size()) ? byNode_[treeNode] : nullptr;
}

NodeItem* TreeScene::itemForInstance(int instance) const {
    return instance >= 0 && instance < static_cast<int>(byInstance_.size()) ? byInstance_[instance] : nullptr;
}

NodeItem* TreeScene::visibleItemFor(int treeNode) const {
    const Tree& tree = session_->tree();
    while (treeNode >= 0 && treeNode < static_cast<int>(byNode_.size())) {
        if (byNode_[treeNode]) return byNode_[treeNode];
        treeNode = tree.nodes[treeNode].parent;
    }
    return nullptr;
}

EdgeItem* TreeScene::edgeTo(const NodeItem* child) const {
    if (!child || child->viewIndex() < 0 || child->viewIndex() >= static_cast<int>(edges_.size()))
        return nullptr;
    return edges_[child->viewIndex()];
}

FrameItem* TreeScene::frameFor(int instance) const {
    return instance >= 0 && instance < static_cast<int>(frameByInstance_.size()) ? frameByInstance_[instance]
                                                                                 : nullptr;
}

NodeItem* TreeScene::nodeItemAt(const QPointF& scenePos) const {
    for (QGraphicsItem* it : items(scenePos, Qt::IntersectsItemBoundingRect, Qt::DescendingOrder))
        if (it->type() == NodeItem::Type) {
            auto* n = static_cast<NodeItem*>(it);
            if (n->rect().contains(n->mapFromScene(scenePos))) return n;
        }
    return nullptr;
}

FrameItem* TreeScene::frameBadgeAt(const QPointF& scenePos) const {
    for (FrameItem* f : frames_)
        if (f->badgeRect().contains(scenePos)) return f;
    return nullptr;
}

void TreeScene::clearItems() {
    highlighted_ = nullptr;
    // Items not yet polished (the scene polishes them from a queued call) are each looked up in a list when
    // deleted: with 40,000 items that is seconds. Deliver the queued calls first.
    QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
    clear();
    forgetItems();
}

void TreeScene::forgetItems() {
    nodes_.clear();
    edges_.clear();
    byNode_.clear();
    byInstance_.clear();
    frames_.clear();
    buses_.clear();
    frameByInstance_.clear();
    collapsed_.clear();
    content_ = QRectF();
}

TreeScene::Reuse TreeScene::takeItems() {
    if (highlighted_) highlighted_->setHighlighted(false);
    highlighted_ = nullptr;
    Reuse r;
    r.nodes = nodes_;
    r.left = static_cast<qsizetype>(nodes_.size());
    r.edges = edges_;
    for (FrameItem* f : frames_) r.frames.insert(f->label(), f);
    qDeleteAll(buses_); // made afresh by every layout
    forgetItems();
    return r;
}

void TreeScene::fitIndexArea() {
    // Every change of the scene rect rebuilds the BSP index of every item (as long as a repaint of them all):
    // it grows with slack and shrinks only when far too big, so that most edits leave it as it is.
    const auto area = [](const QRectF& r) { return r.width() * r.height(); };
    if (content_.isNull()) {
        indexArea_ = QRectF();
    } else if (!indexArea_.contains(content_) || area(indexArea_) > 4 * area(content_)) {
        const double dx = content_.width() / 4, dy = content_.height() / 4;
        indexArea_ = content_.adjusted(-dx, -dy, dx, dy);
    }
    setSceneRect(indexArea_);
}

void TreeScene::rebuild() {
    rebuildItems(false);
}

void TreeScene::setWideNodes(const WideNodes& wide) {
    if (wide.mode == wide_.mode && wide.threshold == wide_.threshold) return;
    wide_ = wide;
    rebuildItems(false);
}

void TreeScene::rebuildItems(bool newDocument) {
    QElapsedTimer clock;
    clock.start();
    emit aboutToRelayout();
    const Tree& tree = session_->tree();
    const ViewTree& view = session_->viewTree();
    const int n = static_cast<int>(view.items.size());
    std::vector<NodeItem::Content> contents;
    contents.reserve(n);
    std::size_t cursor = 0;
    for (int i = 0; i < n; ++i)
        contents.push_back(newDocument ? contentOf(tree, view.items[i], i)
                                       : contentNear(nodes_, cursor, tree, view.items[i], i));

    // An edit or a view change keeps the items of what is still drawn, so that a small change of a large
    // tree costs little more than its layout. Qt deletes items one at a time in time proportional to all
    // the items of the scene, though: when many go (a large subtree hidden), it is cheaper to start afresh.
    constexpr qsizetype kMostDeletions = 100; // nodes, as many edges again
    Reuse old;
    if (newDocument)
        clearItems();
    else
        old = takeItems();
    std::vector<NodeItem*> added = makeNodeItems(contents, old);
    if (old.left > kMostDeletions) {
        qDeleteAll(added);
        old.forget(); // clear() deletes them
        clearItems();
        added = makeNodeItems(contents, old);
    }

    FramePlan plan(tree, session_->viewOptions(), view, *style_, *frameLabels_);
    frameLabels_->endRebuild(plan.frames.size());
    const double labelH = FrameItem::labelHeight(*style_);
    const LayoutInput in = layoutInputFor(nodes_, view, tree, plan, labelH);
    QElapsedTimer layoutClock;
    layoutClock.start();
    LayoutResult lay;
    if (n > 0) {
        // Graphviz dot only while it stays interactive (~35 ms at 500 nodes, 0.4 s at 2,000): above that
        // the linear tidy-tree layout keeps a toggle well under 100 ms (README: Decisions).
        lay = layoutWrapped(in, wide_, kDotLayoutLimit);
        if (!lay.ok) lay = layoutTidy(in); // should Graphviz fail, the tree is still drawn
    }
    layoutMs_ = layoutClock.nsecsElapsed() / 1e6;

    QRectF bounds;
    edges_.assign(n, nullptr);
    std::vector<QGraphicsItem*> addedOthers; // edges and frames
    // Moving an item takes it out of the BSP index at once, in time that grows with the items sharing its
    // cells (the edges of a node with a thousand children share them all). When much of the tree moves (a
    // wide tree widened near its left), moving without an index and building it once is far cheaper.
    int moved = 0;
    if (lay.ok)
        for (int i = 0; i < n; ++i) moved += nodes_[i]->pos() != QPointF(lay.centers[i].x, lay.centers[i].y);
    const bool reindex = !newDocument && moved > std::max(100, n / 16); // measured: a 16th of 2,000 gains
    if (reindex) setItemIndexMethod(QGraphicsScene::NoIndex);
    // So many moves repaint most of what is shown anyway: one update of everything spares the scene the
    // region of each moved item for each view (issue 13: a third of the repaint after an edit at 20,000).
    if (reindex || newDocument) update();
    if (lay.ok) {
        for (int i = 0; i < n; ++i) {
            nodes_[i]->setPos(lay.centers[i].x, lay.centers[i].y);
            bounds |= nodes_[i]->sceneBoundingRect();
        }
        std::size_t edge = 0;
        for (int i = 0; i < n; ++i)
            for (int c : view.items[i].children) {
                EdgeItem* e = old.takeEdge(nodes_[i], c);
                if (e) {
                    e->setPoints(lay.edges[edge]);
                } else {
                    e = new EdgeItem(nodes_[i], nodes_[c], lay.edges[edge]);
                    e->setZValue(-1);
                    // A kept child keeps its state: updateStates restyles only what changes.
                    e->setState(nodes_[c]->state(), nodes_[c]->isDimmed(), false);
                    addedOthers.push_back(e);
                }
                ++edge;
                edges_[c] = e;
            }
        if (!lay.buses.empty()) {
            auto* bus = new BusItem(lay.buses);
            bus->setZValue(-1);
            buses_.push_back(bus);
            addedOthers.push_back(bus);
        }
        collectFrameRects(plan, nodes_, view, tree);
        for (int f = 0; f < static_cast<int>(plan.frames.size()); ++f) {
            const FramePlan::Frame& fr = plan.frames[f];
            const double side = plan.side(f);
            const FrameItem::Margins margins{side, fr.height * (labelH + kFramePad / 2), side};
            FrameItem* item = old.takeFrame(fr.label);
            if (item) {
                item->setInstance(fr.instance);
                item->setMembers(fr.rects, margins);
            } else {
                item = new FrameItem(style_.get(), fr.instance, fr.label, fr.rects, margins);
                addedOthers.push_back(item);
            }
            item->setZValue(-10 - fr.height); // outer frames behind inner ones
            frames_.push_back(item);
            frameByInstance_[fr.instance] = item;
            bounds |= item->boundingRect();
        }
    }
    old.destroy(); // what is no longer drawn
    for (QGraphicsItem* item : addedOthers) addItem(item);
    for (NodeItem* item : added) addItem(item);
    if (reindex) setItemIndexMethod(QGraphicsScene::BspTreeIndex);
    content_ = bounds.isNull()
                   ? QRectF()
                   : bounds.adjusted(-kContentMargin, -kContentMargin, kContentMargin, kContentMargin);
    fitIndexArea();

    updateStates();
    updateHighlight(session_->selectedNode());
    rebuildMs_ = clock.nsecsElapsed() / 1e6;
    emit relayouted(newDocument);
}

std::vector<NodeItem*> TreeScene::makeNodeItems(const std::vector<NodeItem::Content>& contents, Reuse& old) {
    const Tree& tree = session_->tree();
    const ViewTree& view = session_->viewTree();
    byNode_.assign(tree.nodes.size(), nullptr);
    byInstance_.assign(tree.instances.size(), nullptr);
    frameByInstance_.assign(tree.instances.size(), nullptr);
    nodes_.clear();
    collapsed_.clear();
    nodes_.reserve(contents.size());
    std::vector<NodeItem*> added;
    for (std::size_t i = 0; i < contents.size(); ++i) {
        const ViewItem& v = view.items[i];
        NodeItem* item = old.take(contents[i]);
        if (!item) {
            item = new NodeItem(style_.get(), contents[i]);
            added.push_back(item);
        }
        keepSource(*item, tree, v);
        nodes_.push_back(item);
        if (v.node >= 0) byNode_[v.node] = item;
        if (v.kind == ViewItem::Kind::Instance) byInstance_[v.index] = item;
        if (v.collapsed) collapsed_.push_back(item);
    }
    return added;
}

void TreeScene::updateStates() {
    QElapsedTimer clock;
    clock.start();
    // Tick 0 ran nothing: there is no path to single out, so nothing is dimmed.
    const bool ticked = session_->shownTick() > 0;
    // A repaint request costs about a microsecond per item: when most items change (the first tick, a jump),
    // one repaint of everything is cheaper. The count is known only afterwards, so after a few hundred the
    // rest go without.
    constexpr int kItemRepaints = 400;
    int changed = 0;
    for (NodeItem* item : nodes_) {
        const int node = item->treeNode();
        const State s = session_->shownState(node);
        const bool dimmed = ticked && !session_->tickedInShownTick(node);
        const bool repaint = changed < kItemRepaints;
        if (item->setState(s, dimmed, repaint)) {
            ++changed;
            if (EdgeItem* e = edges_[item->viewIndex()]) e->setState(s, dimmed, repaint);
        }
    }
    if (changed >= kItemRepaints) update();
    // The session recounts what collapsed nodes hide at every tick; the view's structure is unchanged.
    const std::vector<ViewItem>& view = session_->viewTree().items;
    for (NodeItem* item : collapsed_)
        if (item->viewIndex() < static_cast<int>(view.size()))
            item->setHiddenStates(view[item->viewIndex()].hiddenStates);
    stateMs_ = clock.nsecsElapsed() / 1e6;
}

void TreeScene::updateHighlight(int treeNode) {
    NodeItem* item = visibleItemFor(treeNode);
    if (item == highlighted_) return;
    if (highlighted_) highlighted_->setHighlighted(false);
    highlighted_ = item;
    if (item) item->setHighlighted(true);
}

int TreeScene::templateToToggle(int treeNode) const {
    const Tree& tree = session_->tree();
    if (treeNode < 0 || treeNode >= static_cast<int>(tree.nodes.size())) return -1;
    if (NodeItem* item = itemForNode(treeNode); item && item->kind() == NodeItem::Kind::Instance)
        return item->instance(); // the outermost hidden one (the view draws that)
    const std::vector<int> rooted = tree.instancesRootedAt(treeNode);
    for (auto it = rooted.rbegin(); it != rooted.rend(); ++it)
        if (session_->isInstanceExpanded(*it)) return *it;
    for (int i = tree.nodes[treeNode].instance; i >= 0; i = tree.instances[i].parentInstance)
        if (session_->isInstanceExpanded(i)) return i;
    return -1;
}

bool TreeScene::isCollapsible(int treeNode) const {
    const NodeItem* item = itemForNode(treeNode);
    return item && (item->kind() == NodeItem::Kind::Instance || isControl(item->nodeType()));
}

bool TreeScene::toggleTemplate(int treeNode) {
    const int inst = templateToToggle(treeNode);
    if (inst < 0) return false;
    // Hiding an instance from one of its members: the member disappears, its templated node shows it.
    const int root = session_->tree().instances[inst].rootNode;
    if (session_->isInstanceExpanded(inst) && root != treeNode && session_->selectedNode() == treeNode)
        session_->select(root);
    anchorNode_ = root;
    session_->toggleInstance(inst);
    return true;
}

bool TreeScene::toggleCollapsed(int treeNode) {
    if (!isCollapsible(treeNode)) return false;
    anchorNode_ = treeNode;
    session_->setCollapsed(treeNode, !session_->isCollapsed(treeNode));
    return true;
}

int TreeScene::takeAnchorNode() {
    return std::exchange(anchorNode_, -1);
}

void TreeScene::mousePressEvent(QGraphicsSceneMouseEvent* event) {
    const QPointF pos = event->scenePos();
    pressedBadge_ = false;
    if (event->button() == Qt::LeftButton)
        if (FrameItem* f = frameBadgeAt(pos)) {
            pressedBadge_ = true;
            toggleTemplate(session_->tree().instances[f->instance()].rootNode);
            event->accept();
            return;
        }
    if (NodeItem* item = nodeItemAt(pos)) {
        if (event->button() == Qt::LeftButton && item->badgeRect().contains(item->mapFromScene(pos))) {
            pressedBadge_ = true;
            toggleTemplate(item->treeNode());
        } else {
            session_->select(item->treeNode());
        }
        event->accept();
        return;
    }
    event->ignore(); // the background: the canvas pans
}

void TreeScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) {
    // The first click of a double-click on a badge toggled already (and the item under the mouse may be
    // another one now): one toggle per double-click.
    if (std::exchange(pressedBadge_, false)) {
        event->accept();
        return;
    }
    NodeItem* item = event->button() == Qt::LeftButton ? nodeItemAt(event->scenePos()) : nullptr;
    if (!item) {
        event->ignore();
        return;
    }
    event->accept();
    const int node = item->treeNode();
    if (item->kind() == NodeItem::Kind::Instance || !session_->tree().instancesRootedAt(node).empty())
        toggleTemplate(node);
    else if (isControl(item->nodeType()))
        toggleCollapsed(node);
}

QString TreeScene::toolTipFor(const NodeItem* item) const {
    if (!item) return {};
    const Tree& tree = session_->tree();
    if (item->isBroken()) {
        const ViewItem& v = session_->viewTree().items[item->viewIndex()];
        const BrokenChild& b = tree.broken[v.index];
        return tr("%1 — could not be made (not in the tree that runs)\n%2:%3: %4")
            .arg(qs(b.name), qs(b.loc.fileName()))
            .arg(b.loc.line)
            .arg(qs(b.problem));
    }
    const TreeNode& n = tree.nodes[item->treeNode()];
    QStringList lines;
    if (item->kind() == NodeItem::Kind::Instance) {
        const TemplateInstance& in = tree.instances[item->instance()];
        lines << qs(in.name) + QStringLiteral(" — templated node <") + qs(in.templateName) + QLatin1Char('>');
        const QStringList args = argumentLines(in.viewArgs);
        for (const QString& a : args) lines << QStringLiteral("  ") + a;
        lines << QStringLiteral("%1 nodes inside; shows the state of its $name node (%2)")
                     .arg(in.members.size())
                     .arg(qs(std::string(nodeTypeName(n.type))));
    } else {
        const QString sym = qs(std::string(nodeTypeSymbol(n.type)));
        lines << qs(n.name) + QStringLiteral(" — ") + qs(std::string(nodeTypeName(n.type))) +
                     (sym.isEmpty() ? QString() : QStringLiteral(" (") + sym + QLatin1Char(')'));
        for (const auto& e : n.fields.entries()) {
            if (e.key == "type" || e.key == "children") continue;
            lines << QStringLiteral("  ") + qs(e.key) + QStringLiteral(": ") + valueText(e.value);
        }
        if (n.instance >= 0)
            lines << QStringLiteral("generated by ") + qs(tree.instances[n.instance].name) +
                         QStringLiteral(" <") + qs(tree.instances[n.instance].templateName) +
                         QLatin1Char('>');
    }
    if (item->isViewChild()) lines << QStringLiteral("a child of the expanded templated node (view child)");
    if (item->isCollapsed())
        lines << QStringLiteral("collapsed: %1 nodes below are not drawn").arg(item->hiddenCount());
    QString state = QStringLiteral("state: ") + qs(std::string(stateName(item->state())));
    if (const std::size_t t = session_->shownTick(); t > 0)
        state +=
            (session_->tickedInShownTick(item->treeNode()) ? QStringLiteral(", ticked in tick %1")
                                                           : QStringLiteral(", not ticked in tick %1 (kept)"))
                .arg(t);
    lines << state;
    return lines.join(QLatin1Char('\n'));
}

void TreeScene::helpEvent(QGraphicsSceneHelpEvent* event) {
    // Built on demand: 20,000 precomputed tooltips would cost more than the items.
    if (const NodeItem* item = nodeItemAt(event->scenePos())) {
        QToolTip::showText(event->screenPos(), toolTipFor(item), event->widget());
        event->accept();
        return;
    }
    for (const FrameItem* f : frames_)
        if (f->labelRect().contains(event->scenePos())) {
            const TemplateInstance& in = session_->tree().instances[f->instance()];
            QToolTip::showText(event->screenPos(),
                               tr("%1 — templated node <%2>, expanded (%n node(s) inside)\n"
                                  "− or double-click its root: hide it again",
                                  "", static_cast<int>(in.members.size()))
                                   .arg(qs(in.name), qs(in.templateName)),
                               event->widget());
            event->accept();
            return;
        }
    QToolTip::hideText();
    event->ignore();
}

} // namespace tp::ui
