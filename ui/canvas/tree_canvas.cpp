#include "tree_canvas.h"

#include "canvas_legend.h"
#include "colors.h"
#include "document_session.h"
#include "node_item.h"
#include "overview_map.h"
#include "tree_scene.h"

#include <QApplication>
#include <QDrag>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMimeData>
#include <QPainter>
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace tp::ui {
namespace {

// Where a node is pinned across a relayout: its top centre (its box may change size when toggled).
QPointF anchorPoint(const NodeItem* item) {
    return item->mapToScene(QPointF(0, item->rect().top()));
}

} // namespace

TreeCanvas::TreeCanvas(DocumentSession* session, QWidget* parent)
    : QGraphicsView(parent), session_(session), scene_(new TreeScene(session, this)),
      overview_(new OverviewMap(this)) {
    setScene(scene_);
    setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
    setBackgroundBrush(colors::background());
    setDragMode(QGraphicsView::ScrollHandDrag);
    // Zooming keeps its own anchor (setZoom), exact under offscreen tests too.
    setTransformationAnchor(QGraphicsView::NoAnchor);
    // Scroll bars come and go with a relayout; with the view's centre as the anchor every such resize of the
    // viewport would shift the tree by half a bar. The top left stays put instead.
    setResizeAnchor(QGraphicsView::NoAnchor);
    setViewportUpdateMode(QGraphicsView::MinimalViewportUpdate);
    // Every item sets the pen, brush and font it paints with.
    setOptimizationFlags(QGraphicsView::DontSavePainterState | QGraphicsView::DontAdjustForAntialiasing);
    setFocusPolicy(Qt::StrongFocus);
    connect(scene_, &TreeScene::aboutToRelayout, this, &TreeCanvas::rememberAnchor);
    connect(scene_, &TreeScene::relayouted, this, &TreeCanvas::restoreAnchor);
    connect(scene_, &TreeScene::relayouted, overview_, &OverviewMap::treeChanged);
    connect(this, &TreeCanvas::zoomChanged, overview_, &OverviewMap::viewMoved);
    legend_ = new CanvasLegend(this); // after the overview, which it keeps clear of
    if (scene_->contentRect().isValid()) setSceneRect(scene_->contentRect());
}

TreeCanvas::~TreeCanvas() {
    // The legend watches the viewport and the overview: it goes first, before the view's own parts are
    // destroyed and its children hidden (a Hide it filtered then would call into a half-destroyed view).
    delete legend_;
}

double TreeCanvas::zoom() const {
    return transform().m11();
}

void TreeCanvas::setZoom(double z, QPointF viewportAnchor) {
    z = std::clamp(z, kMinZoom, kMaxZoom);
    if (std::abs(z - zoom()) < 1e-9) return;
    const QPointF scenePoint = viewportTransform().inverted().map(viewportAnchor);
    setTransform(QTransform::fromScale(z, z));
    const QPointF moved = viewportTransform().map(scenePoint) - viewportAnchor;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + qRound(moved.x()));
    verticalScrollBar()->setValue(verticalScrollBar()->value() + qRound(moved.y()));
    emit zoomChanged(z);
}

void TreeCanvas::zoomIn() {
    autoFit_ = false;
    setZoom(zoom() * kZoomStep, QRectF(viewport()->rect()).center());
}

void TreeCanvas::zoomOut() {
    autoFit_ = false;
    setZoom(zoom() / kZoomStep, QRectF(viewport()->rect()).center());
}

void TreeCanvas::resetZoom() {
    autoFit_ = false;
    setZoom(1.0, QRectF(viewport()->rect()).center());
}

void TreeCanvas::fitToWindow() {
    fit(true);
}

void TreeCanvas::fitWholeTree() {
    autoFit_ = false;
    fit(false);
}

void TreeCanvas::fit(bool readable) {
    const QRectF r = scene_->contentRect();
    setSceneRect(r);
    if (r.isEmpty()) return;
    // What the viewport will be once the scroll bars of a zoomed-in view are gone.
    const QSizeF vp = maximumViewportSize();
    const double whole = std::min({vp.width() / r.width(), vp.height() / r.height(), 1.0});
    const double z = std::clamp(readable ? std::max(whole, kReadableZoom) : whole, kMinZoom, kMaxZoom);
    setTransform(QTransform::fromScale(z, z));
    if (!readable || whole >= kReadableZoom) {
        centerOn(r.center());
    } else {
        // The root at the top, centred; its children below it.
        const NodeItem* root = scene_->nodeItems().empty() ? nullptr : scene_->nodeItems().front();
        const QPointF top = root ? root->mapToScene(QPointF(0, root->rect().top())) : r.topLeft();
        centerOn(QPointF(top.x(), r.top() + viewport()->height() / z / 2));
    }
    emit zoomChanged(z);
}

void TreeCanvas::centerOnNode(int treeNode) {
    if (const NodeItem* item = scene_->visibleItemFor(treeNode)) {
        autoFit_ = false;
        centerOn(item);
    }
}

void TreeCanvas::bringIntoView(int treeNode) {
    const NodeItem* item = scene_->visibleItemFor(treeNode);
    if (!item) return;
    autoFit_ = false;
    const QRectF box = item->mapRectToScene(item->rect());
    if (zoom() < kReadableZoom) {
        setZoom(kReadableZoom, QRectF(viewport()->rect()).center());
        centerOn(box.center());
        return;
    }
    // Well inside: a margin of a fifth of the view on every side (or all of it for a box wider than that).
    const QRectF visible = mapToScene(viewport()->rect()).boundingRect();
    const double mx = std::min(visible.width() / 5, std::max(0.0, (visible.width() - box.width()) / 2));
    const double my = std::min(visible.height() / 5, std::max(0.0, (visible.height() - box.height()) / 2));
    if (!visible.adjusted(mx, my, -mx, -my).contains(box)) centerOn(box.center());
}

void TreeCanvas::centerOnScenePoint(QPointF scenePoint) {
    autoFit_ = false;
    // The scene rect may be the tree's exactly: let the view go to any point of it.
    setSceneRect(sceneRect() | scene_->contentRect());
    centerOn(scenePoint);
}

void TreeCanvas::scrollContentsBy(int dx, int dy) {
    QGraphicsView::scrollContentsBy(dx, dy);
    overview_->viewMoved();
}

NodeItem* TreeCanvas::nodeItemAt(QPoint viewportPos) const {
    return scene_->nodeItemAt(mapToScene(viewportPos));
}

void TreeCanvas::toggleSelectedTemplate() {
    scene_->toggleTemplate(session_->selectedNode());
}

void TreeCanvas::toggleSelectedCollapsed() {
    scene_->toggleCollapsed(session_->selectedNode());
}

void TreeCanvas::setLegendVisible(bool visible) {
    legend_->setVisible(visible);
}

// Before the scene replaces its items: which node to keep in place, and where it is on screen. The node just
// toggled here; else (a change from elsewhere) the selected node if it is on screen; else the node nearest to
// the middle of the viewport.
void TreeCanvas::rememberAnchor() {
    anchorName_.clear();
    if (session_->isEditing()) {
        // The session holds the edited tree already, the items are the old one's: keep the selected node (or
        // the one nearest the middle) in place by its name.
        const QRectF vp = viewport()->rect();
        const QTransform t = viewportTransform();
        const QPointF middle = t.inverted().map(vp.center());
        const NodeItem* item = nullptr;
        double best = 0;
        for (const NodeItem* n : scene_->nodeItems()) {
            if (n->isHighlighted() && vp.contains(t.map(anchorPoint(n)))) {
                item = n;
                break;
            }
            const QPointF d = n->pos() - middle;
            const double dist = d.x() * d.x() + d.y() * d.y();
            if (!item || dist < best) item = n, best = dist;
        }
        anchorNode_ = -1;
        if (item) anchorName_ = item->name();
        anchorViewPos_ = item ? t.map(anchorPoint(item)) : QPointF();
        return;
    }
    const int toggled = scene_->takeAnchorNode();
    const QRectF vp = viewport()->rect();
    const QTransform t = viewportTransform();
    const NodeItem* item = scene_->visibleItemFor(toggled);
    if (!item) {
        const NodeItem* sel = scene_->visibleItemFor(session_->selectedNode());
        if (sel && vp.contains(t.map(anchorPoint(sel)))) item = sel;
    }
    if (!item) {
        const QPointF middle = t.inverted().map(vp.center());
        double best = 0;
        for (const NodeItem* n : scene_->nodeItems()) {
            const QPointF d = n->pos() - middle;
            const double dist = d.x() * d.x() + d.y() * d.y();
            if (!item || dist < best) item = n, best = dist;
        }
    }
    anchorNode_ = item ? item->treeNode() : -1;
    anchorViewPos_ = item ? t.map(anchorPoint(item)) : QPointF();
}

// After the relayout: scroll so that the anchor node is where it was. The view's scene rect grows to allow
// it (the scene may now be smaller than the part of it that was on screen).
void TreeCanvas::restoreAnchor(bool newDocument) {
    if (newDocument || (session_->isEditing() && autoFit_)) {
        autoFit_ = true;
        fitToWindow();
        return;
    }
    if (!anchorName_.isEmpty()) {
        const Tree& tree = session_->tree();
        const std::string name = anchorName_.toStdString();
        anchorNode_ = tree.find(name);
        if (auto it = tree.instanceByName.find(name); it != tree.instanceByName.end())
            anchorNode_ = tree.instances[it->second].rootNode;
    }
    const NodeItem* item = anchorNode_ >= 0 ? scene_->visibleItemFor(anchorNode_) : nullptr;
    if (!item) {
        setSceneRect(scene_->contentRect());
        return;
    }
    autoFit_ = false;
    const double z = zoom();
    const QPointF p = anchorPoint(item);
    const QRectF wanted(p - anchorViewPos_ / z, QSizeF(viewport()->size()) / z);
    setSceneRect(scene_->contentRect() | wanted.adjusted(-2, -2, 2, 2));
    const QPointF moved = viewportTransform().map(p) - anchorViewPos_;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() + qRound(moved.x()));
    verticalScrollBar()->setValue(verticalScrollBar()->value() + qRound(moved.y()));
    if (!anchorName_.isEmpty()) keepTreeInView();
}

// Keeping the edited node where it was can push the rest of the tree out of sight (a node moved to the far
// end of its siblings, a subtree cut away): the view then moves as little as it can so that a tree that fits
// is seen whole, and one that does not leaves no empty strip on a side it runs past on the other.
void TreeCanvas::keepTreeInView() {
    const QRectF tree = scene_->contentRect();
    const QRectF seen = mapToScene(viewport()->rect()).boundingRect();
    if (tree.isEmpty()) return;
    auto shift = [](double treeLo, double treeHi, double seenLo, double seenHi) {
        if (treeHi - treeLo <= seenHi - seenLo) { // fits: all of it
            if (treeLo < seenLo) return treeLo - seenLo;
            if (treeHi > seenHi) return treeHi - seenHi;
            return 0.0;
        }
        if (seenLo < treeLo) return treeLo - seenLo; // empty on the left (top), tree beyond the right
        if (seenHi > treeHi) return treeHi - seenHi;
        return 0.0;
    };
    const double dx = shift(tree.left(), tree.right(), seen.left(), seen.right());
    const double dy = shift(tree.top(), tree.bottom(), seen.top(), seen.bottom());
    if (dx == 0 && dy == 0) return;
    const QRectF wanted = seen.translated(dx, dy);
    setSceneRect(tree | wanted.adjusted(-2, -2, 2, 2));
    centerOn(wanted.center());
}

QMenu* TreeCanvas::createContextMenu(NodeItem* item, QWidget* parent) {
    auto* menu = new QMenu(parent);
    auto add = [menu](const QString& text, const char* name, auto slot) {
        QAction* a = menu->addAction(text);
        a->setObjectName(QString::fromLatin1(name));
        connect(a, &QAction::triggered, menu, slot);
        return a;
    };
    const int node = item ? item->treeNode() : -1;
    if (item) {
        if (const int inst = scene_->templateToToggle(node); inst >= 0) {
            const QString name = QString::fromStdString(session_->tree().instances[inst].name);
            if (session_->isInstanceExpanded(inst))
                add(tr("Hide Template %1\tE").arg(name), "hideTemplate",
                    [this, node] { scene_->toggleTemplate(node); });
            else
                add(tr("Expand Template %1\tE").arg(name), "expandTemplate",
                    [this, node] { scene_->toggleTemplate(node); });
        }
        if (scene_->isCollapsible(node)) {
            if (session_->isCollapsed(node))
                add(tr("Expand Subtree\tC"), "expandSubtree",
                    [this, node] { scene_->toggleCollapsed(node); });
            else
                add(tr("Collapse Subtree\tC"), "collapseSubtree",
                    [this, node] { scene_->toggleCollapsed(node); });
        }
        menu->addSeparator();
    }
    const bool templates = !session_->tree().instances.empty();
    add(tr("Expand All Templates"), "expandAll", [this, node] {
        scene_->setAnchorNode(node);
        session_->expandAll();
    })->setEnabled(templates);
    add(tr("Hide All Templates"), "collapseAll", [this, node] {
        scene_->setAnchorNode(node);
        session_->collapseAll();
    })->setEnabled(templates);
    menu->addSeparator();
    add(tr("Fit to Window\tF"), "fitToWindow", [this] { fitToWindow(); });
    return menu;
}

bool TreeCanvas::event(QEvent* e) {
    // The canvas's keys win over window shortcuts while it has the focus.
    if (e->type() == QEvent::ShortcutOverride) {
        auto* k = static_cast<QKeyEvent*>(e);
        const auto mods = k->modifiers() & ~Qt::KeypadModifier;
        const bool plain = mods == Qt::NoModifier &&
                           (k->key() == Qt::Key_F || k->key() == Qt::Key_E || k->key() == Qt::Key_C);
        const bool ctrl = (mods & Qt::ControlModifier) && !(mods & Qt::AltModifier) &&
                          (k->key() == Qt::Key_Plus || k->key() == Qt::Key_Equal ||
                           k->key() == Qt::Key_Minus || k->key() == Qt::Key_0);
        if (plain || ctrl) {
            e->accept();
            return true;
        }
    }
    return QGraphicsView::event(e);
}

void TreeCanvas::keyPressEvent(QKeyEvent* e) {
    const auto mods = e->modifiers() & ~Qt::KeypadModifier;
    if (mods == Qt::ShiftModifier && e->key() == Qt::Key_F) {
        fitWholeTree();
        return;
    }
    if (mods == Qt::NoModifier) {
        switch (e->key()) {
        case Qt::Key_F:
            autoFit_ = true;
            fitToWindow();
            return;
        case Qt::Key_E:
            toggleSelectedTemplate();
            return;
        case Qt::Key_C:
            toggleSelectedCollapsed();
            return;
        default:
            break;
        }
    }
    if ((mods & Qt::ControlModifier) && !(mods & Qt::AltModifier)) {
        switch (e->key()) {
        case Qt::Key_Plus:
        case Qt::Key_Equal:
            zoomIn();
            return;
        case Qt::Key_Minus:
            zoomOut();
            return;
        case Qt::Key_0:
            autoFit_ = true;
            fitToWindow();
            return;
        default:
            break;
        }
    }
    QGraphicsView::keyPressEvent(e);
}

void TreeCanvas::wheelEvent(QWheelEvent* e) {
    const int dy = e->angleDelta().y();
    if ((e->modifiers() & Qt::ShiftModifier) || dy == 0) { // Shift+wheel scrolls
        QGraphicsView::wheelEvent(e);
        return;
    }
    autoFit_ = false;
    setZoom(zoom() * std::pow(kZoomStep, dy / 120.0), e->position());
    e->accept();
}

void TreeCanvas::contextMenuEvent(QContextMenuEvent* e) {
    NodeItem* item = nodeItemAt(e->pos());
    selectingHere_ = true;
    if (item) session_->select(item->treeNode());
    selectingHere_ = false;
    QMenu* menu = createContextMenu(item, this);
    emit contextMenuAboutToShow(menu, item ? item->treeNode() : -1);
    menu->exec(e->globalPos());
    delete menu;
}

void TreeCanvas::mousePressEvent(QMouseEvent* e) {
    autoFit_ = false;
    pressedName_.clear();
    if (e->button() == Qt::LeftButton)
        if (NodeItem* item = nodeItemAt(e->pos()); item && !item->isBroken()) {
            pressedName_ = item->name();
            pressPos_ = e->pos();
        }
    selectingHere_ = true;
    QGraphicsView::mousePressEvent(e);
    selectingHere_ = false;
}

void TreeCanvas::mouseMoveEvent(QMouseEvent* e) {
    if (!pressedName_.isEmpty() && (e->buttons() & Qt::LeftButton) &&
        (e->pos() - pressPos_).manhattanLength() >= QApplication::startDragDistance()) {
        // Dragging a node moves it (with its subtree) onto the node it is dropped on.
        auto* drag = new QDrag(this);
        auto* mime = new QMimeData;
        mime->setData(kNodeMime, pressedName_.toUtf8());
        mime->setText(pressedName_);
        drag->setMimeData(mime);
        pressedName_.clear();
        drag->exec(Qt::MoveAction);
        return;
    }
    QGraphicsView::mouseMoveEvent(e);
}

void TreeCanvas::mouseReleaseEvent(QMouseEvent* e) {
    pressedName_.clear();
    QGraphicsView::mouseReleaseEvent(e);
}

void TreeCanvas::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasFormat(kNodeMime) || e->mimeData()->hasFormat(kTypeMime))
        e->acceptProposedAction();
    else
        e->ignore(); // files go to the window, which opens them
}

void TreeCanvas::dragMoveEvent(QDragMoveEvent* e) {
    const QMimeData* m = e->mimeData();
    if (!m->hasFormat(kNodeMime) && !m->hasFormat(kTypeMime)) {
        e->ignore();
        return;
    }
    // A node goes onto another node; a new one also onto the background (the first node of an empty tree).
    NodeItem* target = nodeItemAt(e->position().toPoint());
    if (target && m->hasFormat(kNodeMime) && target->name() == QString::fromUtf8(m->data(kNodeMime)))
        target = nullptr;
    if (target || m->hasFormat(kTypeMime))
        e->acceptProposedAction();
    else
        e->ignore();
}

void TreeCanvas::dropEvent(QDropEvent* e) {
    const QMimeData* m = e->mimeData();
    NodeItem* target = nodeItemAt(e->position().toPoint());
    const int node = target ? target->treeNode() : -1;
    if (m->hasFormat(kNodeMime)) {
        if (node < 0) return e->ignore();
        const QString name = QString::fromUtf8(m->data(kNodeMime));
        const QRectF box = target->rect();
        const double x = target->mapFromScene(mapToScene(e->position().toPoint())).x();
        if (x < box.left() + box.width() / 4)
            emit nodeDroppedBeside(name, node, false);
        else if (x > box.right() - box.width() / 4)
            emit nodeDroppedBeside(name, node, true);
        else
            emit nodeDropped(name, node);
    } else if (m->hasFormat(kTypeMime)) {
        emit typeDropped(QString::fromUtf8(m->data(kTypeMime)), node);
    } else {
        return e->ignore();
    }
    e->acceptProposedAction();
}

void TreeCanvas::resizeEvent(QResizeEvent* e) {
    QGraphicsView::resizeEvent(e);
    overview_->viewMoved();
    // Until the user has moved the view, the whole tree stays in sight as the window settles.
    if (autoFit_) fitToWindow();
}

} // namespace tp::ui
