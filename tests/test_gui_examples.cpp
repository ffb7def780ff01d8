// File > Open Example, driven as a user does: Alt+F, X for the submenu, an entry by its title; the tree
// it opens is drawn on the canvas and named in the title; unsaved changes are asked about first, and a
// Cancel keeps them; Ctrl+S on an example saves the user's copy, with the files it reads, and leaves the
// example as it was. Also the list itself: every bundled example by its first comment line, in teaching
// order, without the input samples files.
#include "document_session.h"
#include "example_files.h"
#include "gui_test_util.h"
#include "main_window.h"
#include "node_item.h"
#include "tree_canvas.h"
#include "tree_scene.h"
#include "yaml_editor.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using tp::testutil::example;
using tp::testutil::menusClosed;
using tp::testutil::popupOtherThan;

namespace {

QStringList texts(const QMenu* menu) {
    QStringList out;
    for (const QAction* a : menu->actions())
        if (!a->isSeparator()) out << a->text();
    return out;
}

} // namespace

class TestGuiExamples : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void listsTheBundledExamples();
    void opensAnExampleFromTheMenu();
    void asksAboutUnsavedChangesFirst();
    void opensTheExampleThatImportsALibrary();
    void savingAnExampleSavesACopyWithWhatItReads();

  private:
    // File > Open Example: the submenu, opened by keys (Alt+F, X).
    QMenu* openExamplesMenu() {
        w_->activateWindow();
        if (!QTest::qWaitForWindowActive(w_)) return nullptr;
        QTest::keyClick(w_, Qt::Key_F, Qt::AltModifier);
        QMenu* file = popupOtherThan(nullptr);
        if (!file || !file->title().contains(QStringLiteral("File"))) return nullptr;
        QTest::keyClick(file, Qt::Key_X);
        QMenu* examples = popupOtherThan(file);
        return examples && examples->objectName() == QStringLiteral("examplesMenu") ? examples : nullptr;
    }
    // Clicks the entry whose text starts with `title` in the open examples menu.
    bool clickExample(QMenu* menu, const QString& title) {
        for (QAction* a : menu->actions())
            if (a->text().startsWith(title)) {
                QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
                return menusClosed(w_);
            }
        return false;
    }
    bool drawn(const char* name) const {
        const int n = w_->session()->tree().find(name);
        return n >= 0 && w_->canvas()->treeScene()->itemForNode(n);
    }

    MainWindow* w_ = nullptr;
    QTemporaryDir dir_;
};

void TestGuiExamples::init() {
    w_ = new MainWindow;
    w_->resize(1280, 820);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
}

void TestGuiExamples::cleanup() {
    w_->setSaveQuestion([](const QString&) { return QMessageBox::Discard; });
    delete w_;
    w_ = nullptr;
}

void TestGuiExamples::listsTheBundledExamples() {
    // A build run finds the source tree's folder.
    QCOMPARE(exampleDir(), QDir(QStringLiteral(TREEPLATE_RESOURCES "/examples")).canonicalPath());
    QStringList names, titles;
    for (const ExampleFile& e : exampleFiles()) {
        names << QFileInfo(e.path).fileName();
        titles << e.title;
    }
    QCOMPARE(names, QStringList({"latch.yaml", "sequence_star.yaml", "robot_fetch.yaml", "delivery_js.yaml",
                                 "patrol.yaml", "skills_library.yaml", "errors.yaml"}));
    QCOMPARE(titles.first(), QStringLiteral("Latch, the paper's first node template"));
    QCOMPARE(titles.last(), QStringLiteral("Deliberate errors, to see the Errors panel"));
    // The menu shows the same titles, in the same order.
    QMenu* menu = openExamplesMenu();
    QVERIFY(menu);
    QCOMPARE(texts(menu), titles);
    tp::testutil::savePng(menu, QStringLiteral("open-example-menu"));
    QTest::keyClick(menu, Qt::Key_Escape);
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_Escape);
    QVERIFY(menusClosed(w_));
    // A folder of its own: a file without a comment is listed by its name; samples files are not.
    QTemporaryDir d;
    QFile plain(d.filePath("zeta.yaml")), input(d.filePath("zeta_input.yaml"));
    QVERIFY(plain.open(QIODevice::WriteOnly) && plain.write("nodes: {a: {type: action}}\n") > 0);
    QVERIFY(input.open(QIODevice::WriteOnly) && input.write("# samples\nsamples: []\n") > 0);
    plain.close();
    input.close();
    const QList<ExampleFile> own = exampleFiles(d.path());
    QCOMPARE(own.size(), qsizetype(1));
    QCOMPARE(own[0].title, QStringLiteral("zeta"));
}

void TestGuiExamples::opensAnExampleFromTheMenu() {
    QMenu* menu = openExamplesMenu();
    QVERIFY(menu);
    QVERIFY(clickExample(menu, QStringLiteral("Sequence*")));
    QCOMPARE(w_->session()->path(), QFileInfo(example("sequence_star.yaml")).canonicalFilePath());
    QVERIFY2(w_->windowTitle().startsWith(QStringLiteral("sequence_star.yaml")),
             qPrintable(w_->windowTitle()));
    for (const char* n : {"mission", "take_off", "fly_to_goal", "land"}) QVERIFY2(drawn(n), n);
    QVERIFY(w_->session()->runnable());

    // Another one by keys only: Down to the third entry, Enter.
    menu = openExamplesMenu();
    QVERIFY(menu);
    // The key that opened the submenu may have made its first entry active already; else Down does.
    if (!menu->activeAction()) QTest::keyClick(menu, Qt::Key_Down);
    QCOMPARE(menu->activeAction(), menu->actions().value(0));
    for (int i = 0; i < 2; ++i) QTest::keyClick(menu, Qt::Key_Down);
    QVERIFY(menu->activeAction() && menu->activeAction()->text().startsWith(QStringLiteral("A fetch robot")));
    QTest::keyClick(menu, Qt::Key_Return);
    QVERIFY(menusClosed(w_));
    QVERIFY2(w_->windowTitle().startsWith(QStringLiteral("robot_fetch.yaml")), qPrintable(w_->windowTitle()));
    for (const char* n : {"main", "on_start", "mission", "to_shelf", "pick", "to_home", "drop"})
        QVERIFY2(drawn(n), n);
}

void TestGuiExamples::asksAboutUnsavedChangesFirst() {
    const QString mine = dir_.filePath("mine.yaml");
    QVERIFY(QFile::copy(example("latch.yaml"), mine));
    QVERIFY(w_->openFile(mine));
    YamlEditor* ed = w_->textEditor();
    ed->setFocus();
    ed->moveCursor(QTextCursor::End);
    QTest::keyClicks(ed, "# my note");
    QTest::keyClick(ed, Qt::Key_Return);
    QStringList asked;
    w_->setSaveQuestion([&](const QString& name) {
        asked << name;
        return QMessageBox::Cancel;
    });
    QMenu* menu = openExamplesMenu();
    QVERIFY(menu);
    QVERIFY(clickExample(menu, QStringLiteral("Deliberate errors")));
    QCOMPARE(asked, QStringList{"mine.yaml"});
    QCOMPARE(w_->session()->path(), mine); // cancelled: still mine, still modified
    QVERIFY(w_->isWindowModified());
    QVERIFY(ed->toPlainText().endsWith("# my note\n"));

    w_->setSaveQuestion([&](const QString& name) {
        asked << name;
        return QMessageBox::Discard;
    });
    menu = openExamplesMenu();
    QVERIFY(menu);
    QVERIFY(clickExample(menu, QStringLiteral("Deliberate errors")));
    QCOMPARE(asked.size(), 2);
    QVERIFY2(w_->windowTitle().startsWith(QStringLiteral("errors.yaml")), qPrintable(w_->windowTitle()));
    QVERIFY(!w_->isWindowModified());
    // A file with errors still shows its tree, and does not run.
    for (const char* n : {"main", "check", "is_open", "close_door"}) QVERIFY2(drawn(n), n);
    QVERIFY(!w_->session()->runnable());
}

void TestGuiExamples::opensTheExampleThatImportsALibrary() {
    QMenu* menu = openExamplesMenu();
    QVERIFY(menu);
    QVERIFY(clickExample(menu, QStringLiteral("A patrol")));
    QVERIFY2(w_->windowTitle().startsWith(QStringLiteral("patrol.yaml")), qPrintable(w_->windowTitle()));
    QVERIFY(w_->session()->runnable());
    for (const char* n : {"patrol", "round", "to_a", "to_b", "to_c"}) QVERIFY2(drawn(n), n);
    // Four ticks (F10 on the canvas): the patrol is done.
    w_->canvas()->setFocus();
    for (int i = 0; i < 4; ++i) QTest::keyClick(w_->canvas(), Qt::Key_F10);
    QCOMPARE(w_->session()->shownTick(), 4);
    const int patrol = w_->session()->tree().find("patrol");
    QCOMPARE(w_->canvas()->treeScene()->itemForNode(patrol)->state(), State::Success);
}

QTEST_MAIN(TestGuiExamples)
// An example is the program's file (read-only once installed): Ctrl+S asks where to save the user's copy,
// offered under the example's name outside the examples folder, and writes the library it imports beside
// the copy, so that the copy runs. The example stays as it was; the copy is then saved in place.
void TestGuiExamples::savingAnExampleSavesACopyWithWhatItReads() {
    QFile original(example("patrol.yaml"));
    QVERIFY(original.open(QIODevice::ReadOnly));
    const QByteArray before = original.readAll();
    original.close();
    QMenu* menu = openExamplesMenu();
    QVERIFY(menu);
    QVERIFY(clickExample(menu, QStringLiteral("A patrol")));
    QVERIFY(w_->statusBar()->currentMessage().contains(QStringLiteral("your copy")));
    YamlEditor* ed = w_->textEditor();
    ed->setFocus();
    ed->moveCursor(QTextCursor::End);
    QTest::keyClicks(ed, "# my patrol");
    QTest::keyClick(ed, Qt::Key_Return);

    QTemporaryDir mine;
    const QString copy = mine.filePath("rounds/my_patrol.yaml");
    QVERIFY(QDir().mkpath(mine.filePath("rounds")));
    QStringList starts;
    w_->setFileQuestion([&](const QString&, const QString& start, const QString&) {
        starts << start;
        return copy;
    });
    QTest::keyClick(w_, Qt::Key_S, Qt::ControlModifier);
    QCOMPARE(starts.size(), 1);
    QCOMPARE(QFileInfo(starts[0]).fileName(), QStringLiteral("patrol.yaml"));
    QVERIFY2(QFileInfo(starts[0]).absolutePath() != exampleDir(), qPrintable(starts[0]));
    QCOMPARE(w_->session()->path(), copy);
    QVERIFY(!w_->isWindowModified());
    QFile saved(copy);
    QVERIFY(saved.open(QIODevice::ReadOnly));
    QVERIFY(saved.readAll().endsWith("# my patrol\n"));
    QVERIFY(QFileInfo::exists(mine.filePath("rounds/skills_library.yaml")));
    QVERIFY(w_->statusBar()->currentMessage().contains(QStringLiteral("skills_library.yaml")));
    QVERIFY(w_->session()->runnable()); // its import is found beside it
    QVERIFY(w_->session()->diagnostics().all().empty());
    QVERIFY(original.open(QIODevice::ReadOnly));
    QCOMPARE(original.readAll(), before);
    original.close();

    // The copy is the user's now: Ctrl+S saves it where it is.
    ed->setFocus();
    QTest::keyClicks(ed, "# again");
    QTest::keyClick(ed, Qt::Key_Return);
    QTest::keyClick(w_, Qt::Key_S, Qt::ControlModifier);
    QCOMPARE(starts.size(), 1);
    QVERIFY(!w_->isWindowModified());

    // A second copy in the same folder keeps the library the user may have changed there; an example's
    // input samples go along under the copy's name.
    QFile lib(mine.filePath("rounds/skills_library.yaml"));
    QVERIFY(lib.open(QIODevice::Append) && lib.write("# mine\n") > 0);
    lib.close();
    w_->setSaveQuestion([](const QString&) { return QMessageBox::Discard; });
    QVERIFY(w_->openFile(example("patrol.yaml")));
    const QString second = mine.filePath("rounds/patrol2.yaml");
    w_->setFileQuestion([&](const QString&, const QString&, const QString&) { return second; });
    ed->setFocus();
    QTest::keyClicks(ed, "# two");
    QTest::keyClick(w_, Qt::Key_S, Qt::ControlModifier);
    QCOMPARE(w_->session()->path(), second);
    QVERIFY(lib.open(QIODevice::ReadOnly));
    QVERIFY(lib.readAll().endsWith("# mine\n"));
    lib.close();
    QVERIFY(w_->statusBar()->currentMessage().contains(QStringLiteral("kept")));

    QVERIFY(w_->openFile(example("robot_fetch.yaml")));
    const QString fetch = mine.filePath("fetch.yaml");
    w_->setFileQuestion([&](const QString&, const QString&, const QString&) { return fetch; });
    ed->setFocus();
    QTest::keyClicks(ed, "# fetch");
    QTest::keyClick(w_, Qt::Key_S, Qt::ControlModifier);
    QCOMPARE(w_->session()->path(), fetch);
    QVERIFY(QFileInfo::exists(mine.filePath("robot_fetch_input.yaml"))); // by the name its comments give

    // Never over the copy itself, nor into the examples folder.
    QVERIFY(w_->openFile(example("patrol.yaml")));
    const QString clash = mine.filePath("skills_library.yaml");
    w_->setFileQuestion([&](const QString&, const QString&, const QString&) { return clash; });
    ed->setFocus();
    ed->moveCursor(QTextCursor::End);
    QTest::keyClicks(ed, "# clash");
    QTest::keyClick(w_, Qt::Key_S, Qt::ControlModifier);
    QCOMPARE(w_->session()->path(), clash);
    QVERIFY(w_->statusBar()->currentMessage().contains(QStringLiteral("was not copied")));
    QFile tree(clash);
    QVERIFY(tree.open(QIODevice::ReadOnly));
    QVERIFY(tree.readAll().endsWith("# clash"));
}

#include "test_gui_examples.moc"
