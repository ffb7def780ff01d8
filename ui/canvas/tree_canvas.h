// The tree canvas: a QGraphicsView of a TreeScene. Wheel zoom about the cursor, Ctrl++/Ctrl+- and fit to
// window (F, Ctrl+0), panning by dragging the background, keys E (toggle the selected node's templated node)
// and C (collapse/expand the selected subtree), a context menu, and a legend (CanvasLegend). When the view
// changes (a toggle here or anywhere else) the layout is redone without the view jumping: the toggled node
// (or the selected one) stays where it was on screen. Fit and bringIntoView never zoom out below a readable
// size (kReadableZoom); an overview in the corner (OverviewMap) shows what is out of sight.
#pragma once

#include <QGraphicsView>

class QMenu;

namespace tp::ui {

class DocumentSession;
class NodeItem;
class OverviewMap;
class TreeScene;

class TreeCanvas : public QGraphicsView {
    Q_OBJECT
  public:
    static constexpr double kMinZoom = 0.002, kMaxZoom = 4.0, kZoomStep = 1.25;
    // Node names are about 8 pixels high: below this Fit stops zooming out and a node brought into view is
    // magnified to it.
    static constexpr double kReadableZoom = 0.6;
    // Drag and drop: a node dragged from the canvas carries its name, a palette entry its type.
    static constexpr const char* kNodeMime = "application/x-treeplate-node";
    static constexpr const char* kTypeMime = "application/x-treeplate-type";

    explicit TreeCanvas(DocumentSession* session, QWidget* parent = nullptr);
    ~TreeCanvas() override;

    TreeScene* treeScene() const { return scene_; }
    DocumentSession* session() const { return session_; }

    double zoom() const;
    // Zooms about a point of the viewport, which stays where it is (clamped to kMinZoom..kMaxZoom).
    void setZoom(double zoom, QPointF viewportAnchor);
    void centerOnNode(int treeNode);
    // Scrolls to the node's item (or the drawn item that holds it) unless it is well inside the view, and
    // zooms in to kReadableZoom if it would be drawn smaller: what Find, the Outline, the text, the Errors
    // panel and a breakpoint stop do with the node they select.
    void bringIntoView(int treeNode);
    void centerOnScenePoint(QPointF scenePoint);
    // True while a click or the context menu here selects a node (it is in view already: no scrolling).
    bool isSelectingHere() const { return selectingHere_; }
    NodeItem* nodeItemAt(QPoint viewportPos) const;

    // The context menu for a node (nullptr: the background). The caller owns it; its actions carry object
    // names (expandTemplate, hideTemplate, collapseSubtree, expandSubtree, expandAll, collapseAll,
    // fitToWindow).
    QMenu* createContextMenu(NodeItem* item, QWidget* parent = nullptr);

    QWidget* legend() const { return legend_; }
    void setLegendVisible(bool visible);
    OverviewMap* overview() const { return overview_; }

  public slots:
    void zoomIn();
    void zoomOut();
    // Shows the whole tree, never magnified beyond 100 % nor shrunk below kReadableZoom: a tree too big for
    // that shows its root at the top (the overview shows the rest).
    void fitToWindow();
    void fitWholeTree(); // Shift+F: all of it, however small (down to kMinZoom)
    void resetZoom();   // 100 %
    void toggleSelectedTemplate();
    void toggleSelectedCollapsed();

  signals:
    void zoomChanged(double zoom);
    // Before the context menu shows: others add their entries (treeNode -1: the background).
    void contextMenuAboutToShow(QMenu* menu, int treeNode);
    // A node (by name) or a new node of `type` was dropped on `targetNode` (-1: the background). A node
    // dropped on the left or right quarter of a box goes beside it (reordering), elsewhere under it.
    void nodeDropped(const QString& name, int targetNode);
    void nodeDroppedBeside(const QString& name, int targetNode, bool after);
    void typeDropped(const QString& type, int targetNode);

  protected:
    bool event(QEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

  private:
    void fit(bool readable);
    void rememberAnchor();
    void restoreAnchor(bool newDocument);
    void keepTreeInView(); // after an edit's relayout: no empty side while the tree runs off the other
    void scrollContentsBy(int dx, int dy) override;

    DocumentSession* session_;
    TreeScene* scene_;
    QWidget* legend_; // a CanvasLegend
    OverviewMap* overview_;
    int anchorNode_ = -1;
    QString anchorName_;
    QString pressedName_; // the node a left press started on: a drag source
    QPoint pressPos_;     // after an edit: the anchor by name (node indices change)
    QPointF anchorViewPos_;
    bool selectingHere_ = false;
    bool autoFit_ = true; // until the user zooms or pans, a resize fits the tree again
};

} // namespace tp::ui
