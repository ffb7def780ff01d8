// The tree as a QGraphicsScene: a view of one DocumentSession. documentChanged/viewChanged rebuild every item
// from the session's ViewTree and lay them out (tp::layoutTree, node sizes from the font metrics);
// tickChanged only restyles the items whose state or ticked flag changed (no relayout, no new items).
// Clicks select, the badges and double-clicks toggle through the session; the canvas (TreeCanvas) adds
// zoom, panning, keys and menus.
#pragma once

#include "layout_wrap.h"
#include "node_item.h"

#include <QGraphicsScene>

#include <memory>
#include <vector>

namespace tp::ui {

class BusItem;
class DocumentSession;
class EdgeItem;
class FrameItem;

class FrameLabels; // the frame labels a rebuild keeps for the next one

class TreeScene : public QGraphicsScene {
    Q_OBJECT
  public:
    explicit TreeScene(DocumentSession* session, QObject* parent = nullptr);
    ~TreeScene() override;

    DocumentSession* session() const { return session_; }

    // The item drawing `treeNode`: its Node item, or the hidden Instance item whose `$name` node it is
    // (nullptr when the node is not drawn).
    NodeItem* itemForNode(int treeNode) const;
    // The item of a hidden templated node (nullptr when it is expanded or not drawn).
    NodeItem* itemForInstance(int instance) const;
    // itemForNode, or else the item of the nearest drawn ancestor (for a member of a hidden instance or a
    // node below a collapsed one): where a selected node is shown.
    NodeItem* visibleItemFor(int treeNode) const;
    // Indexed by view item index (session->viewTree().items).
    const std::vector<NodeItem*>& nodeItems() const { return nodes_; }
    // The edge from the parent's item to `child` (nullptr for the root).
    EdgeItem* edgeTo(const NodeItem* child) const;
    // The frame of an expanded instance (nullptr when hidden or not drawn).
    FrameItem* frameFor(int instance) const;
    const std::vector<FrameItem*>& frameItems() const { return frames_; }
    // Everything drawn, with a margin: what "fit to window" shows.
    QRectF contentRect() const { return content_; }
    // The topmost node item at a scene position (nullptr: none).
    NodeItem* nodeItemAt(const QPointF& scenePos) const;

    // What E does for `treeNode`: the outermost hidden instance rooted at it, else the innermost expanded one
    // rooted at it, else the innermost expanded instance it is a member of; -1 when none.
    int templateToToggle(int treeNode) const;
    bool isCollapsible(int treeNode) const; // a control node (or a templated node) that is drawn

    // Toggles through the session. Each remembers the node as the anchor the canvas keeps in place on screen
    // across the relayout (takeAnchorNode). Return false when there is nothing to toggle.
    bool toggleTemplate(int treeNode);
    bool toggleCollapsed(int treeNode);
    void setAnchorNode(int treeNode) { anchorNode_ = treeNode; }
    int takeAnchorNode();

    // The tooltip: type, name and every field; for a templated node its template and arguments.
    QString toolTipFor(const NodeItem* item) const;

    // How a node with many children lays them out (View ▸ Wide Nodes): wrapped rows by default.
    const WideNodes& wideNodes() const { return wide_; }
    void setWideNodes(const WideNodes& wide);

    // Milliseconds spent by the last rebuild (items + layout), of which in layoutTree, and by the last state
    // update: for benchmarks and the tests that guard them.
    double lastRebuildMs() const { return rebuildMs_; }
    double lastLayoutMs() const { return layoutMs_; }
    double lastStateUpdateMs() const { return stateMs_; }

  public slots:
    void rebuild();
    void updateStates();

  signals:
    // Around every rebuild: item positions are still the old ones in the first, the new ones in the second.
    void aboutToRelayout();
    void relayouted(bool newDocument);

  protected:
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
    void helpEvent(QGraphicsSceneHelpEvent* event) override;

  private:
    struct Reuse;
    void rebuildItems(bool newDocument);
    void clearItems();  // deletes every item
    void forgetItems(); // empties the indexes (the items are deleted elsewhere)
    Reuse takeItems();  // the drawn items, out of the indexes, for the next rebuild to keep or delete
    // The node items of `contents` (by view index), kept from `old` or new; returns the new ones.
    std::vector<NodeItem*> makeNodeItems(const std::vector<NodeItem::Content>& contents, Reuse& old);
    void fitIndexArea(); // the scene rect: where the BSP index expects items
    void updateHighlight(int treeNode);
    std::array<int, 4> hiddenStatesBelow(int treeNode) const;
    FrameItem* frameBadgeAt(const QPointF& scenePos) const;

    DocumentSession* session_;
    std::unique_ptr<NodeStyle> style_;
    std::vector<NodeItem*> nodes_;      // by view item index
    std::vector<EdgeItem*> edges_;      // by the child's view item index
    std::vector<NodeItem*> byNode_;     // by tree node
    std::vector<NodeItem*> byInstance_; // by instance: hidden Instance items
    std::vector<FrameItem*> frames_;
    std::vector<BusItem*> buses_; // the bus lines of the wrapped wide nodes (none or one item)
    std::vector<FrameItem*> frameByInstance_;
    std::unique_ptr<FrameLabels> frameLabels_;
    std::vector<NodeItem*> collapsed_; // the collapsed items, whose counts change with the tick
    QRectF content_, indexArea_;
    NodeItem* highlighted_ = nullptr;
    int anchorNode_ = -1;
    WideNodes wide_;
    bool pressedBadge_ = false; // the last press toggled through a badge
    double rebuildMs_ = 0, layoutMs_ = 0, stateMs_ = 0;
};

} // namespace tp::ui
