// The window's keys as a user presses them: no key is bound to two actions (Qt then runs neither and
// prints "Ambiguous shortcut overload"), and Format Document, Undo and both Redo keys work.
#include "document_session.h"
#include "gui_test_util.h"
#include "main_window.h"

#include <QAction>
#include <QMap>
#include <QUndoStack>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using tp::testutil::example;

class TestGuiShortcuts : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void noKeyIsBoundTwice();
    void formatUndoRedoByKeys();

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

QTEST_MAIN(TestGuiShortcuts)
#include "test_gui_shortcuts.moc"
