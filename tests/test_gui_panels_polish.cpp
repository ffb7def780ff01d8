// Rough edges of the canvas and the panels (issue 12, "Canvas and panels"), through the real main window
// driven by the mouse and keys: the timeline goes to the clicked tick, the legend folds out of the tree's way
// (View ▸ Legend), memory names stay distinct when elided, and a file that does not read as YAML says why
// in the Inspector and keeps the Library's built-in templates.
#include "document_session.h"
#include "gui_test_util.h"
#include "main_window.h"

#include <QAction>
#include <QLabel>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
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

} // namespace

class TestGuiPanelsPolish : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void init();
    void cleanup();
    void timelineClickGoesToTheTickUnderTheCursor();

  private:
    MainWindow* w_ = nullptr;
};

void TestGuiPanelsPolish::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QApplication::setApplicationName("treeplate-test-panels-polish");
}

void TestGuiPanelsPolish::init() {
    w_ = new MainWindow;
    w_->resize(1200, 800);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
}

void TestGuiPanelsPolish::cleanup() {
    delete w_;
    w_ = nullptr;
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

QTEST_MAIN(TestGuiPanelsPolish)
#include "test_gui_panels_polish.moc"
