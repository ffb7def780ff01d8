// Debug ▸ Memory, driven with the keys a user presses: the choice is written into the document's own
// `memory:` key as one undoable edit, the build runs on it, and the menu says which memory and why.
#include "document_session.h"
#include "gui_test_util.h"
#include "main_window.h"

#include <QMenu>
#include <QMenuBar>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using tp::testutil::example;

class TestGuiMemoryMenu : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void choosesJavaScriptThenUndoes();
    void saysWhyInTheMenu();

  private:
    // Alt+D opens Debug, M its Memory submenu: the menu a user sees.
    QMenu* openMemoryMenu();
    MainWindow* w_ = nullptr;
};

void TestGuiMemoryMenu::init() {
    w_ = new MainWindow;
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(w_->openFile(example("latch.yaml")));
}

void TestGuiMemoryMenu::cleanup() {
    delete w_;
    w_ = nullptr;
}

QMenu* TestGuiMemoryMenu::openMemoryMenu() {
    QTest::keyClick(w_, Qt::Key_D, Qt::AltModifier);
    QMenu* debug = nullptr;
    for (int i = 0; i < 50 && !debug; ++i) {
        QTest::qWait(20);
        debug = qobject_cast<QMenu*>(QApplication::activePopupWidget());
    }
    if (!debug || !debug->title().contains(QStringLiteral("Debug"))) return nullptr;
    QTest::keyClick(debug, Qt::Key_M);
    QMenu* memory = nullptr;
    for (int i = 0; i < 50 && !memory; ++i) {
        QTest::qWait(20);
        auto* m = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (m && m != debug) memory = m;
    }
    return memory;
}

void TestGuiMemoryMenu::choosesJavaScriptThenUndoes() {
    DocumentSession* s = w_->session();
    QCOMPARE(s->build()->memory.kind, MemoryKind::Numeric);
    const QString before = s->text();
    QMenu* memory = openMemoryMenu();
    QVERIFY(memory);
    QTest::keyClick(memory, Qt::Key_J);
    QTRY_VERIFY(s->text().contains(QStringLiteral("memory: javascript")));
    QTRY_COMPARE(s->build()->memory.kind, MemoryKind::JavaScript);
    QVERIFY(w_->windowTitle().contains(QLatin1Char('*')));
    // The built-in latch still latches on the JavaScript memory: c is S from tick 3 on, example too.
    for (int i = 0; i < 4; ++i) QTest::keyClick(w_, Qt::Key_F10);
    const int example = s->tree().find("example");
    QVERIFY(example >= 0);
    QCOMPARE(s->build()->program.memory, MemoryKind::JavaScript);
    QTRY_COMPARE(s->shownTick(), std::size_t(4));
    // The file's own latch is written for the calculator: on JavaScript `__STATE__c = FAILURE` (its F rule,
    // tried first) assigns, and is true, so the latch fails where the numeric memory gives S.
    QCOMPARE(s->shownState(example), State::Failure);
    QTest::keyClick(w_, Qt::Key_Z, Qt::ControlModifier);
    QTRY_COMPARE(s->text(), before);
    QTRY_COMPARE(s->build()->memory.kind, MemoryKind::Numeric);
    for (int i = 0; i < 4; ++i) QTest::keyClick(w_, Qt::Key_F10);
    QTRY_COMPARE(s->shownTick(), std::size_t(4));
    QCOMPARE(s->shownState(s->tree().find("example")), State::Success);
    // Numeric by name, then Automatic removes the key again.
    memory = openMemoryMenu();
    QVERIFY(memory);
    QTest::keyClick(memory, Qt::Key_N);
    QTRY_VERIFY(s->text().contains(QStringLiteral("memory: numeric")));
    memory = openMemoryMenu();
    QVERIFY(memory);
    QTest::keyClick(memory, Qt::Key_A);
    QTRY_VERIFY(!s->text().contains(QStringLiteral("memory:")));
}

void TestGuiMemoryMenu::saysWhyInTheMenu() {
    QVERIFY(w_->openFile(example("delivery_js.yaml")));
    QMenu* memory = openMemoryMenu();
    QVERIFY(memory);
    QStringList texts;
    QAction* checked = nullptr;
    for (QAction* a : memory->actions()) {
        texts << a->text();
        if (a->isChecked()) checked = a;
    }
    QVERIFY2(checked && checked->text().contains(QStringLiteral("JavaScript")), qPrintable(texts.join('|')));
    QVERIFY2(texts.last().startsWith(
                 QStringLiteral("runs on JavaScript memory: the document's `memory: javascript`")),
             qPrintable(texts.join('|')));
    QTest::keyClick(memory, Qt::Key_Escape);
}

QTEST_MAIN(TestGuiMemoryMenu)
#include "test_gui_memory_menu.moc"
