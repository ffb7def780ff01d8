// A tree with errors keeps its shape on the canvas: a child whose template is unknown, and one that is not
// declared, are drawn where the file lists them, marked as errors (red fill, dashed red border, a "!"
// badge), with the error on hover, a row in the Outline, and a box in the DOT export.
#include "colors.h"
#include "document_session.h"
#include "dot_writer.h"
#include "edge_item.h"
#include "errors_panel.h"
#include "gui_test_util.h"
#include "main_window.h"
#include "node_item.h"
#include "outline_model.h"
#include "outline_panel.h"
#include "tree_canvas.h"
#include "tree_scene.h"

#include <QHelpEvent>
#include <QTemporaryDir>
#include <QToolTip>
#include <QTreeView>
#include <QtTest>

using namespace tp;
using namespace tp::ui;

namespace {
constexpr const char* kBroken = "templates:\n"
                                "  t:\n"
                                "    nodes:\n"
                                "      $name: {type: condition, S: x = 1}\n"
                                "nodes:\n"
                                "  root: {type: sequence, children: [a, ghost, b, c]}\n"
                                "  a: {type: condition, S: x = 1}\n"
                                "  ghost: {type: t/nosuch}\n"
                                "  b: {type: condition, S: x = 2}\n";
} // namespace

class TestGuiBrokenTree : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void brokenChildrenAreDrawnInPlace();
    void hoverSaysWhy();
    void outlineAndDotShowThem();
    void clicksAndKeysOnThemAreHarmless();

  private:
    NodeItem* itemNamed(const QString& name) const {
        for (NodeItem* item : w_->canvas()->treeScene()->nodeItems())
            if (item->name() == name) return item;
        return nullptr;
    }
    QPoint onScreen(const NodeItem* item) const {
        return w_->canvas()->mapFromScene(item->sceneBoundingRect().center());
    }

    QTemporaryDir dir_;
    MainWindow* w_ = nullptr;
};

void TestGuiBrokenTree::init() {
    const QString path = dir_.filePath("broken.yaml");
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(kBroken);
    f.close();
    w_ = new MainWindow;
    w_->resize(1100, 800);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(w_->openFile(path));
    QTRY_VERIFY(!w_->canvas()->treeScene()->nodeItems().empty());
}

void TestGuiBrokenTree::cleanup() {
    delete w_;
    w_ = nullptr;
}

// root's four children in the file's order: a, ghost (unknown template), b, c (not declared); the two that
// could not be made are marked, with an edge from root as any child.
void TestGuiBrokenTree::brokenChildrenAreDrawnInPlace() {
    QVERIFY(!w_->session()->runnable());
    QCOMPARE(w_->canvas()->treeScene()->nodeItems().size(), std::size_t(5));
    NodeItem *a = itemNamed("a"), *ghost = itemNamed("ghost"), *b = itemNamed("b"), *c = itemNamed("c");
    QVERIFY(a && ghost && b && c);
    QVERIFY(!a->isBroken() && !b->isBroken());
    QVERIFY(ghost->isBroken() && c->isBroken());
    QCOMPARE(ghost->fillColor(), colors::brokenFill());
    QCOMPARE(c->fillColor(), colors::brokenFill());
    QVERIFY(a->pos().x() < ghost->pos().x() && ghost->pos().x() < b->pos().x() &&
            b->pos().x() < c->pos().x());
    QCOMPARE(ghost->pos().y(), a->pos().y());
    QVERIFY(w_->canvas()->treeScene()->edgeTo(ghost));
    QVERIFY(w_->canvas()->treeScene()->edgeTo(c));
    // The Errors panel lists both errors as before.
    const Diagnostics& d = w_->session()->diagnostics();
    QVERIFY(d.errorCount() >= 2);
    QVERIFY(testutil::savePng(w_->canvas(), "broken-tree"));
}

// Hovering a marked node shows the error that left it out, with its place.
void TestGuiBrokenTree::hoverSaysWhy() {
    for (const auto& [name, why] : {std::pair<QString, QString>{"ghost", "unknown template `nosuch`"},
                                    std::pair<QString, QString>{"c", "`c` is not declared"}}) {
        const QPoint at = onScreen(itemNamed(name));
        QHelpEvent help(QEvent::ToolTip, at, w_->canvas()->viewport()->mapToGlobal(at));
        QApplication::sendEvent(w_->canvas()->viewport(), &help);
        QTRY_VERIFY2(QToolTip::text().contains(why), qPrintable(QToolTip::text()));
        QVERIFY(QToolTip::text().contains("broken.yaml:6"));
        QToolTip::hideText();
    }
}

void TestGuiBrokenTree::outlineAndDotShowThem() {
    const QAbstractItemModel* m = w_->outlinePanel()->view()->model();
    const QModelIndex root = m->index(0, 0);
    QCOMPARE(m->rowCount(root), 4);
    QCOMPARE(m->index(1, OutlineModel::Name, root).data().toString(), QString("ghost"));
    QCOMPARE(m->index(1, OutlineModel::Kind, root).data().toString(), QString("error"));
    QVERIFY(m->index(1, OutlineModel::Name, root).data(Qt::ToolTipRole).toString().contains("nosuch"));
    QCOMPARE(m->index(3, OutlineModel::Name, root).data().toString(), QString("c"));
    const std::string dot = writeDot(w_->session()->tree(), w_->session()->viewTree(), {});
    QVERIFY2(dot.find("ghost\\n(error)") != std::string::npos, dot.c_str());
    QVERIFY(dot.find("dashed") != std::string::npos);
}

// Clicking a marked node selects nothing (it is not a node of the tree); E, C, and a drag from it do nothing.
void TestGuiBrokenTree::clicksAndKeysOnThemAreHarmless() {
    w_->session()->select(w_->session()->tree().find("a"));
    const QPoint at = onScreen(itemNamed("ghost"));
    QTest::mouseClick(w_->canvas()->viewport(), Qt::LeftButton, {}, at);
    QCOMPARE(w_->session()->selectedNode(), -1);
    QTest::keyClick(w_->canvas(), Qt::Key_E);
    QTest::keyClick(w_->canvas(), Qt::Key_C);
    QTest::mousePress(w_->canvas()->viewport(), Qt::LeftButton, {}, at);
    QTest::mouseMove(w_->canvas()->viewport(), at + QPoint(40, 40));
    QTest::mouseRelease(w_->canvas()->viewport(), Qt::LeftButton, {}, at + QPoint(40, 40));
    QCOMPARE(w_->canvas()->treeScene()->nodeItems().size(), std::size_t(5));
    QVERIFY(!w_->session()->isModified());
}

QTEST_MAIN(TestGuiBrokenTree)
#include "test_gui_broken_tree.moc"
