// Editing speed on the real window (offscreen), on trees of 2,000 nodes (issue 4 asks for under 50 ms) and,
// to see how it scales, of 20,000:
// one structured edit command with its rebuild, relayout and repaint; its undo; and the revalidation after
// a keystroke in the YAML text pane (the text becomes the document: parse, expand, compile, redraw).
// Built, never run by ctest:  QT_QPA_PLATFORM=offscreen build/tests/guibench_edit
#include "bench_trees.h"
#include "document_session.h"
#include "edit_actions.h"
#include "main_window.h"
#include "text_sync.h"
#include "tree_canvas.h"
#include "tree_scene.h"
#include "yaml_editor.h"

#include <QElapsedTimer>
#include <QUndoStack>
#include <QtTest>

#include <algorithm>
#include <vector>

using namespace tp;
using namespace tp::ui;

namespace {

// A plain tree of `nodes` primary nodes: a root sequence of selectors of conditions and actions.
std::string plainTree(int nodes) {
    const int groups = std::max(1, (nodes - 1) / 10);
    std::string y = "nodes:\n  root:\n    type: sequence\n    children: [";
    for (int g = 0; g < groups; ++g) y += (g ? ", g" : "g") + std::to_string(g);
    y += "]\n";
    for (int g = 0; g < groups; ++g) {
        const std::string G = std::to_string(g);
        y += "  g" + G + ": {type: selector, children: [";
        for (int k = 0; k < 9; ++k) y += (k ? ", n" : "n") + G + "_" + std::to_string(k);
        y += "]}\n";
        for (int k = 0; k < 9; ++k) {
            const std::string N = "n" + G + "_" + std::to_string(k);
            if (k % 2)
                y += "  " + N + ": {type: action, assign: {x" + G + ": x" + G + " + 1}}\n";
            else
                y +=
                    "  " + N + ": {type: condition, S: x" + G + " > " + std::to_string(k) + ", R: default}\n";
        }
    }
    return y;
}

void paint(MainWindow& w) {
    w.canvas()->viewport()->repaint();
    QCoreApplication::processEvents();
}

} // namespace

class GuiBenchEdit : public QObject {
    Q_OBJECT
  private slots:
    void editCommand_data();
    void editCommand();
    void undo_data() { editCommand_data(); }
    void undo();
    void keystroke_data() { editCommand_data(); }
    void keystroke();
};

void GuiBenchEdit::editCommand_data() {
    QTest::addColumn<bool>("templated");
    QTest::addColumn<int>("nodes");
    QTest::newRow("2000 plain nodes") << false << 2000;
    QTest::newRow("2000 nodes, templates expanded") << true << 2000;
    QTest::newRow("20000 plain nodes") << false << 20000;
    QTest::newRow("20000 nodes, templates expanded") << true << 20000;
}

static void openTree(MainWindow& w, bool templated, int nodes) {
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const std::string y = templated ? benchtrees::templatedTree(nodes, false) : plainTree(nodes);
    QVERIFY(w.session()->loadText(QString::fromStdString(y), "/tmp/bench.yaml"));
    if (templated) w.session()->expandAll();
    paint(w);
}

// The edit measured: a child added under a node in the middle (a parent inserted above one, in the templated
// tree, whose nodes there are templated).
static bool editInTheMiddle(MainWindow& w, bool templated) {
    w.session()->selectByName(templated ? "c50_3" : "g100");
    return templated ? w.editActions()->insertParent("sequence") : w.editActions()->addChild("action");
}

void GuiBenchEdit::editCommand() {
    QFETCH(bool, templated);
    QFETCH(int, nodes);
    MainWindow w;
    openTree(w, templated, nodes);
    // Each edit is a patch of the text (issue 10): the children line and the new node's lines change. The
    // places of the new text are read off the UI thread after the repaint, and the next edit is made from
    // them: a user's next edit comes after that, so the wait is not part of what is measured (medians of
    // seven edits, reported as the benchmark's result).
    std::vector<double> ms;
    for (int k = 0; k < 7; ++k) {
        while (w.session()->isBuilding()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
        QElapsedTimer t;
        t.start();
        QVERIFY(editInTheMiddle(w, templated));
        paint(w);
        ms.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    std::sort(ms.begin(), ms.end());
    QTest::setBenchmarkResult(ms[ms.size() / 2], QTest::WalltimeMilliseconds);
    while (w.session()->isBuilding()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
}

void GuiBenchEdit::undo() {
    QFETCH(bool, templated);
    QFETCH(int, nodes);
    MainWindow w;
    openTree(w, templated, nodes);
    // A rename, undone and redone.
    w.session()->selectByName(templated ? "c50_3" : "g100");
    QVERIFY(w.editActions()->renameSelected("renamed"));
    paint(w);
    QBENCHMARK {
        w.session()->undoStack()->undo();
        paint(w);
        w.session()->undoStack()->redo();
        paint(w);
    }
}

void GuiBenchEdit::keystroke() {
    QFETCH(bool, templated);
    QFETCH(int, nodes);
    MainWindow w;
    openTree(w, templated, nodes);
    const QString base = w.session()->text();
    int i = 0;
    QBENCHMARK {
        // One character more in a comment at the end: the text pane hands the text over and everything
        // is revalidated and redrawn.
        w.session()->setText(base + QStringLiteral("# %1\n").arg(i++));
        // The text is read off the UI thread: wait for the new tree, then draw it.
        while (w.session()->isBuilding()) QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
        paint(w);
    }
}

QTEST_MAIN(GuiBenchEdit)
#include "guibench_edit.moc"
