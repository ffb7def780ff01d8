// The debugger through the real window, by keys, clicks and menus: breakpoints added from Debug ▸ Break When
// and the canvas's context menu, marked only when they fire, cleared by Reset, following their node across
// renames, undo, redo and reload (with the expanded templated nodes); Run stops at the last input sample
// unless told to keep running, and runs on without samples.
#include "breakpoints_panel.h"
#include "document_session.h"
#include "edit_actions.h"
#include "gui_test_util.h"
#include "main_window.h"
#include "node_item.h"
#include "samples_panel.h"
#include "tree_canvas.h"
#include "tree_scene.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using tp::testutil::example;
using tp::testutil::popupOtherThan;
using tp::testutil::menusClosed;

namespace {

QString readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

} // namespace

class TestGuiDebugger : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void onlyTheBreakpointThatFiredIsMarked();
    void breakWhenFromTheContextMenu();
    void breakpointsFollowRenamesUndoAndRedo();
    void reloadKeepsBreakpointsAndExpandedNodes();
    void runStopsAtTheLastSample();
    void runKeepsGoingWhenAsked();
    void runWithoutSamplesIsNotLimited();

  private:
    DocumentSession* s() const { return w_->session(); }
    QStringList rows() const {
        QStringList out;
        for (int i = 0; i < w_->breakpointsPanel()->rowCount(); ++i)
            out << w_->breakpointsPanel()->rowText(i);
        return out;
    }
    QPoint nodeCenter(const char* name) const {
        NodeItem* item = w_->canvas()->treeScene()->itemForNode(s()->tree().find(name));
        return item ? w_->canvas()->mapFromScene(item->sceneBoundingRect().center()) : QPoint(-1, -1);
    }
    // A click on the node's box, as a user selects it.
    void clickNode(const char* name) {
        QTest::mouseClick(w_->canvas()->viewport(), Qt::LeftButton, {}, nodeCenter(name));
    }
    // Debug ▸ Break When ▸ the condition with mnemonic `key`, for the selected node.
    bool breakWhenByKeys(Qt::Key key) {
        QTest::keyClick(w_, Qt::Key_D, Qt::AltModifier);
        QMenu* debug = popupOtherThan(nullptr);
        if (!debug || !debug->title().contains(QStringLiteral("Debug"))) return false;
        QTest::keyClick(debug, Qt::Key_W);
        QMenu* when = popupOtherThan(debug);
        if (!when || when->objectName() != QStringLiteral("breakWhenMenu")) return false;
        QTest::keyClick(when, key);
        return menusClosed(w_);
    }
    // The rate box of the toolbar, typed as a user does (0: as fast as possible).
    void typeRate(const char* rate) {
        auto* box = w_->findChild<QDoubleSpinBox*>(QStringLiteral("rate"));
        QVERIFY(box);
        box->setFocus();
        QTest::keyClick(box, Qt::Key_A, Qt::ControlModifier);
        QTest::keyClicks(box, QString::fromLatin1(rate));
        QTest::keyClick(box, Qt::Key_Return);
    }
    QString status() const { return w_->statusBar()->currentMessage(); }

    MainWindow* w_ = nullptr;
    QTemporaryDir dir_;
};

void TestGuiDebugger::init() {
    w_ = new MainWindow;
    w_->resize(1280, 820);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(w_->openFile(example("latch.yaml")));
}

void TestGuiDebugger::cleanup() {
    delete w_;
    w_ = nullptr;
}

void TestGuiDebugger::onlyTheBreakpointThatFiredIsMarked() {
    // Issue 12: "becomes F" and "becomes S" on c, F5: Run stops at tick 3, where only S fired.
    clickNode("c");
    QCOMPARE(s()->selectedNode(), s()->tree().find("c"));
    QVERIFY(breakWhenByKeys(Qt::Key_F));
    QVERIFY(breakWhenByKeys(Qt::Key_S));
    QCOMPARE(rows(),
             (QStringList{QStringLiteral("c \u2014 becomes F"), QStringLiteral("c \u2014 becomes S")}));
    typeRate("0");
    QTest::keyClick(w_, Qt::Key_F5);
    QTRY_VERIFY(!s()->isRunning());
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 3 / 3"));
    QCOMPARE(rows().at(0), QStringLiteral("c \u2014 becomes F"));
    QCOMPARE(rows().at(1), QStringLiteral("c \u2014 becomes S   \u25c0 hit at tick 3"));
    QVERIFY(status().contains(QStringLiteral("Breakpoint: c at tick 3")));
    // The latch holds S from there on and c is not ticked again (sample 4's x = 2 never reaches it): Step
    // fires nothing, and the mark stays on the one that fired.
    QTest::keyClick(w_, Qt::Key_F10);
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 4 / 4"));
    QCOMPARE(rows().at(0), QStringLiteral("c \u2014 becomes F"));
    QCOMPARE(rows().at(1), QStringLiteral("c \u2014 becomes S   \u25c0 hit at tick 3"));
    // Back to tick 1 (Shift+F10) and Run again: it replays the recorded ticks and stops at tick 3 again.
    for (int i = 0; i < 3; ++i) QTest::keyClick(w_, Qt::Key_F10, Qt::ShiftModifier);
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 1 / 4"));
    s()->select(-1);
    QTest::keyClick(w_, Qt::Key_F5);
    QTRY_VERIFY(!s()->isRunning());
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 3 / 4"));
    QCOMPARE(rows().at(1), QStringLiteral("c \u2014 becomes S   \u25c0 hit at tick 3"));
    QCOMPARE(s()->selectedNode(), s()->tree().find("c"));
    // Reset (Ctrl+R) clears the marks: the run they belong to is gone.
    QTest::keyClick(w_, Qt::Key_R, Qt::ControlModifier);
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 0 / 0"));
    QCOMPARE(rows(),
             (QStringList{QStringLiteral("c \u2014 becomes F"), QStringLiteral("c \u2014 becomes S")}));
    // Unchecking it in the menu removes it.
    QVERIFY(breakWhenByKeys(Qt::Key_F));
    QCOMPARE(rows(), QStringList{QStringLiteral("c \u2014 becomes S")});
    // c is R from tick 1: Run stops there, then at tick 3, each time with only that stop's row marked.
    QVERIFY(breakWhenByKeys(Qt::Key_R));
    QTest::keyClick(w_, Qt::Key_F5);
    QTRY_VERIFY(!s()->isRunning());
    QCOMPARE(rows(), (QStringList{QStringLiteral("c \u2014 becomes S"),
                                  QStringLiteral("c \u2014 becomes R   \u25c0 hit at tick 1")}));
    QTest::keyClick(w_, Qt::Key_F5);
    QTRY_VERIFY(!s()->isRunning());
    QCOMPARE(rows(), (QStringList{QStringLiteral("c \u2014 becomes S   \u25c0 hit at tick 3"),
                                  QStringLiteral("c \u2014 becomes R")}));
}

void TestGuiDebugger::breakWhenFromTheContextMenu() {
    // Right-click c, Break When ▸ Becomes RUNNING, by mouse.
    const QPoint at = nodeCenter("c");
    bool drove = false;
    QTimer::singleShot(0, this, [&] {
        QMenu* menu = popupOtherThan(nullptr);
        if (!menu) return;
        QAction* when = nullptr;
        for (QAction* a : menu->actions())
            if (a->menu() && a->menu()->objectName() == QStringLiteral("breakWhenMenu")) when = a;
        if (!when) {
            menu->close();
            return;
        }
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(when).center());
        QMenu* sub = popupOtherThan(menu);
        if (!sub) {
            menu->close();
            return;
        }
        QAction* running = nullptr;
        for (QAction* a : sub->actions())
            if (a->text() == QStringLiteral("Becomes &RUNNING")) running = a;
        if (!running) {
            menu->close();
            return;
        }
        QTest::mouseClick(sub, Qt::LeftButton, {}, sub->actionGeometry(running).center());
        drove = true;
    });
    QContextMenuEvent e(QContextMenuEvent::Mouse, at, w_->canvas()->viewport()->mapToGlobal(at));
    QApplication::sendEvent(w_->canvas()->viewport(), &e);
    QVERIFY(drove);
    QVERIFY(menusClosed(w_));
    QCOMPARE(rows(), QStringList{QStringLiteral("c \u2014 becomes R")});
    QCOMPARE(s()->selectedNode(), s()->tree().find("c")); // the right-clicked node is selected
    // The Debug menu shows it checked for the selected node.
    QTest::keyClick(w_, Qt::Key_D, Qt::AltModifier);
    QMenu* debug = popupOtherThan(nullptr);
    QVERIFY(debug);
    QTest::keyClick(debug, Qt::Key_W);
    QMenu* when = popupOtherThan(debug);
    QVERIFY(when);
    QStringList checked;
    for (QAction* a : when->actions())
        if (a->isChecked()) checked << a->text();
    QCOMPARE(checked, QStringList{QStringLiteral("Becomes &RUNNING")});
    QTest::keyClick(when, Qt::Key_Escape);
    QTest::keyClick(debug, Qt::Key_Escape);
    QVERIFY(menusClosed(w_));
}

void TestGuiDebugger::breakpointsFollowRenamesUndoAndRedo() {
    clickNode("c");
    QVERIFY(breakWhenByKeys(Qt::Key_F));
    QVERIFY(breakWhenByKeys(Qt::Key_S));
    // `example` expanded (E on the canvas) stays expanded through the edits.
    clickNode("example");
    w_->canvas()->setFocus();
    QTest::keyClick(w_->canvas(), Qt::Key_E);
    const auto expanded = [this](const char* name) {
        auto it = s()->tree().instanceByName.find(name);
        return it != s()->tree().instanceByName.end() && s()->isInstanceExpanded(it->second);
    };
    QVERIFY(expanded("example"));

    clickNode("c");
    w_->editActions()->setNameQuestion([](const QString&) { return QStringLiteral("ready"); });
    w_->canvas()->setFocus();
    QTest::keyClick(w_->canvas(), Qt::Key_F2);
    QTRY_VERIFY(s()->text().contains(QStringLiteral("child: ready")));
    const QStringList ready{QStringLiteral("ready \u2014 becomes F"),
                            QStringLiteral("ready \u2014 becomes S")};
    const QStringList c{QStringLiteral("c \u2014 becomes F"), QStringLiteral("c \u2014 becomes S")};
    QCOMPARE(rows(), ready);
    QVERIFY(expanded("example"));
    QTest::keyClick(w_->canvas(), Qt::Key_Z, Qt::ControlModifier);
    QTRY_VERIFY(s()->text().contains(QStringLiteral("child: c")));
    QCOMPARE(rows(), c);
    QVERIFY(expanded("example"));
    QTest::keyClick(w_->canvas(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_VERIFY(s()->text().contains(QStringLiteral("child: ready")));
    QCOMPARE(rows(), ready);

    // Renaming the templated node: its expanded view and its members follow it.
    clickNode("example");
    w_->editActions()->setNameQuestion([](const QString&) { return QStringLiteral("remember"); });
    w_->canvas()->setFocus();
    QTest::keyClick(w_->canvas(), Qt::Key_F2);
    QTRY_VERIFY(s()->text().contains(QStringLiteral("remember: {type: t/latch")));
    QVERIFY(expanded("remember"));
    QCOMPARE(rows(), ready);
    // The breakpoints still fire on the renamed node.
    typeRate("0");
    QTest::keyClick(w_, Qt::Key_F5);
    QTRY_VERIFY(!s()->isRunning());
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 3 / 3"));
    QCOMPARE(rows().at(1), QStringLiteral("ready \u2014 becomes S   \u25c0 hit at tick 3"));
}

void TestGuiDebugger::reloadKeepsBreakpointsAndExpandedNodes() {
    const QString path = dir_.filePath(QStringLiteral("latch.yaml"));
    QFile::remove(path);
    QVERIFY(QFile::copy(example("latch.yaml"), path));
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
    QVERIFY(w_->openFile(path));
    clickNode("c");
    QVERIFY(breakWhenByKeys(Qt::Key_S));
    clickNode("example");
    w_->canvas()->setFocus();
    QTest::keyClick(w_->canvas(), Qt::Key_E);
    const int inst = s()->tree().instanceByName.at("example");
    QVERIFY(s()->isInstanceExpanded(inst));
    // File ▸ Reload (Ctrl+Shift+R) of the same file.
    QTest::keyClick(w_, Qt::Key_R, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(rows(), QStringList{QStringLiteral("c \u2014 becomes S")});
    QVERIFY(s()->isInstanceExpanded(s()->tree().instanceByName.at("example")));
    QCOMPARE(s()->selectedNode(), s()->tree().find("example"));
    // The file renamed `c` elsewhere (another editor): the breakpoint follows it.
    QString text = readAll(path);
    text.replace(QStringLiteral("child: c}"), QStringLiteral("child: ready}"))
        .replace(QStringLiteral("\n  c: {"), QStringLiteral("\n  ready: {"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text.toUtf8());
    f.close();
    QTest::keyClick(w_, Qt::Key_R, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(s()->tree().find("ready") >= 0);
    QCOMPARE(rows(), QStringList{QStringLiteral("ready \u2014 becomes S")});
    QVERIFY(s()->isInstanceExpanded(s()->tree().instanceByName.at("example")));
    // Opening a file anew starts without them.
    QVERIFY(w_->openFile(example("latch.yaml")));
    QVERIFY(rows().isEmpty());
}

void TestGuiDebugger::runStopsAtTheLastSample() {
    // latch.yaml has 5 samples: F5 stops at tick 5 and says why.
    typeRate("0");
    QTest::keyClick(w_, Qt::Key_F5);
    QTRY_VERIFY(!s()->isRunning());
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 5 / 5"));
    QVERIFY(!w_->action("run")->isChecked());
    QVERIFY2(status().contains(QStringLiteral("Run stopped at tick 5, the last sample")),
             qPrintable(status()));
    QCOMPARE(w_->samplesPanel()->statusText(), QStringLiteral("Tick 5 applied sample 5 of 5."));
    // F5 again does not run past it; Step does, and the Samples panel says what a tick past them does.
    QTest::keyClick(w_, Qt::Key_F5);
    QVERIFY(!s()->isRunning());
    QVERIFY(!w_->action("run")->isChecked());
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 5 / 5"));
    QTest::keyClick(w_, Qt::Key_F10);
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 6 / 6"));
    QCOMPARE(w_->samplesPanel()->statusText(),
             QStringLiteral("Tick 6: the samples end at tick 5; later ticks apply no sample, so every input "
                            "keeps its last value."));
    // From the start again, at 10 ticks/s (the issue's rate) it stops at 5 too.
    QTest::keyClick(w_, Qt::Key_R, Qt::ControlModifier);
    typeRate("50");
    QTest::keyClick(w_, Qt::Key_F5);
    QVERIFY(s()->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(!s()->isRunning(), 5000);
    QCOMPARE(w_->tickLabel()->text(), QStringLiteral("tick 5 / 5"));
}

void TestGuiDebugger::runKeepsGoingWhenAsked() {
    // Debug ▸ Keep Running Past the Samples, by keys.
    QTest::keyClick(w_, Qt::Key_D, Qt::AltModifier);
    QMenu* debug = popupOtherThan(nullptr);
    QVERIFY(debug);
    QTest::keyClick(debug, Qt::Key_K);
    QVERIFY(menusClosed(w_));
    QVERIFY(w_->action("runPastSamples")->isChecked());
    typeRate("0");
    QTest::keyClick(w_, Qt::Key_F5);
    QTRY_VERIFY(s()->recordedTicks() > 20);
    QTest::keyClick(w_, Qt::Key_F5); // Pause
    QVERIFY(!s()->isRunning());
    QVERIFY(w_->samplesPanel()->statusText().contains(QStringLiteral("the samples end at tick 5")));
}

void TestGuiDebugger::runWithoutSamplesIsNotLimited() {
    QVERIFY(s()->loadText(QStringLiteral("nodes:\n  root: {type: action, assign: {x: x + 1}}\n")));
    QCOMPARE(w_->samplesPanel()->statusText(),
             QStringLiteral("No samples: inputs keep their initial values."));
    typeRate("0");
    QTest::keyClick(w_, Qt::Key_F5);
    QTRY_VERIFY(s()->recordedTicks() > 20);
    QTest::keyClick(w_, Qt::Key_F5);
    QVERIFY(!s()->isRunning());
    QCOMPARE(w_->samplesPanel()->statusText(),
             QStringLiteral("No samples: inputs keep their initial values."));
    QVERIFY(!status().contains(QStringLiteral("sample")));
}

QTEST_MAIN(TestGuiDebugger)
#include "test_gui_debugger.moc"
