// The real main window, driven as a user would (offscreen): open the Latch example, step with F10 and
// check every item's state and colour, toggle the templated node, step back and jump on the timeline
// and check the memory panel, a breakpoint stopping a run, a broken file's errors. Each major state is
// saved as a PNG (TREEPLATE_ARTIFACTS, default <tmp>/treeplate-artifacts).
#include "colors.h"
#include "document_session.h"
#include "errors_panel.h"
#include "gui_test_util.h"
#include "main_window.h"
#include "memory_model.h"
#include "memory_panel.h"
#include "node_item.h"
#include "tree_canvas.h"
#include "tree_scene.h"

#include <QAction>
#include <QDir>
#include <QLabel>
#include <QSlider>
#include <QTemporaryDir>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using namespace tp::testutil;

namespace {} // namespace

class TestGuiMainWindow : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void opensTheLatchExample();
    void stepsFourTicksWithStateColours();
    void togglesTheTemplatedNode();
    void stepBackAndTimelineShowThatTick();
    void breakpointStopsTheRun();
    void brokenFileShowsItsErrors();

  private:
    int node(const char* name) const { return w_->session()->tree().find(name); }
    NodeItem* item(const char* name) const { return w_->canvas()->treeScene()->itemForNode(node(name)); }
    double memoryValue(const QString& name) const {
        QModelIndex i = w_->memoryPanel()->indexOf(name, MemoryModel::ValueColumn);
        return i.data(MemoryModel::NumberRole).toDouble();
    }
    bool memoryChanged(const QString& name) const {
        QModelIndex i = w_->memoryPanel()->indexOf(name, MemoryModel::ValueColumn);
        return i.data(MemoryModel::ChangedRole).toBool();
    }

    MainWindow* w_ = nullptr;
};

void TestGuiMainWindow::init() {
    w_ = new MainWindow;
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(w_->openFile(example("latch.yaml")));
}

void TestGuiMainWindow::cleanup() {
    delete w_;
    w_ = nullptr;
}

void TestGuiMainWindow::opensTheLatchExample() {
    QVERIFY(w_->windowTitle().contains("latch.yaml"));
    QCOMPARE(w_->canvas()->treeScene()->nodeItems().size(), std::size_t(2));
    NodeItem* ex = item("example");
    QVERIFY(ex);
    QCOMPARE(ex->kind(), NodeItem::Kind::Instance);
    QCOMPARE(ex->fillColor(), colors::templateFill());
    QCOMPARE(item("c")->fillColor(), colors::conditionFill());
    QCOMPARE(ex->borderColor(), colors::state(State::Undefined));
    QCOMPARE(w_->tickLabel()->text(), QString("tick 0 / 0"));
    QVERIFY(w_->action("step")->isEnabled());
    QVERIFY(!w_->action("stepBack")->isEnabled());
    QVERIFY(w_->recentFiles().first().endsWith("latch.yaml"));
    QVERIFY(savePng(w_, "window-opened"));
}

void TestGuiMainWindow::stepsFourTicksWithStateColours() {
    w_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w_));
    const char* expected[] = {"RR", "RR", "SS", "SS"}; // example, c after each tick
    for (int t = 0; t < 4; ++t) {
        QTest::keyClick(w_, Qt::Key_F10);
        QCOMPARE(w_->session()->shownTick(), std::size_t(t + 1));
        State ex = *parseState(std::string(1, expected[t][0]));
        State c = *parseState(std::string(1, expected[t][1]));
        QCOMPARE(item("example")->state(), ex);
        QCOMPARE(item("example")->borderColor().rgb(), colors::state(ex).rgb());
        QCOMPARE(item("c")->state(), c);
        QCOMPARE(item("c")->borderColor().rgb(), colors::state(c).rgb());
    }
    // Tick 4: the mask returns S and c is not ticked: it keeps S but is drawn dimmed.
    QVERIFY(item("c")->isDimmed());
    QVERIFY(!item("example")->isDimmed());
    QCOMPARE(w_->tickLabel()->text(), QString("tick 4 / 4"));
    QCOMPARE(w_->timeline()->maximum(), 4);
    QCOMPARE(w_->timeline()->value(), 4);
    QVERIFY(savePng(w_, "window-tick4"));
}

void TestGuiMainWindow::togglesTheTemplatedNode() {
    TreeScene* scene = w_->canvas()->treeScene();
    const int inst = w_->session()->tree().instanceByName.at("example");
    QVERIFY(scene->itemForInstance(inst));
    w_->session()->step();
    w_->session()->step();
    w_->session()->step(); // example S, c S
    // Double-click the hidden templated node on the canvas.
    NodeItem* ex = scene->itemForInstance(inst);
    QPoint at = w_->canvas()->mapFromScene(ex->sceneBoundingRect().center());
    QTest::mouseDClick(w_->canvas()->viewport(), Qt::LeftButton, Qt::NoModifier, at);
    QTRY_VERIFY(w_->session()->isInstanceExpanded(inst));
    QCOMPARE(scene->nodeItems().size(), std::size_t(3));
    QVERIFY(!scene->itemForInstance(inst));
    QVERIFY(scene->frameFor(inst));
    NodeItem* skipper = item("example");
    QCOMPARE(skipper->kind(), NodeItem::Kind::Node);
    QCOMPARE(skipper->nodeType(), NodeType::Skipper);
    QVERIFY(item("c")->isViewChild());
    QCOMPARE(item("c")->fillColor(), colors::viewChildFill());
    QVERIFY(!item("_example_mask")->isViewChild());
    // Children below their parent, in order: mask left of c.
    QVERIFY(item("_example_mask")->sceneBoundingRect().center().y() >
            skipper->sceneBoundingRect().center().y());
    QVERIFY(item("_example_mask")->sceneBoundingRect().center().x() <
            item("c")->sceneBoundingRect().center().x());
    QCOMPARE(item("c")->state(), State::Success);
    QVERIFY(savePng(w_, "window-expanded"));
    // And back with the key E on the selected node.
    w_->session()->select(node("example"));
    w_->canvas()->setFocus();
    QTest::keyClick(w_->canvas(), Qt::Key_E);
    QTRY_VERIFY(!w_->session()->isInstanceExpanded(inst));
    QCOMPARE(scene->nodeItems().size(), std::size_t(2));
}

void TestGuiMainWindow::stepBackAndTimelineShowThatTick() {
    for (int i = 0; i < 5; ++i) w_->action("step")->trigger();
    QCOMPARE(memoryValue("x"), 0.0);
    w_->action("stepBack")->trigger(); // tick 4: x = 2, changed in that tick
    QCOMPARE(w_->session()->shownTick(), std::size_t(4));
    QCOMPARE(memoryValue("x"), 2.0);
    QVERIFY(memoryChanged("x"));
    QCOMPARE(w_->tickLabel()->text(), QString("tick 4 / 5"));
    w_->timeline()->setValue(3); // tick 3: x = 1, c S and ticked
    QCOMPARE(w_->session()->shownTick(), std::size_t(3));
    QCOMPARE(memoryValue("x"), 1.0);
    QVERIFY(!item("c")->isDimmed());
    QCOMPARE(item("c")->state(), State::Success);
    w_->timeline()->setValue(1);
    QCOMPARE(item("example")->state(), State::Running);
    QCOMPARE(item("c")->state(), State::Running);
    QVERIFY(!memoryChanged("x")); // x stayed 0 in tick 1
    w_->action("reset")->trigger();
    QCOMPARE(w_->tickLabel()->text(), QString("tick 0 / 0"));
    QCOMPARE(item("example")->state(), State::Undefined);
}

void TestGuiMainWindow::breakpointStopsTheRun() {
    DocumentSession* s = w_->session();
    s->addBreakpoint({node("c"), Breakpoint::Kind::BecomesFailure}); // never: c is latched S from tick 3
    s->addBreakpoint({node("_example_mask"), Breakpoint::Kind::BecomesSuccess});
    s->setRate(500);
    w_->action("run")->trigger();
    QVERIFY(s->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(!s->isRunning(), 5000);
    QCOMPARE(s->shownTick(), std::size_t(4)); // the mask sees c's S on tick 4
    QCOMPARE(s->selectedNode(), node("_example_mask"));
    // The mask is a member of the hidden latch: the run stops with it revealed and selected.
    QVERIFY(s->isInstanceExpanded(s->tree().instanceByName.at("example")));
    QVERIFY(item("_example_mask")->isHighlighted());
    QCOMPARE(item("_example_mask")->state(), State::Success);
    QCOMPARE(item("c")->state(), State::Success);
    QVERIFY(!w_->action("run")->isChecked());
    QVERIFY(savePng(w_, "window-breakpoint"));
}

void TestGuiMainWindow::brokenFileShowsItsErrors() {
    QTemporaryDir dir;
    const QString path = dir.filePath("broken.yaml");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("nodes:\n  root: {type: sequence, children: [a, ghost]}\n  a: {type: condition, S: x = = 1}\n");
    f.close();
    w_->openFile(path);
    QVERIFY(!w_->session()->runnable());
    QCOMPARE(w_->errorsPanel()->rowCount(), 2); // the missing child and the bad expression
    QVERIFY(w_->errorsPanel()->headerText().contains("annot run"));
    QVERIFY(!w_->action("step")->isEnabled());
    QCOMPARE(w_->tickLabel()->text(), QString("cannot run"));
    // Opened as far as it can: root, a, and the missing ghost drawn marked where the file lists it.
    QCOMPARE(w_->canvas()->treeScene()->nodeItems().size(), std::size_t(3));
    QVERIFY(w_->canvas()->treeScene()->nodeItems().back()->isBroken());
    QVERIFY(savePng(w_, "window-errors"));
}

QTEST_MAIN(TestGuiMainWindow)
#include "gui_test_util.h"
#include "test_gui_main_window.moc"
