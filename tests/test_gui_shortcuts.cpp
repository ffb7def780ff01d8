// The window's keys as a user presses them: no key is bound to two actions (Qt then runs neither and
// prints "Ambiguous shortcut overload"); Format Document, Undo, both Redo keys, Step, Step Back, Run, Find
// and Save work; Make Template is in the Edit menu; Help ▸ Keyboard Shortcuts lists every key.
#include "document_session.h"
#include "find_bar.h"
#include "gui_test_util.h"
#include "main_window.h"
#include "shortcuts_dialog.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMap>
#include <QMenu>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using tp::testutil::example;
using tp::testutil::popupOtherThan;

class TestGuiShortcuts : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void noKeyIsBoundTwice();
    void formatUndoRedoByKeys();
    void stepStepBackAndRunByKeys();
    void findByKey();
    void saveByKey();
    void makeTemplateIsInTheEditMenu();
    void keyboardShortcutsListsEveryKey();

  private:
    MainWindow* w_ = nullptr;
};

void TestGuiShortcuts::init() {
    w_ = new MainWindow;
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(w_->openFile(example("latch.yaml")));
}

void TestGuiShortcuts::cleanup() {
    delete w_;
    w_ = nullptr;
}

void TestGuiShortcuts::noKeyIsBoundTwice() {
    // Keys of actions that can fire in the same place: the window's own, and those of one widget (the
    // canvas's commands are WidgetWithChildrenShortcut on the canvas: a widget's may repeat another's).
    QMap<QObject*, QMap<QString, QString>> seen; // shortcut context owner -> key -> action
    QStringList clashes;
    int keys = 0;
    for (QAction* a : w_->findChildren<QAction*>()) {
        QObject* scope =
            a->shortcutContext() == Qt::WindowShortcut || a->shortcutContext() == Qt::ApplicationShortcut
                ? static_cast<QObject*>(w_)
                : a->parent();
        QStringList own;
        for (const QKeySequence& k : a->shortcuts()) {
            const QString key = k.toString();
            if (key.isEmpty()) continue;
            ++keys;
            if (own.contains(key)) clashes << QStringLiteral("%1 twice on %2").arg(key, a->objectName());
            own << key;
            auto& inScope = seen[scope];
            if (inScope.contains(key) && inScope[key] != a->objectName())
                clashes << QStringLiteral("%1 on %2 and %3").arg(key, inScope[key], a->objectName());
            inScope[key] = a->objectName();
        }
    }
    QVERIFY(keys > 20);
    QVERIFY2(clashes.isEmpty(), qPrintable(clashes.join(QStringLiteral("; "))));
}

void TestGuiShortcuts::formatUndoRedoByKeys() {
    QTest::failOnWarning(QRegularExpression(QStringLiteral("Ambiguous shortcut")));
    DocumentSession* s = w_->session();
    const QString original = s->text();
    QVERIFY(original.contains(QStringLiteral("# remembers"))); // hand-written, not in the canonical style
    QTest::keyClick(w_, Qt::Key_I, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_VERIFY(s->text() != original);
    const QString formatted = s->text();
    QVERIFY(formatted.contains(QStringLiteral("templates:")));
    QTest::keyClick(w_, Qt::Key_Z, Qt::ControlModifier);
    QTRY_COMPARE(s->text(), original);
    QTest::keyClick(w_, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_COMPARE(s->text(), formatted);
    QTest::keyClick(w_, Qt::Key_Z, Qt::ControlModifier);
    QTRY_COMPARE(s->text(), original);
    QTest::keyClick(w_, Qt::Key_Y, Qt::ControlModifier);
    QTRY_COMPARE(s->text(), formatted);
    // Formatting a formatted document changes nothing and pushes no step.
    const int steps = s->undoStack()->count();
    QTest::keyClick(w_, Qt::Key_I, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(s->undoStack()->count(), steps);
}

void TestGuiShortcuts::stepStepBackAndRunByKeys() {
    QTest::failOnWarning(QRegularExpression(QStringLiteral("Ambiguous shortcut")));
    QLabel* tick = w_->tickLabel();
    QCOMPARE(tick->text(), QStringLiteral("tick 0 / 0"));
    for (int i = 0; i < 3; ++i) QTest::keyClick(w_, Qt::Key_F10);
    QCOMPARE(tick->text(), QStringLiteral("tick 3 / 3"));
    QTest::keyClick(w_, Qt::Key_F10, Qt::ShiftModifier);
    QCOMPARE(tick->text(), QStringLiteral("tick 2 / 3"));
    QTest::keyClick(w_, Qt::Key_F10, Qt::ShiftModifier);
    QCOMPARE(tick->text(), QStringLiteral("tick 1 / 3"));
    // F5 runs from the shown tick to the last of the 5 samples; the button reads Pause while it runs.
    w_->findChild<QDoubleSpinBox*>(QStringLiteral("rate"))->setValue(20);
    QTest::keyClick(w_, Qt::Key_F5);
    QVERIFY(w_->session()->isRunning());
    QCOMPARE(w_->action("run")->text(), QStringLiteral("&Pause"));
    QTRY_COMPARE(tick->text(), QStringLiteral("tick 5 / 5"));
    QTRY_VERIFY(!w_->session()->isRunning());
    QCOMPARE(w_->action("run")->text(), QStringLiteral("&Run"));
}

void TestGuiShortcuts::findByKey() {
    QVERIFY(QTest::qWaitForWindowActive(w_));
    FindBar* bar = w_->findBar();
    QVERIFY(!bar->isVisible());
    QTest::keyClick(w_, Qt::Key_F, Qt::ControlModifier);
    QVERIFY(bar->isVisible());
    QTRY_VERIFY(bar->lineEdit()->hasFocus());
    QTest::keyClicks(bar->lineEdit(), QStringLiteral("example"));
    QTRY_COMPARE(w_->session()->selectedNode(), w_->session()->tree().find("example"));
    QTest::keyClick(bar->lineEdit(), Qt::Key_Escape);
    QVERIFY(!bar->isVisible());
}

void TestGuiShortcuts::saveByKey() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("latch.yaml"));
    QVERIFY(QFile::copy(example("latch.yaml"), path));
    QFile::setPermissions(path, QFile::ReadOwner | QFile::WriteOwner);
    QVERIFY(w_->openFile(path));
    QTest::keyClick(w_, Qt::Key_I, Qt::ControlModifier | Qt::ShiftModifier); // Format: a change to save
    QTRY_VERIFY(w_->isWindowModified());
    QVERIFY(w_->windowTitle().startsWith(QStringLiteral("latch.yaml[*]")));
    QTest::keyClick(w_, Qt::Key_S, Qt::ControlModifier);
    QTRY_VERIFY(!w_->isWindowModified());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString onDisk = QString::fromUtf8(f.readAll());
    QCOMPARE(onDisk, w_->session()->text());
    QVERIFY(!onDisk.contains(QStringLiteral("# remembers"))); // the formatted text, not the original
}

void TestGuiShortcuts::makeTemplateIsInTheEditMenu() {
    QTest::keyClick(w_, Qt::Key_E, Qt::AltModifier);
    QMenu* edit = popupOtherThan(nullptr);
    QVERIFY(edit);
    QVERIFY(edit->title().contains(QStringLiteral("Edit")));
    QAction* make = nullptr;
    for (QAction* a : edit->actions())
        if (a->objectName() == QStringLiteral("makeTemplate")) make = a;
    QVERIFY(make);
    QCOMPARE(make->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_T));
    QVERIFY(edit->actionGeometry(make).isValid());
    QTest::keyClick(edit, Qt::Key_Escape);
}

void TestGuiShortcuts::keyboardShortcutsListsEveryKey() {
    // Help ▸ Keyboard Shortcuts, by keys.
    QTest::keyClick(w_, Qt::Key_H, Qt::AltModifier);
    QMenu* help = popupOtherThan(nullptr);
    QVERIFY(help);
    QTest::keyClick(help, Qt::Key_K);
    ShortcutsDialog* d = nullptr;
    QTRY_VERIFY((d = w_->findChild<ShortcutsDialog*>()) && d->isVisible());
    QStringList rows;
    for (int i = 0; i < d->rowCount(); ++i) rows << d->rowText(i);
    for (const char* want : {"Debug\tStep\tF10", "Debug\tStep Back\tShift+F10", "Debug\tRun\tF5",
                             "Edit\tRedo\tCtrl+Shift+Z, Ctrl+Y", "Edit\tMake Template from Selection\tCtrl+T",
                             "File\tSave\tCtrl+S", "View\tFind\tCtrl+F", "View\tFit to Window\tCtrl+0, F"})
        QVERIFY2(rows.contains(QString::fromUtf8(want)),
                 qPrintable(QString::fromUtf8(want) + " not in:\n" + rows.join(QLatin1Char('\n'))));
    // Every key of every action of the window is listed with its action.
    const QString all = rows.join(QLatin1Char('\n'));
    for (QAction* a : w_->findChildren<QAction*>())
        for (const QKeySequence& k : a->shortcuts()) {
            const QString key = k.toString(QKeySequence::NativeText);
            QVERIFY2(all.contains(QRegularExpression(
                         QStringLiteral("(\t|, )%1(, |$)").arg(QRegularExpression::escape(key)),
                         QRegularExpression::MultilineOption)),
                     qPrintable(key + " of " + a->objectName()));
        }
    QVERIFY(tp::testutil::savePng(d, QStringLiteral("keyboard_shortcuts")));
    d->close();
}

QTEST_MAIN(TestGuiShortcuts)
#include "test_gui_shortcuts.moc"
