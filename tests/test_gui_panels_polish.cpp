// Rough edges of the canvas and the panels (issue 12, "Canvas and panels"), through the real main window
// driven by the mouse and keys: the timeline goes to the clicked tick, the legend folds out of the tree's way
// (View ▸ Legend), memory names stay distinct when elided, and a file that does not read as YAML says why
// in the Inspector and keeps the Library's built-in templates.
#include "canvas_legend.h"
#include "document_session.h"
#include "gui_test_util.h"
#include "inspector_panel.h"
#include "library_panel.h"
#include "main_window.h"
#include "memory_model.h"
#include "memory_name_delegate.h"
#include "memory_panel.h"
#include "node_item.h"
#include "overview_map.h"
#include "text_sync.h"
#include "tree_canvas.h"
#include "tree_scene.h"
#include "yaml_editor.h"

#include <QAction>
#include <QLabel>
#include <QHeaderView>
#include <QSettings>
#include <QTableView>
#include <QToolTip>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using namespace tp::testutil;

namespace {

// Where a user clicks to mean tick `v`: the centre of the handle's place for that value.
QPoint timelinePoint(QSlider* s, int v) {
    QStyleOptionSlider opt;
    opt.initFrom(s);
    opt.orientation = s->orientation();
    opt.minimum = s->minimum();
    opt.maximum = s->maximum();
    opt.sliderPosition = opt.sliderValue = s->value();
    const QRect groove = s->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, s);
    const QRect handle = s->style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, s);
    const int x = groove.x() + handle.width() / 2 +
                  QStyle::sliderPositionFromValue(s->minimum(), s->maximum(), v, groove.width() - handle.width());
    return {x, s->rect().center().y()};
}

CanvasLegend* legendOf(MainWindow* w) {
    return qobject_cast<CanvasLegend*>(w->canvas()->legend());
}

// The nodes drawn under `r` (the canvas's coordinates), by name.
QStringList nodesUnder(TreeCanvas* canvas, QRect r) {
    QStringList out;
    for (const NodeItem* n : canvas->treeScene()->nodeItems()) {
        const QRect box = canvas->mapFromScene(n->sceneBoundingRect()).boundingRect().translated(
            canvas->viewport()->pos());
        if (box.intersects(r) && canvas->viewport()->geometry().intersects(box)) out << n->name();
    }
    return out;
}

QString inspectorNote(MainWindow* w) {
    auto* note = w->inspectorPanel()->content()->findChild<QLabel*>("inspectorNote");
    return note && note->isVisible() ? note->text() : QString();
}

// The Library's groups as shown, each with its entries: "Built-in templates: latch, ...".
QStringList libraryGroups(MainWindow* w) {
    QStringList out;
    QTreeWidget* list = w->libraryPanel()->list();
    for (int g = 0; g < list->topLevelItemCount(); ++g) {
        QTreeWidgetItem* group = list->topLevelItem(g);
        if (group->isHidden()) continue;
        QStringList names;
        for (int i = 0; i < group->childCount(); ++i) names << group->child(i)->text(0);
        out << group->text(0) + ": " + names.join(", ");
    }
    return out;
}

} // namespace

class TestGuiPanelsPolish : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void init();
    void cleanup();
    void legendOpenWhereItHidesNothing();
    void legendFoldsOverTheTreeAndOpensOnHover();
    void legendKeepsClearOfTheOverview();
    void viewMenuHidesTheLegendForGood();
    void memoryNamesStayDistinctWhenElided();
    void timelineClickGoesToTheTickUnderTheCursor();
    void unreadableFileSaysWhyAndKeepsTheLibrary();
    void typingThatDoesNotReadSaysWhere();

  private:
    MainWindow* w_ = nullptr;
};

void TestGuiPanelsPolish::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setApplicationName("treeplate-test-panels-polish");
}

void TestGuiPanelsPolish::init() {
    QSettings().remove("view");
    w_ = new MainWindow;
    w_->resize(1200, 800);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
}

void TestGuiPanelsPolish::cleanup() {
    delete w_;
    w_ = nullptr;
}

void TestGuiPanelsPolish::legendOpenWhereItHidesNothing() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    CanvasLegend* legend = legendOf(w_);
    QVERIFY(legend && legend->isVisible());
    QVERIFY(legend->isOpen());
    QCOMPARE(legend->size(), legend->openSize());
    const QRect vp = w_->canvas()->viewport()->geometry();
    QVERIFY(vp.contains(legend->geometry()));
    QVERIFY(legend->geometry().bottom() > vp.bottom() - 20 && legend->geometry().left() < vp.left() + 20);
    QVERIFY(nodesUnder(w_->canvas(), legend->geometry()).isEmpty());
    QVERIFY(savePng(w_->canvas(), "legend_open"));
}

void TestGuiPanelsPolish::legendFoldsOverTheTreeAndOpensOnHover() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    TreeCanvas* canvas = w_->canvas();
    CanvasLegend* legend = legendOf(w_);
    // Zoomed in until the tree fills the canvas: the legend would hide nodes, so it folds into a tab.
    canvas->setFocus();
    for (int i = 0; i < 6; ++i) QTest::keyClick(canvas, Qt::Key_Plus, Qt::ControlModifier);
    QVERIFY(canvas->zoom() > 3);
    QTest::mouseMove(canvas->viewport(), canvas->viewport()->rect().center());
    QVERIFY(!legend->isOpen());
    QCOMPARE(legend->size(), legend->foldedSize());
    QVERIFY(legend->width() < legend->openSize().width() / 2);
    const QRect vp = canvas->viewport()->geometry();
    QVERIFY(legend->geometry().bottom() > vp.bottom() - 20 && legend->geometry().left() < vp.left() + 20);
    QVERIFY(savePng(canvas, "legend_folded"));
    // The mouse on the tab opens it; off it, it folds again.
    QTest::mouseMove(legend, legend->rect().center());
    QTRY_VERIFY(legend->isOpen());
    QCOMPARE(legend->size(), legend->openSize());
    QVERIFY(savePng(canvas, "legend_peeked"));
    QTest::mouseMove(canvas->viewport(), canvas->viewport()->rect().center());
    QTRY_VERIFY(!legend->isOpen());
    // A click opens it too (no hover on a touch screen), a second one folds it.
    QTest::mouseClick(legend, Qt::LeftButton, {}, legend->rect().center());
    QVERIFY(legend->isOpen());
    QTest::mouseClick(legend, Qt::LeftButton, {}, QPoint(5, legend->height() - 5));
    QVERIFY(!legend->isOpen());
    // Back to the fitted tree: open again, hiding nothing.
    QTest::keyClick(canvas, Qt::Key_F);
    QTest::mouseMove(canvas->viewport(), canvas->viewport()->rect().topRight() + QPoint(-5, 5));
    QTRY_VERIFY(legend->isOpen());
    QVERIFY(nodesUnder(canvas, legend->geometry()).isEmpty());
}

void TestGuiPanelsPolish::legendKeepsClearOfTheOverview() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    w_->session()->loadText(latchesYaml(200), "/tmp/latches.yaml");
    TreeCanvas* canvas = w_->canvas();
    CanvasLegend* legend = legendOf(w_);
    QWidget* overview = canvas->overview();
    for (int width : {1400, 900, 700, 520}) {
        w_->resize(width, 700);
        QTest::qWait(20);
        QTest::keyClick(canvas, Qt::Key_F);
        QVERIFY2(overview->isVisible(), qPrintable(QString::number(width)));
        QVERIFY2(!legend->geometry().intersects(overview->geometry()),
                 qPrintable(QStringLiteral("%1: legend %2,%3 %4x%5 (%6), overview %7,%8 %9x%10")
                                .arg(width)
                                .arg(legend->x())
                                .arg(legend->y())
                                .arg(legend->width())
                                .arg(legend->height())
                                .arg(legend->isOpen() ? "open" : "folded")
                                .arg(overview->x())
                                .arg(overview->y())
                                .arg(overview->width())
                                .arg(overview->height())));
        const QStringList hidden = nodesUnder(canvas, legend->geometry());
        QVERIFY2(hidden.isEmpty() || !legend->isOpen(), qPrintable(hidden.join(", ")));
        if (legend->isOpen()) QVERIFY(hidden.isEmpty());
    }
    QVERIFY(savePng(canvas, "legend_with_overview"));
}

void TestGuiPanelsPolish::viewMenuHidesTheLegendForGood() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    auto* show = w_->findChild<QAction*>("showLegend");
    QVERIFY(show && show->isCheckable() && show->isChecked());
    show->trigger();
    QVERIFY(!legendOf(w_)->isVisible());
    QVERIFY(!show->isChecked());
    // Remembered: the next window starts without it.
    delete w_;
    w_ = new MainWindow;
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(w_->openFile(example("latch.yaml")));
    show = w_->findChild<QAction*>("showLegend");
    QVERIFY(!show->isChecked());
    QVERIFY(!legendOf(w_)->isVisible());
    show->trigger();
    QVERIFY(legendOf(w_)->isVisible());
    QVERIFY(legendOf(w_)->isOpen());
}

void TestGuiPanelsPolish::memoryNamesStayDistinctWhenElided() {
    DocumentSession s;
    QVERIFY(s.loadText("vars:\n"
                       "  __mission_sequence_star_latch_0_mem: 0\n"
                       "  __mission_sequence_star_latch_1_mem: 0\n"
                       "  __other_sequence_star_latch_1_mem: 0\n"
                       "  x: 1\n"
                       "nodes:\n"
                       "  root: {type: action, assign: {x: 2}}\n"));
    MemoryPanel panel(&s);
    panel.resize(330, 220);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QTableView* view = panel.view();
    // The names take the room the values do not need.
    QVERIFY(view->columnWidth(MemoryModel::NameColumn) > view->columnWidth(MemoryModel::ValueColumn));
    auto* delegate = qobject_cast<MemoryNameDelegate*>(view->itemDelegateForColumn(MemoryModel::NameColumn));
    QVERIFY(delegate);
    QStringList shown;
    for (const char* name : {"__mission_sequence_star_latch_0_mem", "__mission_sequence_star_latch_1_mem",
                             "__other_sequence_star_latch_1_mem"}) {
        const QModelIndex i = panel.indexOf(name, MemoryModel::NameColumn);
        QVERIFY(i.isValid());
        const QString text = delegate->shownText(i);
        QVERIFY2(text != QLatin1String(name), qPrintable(text)); // the column is too narrow for it
        QVERIFY2(QFontMetrics(view->font()).horizontalAdvance(text) <= view->visualRect(i).width(),
                 qPrintable(text));
        shown << text;
        // Hovering shows the whole name.
        const QPoint at = view->visualRect(i).center();
        QHelpEvent help(QEvent::ToolTip, at, view->viewport()->mapToGlobal(at));
        QCoreApplication::sendEvent(view->viewport(), &help);
        QTRY_COMPARE(QToolTip::text(), QString::fromLatin1(name));
        QToolTip::hideText();
    }
    // Each reads as itself: the two latches by their ends, the two instances by their starts.
    QVERIFY2(shown.removeDuplicates() == 0, qPrintable(shown.join(" | ")));
    QVERIFY2(shown[0].endsWith("_0_mem") && shown[1].endsWith("_1_mem"), qPrintable(shown.join(" | ")));
    QVERIFY2(shown[1].startsWith("__mi") && shown[2].startsWith("__ot"), qPrintable(shown.join(" | ")));
    QCOMPARE(delegate->shownText(panel.indexOf("x", MemoryModel::NameColumn)), QString("x"));
    QVERIFY(savePng(&panel, "memory_long_names"));
}

void TestGuiPanelsPolish::timelineClickGoesToTheTickUnderTheCursor() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    for (int i = 0; i < 6; ++i) QTest::keyClick(w_, Qt::Key_F10);
    QSlider* timeline = w_->timeline();
    QCOMPARE(timeline->maximum(), 6);
    QTest::mouseClick(timeline, Qt::LeftButton, {}, timelinePoint(timeline, 2));
    QCOMPARE(w_->session()->shownTick(), std::size_t(2));
    // Not a page towards it: the tick under the cursor, forwards and backwards.
    QTest::mouseClick(timeline, Qt::LeftButton, {}, timelinePoint(timeline, 4));
    QCOMPARE(w_->session()->shownTick(), std::size_t(4));
    QCOMPARE(w_->tickLabel()->text(), QString("tick 4 / 6"));
    QTest::mouseClick(timeline, Qt::LeftButton, {}, timelinePoint(timeline, 1));
    QCOMPARE(w_->session()->shownTick(), std::size_t(1));
    // A press on the groove grabs the handle there: dragging goes on from it.
    QTest::mousePress(timeline, Qt::LeftButton, {}, timelinePoint(timeline, 3));
    QCOMPARE(w_->session()->shownTick(), std::size_t(3));
    QMouseEvent move(QEvent::MouseMove, timelinePoint(timeline, 5), timeline->mapToGlobal(timelinePoint(timeline, 5)),
                     Qt::NoButton, Qt::LeftButton, {});
    QApplication::sendEvent(timeline, &move);
    QTest::mouseRelease(timeline, Qt::LeftButton, {}, timelinePoint(timeline, 5));
    QCOMPARE(w_->session()->shownTick(), std::size_t(5));
}

void TestGuiPanelsPolish::unreadableFileSaysWhyAndKeepsTheLibrary() {
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.yaml");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("nodes:\n  a:\n    type: action\n    assign: {x: 1\n");
    f.close();
    w_->openFile(path);
    QVERIFY(!w_->session()->document());
    // Not "No file is open.": what is wrong and where, and what to do.
    const QString note = inspectorNote(w_);
    QVERIFY2(note.contains("does not read (line 5, column 1: YAML syntax error: end of map flow not found)"), qPrintable(note));
    QVERIFY(note.contains("YAML Text"));
    QVERIFY(!note.contains("No file is open"));
    // The built-in templates are there to be used once it reads.
    const QStringList groups = libraryGroups(w_);
    QVERIFY2(groups.filter(QRegularExpression("^Built-in templates: .*latch")).size() == 1,
             qPrintable(groups.join(" | ")));
    QVERIFY(groups.first().startsWith("Node types: sequence"));

    // Fixed in the text, it reads: the usual hint, the library as before.
    QPlainTextEdit* text = w_->textEditor();
    text->setFocus();
    QTest::keyClick(text, Qt::Key_End, Qt::ControlModifier);
    QTest::keyClick(text, Qt::Key_Backspace); // the line end
    QTest::keyClicks(text, "}");
    QTest::keyClick(text, Qt::Key_Return);
    w_->textSync()->flush();
    w_->session()->settle();
    QVERIFY(w_->session()->document());
    QTRY_COMPARE(inspectorNote(w_), QString("Select a node to edit it here."));
    QVERIFY(libraryGroups(w_).filter("Built-in templates").size() == 1);
}

void TestGuiPanelsPolish::typingThatDoesNotReadSaysWhere() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    const QStringList before = libraryGroups(w_);
    QVERIFY(before.filter("Templates of this file: latch").size() == 1);
    QPlainTextEdit* text = w_->textEditor();
    text->setFocus();
    QTest::keyClick(text, Qt::Key_End, Qt::ControlModifier);
    QTest::keyClicks(text, "bad: [");
    QTest::keyClick(text, Qt::Key_Return);
    w_->textSync()->flush();
    w_->session()->settle();
    QVERIFY(w_->session()->textHasErrors());
    // Nothing selected: the note says the text does not read, where, and that the canvas is the last good
    // tree (not "Select a node").
    QTRY_VERIFY(inspectorNote(w_).contains("does not read (line"));
    QVERIFY(inspectorNote(w_).contains("last good tree"));
    // The last good version's templates stay listed.
    QCOMPARE(libraryGroups(w_), before);
    // A node selected: the form of the last good tree, with the same note above it.
    w_->session()->selectByName("c");
    QTRY_VERIFY(inspectorNote(w_).contains("does not read (line"));
}

QTEST_MAIN(TestGuiPanelsPolish)
#include "test_gui_panels_polish.moc"
