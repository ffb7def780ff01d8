// Big trees through the real window, driven by keys and clicks: 2,000 latches under one node. Fit keeps the
// nodes readable and the overview shows the rest; the wide node's children wrap in rows; Find, the Outline
// and the text cursor bring their node into view; the Outline follows the canvas (hidden/expanded, the
// shown tick's states, the selection) and filters by name.
#include "canvas_view_menu.h"
#include "colors.h"
#include "document_session.h"
#include "errors_panel.h"
#include "find_bar.h"
#include "gui_test_util.h"
#include "main_window.h"
#include "node_item.h"
#include "outline_model.h"
#include "outline_panel.h"
#include "overview_map.h"
#include "tree_canvas.h"
#include "tree_scene.h"
#include "yaml_editor.h"

#include <QAction>
#include <QDockWidget>
#include <QLineEdit>
#include <QMenu>
#include <QScrollBar>
#include <QSortFilterProxyModel>
#include <QTemporaryDir>
#include <QTextBlock>
#include <QTreeView>
#include <QTreeWidget>
#include <QtTest>

using namespace tp;
using namespace tp::ui;

class TestGuiBigTrees : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void init();
    void cleanup();
    void fitKeepsNodesReadable();
    void wideNodeWrapsInRows();
    void findBringsTheMatchIntoView();
    void outlineFilterAndClickSelect();
    void canvasSelectionShowsInOutline();
    void outlineFollowsExpandAndStates();
    void textCursorBringsNodeIntoView();
    void overviewClickMovesTheCanvas();
    void editKeepsTheTreeInView();
    void errorsPanelBringsItsNodeIntoView();
    void breakpointStopBringsItsNodeIntoView();
    void overviewDragMovesTheCanvas();

  private:
    TreeCanvas* canvas() const { return w_->canvas(); }
    int node(const QString& name) const { return w_->session()->tree().find(name.toStdString()); }
    // Where the item drawing `name` is on screen (viewport coordinates), and whether it is all in sight.
    QRect onScreen(const QString& name) const {
        const NodeItem* item = canvas()->treeScene()->visibleItemFor(node(name));
        return item ? canvas()->mapFromScene(item->mapRectToScene(item->rect())).boundingRect() : QRect();
    }
    bool inSight(const QString& name) const {
        const QRect r = onScreen(name);
        return !r.isNull() && canvas()->viewport()->rect().contains(r);
    }
    // Node items drawn wholly inside the viewport.
    int itemsInSight() const {
        int n = 0;
        const QRect vp = canvas()->viewport()->rect();
        for (const NodeItem* item : canvas()->treeScene()->nodeItems())
            n += vp.contains(canvas()->mapFromScene(item->mapRectToScene(item->rect())).boundingRect());
        return n;
    }
    QTreeView* outline() const { return w_->outlinePanel()->view(); }
    QModelIndex outlineRow(const QString& name) const;
    void showOutline();

    QTemporaryDir dir_;
    QString path_;
    MainWindow* w_ = nullptr;
};

void TestGuiBigTrees::initTestCase() {
    QVERIFY(dir_.isValid());
    path_ = dir_.filePath("latches2000.yaml");
    QFile f(path_);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(testutil::latchesYaml(2000).toUtf8());
}

void TestGuiBigTrees::init() {
    w_ = new MainWindow;
    w_->resize(1280, 860);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(w_->openFile(path_));
    QTRY_VERIFY(!canvas()->treeScene()->nodeItems().empty());
    canvas()->setFocus();
    QTest::keyClick(canvas(), Qt::Key_F);
}

void TestGuiBigTrees::cleanup() {
    delete w_;
    w_ = nullptr;
}

QModelIndex TestGuiBigTrees::outlineRow(const QString& name) const {
    const QAbstractItemModel* m = outline()->model();
    const QModelIndexList found =
        m->match(m->index(0, 0), Qt::DisplayRole, name, 1, Qt::MatchExactly | Qt::MatchRecursive);
    return found.isEmpty() ? QModelIndex() : found.first();
}

void TestGuiBigTrees::showOutline() {
    auto* dock = w_->findChild<QDockWidget*>("outlineDock");
    QVERIFY(dock);
    dock->show();
    dock->raise();
    QTRY_VERIFY(outline()->isVisible());
}

// F on a tree far too big for the window: 60 % (names readable), the root at the top with the first row of
// its children under it, and the overview in the corner.
void TestGuiBigTrees::fitKeepsNodesReadable() {
    QVERIFY(canvas()->zoom() >= TreeCanvas::kReadableZoom - 1e-9);
    QVERIFY(inSight("root"));
    QVERIFY2(itemsInSight() >= 20, qPrintable(QString::number(itemsInSight())));
    QVERIFY(canvas()->overview()->isVisible());
    QVERIFY(canvas()->viewport()->rect().contains(
        canvas()->overview()->geometry().translated(-canvas()->viewport()->pos())));
    // Ctrl+0 does the same; zooming out by hand is still possible.
    QTest::keyClick(canvas(), Qt::Key_Minus, Qt::ControlModifier);
    QVERIFY(canvas()->zoom() < TreeCanvas::kReadableZoom);
    QTest::keyClick(canvas(), Qt::Key_0, Qt::ControlModifier);
    QVERIFY(std::abs(canvas()->zoom() - TreeCanvas::kReadableZoom) < 1e-9);
    QVERIFY(testutil::savePng(w_, "big-tree-fitted"));
    // Shift+F (View ▸ Fit Whole Tree): all of it in the window, however small; no overview needed.
    QTest::keyClick(canvas(), Qt::Key_F, Qt::ShiftModifier);
    QVERIFY(canvas()->zoom() < TreeCanvas::kReadableZoom / 4);
    auto whole = [&] { return canvas()->mapFromScene(canvas()->treeScene()->contentRect()).boundingRect(); };
    // (once the scroll bars of the zoomed-in view are gone)
    QTRY_VERIFY(canvas()->viewport()->rect().adjusted(-2, -2, 2, 2).contains(whole()));
    QVERIFY(!canvas()->overview()->isVisible());
    QTest::keyClick(canvas(), Qt::Key_F);
    QVERIFY(canvas()->overview()->isVisible());
}

// 2,000 children in balanced rows of at most 30 under the root, not a 2,000-box strip; View ▸ Wide Nodes
// switches to one row and back.
void TestGuiBigTrees::wideNodeWrapsInRows() {
    const QRectF wrapped = canvas()->treeScene()->contentRect();
    QVERIFY2(wrapped.width() < 30 * 200, qPrintable(QString::number(wrapped.width())));
    const QRect first = onScreen("l0"), second = onScreen("l1"), row2 = onScreen("l30");
    QCOMPARE(first.top(), second.top());
    QVERIFY(row2.top() > first.bottom());
    QVERIFY(std::abs(row2.left() - first.left()) < 10); // a column (each box centred over its child)
    auto* strip = w_->findChild<QAction*>("wideStrip");
    QVERIFY(strip);
    strip->trigger();
    QVERIFY(canvas()->treeScene()->contentRect().width() > 2000 * 60);
    QCOMPARE(onScreen("l30").top(), onScreen("l0").top());
    w_->findChild<QAction*>("wideRows")->trigger();
    QCOMPARE(canvas()->treeScene()->contentRect(), wrapped);
}

// Ctrl+F, `l1000`: the canvas goes to l1000 at a readable size; Enter: to its member _l1000_mask, which is
// drawn by expanding l1000.
void TestGuiBigTrees::findBringsTheMatchIntoView() {
    QTest::keyClick(canvas(), Qt::Key_Minus, Qt::ControlModifier); // zoomed out below readable
    QTest::keyClick(canvas(), Qt::Key_Minus, Qt::ControlModifier);
    QTest::keyClick(w_, Qt::Key_F, Qt::ControlModifier);
    QLineEdit* find = w_->findBar()->lineEdit();
    QTRY_VERIFY(find->hasFocus());
    QTest::keyClicks(find, "l1000");
    QCOMPARE(w_->session()->selectedNode(), node("l1000"));
    QVERIFY(inSight("l1000"));
    QVERIFY(canvas()->zoom() >= TreeCanvas::kReadableZoom - 1e-9);
    QVERIFY(testutil::savePng(w_, "big-tree-find-l1000"));
    QTest::keyClick(find, Qt::Key_Return);
    QCOMPARE(w_->findBar()->statusText().left(6), QString("2 of 2"));
    QCOMPARE(w_->session()->selectedNode(), node("_l1000_mask"));
    QTRY_VERIFY(canvas()->treeScene()->itemForNode(node("_l1000_mask")));
    QVERIFY(inSight("_l1000_mask"));
}

// Typing in the Outline's filter leaves the matches (and their ancestors); a click on a row selects its node
// and the canvas goes there.
void TestGuiBigTrees::outlineFilterAndClickSelect() {
    showOutline();
    QVERIFY(!inSight("l1500"));
    QLineEdit* filter = w_->outlinePanel()->filter();
    QTest::mouseClick(filter, Qt::LeftButton);
    QTest::keyClicks(filter, "l1500");
    const QAbstractItemModel* m = outline()->model();
    QCOMPARE(m->rowCount(), 1);               // the root
    QCOMPARE(m->rowCount(m->index(0, 0)), 1); // l1500 alone
    const QModelIndex row = outlineRow("l1500");
    QVERIFY(row.isValid());
    QCOMPARE(row.siblingAtColumn(OutlineModel::Kind).data().toString(), QString("<latch>"));
    QCOMPARE(row.siblingAtColumn(OutlineModel::Template).data().toString(), QString("latch"));
    const QRect r = outline()->visualRect(row);
    QVERIFY(!r.isEmpty());
    QTest::mouseClick(outline()->viewport(), Qt::LeftButton, {}, r.center());
    QCOMPARE(w_->session()->selectedNode(), node("l1500"));
    QVERIFY(inSight("l1500"));
    // Clearing the filter keeps the row current.
    filter->clear();
    QCOMPARE(outline()->currentIndex().data().toString(), QString("l1500"));
}

// A click on a node of the canvas (one in sight) makes its row current (scrolled to) in the Outline.
void TestGuiBigTrees::canvasSelectionShowsInOutline() {
    showOutline();
    QString name; // a node of the first row in sight
    for (int i = 0; i < 30 && name.isEmpty(); ++i)
        if (inSight(QStringLiteral("l%1").arg(i))) name = QStringLiteral("l%1").arg(i);
    QVERIFY(!name.isEmpty());
    const QRect r = onScreen(name);
    const double zoom = canvas()->zoom();
    const QPoint scroll(canvas()->horizontalScrollBar()->value(), canvas()->verticalScrollBar()->value());
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, r.center());
    QCOMPARE(w_->session()->selectedNode(), node(name));
    QCOMPARE(outline()->currentIndex().data().toString(), name);
    QVERIFY(outline()->viewport()->rect().intersects(outline()->visualRect(outline()->currentIndex())));
    // The canvas did not move for a click on it.
    QCOMPARE(canvas()->zoom(), zoom);
    QCOMPARE(QPoint(canvas()->horizontalScrollBar()->value(), canvas()->verticalScrollBar()->value()),
             scroll);
}

// Expanding l2 on the canvas (E) gives its row the members; F10 colours the marks with the shown tick.
void TestGuiBigTrees::outlineFollowsExpandAndStates() {
    showOutline();
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, onScreen("l2").center());
    QCOMPARE(outlineRow("l2").siblingAtColumn(OutlineModel::Kind).data().toString(), QString("<latch>"));
    QCOMPARE(outline()->model()->rowCount(outlineRow("l2")), 1); // hidden: its child c2
    QTest::keyClick(canvas(), Qt::Key_E);
    const QModelIndex l2 = outlineRow("l2");
    QCOMPARE(l2.siblingAtColumn(OutlineModel::Kind).data().toString(), QString("skipper"));
    QCOMPARE(outline()->model()->rowCount(l2), 2); // _l2_mask, c2
    QCOMPARE(outline()->model()->index(0, 0, l2).data().toString(), QString("_l2_mask"));

    auto markColour = [&](const QString& name) {
        const QPixmap pm = outlineRow(name).data(Qt::DecorationRole).value<QPixmap>();
        return pm.toImage().pixelColor(pm.width() / 2, pm.height() / 2);
    };
    QCOMPARE(markColour("c0"), QColor(Qt::transparent)); // hollow: not run yet
    canvas()->setFocus();
    QTest::keyClick(w_, Qt::Key_F10);
    QCOMPARE(w_->session()->shownTick(), std::size_t(1));
    QCOMPARE(w_->session()->shownState(node("c0")), State::Success); // x = 0
    QCOMPARE(markColour("c0"), colors::state(State::Success));
    QCOMPARE(markColour("root"), colors::state(w_->session()->shownState(node("root"))));
    // Tick 2: the latch l0 holds its S without ticking c0: hollow, as the canvas dims it.
    QTest::keyClick(w_, Qt::Key_F10);
    QCOMPARE(w_->session()->shownTick(), std::size_t(2));
    QVERIFY(!w_->session()->tickedInShownTick(node("c0")));
    QCOMPARE(markColour("c0"), QColor(Qt::transparent));
    QCOMPARE(markColour("l0"), colors::state(w_->session()->shownState(node("l0"))));
}

// Clicking into the text on `l1700:` selects l1700 and the canvas goes there.
void TestGuiBigTrees::textCursorBringsNodeIntoView() {
    QVERIFY(!inSight("l1700"));
    YamlEditor* text = w_->textEditor();
    const QTextBlock block = text->document()->find(QStringLiteral("  l1700:")).block();
    QVERIFY(block.isValid());
    QTextCursor at(block);
    at.movePosition(QTextCursor::Right, QTextCursor::MoveAnchor, 4);
    text->setTextCursor(at); // puts the line in view; the click is what the user does
    QTest::mouseClick(text->viewport(), Qt::LeftButton, {}, text->cursorRect(at).center());
    QTRY_COMPARE(w_->session()->selectedNode(), node("l1700"));
    QVERIFY(inSight("l1700"));
}

// A click in the overview centres the canvas on that point of the tree.
void TestGuiBigTrees::overviewClickMovesTheCanvas() {
    OverviewMap* map = canvas()->overview();
    QVERIFY(map->isVisible());
    const QPoint target(map->width() / 2, map->height() * 2 / 3);
    QTest::mouseClick(map, Qt::LeftButton, {}, target);
    const QPointF wanted = map->toScene(target);
    const QPointF centre = canvas()->mapToScene(canvas()->viewport()->rect().center());
    QVERIFY2(std::abs(centre.x() - wanted.x()) < 5 && std::abs(centre.y() - wanted.y()) < 5,
             qPrintable(
                 QString("%1,%2 vs %3,%4").arg(centre.x()).arg(centre.y()).arg(wanted.x()).arg(wanted.y())));
    QVERIFY(map->frameRect().contains(target));
    // Off in View ▸ Overview.
    w_->findChild<QAction*>("showOverview")->trigger();
    QVERIFY(!map->isVisible());
    w_->findChild<QAction*>("showOverview")->trigger();
    QVERIFY(map->isVisible());
}

// Alt+Down moves c0 to the end of its siblings; the canvas keeps c0 where it was on screen, but not at the
// price of the tree: one that fits stays whole in view.
void TestGuiBigTrees::editKeepsTheTreeInView() {
    const QString path = dir_.filePath("three.yaml");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("nodes:\n  root: {type: sequence, children: [c0, c1, c2]}\n"
            "  c0: {type: condition, S: x = 0}\n  c1: {type: condition, S: x = 1}\n"
            "  c2: {type: condition, S: x = 2}\n");
    f.close();
    QVERIFY(w_->openFile(path));
    QTRY_COMPARE(canvas()->treeScene()->nodeItems().size(), std::size_t(4));
    auto treeShown = [&] {
        return canvas()
            ->viewport()
            ->rect()
            .adjusted(-3, -3, 3, 3)
            .contains(canvas()->mapFromScene(canvas()->treeScene()->contentRect()).boundingRect());
    };
    QTRY_VERIFY(treeShown());
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, onScreen("c0").center());
    QCOMPARE(w_->session()->selectedNode(), node("c0"));
    auto place = [&] {
        const std::vector<int>& kids = w_->session()->tree().nodes[w_->session()->tree().root].children;
        return int(std::find(kids.begin(), kids.end(), node("c0")) - kids.begin());
    };
    for (int i = 1; i <= 2; ++i) {
        QTest::keyClick(canvas(), Qt::Key_Down, Qt::AltModifier);
        QTRY_COMPARE(place(), i);
    }
    QTRY_VERIFY(treeShown());
    QVERIFY(inSight("c0"));
}

// A warning about c1900 in the Errors panel (a condition's children are ignored): activating its row
// (double-click) selects c1900 and the canvas goes there at a readable size.
void TestGuiBigTrees::errorsPanelBringsItsNodeIntoView() {
    QString text = testutil::latchesYaml(2000);
    text.replace("  c1900: {type: condition, S: x = 1900, R: default}",
                 "  c1900: {type: condition, S: x = 1900, R: default, children: [c0]}");
    const QString path = dir_.filePath("warned.yaml");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text.toUtf8());
    f.close();
    QVERIFY(w_->openFile(path));
    QTRY_VERIFY(!canvas()->treeScene()->nodeItems().empty());
    QVERIFY(!inSight("c1900"));
    QTreeWidget* list = w_->errorsPanel()->list();
    auto* dock = w_->findChild<QDockWidget*>("errorsDock");
    dock->show();
    dock->raise();
    QTRY_VERIFY(list->isVisible());
    QTreeWidgetItem* row = nullptr;
    for (int i = 0; i < list->topLevelItemCount() && !row; ++i)
        for (int c = 0; c < list->columnCount(); ++c)
            if (list->topLevelItem(i)->text(c).contains("children are ignored")) row = list->topLevelItem(i);
    QVERIFY2(row, "no row about c1900's children");
    list->scrollToItem(row);
    const QRect r = list->visualItemRect(row);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, r.center());
    QTest::mouseDClick(list->viewport(), Qt::LeftButton, {}, r.center());
    QTRY_COMPARE(w_->session()->selectedNode(), node("c1900"));
    QVERIFY(inSight("c1900"));
    QVERIFY(canvas()->zoom() >= TreeCanvas::kReadableZoom - 1e-9);
}

// Zoomed out to a grey band, Run (F5) stops at a breakpoint on c2 (S at tick 3): the canvas shows c2 at a
// readable size.
void TestGuiBigTrees::breakpointStopBringsItsNodeIntoView() {
    QTest::keyClick(canvas(), Qt::Key_F, Qt::ShiftModifier);
    QVERIFY(canvas()->zoom() < TreeCanvas::kReadableZoom / 4);
    Breakpoint b;
    b.node = node("c2");
    b.kind = Breakpoint::Kind::BecomesSuccess;
    w_->session()->addBreakpoint(b);
    w_->session()->setRate(0);
    canvas()->setFocus();
    QTest::keyClick(w_, Qt::Key_F5);
    QTRY_VERIFY(!w_->session()->isRunning());
    QCOMPARE(w_->session()->shownState(node("c2")), State::Success);
    QVERIFY(inSight("c2"));
    QVERIFY(canvas()->zoom() >= TreeCanvas::kReadableZoom - 1e-9);
}

// Dragging in the overview moves the canvas along with the mouse.
void TestGuiBigTrees::overviewDragMovesTheCanvas() {
    OverviewMap* map = canvas()->overview();
    QVERIFY(map->isVisible());
    const QPoint from(map->width() / 2, map->height() / 3), to(map->width() / 2, map->height() * 2 / 3);
    QTest::mousePress(map, Qt::LeftButton, {}, from);
    QTest::mouseMove(map, to);
    QTest::mouseRelease(map, Qt::LeftButton, {}, to);
    const QPointF wanted = map->toScene(to);
    const QPointF centre = canvas()->mapToScene(canvas()->viewport()->rect().center());
    QVERIFY2(std::abs(centre.y() - wanted.y()) < 5,
             qPrintable(QString("%1 vs %2").arg(centre.y()).arg(wanted.y())));
}

QTEST_MAIN(TestGuiBigTrees)
#include "test_gui_big_trees.moc"
