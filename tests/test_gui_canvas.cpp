// The tree canvas (TreeScene, TreeCanvas and their items) driven for real under the offscreen platform:
// the two views of a templated node, layout order, state colours through a run, collapsed counts, mouse,
// keys, menus, zoom, the view staying put across toggles, speed on large trees, and PNGs to look at.
#include "colors.h"
#include "document_session.h"
#include "edge_item.h"
#include "frame_item.h"
#include "gui_test_util.h"
#include "node_item.h"
#include "tree_canvas.h"
#include "tree_scene.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMenu>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>

#include <memory>
#include <random>

using namespace tp;
using namespace tp::ui;
using namespace tp::testutil;

namespace {

// A random behavior tree of about `n` nodes: controls with 2..4 children, conditions on four inputs, and a
// sample list that makes it run different paths.
QString randomTreeYaml(int n, unsigned seed) {
    std::mt19937 rng(seed);
    const char* controls[] = {"sequence", "selector", "skipper", "parallel"};
    QString nodes;
    int next = 1;
    std::vector<int> frontier{0};
    std::vector<std::vector<int>> children(1);
    while (next < n && !frontier.empty()) {
        const std::size_t pick = std::uniform_int_distribution<std::size_t>(0, frontier.size() - 1)(rng);
        const int v = frontier[pick];
        frontier[pick] = frontier.back();
        frontier.pop_back();
        const int k = std::uniform_int_distribution<int>(2, 4)(rng);
        for (int i = 0; i < k && next < n; ++i) {
            children[v].push_back(next);
            children.emplace_back();
            frontier.push_back(next++);
        }
    }
    for (int v = 0; v < next; ++v) {
        if (!children[v].empty()) {
            QStringList c;
            for (int x : children[v]) c << QStringLiteral("n%1").arg(x);
            nodes += QStringLiteral("  n%1: {type: %2, children: [%3]}\n")
                         .arg(v)
                         .arg(QLatin1String(controls[rng() % 4]))
                         .arg(c.join(QStringLiteral(", ")));
        } else {
            const int var = static_cast<int>(rng() % 4);
            nodes += QStringLiteral("  n%1: {type: condition, S: in%2 > %3, F: in%2 < %4, R: default}\n")
                         .arg(v)
                         .arg(var)
                         .arg(rng() % 50 + 50)
                         .arg(rng() % 30);
        }
    }
    QString samples = QStringLiteral("samples:\n");
    for (int t = 0; t < 20; ++t)
        samples += QStringLiteral("  - {in0: %1, in1: %2, in2: %3, in3: %4}\n")
                       .arg(rng() % 100)
                       .arg(rng() % 100)
                       .arg(rng() % 100)
                       .arg(rng() % 100);
    return QStringLiteral("vars: {in0: 0, in1: 0, in2: 0, in3: 0}\nnodes:\n") + nodes + samples;
}

QPointF viewportPosOf(const TreeCanvas& canvas, const NodeItem* item) {
    return canvas.viewportTransform().map(item->mapToScene(QPointF(0, item->rect().top())));
}

QPoint viewportCenterOf(const TreeCanvas& canvas, const NodeItem* item) {
    return canvas.mapFromScene(item->sceneBoundingRect().center());
}

} // namespace

class TestGuiCanvas : public QObject {
    Q_OBJECT

    std::unique_ptr<DocumentSession> session;
    std::unique_ptr<TreeCanvas> canvas;

    TreeScene* scene() const { return canvas->treeScene(); }
    int node(const char* name) const { return session->tree().find(name); }
    NodeItem* item(const char* name) const { return scene()->itemForNode(node(name)); }

    void openAndShow(const QString& pathOrYaml, bool isText = false, QSize size = {900, 600}) {
        session = std::make_unique<DocumentSession>();
        canvas = std::make_unique<TreeCanvas>(session.get());
        canvas->resize(size);
        canvas->show();
        QVERIFY(QTest::qWaitForWindowExposed(canvas.get()));
        QVERIFY(isText ? session->loadText(pathOrYaml) : session->open(pathOrYaml));
        QVERIFY(session->hasDocument());
    }

  private slots:
    void cleanup() {
        canvas.reset();
        session.reset();
    }

    // A leaf draws its rules and assignments as written, as many to a line as fit: ABTM's `|` with spaces
    // around it is part of its rule (it was taken for the separator of two rules and dropped).
    void aLeafDrawsALineARule() {
        openAndShow(QStringLiteral(R"(nodes:
  root: {type: sequence, children: [c, a]}
  c: {type: condition, S: x > 1 | y < 2, F: default}
  a: {type: action, assign: {x: x + 1, y: 2}}
)"),
                    true);
        QCOMPARE(item("c")->label(), QStringList({"c", "S: x > 1 | y < 2  F: default"}));
        QCOMPARE(item("a")->label(), QStringList({"a", "x = x + 1  y = 2"}));
    }

    void latchHidden() {
        openAndShow(example("latch.yaml"));
        QCOMPARE(scene()->nodeItems().size(), std::size_t(2));
        NodeItem* ex = item("example");
        NodeItem* c = item("c");
        QVERIFY(ex && c);
        QCOMPARE(ex->kind(), NodeItem::Kind::Instance);
        QVERIFY(ex->instance() >= 0);
        QCOMPARE(scene()->itemForInstance(ex->instance()), ex);
        QCOMPARE(ex->fillColor(), colors::templateFill());
        QVERIFY(!ex->badgeRect().isEmpty());
        QVERIFY(ex->rect().contains(ex->badgeRect()));
        QCOMPARE(ex->label(), QStringList({"<latch>", "example", "child: c"}));
        QCOMPARE(c->kind(), NodeItem::Kind::Node);
        QVERIFY(c->badgeRect().isEmpty());
        QCOMPARE(c->fillColor(), colors::conditionFill());
        QVERIFY(!c->isViewChild());
        QVERIFY(c->label().size() >= 2);
        QCOMPARE(c->label().front(), QStringLiteral("c"));
        QVERIFY(c->label()[1].contains(QStringLiteral("x = 1")));
        // The mask is a member of the hidden instance: not drawn, shown by the instance's item.
        QCOMPARE(scene()->itemForNode(node("_example_mask")), nullptr);
        QCOMPARE(scene()->visibleItemFor(node("_example_mask")), ex);
        QVERIFY(scene()->frameItems().empty());
        QVERIFY(c->pos().y() > ex->pos().y());
        EdgeItem* e = scene()->edgeTo(c);
        QVERIFY(e);
        QCOMPARE(e->from(), ex);
        QCOMPARE(scene()->edgeTo(ex), nullptr);
        // The edge joins the bottom of the parent to the top of the child.
        QVERIFY(std::abs(e->path().pointAtPercent(0).y() - ex->sceneBoundingRect().center().y() -
                         ex->rect().bottom()) < 2);
        QVERIFY(std::abs(e->path().pointAtPercent(1).y() - c->mapToScene(c->rect().topLeft()).y()) < 2);
        QVERIFY(savePng(canvas.get(), QStringLiteral("latch_hidden")));
    }

    void latchExpanded() {
        openAndShow(example("latch.yaml"));
        const int inst = session->tree().instanceByName.at("example");
        session->setInstanceExpanded(inst, true);
        QCOMPARE(scene()->nodeItems().size(), std::size_t(3));
        NodeItem* ex = item("example");
        NodeItem* mask = item("_example_mask");
        NodeItem* c = item("c");
        QVERIFY(ex && mask && c);
        QCOMPARE(ex->kind(), NodeItem::Kind::Node);
        QCOMPARE(ex->nodeType(), NodeType::Skipper);
        QCOMPARE(ex->label().front(), QStringLiteral("=>  example"));
        QCOMPARE(ex->fillColor(), colors::controlFill());
        QCOMPARE(scene()->itemForInstance(inst), nullptr);
        QVERIFY(c->isViewChild());
        QVERIFY(!mask->isViewChild());
        QCOMPARE(c->fillColor(), colors::viewChildFill());
        QCOMPARE(mask->fillColor(), colors::conditionFill());
        // Children below the parent, in order left to right, not overlapping.
        QVERIFY(mask->pos().y() > ex->pos().y());
        QVERIFY(c->pos().y() > ex->pos().y());
        QVERIFY(mask->sceneBoundingRect().right() < c->sceneBoundingRect().left());
        // The frame holds the members and the view child plugged into it, and says which template it is.
        FrameItem* f = scene()->frameFor(inst);
        QVERIFY(f);
        QCOMPARE(scene()->frameItems().size(), std::size_t(1));
        QVERIFY(f->label().contains(QStringLiteral("latch")) &&
                f->label().contains(QStringLiteral("example")));
        QVERIFY(f->outline().contains(ex->mapRectToScene(ex->rect())));
        QVERIFY(f->outline().contains(mask->mapRectToScene(mask->rect())));
        QVERIFY(f->outline().contains(c->mapRectToScene(c->rect())));
        QVERIFY(f->zValue() < scene()->edgeTo(mask)->zValue());
        QVERIFY(!f->badgeRect().isEmpty());
        QVERIFY(savePng(canvas.get(), QStringLiteral("latch_expanded")));
    }

    // SPEC §8: `example` is R, R, S, S, S; on tick 4 the mask decides and `c` is not ticked, so it keeps S.
    void latchRunColours() {
        openAndShow(example("latch.yaml"));
        const int inst = session->tree().instanceByName.at("example");
        // Tick 0: nothing ran, nothing is dimmed.
        QCOMPARE(item("example")->borderColor(), colors::state(State::Undefined));
        QVERIFY(!item("example")->isDimmed());
        session->setInstanceExpanded(inst, true);
        const std::vector<NodeItem*> before = scene()->nodeItems();
        const State expected[] = {State::Running, State::Running, State::Success, State::Success,
                                  State::Success};
        const State expectedC[] = {State::Running, State::Running, State::Success, State::Success,
                                   State::Success};
        for (int t = 0; t < 5; ++t) {
            session->step();
            QCOMPARE(item("example")->state(), expected[t]);
            QCOMPARE(item("example")->borderColor(), colors::state(expected[t]));
            QCOMPARE(item("c")->borderColor(), colors::state(expectedC[t]));
            QVERIFY(!item("example")->isDimmed());
            QCOMPARE(scene()->edgeTo(item("c"))->color().rgb(), colors::state(expectedC[t]).rgb());
            if (t == 3) {
                QVERIFY(item("c")->isDimmed());
                QVERIFY(scene()->edgeTo(item("c"))->isDimmed());
                QVERIFY(!item("_example_mask")->isDimmed());
                QVERIFY(savePng(canvas.get(), QStringLiteral("latch_tick4")));
            } else if (t < 3) {
                QVERIFY(!item("c")->isDimmed());
            }
        }
        // A step only restyles: the same items.
        QCOMPARE(scene()->nodeItems(), before);
        // Hidden again, the instance shows its $name node's state.
        session->setInstanceExpanded(inst, false);
        QCOMPARE(item("example")->kind(), NodeItem::Kind::Instance);
        QCOMPARE(item("example")->borderColor(), colors::state(State::Success));
        session->stepBack();
        session->stepBack();
        session->stepBack();
        QCOMPARE(item("example")->borderColor(), colors::state(State::Running));
    }

    void collapsedCounts() {
        openAndShow(example("latch.yaml"));
        const int inst = session->tree().instanceByName.at("example");
        session->setInstanceExpanded(inst, true);
        session->select(node("example"));
        QTest::keyClick(canvas.get(), Qt::Key_C);
        QVERIFY(session->isCollapsed(node("example")));
        QCOMPARE(scene()->nodeItems().size(), std::size_t(1));
        NodeItem* ex = item("example");
        QVERIFY(ex->isCollapsed());
        QCOMPARE(ex->hiddenCount(), 2);
        QCOMPARE(item("c"), nullptr);
        QCOMPARE(scene()->visibleItemFor(node("c")), ex);
        QVERIFY(ex->label().back().startsWith(QStringLiteral("+2")));
        for (int t = 0; t < 3; ++t) session->step();
        // Tick 3: the mask still saw c running (R), then c succeeded (S).
        QCOMPARE(ex->hiddenStates()[static_cast<int>(State::Running)], 1);
        QCOMPARE(ex->hiddenStates()[static_cast<int>(State::Success)], 1);
        QCOMPARE(ex->label().back(), QStringLiteral("+2 R1 S1"));
        QVERIFY(savePng(canvas.get(), QStringLiteral("latch_collapsed")));
        QTest::keyClick(canvas.get(), Qt::Key_C);
        QCOMPARE(scene()->nodeItems().size(), std::size_t(3));
        QVERIFY(!item("example")->isCollapsed());
    }

    void doubleClickTogglesAndKeepsPosition() {
        openAndShow(example("latch.yaml"));
        NodeItem* ex = item("example");
        const QPointF before = viewportPosOf(*canvas, ex);
        QTest::mouseDClick(canvas->viewport(), Qt::LeftButton, {}, viewportCenterOf(*canvas, ex));
        const int inst = session->tree().instanceByName.at("example");
        QVERIFY(session->isInstanceExpanded(inst));
        QCOMPARE(scene()->nodeItems().size(), std::size_t(3));
        ex = item("example");
        QCOMPARE(ex->kind(), NodeItem::Kind::Node);
        QVERIFY((viewportPosOf(*canvas, ex) - before).manhattanLength() <= 3);
        // Double-click on the expanded root hides it again.
        QTest::mouseDClick(canvas->viewport(), Qt::LeftButton, {}, viewportCenterOf(*canvas, ex));
        QVERIFY(!session->isInstanceExpanded(inst));
        QVERIFY((viewportPosOf(*canvas, item("example")) - before).manhattanLength() <= 3);
        // Double-click on a control node collapses it, and again expands it.
        openAndShow(latchesYaml(3), true);
        NodeItem* root = item("root");
        const QPointF rootBefore = viewportPosOf(*canvas, root);
        QTest::mouseDClick(canvas->viewport(), Qt::LeftButton, {}, viewportCenterOf(*canvas, root));
        QVERIFY(session->isCollapsed(node("root")));
        QCOMPARE(scene()->nodeItems().size(), std::size_t(1));
        QCOMPARE(item("root")->hiddenCount(), 9);
        QVERIFY((viewportPosOf(*canvas, item("root")) - rootBefore).manhattanLength() <= 3);
        QTest::mouseDClick(canvas->viewport(), Qt::LeftButton, {}, viewportCenterOf(*canvas, item("root")));
        QVERIFY(!session->isCollapsed(node("root")));
        QCOMPARE(scene()->nodeItems().size(), std::size_t(7));
        // A double-click on a leaf does nothing.
        QTest::mouseDClick(canvas->viewport(), Qt::LeftButton, {}, viewportCenterOf(*canvas, item("c0")));
        QCOMPARE(scene()->nodeItems().size(), std::size_t(7));
    }

    // A latch on the right of a wide tree, zoomed in: expanding it keeps it where it is on screen although
    // the whole tree is laid out again (and becomes wider).
    void toggleKeepsNodeOnScreen() {
        openAndShow(latchesYaml(8), true, {800, 500});
        canvas->resetZoom();
        NodeItem* l6 = item("l6");
        QVERIFY(l6 && l6->kind() == NodeItem::Kind::Instance);
        // From the far left, scrolled as far as the scene allows: the node is in sight.
        canvas->horizontalScrollBar()->setValue(canvas->horizontalScrollBar()->minimum());
        QVERIFY(!canvas->viewport()->rect().contains(
            canvas->mapFromScene(l6->sceneBoundingRect()).boundingRect()));
        canvas->centerOnNode(node("l6"));
        QVERIFY(canvas->viewport()->rect().contains(
            canvas->mapFromScene(l6->sceneBoundingRect()).boundingRect()));
        const QPointF before = viewportPosOf(*canvas, l6);
        QVERIFY(canvas->viewport()->rect().contains(before.toPoint()));
        // Through the badge.
        const QPoint badge = canvas->mapFromScene(l6->mapToScene(l6->badgeRect().center()));
        QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, badge);
        const int inst = session->tree().instanceByName.at("l6");
        QVERIFY(session->isInstanceExpanded(inst));
        QVERIFY((viewportPosOf(*canvas, item("l6")) - before).manhattanLength() <= 3);
        QVERIFY(savePng(canvas.get(), QStringLiteral("latches_one_expanded")));
        // And back through the frame's badge.
        FrameItem* f = scene()->frameFor(inst);
        QVERIFY(f);
        QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {},
                          canvas->mapFromScene(f->badgeRect().center()));
        QVERIFY(!session->isInstanceExpanded(inst));
        QApplication::processEvents(); // scroll bars that came or went with the relayout have settled
        QVERIFY((viewportPosOf(*canvas, item("l6")) - before).manhattanLength() <= 3);
        // A change from elsewhere (another panel) keeps the selected node in place.
        session->select(node("l5"));
        const QPointF l5 = viewportPosOf(*canvas, item("l5"));
        session->expandAll();
        QVERIFY((viewportPosOf(*canvas, item("l5")) - l5).manhattanLength() <= 3);
    }

    void clickSelects() {
        openAndShow(example("latch.yaml"));
        QSignalSpy spy(session.get(), &DocumentSession::selectionChanged);
        NodeItem* c = item("c");
        QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, viewportCenterOf(*canvas, c));
        QCOMPARE(session->selectedNode(), node("c"));
        QCOMPARE(spy.count(), 1);
        QVERIFY(c->isHighlighted());
        QVERIFY(!item("example")->isHighlighted());
        session->select(node("example"));
        QVERIFY(!c->isHighlighted());
        QVERIFY(item("example")->isHighlighted());
        // A click on the background does not select, it starts panning.
        QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, QPoint(3, 3));
        QCOMPARE(session->selectedNode(), node("example"));
    }

    // Dragging the background pans; dragging from a node does not (it selected the node).
    void dragPans() {
        openAndShow(latchesYaml(8), true, {600, 400});
        canvas->resetZoom();
        canvas->centerOnNode(node("l4"));
        QScrollBar* h = canvas->horizontalScrollBar();
        QVERIFY(h->maximum() > 0);
        const int before = h->value();
        const QPoint empty(300, 380); // below the tree
        QVERIFY(!canvas->nodeItemAt(empty));
        QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, empty);
        QTest::mouseMove(canvas->viewport(), empty + QPoint(-60, 0));
        QTest::mouseMove(canvas->viewport(), empty + QPoint(-120, 0));
        QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, empty + QPoint(-120, 0));
        QCOMPARE(h->value(), before + 120);
        const QPoint onNode = viewportCenterOf(*canvas, item("l4"));
        const int panned = h->value();
        QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, onNode);
        QTest::mouseMove(canvas->viewport(), onNode + QPoint(-60, 0));
        QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, onNode + QPoint(-60, 0));
        QCOMPARE(h->value(), panned);
        QCOMPARE(session->selectedNode(), node("l4"));
    }

    void keysToggleTemplates() {
        openAndShow(example("latch.yaml"));
        const int inst = session->tree().instanceByName.at("example");
        session->select(node("example"));
        canvas->setFocus();
        QTest::keyClick(canvas.get(), Qt::Key_E);
        QVERIFY(session->isInstanceExpanded(inst));
        // From a member, E hides its instance and selects the templated node.
        session->select(node("_example_mask"));
        QTest::keyClick(canvas.get(), Qt::Key_E);
        QVERIFY(!session->isInstanceExpanded(inst));
        QCOMPARE(session->selectedNode(), node("example"));
        // A leaf of the file has nothing to toggle.
        session->select(node("c"));
        QTest::keyClick(canvas.get(), Qt::Key_E);
        QTest::keyClick(canvas.get(), Qt::Key_C);
        QVERIFY(!session->isInstanceExpanded(inst));
        QVERIFY(!session->isCollapsed(node("c")));
    }

    void contextMenuActions() {
        openAndShow(example("latch.yaml"));
        auto names = [](QMenu* m) {
            QStringList out;
            for (QAction* a : m->actions())
                if (!a->isSeparator()) out << a->objectName();
            return out;
        };
        std::unique_ptr<QMenu> menu(canvas->createContextMenu(item("example")));
        QCOMPARE(names(menu.get()), QStringList({"expandTemplate", "collapseSubtree", "expandAll",
                                                 "collapseAll", "fitToWindow"}));
        menu->findChild<QAction*>(QStringLiteral("expandTemplate"))->trigger();
        const int inst = session->tree().instanceByName.at("example");
        QVERIFY(session->isInstanceExpanded(inst));
        menu.reset(canvas->createContextMenu(item("example")));
        QVERIFY(names(menu.get()).contains(QStringLiteral("hideTemplate")));
        menu->findChild<QAction*>(QStringLiteral("collapseSubtree"))->trigger();
        QVERIFY(session->isCollapsed(node("example")));
        menu.reset(canvas->createContextMenu(item("example")));
        QVERIFY(names(menu.get()).contains(QStringLiteral("expandSubtree")));
        menu->findChild<QAction*>(QStringLiteral("expandSubtree"))->trigger();
        // A leaf: no template, no subtree.
        menu.reset(canvas->createContextMenu(item("c")));
        QCOMPARE(names(menu.get()), QStringList({"expandAll", "collapseAll", "fitToWindow"}));
        menu->findChild<QAction*>(QStringLiteral("collapseAll"))->trigger();
        QVERIFY(!session->isInstanceExpanded(inst));
    }

    void zoomAndFit() {
        openAndShow(randomTreeYaml(300, 7), true, {800, 500});
        // A tree larger than the window is fitted when it opens.
        QVERIFY(canvas->zoom() < 1.0);
        const double fitted = canvas->zoom();
        canvas->zoomIn();
        QVERIFY(std::abs(canvas->zoom() - fitted * TreeCanvas::kZoomStep) < 1e-9);
        canvas->zoomOut();
        canvas->zoomOut();
        QVERIFY(std::abs(canvas->zoom() - fitted / TreeCanvas::kZoomStep) < 1e-9);
        // Ctrl++ and Ctrl+-.
        QTest::keyClick(canvas.get(), Qt::Key_Plus, Qt::ControlModifier);
        QVERIFY(std::abs(canvas->zoom() - fitted) < 1e-9);
        QTest::keyClick(canvas.get(), Qt::Key_Minus, Qt::ControlModifier);
        QVERIFY(canvas->zoom() < fitted);
        // The wheel zooms about the cursor: the scene point under it stays.
        canvas->resetZoom();
        const QPoint at(600, 150);
        const QPointF sceneAt = canvas->mapToScene(at);
        QWheelEvent wheel(at, canvas->viewport()->mapToGlobal(at), {}, QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(canvas->viewport(), &wheel);
        QVERIFY(std::abs(canvas->zoom() - TreeCanvas::kZoomStep) < 1e-9);
        QVERIFY((canvas->mapFromScene(sceneAt) - at).manhattanLength() <= 2);
        // F fits, but no smaller than readable: this tree is 20 times wider than high, so the root is shown
        // at the top at kReadableZoom.
        QTest::keyClick(canvas.get(), Qt::Key_F);
        QCOMPARE(canvas->zoom(), TreeCanvas::kReadableZoom);
        QVERIFY(canvas->viewport()->rect().contains(
            canvas->mapFromScene(scene()->nodeItems().front()->sceneBoundingRect()).boundingRect()));
        // Shift+F fits the whole tree in the window.
        QTest::keyClick(canvas.get(), Qt::Key_F, Qt::ShiftModifier);
        const QRect shown = canvas->mapFromScene(scene()->contentRect()).boundingRect();
        const QRect vp = canvas->viewport()->rect();
        QVERIFY2(vp.adjusted(-2, -2, 2, 2).contains(shown), qPrintable(QStringLiteral("%1x%2 in %3x%4")
                                                                           .arg(shown.width())
                                                                           .arg(shown.height())
                                                                           .arg(vp.width())
                                                                           .arg(vp.height())));
        QVERIFY(shown.width() >= vp.width() - 3 || shown.height() >= vp.height() - 3);
        QVERIFY(canvas->zoom() < TreeCanvas::kReadableZoom / 4);
        // Ctrl+0 fits as F does; a small tree is shown at 100 %.
        canvas->zoomIn();
        QTest::keyClick(canvas.get(), Qt::Key_0, Qt::ControlModifier);
        QCOMPARE(canvas->zoom(), TreeCanvas::kReadableZoom);
        QTest::keyClick(canvas.get(), Qt::Key_F, Qt::ShiftModifier);
        for (int t = 0; t < 3; ++t) session->step();
        QVERIFY(savePng(canvas.get(), QStringLiteral("random_300_fitted_tick3")));
        openAndShow(example("latch.yaml"));
        QCOMPARE(canvas->zoom(), 1.0);
    }

    void legendInCorner() {
        openAndShow(example("latch.yaml"));
        QWidget* legend = canvas->legend();
        QVERIFY(legend && legend->isVisible());
        QVERIFY(canvas->viewport()->geometry().contains(legend->geometry()));
        // It does not hide the tree at first sight (the latch is drawn above it).
        QVERIFY(!legend->geometry().intersects(
            canvas->mapFromScene(item("c")->sceneBoundingRect()).boundingRect()));
        canvas->setLegendVisible(false);
        QVERIFY(!legend->isVisible());
    }

    void toolTips() {
        openAndShow(example("latch.yaml"));
        const QString inst = scene()->toolTipFor(item("example"));
        QVERIFY(inst.contains(QStringLiteral("<latch>")));
        QVERIFY(inst.contains(QStringLiteral("child: c")));
        const QString c = scene()->toolTipFor(item("c"));
        QVERIFY(c.contains(QStringLiteral("condition")));
        QVERIFY(c.contains(QStringLiteral("S: x = 1")));
        QVERIFY(c.contains(QStringLiteral("F: x = 2")));
        QVERIFY(c.contains(QStringLiteral("R: default")));
    }

    // ABTM's own example: nested templates give nested frames, each inside the one around it.
    void nestedFrames() {
        openAndShow(example("../../../shared/examples/abtm/test_template_parser.yaml"), false, {1400, 800});
        const Tree& tree = session->tree();
        QVERIFY(!tree.instances.empty());
        session->expandAll();
        int nested = 0;
        for (std::size_t i = 0; i < tree.instances.size(); ++i) {
            FrameItem* f = scene()->frameFor(static_cast<int>(i));
            const int parent = tree.instances[i].parentInstance;
            if (!f || parent < 0 || !scene()->frameFor(parent)) continue;
            ++nested;
            QVERIFY(scene()->frameFor(parent)->outline().contains(f->outline().boundingRect().center()));
            QVERIFY(scene()->frameFor(parent)->zValue() < f->zValue());
        }
        QVERIFY(nested > 0);
        for (int t = 0; t < 4; ++t) session->step();
        QVERIFY(savePng(canvas.get(), QStringLiteral("abtm_expanded_tick4")));
        session->collapseAll();
        QVERIFY(savePng(canvas.get(), QStringLiteral("abtm_hidden_tick4")));
        openAndShow(example("sequence_star.yaml"), false, {1000, 500});
        QVERIFY(savePng(canvas.get(), QStringLiteral("sequence_star_hidden")));
        session->expandAll();
        session->step();
        session->step();
        canvas->fitToWindow();
        QVERIFY(savePng(canvas.get(), QStringLiteral("sequence_star_expanded_tick2")));
    }

    // One step on 2,000 nodes well under a frame; 20,000 nodes lay out (tidy) and restyle fast enough.
    void largeTrees() {
        for (int n : {2000, 20000}) {
            openAndShow(randomTreeYaml(n, 3), true, {1200, 800});
            QCOMPARE(scene()->nodeItems().size(), std::size_t(n));
            const double rebuild = scene()->lastRebuildMs(), layout = scene()->lastLayoutMs();
            double worst = 0;
            for (int t = 0; t < 10; ++t) {
                session->step();
                worst = std::max(worst, scene()->lastStateUpdateMs());
            }
            QElapsedTimer paint;
            paint.start();
            canvas->viewport()->repaint();
            const double paintMs = paint.nsecsElapsed() / 1e6;
            QVERIFY(savePng(canvas.get(), QStringLiteral("random_%1_fitted_tick10").arg(n)));
            canvas->resetZoom();
            paint.restart();
            canvas->viewport()->repaint();
            const double paint100 = paint.nsecsElapsed() / 1e6;
            qInfo("%d nodes: rebuild %.1f ms (layout %.1f ms), state update worst %.2f ms, paint fitted %.1f "
                  "ms, "
                  "paint 100%% %.1f ms",
                  n, rebuild, layout, worst, paintMs, paint100);
            if (n == 2000) QVERIFY2(worst < 16, qPrintable(QString::number(worst)));
            QVERIFY2(worst < 100, qPrintable(QString::number(worst)));
            if (n == 20000) QVERIFY2(rebuild < 5000, qPrintable(QString::number(rebuild)));
        }
    }
};

QTEST_MAIN(TestGuiCanvas)
#include "gui_test_util.h"
#include "test_gui_canvas.moc"
