// GUI speed on the real window (offscreen): opening a file to the first paint, one Step (tick + repaint
// of the changed items) and toggling a templated node, on trees of 2,000 and 20,000 nodes.
// Built, never run by ctest:  QT_QPA_PLATFORM=offscreen build/tests/guibench_window
#include "bench_trees.h"
#include "document_session.h"
#include "main_window.h"
#include "tree_canvas.h"
#include "tree_scene.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <random>

using namespace tp;
using namespace tp::ui;

namespace {

std::string treeYaml(int nodes) {
    return benchtrees::templatedTree(nodes, true);
}

QString writeTree(QTemporaryDir& dir, int nodes) {
    const QString path = dir.filePath(QString("tree%1.yaml").arg(nodes));
    std::ofstream(path.toStdString()) << treeYaml(nodes);
    return path;
}

void paint(MainWindow& w) {
    w.canvas()->viewport()->repaint();
    QCoreApplication::processEvents();
}

} // namespace

class GuiBenchWindow : public QObject {
    Q_OBJECT
  private slots:
    void openToFirstPaint_data();
    void openToFirstPaint();
    void step_data() { openToFirstPaint_data(); }
    void step();
    void toggleTemplatedNode_data() { openToFirstPaint_data(); }
    void toggleTemplatedNode();
};

void GuiBenchWindow::openToFirstPaint_data() {
    QTest::addColumn<int>("nodes");
    QTest::newRow("2000 nodes") << 2000;
    QTest::newRow("20000 nodes") << 20000;
}

void GuiBenchWindow::openToFirstPaint() {
    QFETCH(int, nodes);
    QTemporaryDir dir;
    const QString path = writeTree(dir, nodes);
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.session()->open(path);
    w.session()->expandAll();
    QVERIFY(w.session()->runnable());
    QBENCHMARK {
        w.openFile(path);
        w.session()->expandAll(); // the expanded tree: every node drawn
        paint(w);
    }
    QVERIFY(w.canvas()->treeScene()->nodeItems().size() >= static_cast<std::size_t>(nodes * 0.9));
}

void GuiBenchWindow::step() {
    QFETCH(int, nodes);
    QTemporaryDir dir;
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openFile(writeTree(dir, nodes));
    w.session()->expandAll();
    paint(w);
    QBENCHMARK {
        w.session()->step();
        paint(w);
    }
}

void GuiBenchWindow::toggleTemplatedNode() {
    QFETCH(int, nodes);
    QTemporaryDir dir;
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.openFile(writeTree(dir, nodes));
    w.session()->expandAll();
    paint(w);
    const int inst = w.session()->tree().instanceByName.at("s0");
    QBENCHMARK {
        w.session()->toggleInstance(inst);
        paint(w);
    }
}

QTEST_MAIN(GuiBenchWindow)
#include "guibench_window.moc"
