// Editing through the real window (offscreen): each structured command through its action and through the
// canvas's context menu, checked on the YAML it writes; undo gives back the exact previous YAML and redo
// the new one; renaming follows every reference; typing in the text pane (a syntax error keeps the last good
// tree); the library's quick add; save/load round trip, the modified marker, a refused save that loses
// nothing, the question on close; exports; the autosave copy and its restore.
#include "autosave_store.h"
#include "build.h"
#include "colors.h"
#include "document_edit.h"
#include "document_io.h"
#include "document_session.h"
#include "edit_actions.h"
#include "errors_panel.h"
#include "executor.h"
#include "gui_test_util.h"
#include "library_panel.h"
#include "main_window.h"
#include "make_template_dialog.h"
#include "node_item.h"
#include "template_tab.h"
#include "text_sync.h"
#include "tree_canvas.h"
#include "tree_scene.h"
#include "yaml_editor.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QMimeData>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using namespace tp::testutil;

namespace {

QString readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(f.readAll());
}

void writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
}

const char* kTree = R"(nodes:
  root: {type: sequence, children: [check, go]}
  check: {type: condition, S: x > 0, R: default}
  go: {type: action, assign: {y: __STATE__check + 1}}
samples: [{x: 0}, {x: 1}]
)";

} // namespace

class TestGuiEditing : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void init();
    void cleanup();

    void addChildThenUndoRedo();
    void everyCommandUndoesToTheExactText_data();
    void everyCommandUndoesToTheExactText();
    void insertParentAndDeleteKeepingChildren();
    void deleteSubtreeFromTheContextMenu();
    void renameFollowsEveryReference();
    void changeTypeAndReorder();
    void cutAndPasteAsYaml();
    void dropMovesASubtree();
    void quickAddFromTheLibrary();
    void inlineGivesTheSameTrace();
    void typingWithASyntaxErrorKeepsTheLastGoodTree();
    void typingIsOneUndoableCommand();
    void cursorInTextSelectsTheNode();
    void unchangedDocumentSavesByteForByte();
    void saveRoundTripAndModifiedMarker();
    void refusedSaveLosesNothing();
    void closingAsksAboutUnsavedChanges();
    void exportsExpandedYamlDotAndImage();
    void autosaveAndRestore();
    void templateTabFromTheLibrary();
    void makeTemplateThroughTheWindow();
    void selfReferenceDoesNotCrash();
    void pasteThatBreaksTheTreeIsRefused();
    void menuClipboardGoesToTheFocusedText();
    void templateTabSuspendsTheTreeCommands();
    void typingKeepsLineEndsAndNoBreakSpaces();
    void autosaveTakesTypingNotYetHandedOver();
    void renameAndSaveChangeOnlyTheLinesOfTheName();
    void cutAndPasteCarryTheComments();
    void aPatchThatDoesNotReadIsWrittenCanonically();
    void screenshots();

  private:
    QString text() const { return w_->session()->text(); }
    void select(const char* name) { w_->session()->selectByName(name); }
    QAction* act(const char* name) const { return w_->action(name); }

    std::unique_ptr<MainWindow> w_;
    QTemporaryDir dir_;
};

void TestGuiEditing::initTestCase() {
    QStandardPaths::setTestModeEnabled(true); // the autosave folder goes under ~/.qttest
    QApplication::setApplicationName("treeplate-test-editing");
}

void TestGuiEditing::init() {
    QDir(AutosaveStore::defaultDirectory()).removeRecursively();
    w_ = std::make_unique<MainWindow>();
    w_->setSaveQuestion([](const QString&) { return QMessageBox::Discard; });
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    const QString path = dir_.filePath("tree.yaml");
    writeFile(path, kTree);
    QVERIFY(w_->openFile(path));
}

void TestGuiEditing::cleanup() {
    w_.reset();
}

void TestGuiEditing::addChildThenUndoRedo() {
    const QString before = text();
    select("root");
    act("addChild")->trigger();
    const QString after = text();
    QVERIFY(after.contains("children: [check, go, action]"));
    // A patch of the text: the children line and one new line in the style of its flow neighbours.
    QVERIFY2(after.contains("\n  action: {type: action, assign: {}}\n"), qPrintable(after));
    QCOMPARE(after.count('\n'), before.count('\n') + 1);
    QCOMPARE(w_->session()->tree().nodes[w_->session()->selectedNode()].name, std::string("action"));
    QVERIFY(w_->canvas()->treeScene()->itemForNode(w_->session()->tree().find("action")));
    // The edited document was built from memory; the places of the new text follow off the UI thread,
    // and the text pane then marks the new node's lines.
    QTRY_VERIFY(!w_->session()->isBuilding());
    const int line = int(after.left(after.indexOf("  action: {")).count('\n')) + 1;
    QCOMPARE(w_->textEditor()->highlightedLines(), qMakePair(line, line));
    QVERIFY(w_->isWindowModified());
    QCOMPARE(act("undo")->text(), QString("&Undo Add action"));
    act("undo")->trigger();
    QCOMPARE(text(), before); // exactly the bytes read, the user's layout included
    QVERIFY(!w_->isWindowModified());
    QCOMPARE(w_->session()->tree().find("action"), -1);
    act("redo")->trigger();
    QCOMPARE(text(), after);
    QVERIFY(w_->canvas()->treeScene()->itemForNode(w_->session()->tree().find("action")));
}

void TestGuiEditing::everyCommandUndoesToTheExactText_data() {
    QTest::addColumn<QString>("command");
    for (const char* c : {"addChild", "insertParent", "deleteSubtree", "deleteNode", "moveUp", "moveDown",
                          "rename", "changeType", "cutPaste", "drop", "inspectorS", "makeTemplate"})
        QTest::newRow(c) << QString(c);
}

void TestGuiEditing::everyCommandUndoesToTheExactText() {
    QFETCH(QString, command);
    // A file written by hand (comments, its own layout): undo must give back these very bytes.
    const QString path = dir_.filePath("hand.yaml");
    const QByteArray hand =
        "# by hand\nnodes:\n  root:   {type: sequence, children: [check, go]}  # the root\n"
        "  check: {type: condition, S: x > 0, R: default}\n"
        "  go:    {type: action, assign: {y: __STATE__check + 1}}\n"
        "samples: [{x: 0}, {x: 1}]\n";
    writeFile(path, hand);
    QVERIFY(w_->openFile(path));
    const QString before = text();
    EditActions* e = w_->editActions();
    w_->editActions()->setNameQuestion([](const QString&) { return QString("ready"); });
    bool ok = false;
    if (command == "addChild") {
        select("root"), ok = e->addChild("condition");
    } else if (command == "insertParent") {
        select("go"), ok = e->insertParent("selector");
    } else if (command == "deleteSubtree") {
        select("go"), ok = e->deleteSelected(false);
    } else if (command == "deleteNode") {
        select("check"), ok = e->insertParent("parallel");
        select("parallel"), ok = ok && e->deleteSelected(true);
    } else if (command == "moveUp") {
        select("go"), ok = e->moveSelected(-1);
    } else if (command == "moveDown") {
        select("check"), ok = e->moveSelected(+1);
    } else if (command == "rename") {
        select("check"), act("rename")->trigger(), ok = text() != before;
    } else if (command == "changeType") {
        select("root"), ok = e->changeSelectedType("parallel");
    } else if (command == "cutPaste") {
        select("go"), ok = e->cutSelected();
        select("root"), ok = ok && e->paste();
    } else if (command == "drop") {
        emit w_->canvas()->nodeDroppedBeside("go", w_->session()->tree().find("check"), false);
        ok = text() != before;
    } else if (command == "inspectorS") {
        select("check");
        ok = w_->session()->edit("Set S of check", [](Document& d, std::string& error) {
            return setField(d.nodes, "check", "S", Value::scalar("x > 5"), &error);
        });
    } else if (command == "makeTemplate") {
        select("root");
        MakeTemplateSpec spec{"guard", "root", {{"go", "child"}}, {}};
        QString error;
        ok = MakeTemplateDialog::apply(w_->session(), spec, &error);
    }
    QVERIFY2(ok, qPrintable(command));
    const QString after = text();
    if (command == "deleteNode" || command == "cutPaste")
        QCOMPARE(after, before); // undone by the second command: the patches leave the bytes as read
    else
        QVERIFY(after != before);
    QVERIFY2(buildFromText(after.toStdString(), "x.yaml")->runnable(), qPrintable(after)); // it still runs
    QUndoStack* undo = w_->session()->undoStack();
    while (undo->canUndo()) act("undo")->trigger();
    QCOMPARE(text(), before);
    QCOMPARE(w_->textEditor()->toPlainText(), before); // what the text pane shows, too
    QVERIFY(!w_->isWindowModified());
    while (undo->canRedo()) act("redo")->trigger();
    QCOMPARE(text(), after);
}

void TestGuiEditing::insertParentAndDeleteKeepingChildren() {
    select("check");
    act("insertParent")->trigger();
    QVERIFY2(text().contains("  root: {type: sequence, children: [sequence, go]}\n"), qPrintable(text()));
    QVERIFY(text().contains("  sequence: {type: sequence, children: [check]}\n"));
    const QString inserted = text();
    select("sequence");
    act("deleteNode")->trigger();
    QCOMPARE(text(), QString(kTree)); // the parent's line gone, root's children as they were
    QCOMPARE(w_->session()->tree().find("sequence"), -1);
    act("undo")->trigger();
    QCOMPARE(text(), inserted);
}

void TestGuiEditing::deleteSubtreeFromTheContextMenu() {
    const int node = w_->session()->tree().find("go");
    w_->session()->select(node);
    QMenu menu;
    emit w_->canvas()->contextMenuAboutToShow(&menu, node);
    QAction* del = nullptr;
    for (QAction* a : menu.actions())
        if (a->objectName() == "deleteSubtree") del = a;
    QVERIFY(del);
    QVERIFY(del->isEnabled());
    del->trigger();
    QVERIFY(!text().contains("go:"));
    QVERIFY(text().contains("children: [check]"));
    QCOMPARE(w_->session()->tree().find("go"), -1);
    QCOMPARE(act("undo")->text(), QString("&Undo Delete go"));
}

void TestGuiEditing::renameFollowsEveryReference() {
    select("check");
    w_->editActions()->setNameQuestion([](const QString&) { return QString("ready"); });
    act("rename")->trigger();
    QVERIFY2(text().contains("children: [ready, go]"), qPrintable(text()));
    QVERIFY(text().contains("  ready: {type: condition, S: x > 0, R: default}\n"));
    // Only the lines that hold the name changed.
    QCOMPARE(text(), QString(kTree).replace("check", "ready"));
    QVERIFY(text().contains("y: __STATE__ready + 1")); // the expression follows
    QVERIFY(!text().contains("check"));
    QVERIFY(w_->session()->runnable());
    QCOMPARE(w_->session()->tree().nodes[w_->session()->selectedNode()].name, std::string("ready"));
    // A clash is refused, nothing changes.
    const QString before = text();
    select("go");
    QVERIFY(!w_->editActions()->renameSelected("ready"));
    QCOMPARE(text(), before);
}

void TestGuiEditing::changeTypeAndReorder() {
    select("root");
    QVERIFY(w_->editActions()->changeSelectedType("selector"));
    QVERIFY(text().contains("  root: {type: selector, children: [check, go]}\n"));
    select("go");
    act("moveUp")->trigger();
    QVERIFY2(text().contains("children: [go, check]"), qPrintable(text()));
    act("undo")->trigger();
    act("undo")->trigger();
    QCOMPARE(text(), QString(kTree)); // the bytes as read
}

void TestGuiEditing::cutAndPasteAsYaml() {
    select("go");
    act("cut")->trigger();
    const QString clip = QApplication::clipboard()->text();
    // The declaration as the file writes it: it pastes into a text editor as is.
    QCOMPARE(clip, QString("go: {type: action, assign: {y: __STATE__check + 1}}\n"));
    QVERIFY(!text().contains("  go:\n"));
    select("root");
    act("paste")->trigger();
    QVERIFY2(text().contains("children: [check, go]"), qPrintable(text()));
    // Pasting again: the name is taken, the copy gets a free one.
    select("root");
    act("paste")->trigger();
    QVERIFY2(text().contains("children: [check, go, go_2]"), qPrintable(text()));
}

void TestGuiEditing::dropMovesASubtree() {
    select("check");
    QVERIFY(w_->editActions()->insertParent("selector"));
    emit w_->canvas()->nodeDropped("go", w_->session()->tree().find("selector"));
    QVERIFY2(text().contains("  selector: {type: selector, children: [check, go]}\n"), qPrintable(text()));
    QVERIFY(text().contains("  root: {type: sequence, children: [selector]}\n"));
    // Beside a sibling: reordered.
    emit w_->canvas()->nodeDroppedBeside("go", w_->session()->tree().find("check"), false);
    QVERIFY2(text().contains("  selector: {type: selector, children: [go, check]}\n"), qPrintable(text()));
    emit w_->canvas()->nodeDroppedBeside("go", w_->session()->tree().find("check"), true);
    QVERIFY2(text().contains("  selector: {type: selector, children: [check, go]}\n"), qPrintable(text()));
    // Onto its own subtree: refused, nothing changes.
    const QString before = text();
    emit w_->canvas()->nodeDropped("selector", w_->session()->tree().find("check"));
    QCOMPARE(text(), before);
}

void TestGuiEditing::quickAddFromTheLibrary() {
    select("root");
    LibraryPanel* lib = w_->libraryPanel();
    QTest::keyClicks(lib->searchBox(), "cond");
    QCOMPARE(lib->firstMatch(), QString("condition"));
    QTest::keyClick(lib->searchBox(), Qt::Key_Return);
    QVERIFY2(text().contains("children: [check, go, condition]"), qPrintable(text()));
    QVERIFY(lib->searchBox()->text().isEmpty());
    // Templates are there too, with their arguments.
    QTest::keyClicks(lib->searchBox(), "lat");
    QCOMPARE(lib->firstMatch(), QString("t/latch"));
    const auto found = lib->list()->findItems("latch", Qt::MatchExactly | Qt::MatchRecursive);
    QVERIFY(!found.isEmpty());
    // Its arguments, then the first line of its comment.
    QVERIFY2(found.first()->text(1).startsWith("child*  ·  Latch: ticks its child"),
             qPrintable(found.first()->text(1)));
}

void TestGuiEditing::inlineGivesTheSameTrace() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    const QString before = text();
    const auto was = trace(before, {"example", "c"}, 5);
    select("example");
    QVERIFY(act("inlineInstance")->isEnabled());
    act("inlineInstance")->trigger();
    QVERIFY2(!text().contains("t/latch"), qPrintable(text()));
    QVERIFY(text().contains("_example_mask"));
    QCOMPARE(trace(text(), {"example", "c"}, 5), was);
}

void TestGuiEditing::typingWithASyntaxErrorKeepsTheLastGoodTree() {
    YamlEditor* ed = w_->textEditor();
    const std::size_t nodes = w_->session()->tree().nodes.size();
    QCOMPARE(ed->toPlainText(), text());
    ed->setFocus();
    ed->moveCursor(QTextCursor::End);
    QTest::keyClicks(ed, "oops: [unclosed");
    QTest::keyClick(ed, Qt::Key_Return);
    QTRY_VERIFY(w_->session()->textHasErrors());
    QCOMPARE(w_->session()->tree().nodes.size(), nodes); // the canvas keeps the last good tree
    QCOMPARE(w_->canvas()->treeScene()->nodeItems().size(), nodes);
    QVERIFY(!ed->statusBanner().isEmpty());
    QVERIFY(!ed->diagnostics().isEmpty());
    QVERIFY(w_->errorsPanel()->rowCount() > 0);
    QVERIFY(w_->session()->isModified());
    // A structured edit now would overwrite the typing: refused.
    select("root");
    QVERIFY(!w_->editActions()->addChild("action"));
    QVERIFY(ed->toPlainText().contains("oops: [unclosed"));
    // Fixing the text brings the tree back.
    QTest::keyClick(ed, Qt::Key_Backspace);
    QTest::keyClick(ed, Qt::Key_Backspace);
    QTest::keyClicks(ed, "]");
    QTRY_VERIFY(!w_->session()->textHasErrors());
    QVERIFY(ed->statusBanner().isEmpty());
}

void TestGuiEditing::typingIsOneUndoableCommand() {
    const QString before = text();
    YamlEditor* ed = w_->textEditor();
    ed->setFocus();
    QTextCursor c = ed->textCursor();
    c.movePosition(QTextCursor::Start);
    ed->setTextCursor(c);
    QTest::keyClicks(ed, "# my comment");
    QTest::keyClick(ed, Qt::Key_Return);
    QTRY_COMPARE(w_->session()->text(), "# my comment\n" + before);
    QCOMPARE(act("undo")->text(), QString("&Undo Edit YAML text"));
    // The comment is kept by a structured edit of the canvas? No: only by text edits; saving keeps it.
    QString error;
    QVERIFY(w_->session()->save(&error));
    QCOMPARE(readAll(w_->session()->path()), "# my comment\n" + before);
    act("undo")->trigger();
    QCOMPARE(text(), before);
    QCOMPARE(ed->toPlainText(), before);
}

void TestGuiEditing::cursorInTextSelectsTheNode() {
    YamlEditor* ed = w_->textEditor();
    ed->goTo(3, 3); // check: {...}
    QCOMPARE(w_->session()->selectedNode(), w_->session()->tree().find("check"));
    select("go");
    QCOMPARE(ed->highlightedLines(), qMakePair(4, 4));
}

void TestGuiEditing::renameAndSaveChangeOnlyTheLinesOfTheName() {
    // Issue 10's steps: open latch.yaml, select `c`, F2, `ready`, Ctrl+S: only the lines that hold `c`
    // change, both comments stay (and with them the template's description in the Library).
    const QString path = dir_.filePath("latch.yaml");
    const QString original = readAll(QStringLiteral(TREEPLATE_RESOURCES) + "/examples/latch.yaml");
    writeFile(path, original.toUtf8());
    QVERIFY(w_->openFile(path));
    select("c");
    w_->editActions()->setNameQuestion([](const QString&) { return QString("ready"); });
    w_->canvas()->setFocus();
    QTest::keyClick(w_->canvas(), Qt::Key_F2);
    QTest::keyClick(w_->canvas(), Qt::Key_S, Qt::ControlModifier);
    QVERIFY(!w_->isWindowModified());
    const QStringList was = original.split('\n'), now = readAll(path).split('\n');
    QCOMPARE(now.size(), was.size());
    const QRegularExpression holdsC(QStringLiteral("\\bc\\b"));
    for (int i = 0; i < was.size(); ++i) {
        if (was[i] == now[i]) continue;
        QVERIFY2(was[i].contains(holdsC), qPrintable(was[i] + " -> " + now[i]));
        QCOMPARE(QString(was[i]).replace(holdsC, "ready"), now[i]);
    }
    QVERIFY(now.join('\n').contains(
        "  latch:                       # remembers the first S or F of its child\n"));
    QVERIFY(now.join('\n').startsWith("# Latch, the paper's first node template\n"));
}

void TestGuiEditing::cutAndPasteCarryTheComments() {
    const QString path = dir_.filePath("commented.yaml");
    writeFile(path, "nodes:\n"
                    "  root: {type: sequence, children: [check, go]}   # the mission\n"
                    "  # checks x\n"
                    "  check: {type: condition, S: x > 0, R: default}   # positive\n"
                    "  go: {type: action, assign: {y: 1}}\n");
    QVERIFY(w_->openFile(path));
    select("check");
    w_->canvas()->setFocus();
    QTest::keyClick(w_->canvas(), Qt::Key_X, Qt::ControlModifier);
    QCOMPARE(text(), QString("nodes:\n"
                             "  root: {type: sequence, children: [go]}   # the mission\n"
                             "  go: {type: action, assign: {y: 1}}\n"));
    QCOMPARE(QApplication::clipboard()->text(),
             QString("# checks x\ncheck: {type: condition, S: x > 0, R: default}   # positive\n"));
    select("root");
    QTest::keyClick(w_->canvas(), Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(text(), QString("nodes:\n"
                             "  root: {type: sequence, children: [go, check]}   # the mission\n"
                             "  go: {type: action, assign: {y: 1}}\n"
                             "  # checks x\n"
                             "  check: {type: condition, S: x > 0, R: default}   # positive\n"));
    // Copied right after the paste (its places are still being read): the same lines.
    select("check");
    QTest::keyClick(w_->canvas(), Qt::Key_C, Qt::ControlModifier);
    QCOMPARE(QApplication::clipboard()->text(),
             QString("# checks x\ncheck: {type: condition, S: x > 0, R: default}   # positive\n"));
    // Pasted again: the copy is renamed, and keeps the comments.
    select("root");
    QTest::keyClick(w_->canvas(), Qt::Key_V, Qt::ControlModifier);
    QVERIFY2(
        text().endsWith("  # checks x\n  check_2: {type: condition, S: x > 0, R: default}   # positive\n"),
        qPrintable(text()));
}

void TestGuiEditing::aPatchThatDoesNotReadIsWrittenCanonically() {
    // `b` is an alias of `a`'s fields: deleting `a`'s lines leaves `*A` without its anchor. The places build
    // finds the patched text does not read, and the edit is written in the canonical style instead.
    const QString path = dir_.filePath("alias.yaml");
    writeFile(path, "nodes:\n  root: {type: sequence, children: [a, b]}\n"
                    "  a: &A {type: condition, S: x = 1, R: default}\n  b: *A\n");
    QVERIFY(w_->openFile(path));
    const QString before = text();
    select("a");
    w_->canvas()->setFocus();
    QTest::keyClick(w_->canvas(), Qt::Key_Delete);
    QVERIFY(text() != before);
    QTRY_VERIFY(!w_->session()->isBuilding());
    QVERIFY(!w_->session()->textHasErrors());
    auto b = buildFromText(text().toStdString(), "x.yaml");
    QVERIFY2(b->document && b->runnable(), qPrintable(text()));
    QVERIFY(!b->document->findNode("a") && b->document->findNode("b"));
    QCOMPARE(text(), QString::fromStdString(saveDocument(*b->document)));
    const QString canonical = text();
    QTest::keyClick(w_->canvas(), Qt::Key_Z, Qt::ControlModifier); // one undo step: the bytes as read
    QCOMPARE(text(), before);
    QTest::keyClick(w_->canvas(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(text(), canonical);
}

void TestGuiEditing::unchangedDocumentSavesByteForByte() {
    // A file Treeplate did not write, with comments and its own layout: saved unchanged, byte for byte.
    const QString path = dir_.filePath("mine.yaml");
    const QByteArray mine = "# my tree\nnodes:\n    root:   {type: sequence, children: [a]}   # root\n"
                            "    a: {type: action, assign: {x: 1}}\n";
    writeFile(path, mine);
    QVERIFY(w_->openFile(path));
    QVERIFY(w_->session()->save());
    QCOMPARE(readAll(path).toUtf8(), mine);
}

void TestGuiEditing::saveRoundTripAndModifiedMarker() {
    select("root");
    QVERIFY(w_->editActions()->addChild("condition"));
    QVERIFY(w_->windowTitle().contains("[*]"));
    QVERIFY(w_->isWindowModified());
    const QString edited = text();
    act("save")->trigger();
    QVERIFY(!w_->isWindowModified());
    QCOMPARE(readAll(w_->session()->path()), edited);
    // Read back: the same bytes, and the document the edit made.
    QVERIFY(w_->openFile(w_->session()->path()));
    QCOMPARE(text(), edited);
    auto b = buildFromText(edited.toStdString(), "x.yaml");
    QVERIFY(b->document);
    QVERIFY(b->document->findNode("condition"));
    // Format Document writes the canonical style, which reads back as itself byte for byte.
    act("formatDocument")->trigger();
    const QString formatted = text();
    QVERIFY(formatted.contains("  condition:\n    type: condition\n"));
    QCOMPARE(
        QString::fromStdString(saveDocument(*buildFromText(formatted.toStdString(), "x.yaml")->document)),
        formatted);
}

void TestGuiEditing::refusedSaveLosesNothing() {
    select("root");
    QVERIFY(w_->editActions()->addChild("action"));
    const QString edited = text();
    const QString original = readAll(w_->session()->path());
    // A folder that cannot be created (under a regular file) refuses the write, even for root.
    const QString blocked = dir_.filePath("tree.yaml") + "/sub/tree.yaml";
    QString error;
    QVERIFY(!w_->session()->saveAs(blocked, &error));
    QVERIFY2(error.contains("Could not save"), qPrintable(error));
    QCOMPARE(text(), edited); // nothing lost
    QVERIFY(w_->session()->isModified());
    QCOMPARE(readAll(w_->session()->path()), original); // and the file on disk is as it was
    QCOMPARE(w_->session()->path(), dir_.filePath("tree.yaml"));
}

void TestGuiEditing::closingAsksAboutUnsavedChanges() {
    select("root");
    QVERIFY(w_->editActions()->addChild("action"));
    int asked = 0;
    w_->setSaveQuestion([&](const QString& name) {
        ++asked;
        [&] { QCOMPARE(name, QString("tree.yaml")); }();
        return QMessageBox::Cancel;
    });
    QVERIFY(!w_->close()); // cancelled: still open, still modified
    QCOMPARE(asked, 1);
    QVERIFY(w_->session()->isModified());
    // Opening another file asks too.
    QVERIFY(!w_->openFile(example("latch.yaml")));
    QCOMPARE(asked, 2);
    w_->setSaveQuestion([&](const QString&) { return QMessageBox::Save; });
    QVERIFY(w_->close());
    QVERIFY(readAll(dir_.filePath("tree.yaml")).contains("children: [check, go, action]"));
}

void TestGuiEditing::exportsExpandedYamlDotAndImage() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    QStringList asked;
    QString target;
    w_->setFileQuestion([&](const QString& title, const QString&, const QString&) {
        asked << title;
        return target;
    });
    target = dir_.filePath("expanded.yaml");
    w_->action("exportExpanded")->trigger();
    const QString expanded = readAll(target);
    QVERIFY2(!expanded.contains("t/latch") && expanded.contains("_example_mask"), qPrintable(expanded));
    // Streamed, yet the very bytes of the expanded document written whole.
    QCOMPARE(expanded, QString::fromStdString(saveDocument(expandedDocument(*w_->session()->build()))));
    QCOMPARE(trace(expanded, {"example", "c"}, 5), trace(text(), {"example", "c"}, 5));
    target = dir_.filePath("tree.dot");
    w_->action("exportDot")->trigger();
    QVERIFY(readAll(target).startsWith("digraph"));
    target = dir_.filePath("tree.svg");
    w_->action("exportImage")->trigger();
    QVERIFY(readAll(target).contains("<svg"));
    target = dir_.filePath("tree.png");
    w_->action("exportImage")->trigger();
    QImage png(target);
    QVERIFY(!png.isNull());
    // With states, the latch's border is green at tick 3; without, everything is drawn as not run yet.
    for (int i = 0; i < 3; ++i) w_->session()->step();
    target = dir_.filePath("states.svg");
    w_->action("exportImage")->trigger();
    const QString green = colors::state(State::Success).name();
    QVERIFY(readAll(target).contains(green, Qt::CaseInsensitive));
    target = dir_.filePath("plain.svg");
    w_->action("exportImagePlain")->trigger();
    QVERIFY(!readAll(target).contains(green, Qt::CaseInsensitive));
    QCOMPARE(w_->session()->shownTick(), std::size_t(3)); // back where it was
    QCOMPARE(asked.size(), 6);
}

void TestGuiEditing::autosaveAndRestore() {
    select("root");
    QVERIFY(w_->editActions()->addChild("action"));
    const QString edited = text();
    const QString path = w_->session()->path();
    w_->autosaveNow();
    // The "crash": the window goes without saving or discarding (at once: while it lives it is a running
    // instance, which holds its copy's lock).
    w_->setSaveQuestion([](const QString&) { return QMessageBox::Discard; });
    auto crashed = std::move(w_);
    crashed->hide();
    crashed.reset();                         // not closed: no clean close, the copy stays
    QCOMPARE(readAll(path), QString(kTree)); // the file on disk was never touched

    w_ = std::make_unique<MainWindow>();
    w_->setSaveQuestion([](const QString&) { return QMessageBox::Discard; });
    QStringList offered;
    w_->setRestoreQuestion([&](const AutosaveEntry& e) {
        offered << e.originalPath;
        return true;
    });
    QCOMPARE(w_->offerRestore(), 1);
    QCOMPARE(offered, QStringList{QFileInfo(path).absoluteFilePath()});
    QCOMPARE(text(), edited);
    QCOMPARE(w_->session()->path(), QFileInfo(path).absoluteFilePath());
    QVERIFY(w_->session()->isModified());
    act("undo")->trigger(); // the restore is a change of the file on disk
    QCOMPARE(text(), QString(kTree));
    act("redo")->trigger();
    act("save")->trigger();
    QCOMPARE(readAll(path), edited);
    // Saved: nothing is offered any more.
    auto again = std::make_unique<MainWindow>();
    again->setRestoreQuestion([&](const AutosaveEntry&) { return true; });
    QCOMPARE(again->offerRestore(), 0);
}

void TestGuiEditing::templateTabFromTheLibrary() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    emit w_->libraryPanel()->openTemplateRequested("latch");
    QCOMPARE(w_->tabs()->count(), 2);
    auto* tab = qobject_cast<TemplateTab*>(w_->tabs()->currentWidget());
    QVERIFY(tab);
    QCOMPARE(tab->templateName(), QString("latch"));
    // An edit on the tab changes the template in the file, and the instance follows at once.
    tab->preview()->selectByName("~mask");
    QVERIFY(tab->editActions()->insertParent("sequence"));
    QVERIFY2(text().contains("~sequence"), qPrintable(text()));
    QVERIFY(w_->session()->tree().find("_example_sequence") >= 0);
    QCOMPARE(w_->action("undo")->text(), QString("&Undo Insert ~sequence above ~mask in template latch"));
    // Opening it again shows the same tab; opening another file closes it.
    w_->openTemplate("latch");
    QCOMPARE(w_->tabs()->count(), 2);
    w_->setSaveQuestion([](const QString&) { return QMessageBox::Discard; });
    QVERIFY(w_->openFile(example("latch.yaml")));
    QCOMPARE(w_->tabs()->count(), 1);
}

void TestGuiEditing::makeTemplateThroughTheWindow() {
    const auto was = trace(text(), {"root", "go"}, 2);
    select("root");
    QVERIFY(act("makeTemplate")->isEnabled());
    MakeTemplateSpec spec;
    spec.templateName = "guarded";
    spec.root = "root";
    spec.nodeArgs = {{"go", "child"}};
    QString error;
    QVERIFY2(MakeTemplateDialog::apply(w_->session(), spec, &error), qPrintable(error));
    QVERIFY2(text().contains("  guarded:\n"), qPrintable(text()));
    QVERIFY(text().contains("type: t/guarded"));
    QCOMPARE(trace(text(), {"root", "go"}, 2), was);
    act("undo")->trigger();
    QCOMPARE(text(), QString(kTree));
}

void TestGuiEditing::selfReferenceDoesNotCrash() {
    // A templated node passing itself as its child (one keystroke away while typing) makes a cycle.
    w_->session()->setText(
        "nodes:\n  root: {type: sequence, children: [x]}\n  x: {type: t/latch, child: x}\n");
    QTRY_VERIFY(!w_->session()->isBuilding());
    QVERIFY(w_->session()->diagnostics().hasErrors());
    QVERIFY(!w_->canvas()->treeScene()->nodeItems().empty());
    QVERIFY(w_->errorsPanel()->rowCount() > 0);
}

void TestGuiEditing::pasteThatBreaksTheTreeIsRefused() {
    const QString before = text();
    QApplication::clipboard()->setText("x: {type: t/latch, child: root}\n");
    select("check");
    QVERIFY(!w_->editActions()->paste()); // root -> check -> x -> root would be a cycle
    QCOMPARE(text(), before);
    QApplication::clipboard()->setText("x: {type: sequence, children: [x]}\n");
    select("root");
    QVERIFY(!w_->editActions()->paste());
    QCOMPARE(text(), before);
}

void TestGuiEditing::menuClipboardGoesToTheFocusedText() {
    const std::size_t nodes = w_->session()->tree().nodes.size();
    YamlEditor* ed = w_->textEditor();
    ed->setFocus();
    QTRY_VERIFY(ed->hasFocus());
    ed->moveCursor(QTextCursor::End);
    QApplication::clipboard()->setText("# pasted\n");
    select("root");
    act("paste")->trigger(); // Edit ▸ Paste, with the text pane focused
    QVERIFY(ed->toPlainText().contains("# pasted"));
    QCOMPARE(w_->session()->tree().nodes.size(), nodes); // no node was pasted into the tree
}

void TestGuiEditing::templateTabSuspendsTheTreeCommands() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    select("example");
    QVERIFY(act("deleteSubtree")->isEnabled());
    w_->openTemplate("latch");
    QVERIFY(!act("deleteSubtree")->isEnabled()); // it would delete what is not shown
    w_->tabs()->setCurrentIndex(0);
    QVERIFY(act("deleteSubtree")->isEnabled());
}

void TestGuiEditing::typingKeepsLineEndsAndNoBreakSpaces() {
    const QString path = dir_.filePath("crlf.yaml");
    const QString original =
        QString::fromUtf8("# a\u00a0b\r\nnodes:\r\n  a: {type: action, assign: {x: 1}}\r\n");
    writeFile(path, original.toUtf8());
    QVERIFY(w_->openFile(path));
    YamlEditor* ed = w_->textEditor();
    ed->setFocus();
    ed->moveCursor(QTextCursor::End);
    QTest::keyClicks(ed, "#");
    w_->textSync()->flush();
    QCOMPARE(text(), original + "#");
}

void TestGuiEditing::autosaveTakesTypingNotYetHandedOver() {
    YamlEditor* ed = w_->textEditor();
    ed->setFocus();
    ed->moveCursor(QTextCursor::End);
    QTest::keyClicks(ed, "# typed");
    w_->autosaveNow(); // before the pause hands the typing over
    const QDir store(AutosaveStore::defaultDirectory());
    const QStringList copies = store.entryList({"*.autosave.yaml"}, QDir::Files);
    QCOMPARE(copies.size(), 1);
    QVERIFY(readAll(store.filePath(copies.first())).endsWith("# typed"));
    QVERIFY(AutosaveStore().pending().isEmpty()); // the window holds it: not left over
}

void TestGuiEditing::screenshots() {
    // The README's pictures: the editor with the text pane, the library and the inspector.
    QVERIFY(w_->openFile(example("latch.yaml")));
    w_->resize(1400, 820);
    w_->session()->expandAll();
    select("c");
    QCoreApplication::processEvents();
    const QString dir =
        qEnvironmentVariable("TREEPLATE_ARTIFACTS", QDir::tempPath() + "/treeplate-artifacts");
    QDir().mkpath(dir);
    QVERIFY(w_->grab().save(dir + "/editing.png"));
    w_->openTemplate("latch");
    QCoreApplication::processEvents();
    QVERIFY(w_->grab().save(dir + "/template-tab.png"));
}

QTEST_MAIN(TestGuiEditing)
#include "test_gui_editing.moc"
