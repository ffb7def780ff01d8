// An edit of a large tree redraws what changed, not everything (issue 4's speed): the canvas keeps the items
// of the nodes still drawn (and their edges and frames) and shows what changed exactly as a fresh drawing
// would; the text pane replaces only the lines that differ. Checked through the real window, offscreen.
#include "colors.h"
#include "document_session.h"
#include "edge_item.h"
#include "edit_actions.h"
#include "frame_item.h"
#include "main_window.h"
#include "node_item.h"
#include "text_sync.h"
#include "tree_canvas.h"
#include "tree_scene.h"
#include "yaml_editor.h"

#include <QGraphicsItem>
#include <QRandomGenerator>
#include <QTextBlock>
#include <QUndoStack>
#include <QtTest>

#include <algorithm>
#include <map>
#include <set>

using namespace tp;
using namespace tp::ui;

namespace {

const char* kTree = R"(nodes:
  root: {type: sequence, children: [check, go, more]}
  check: {type: condition, S: x > 0, R: default}
  go: {type: action, assign: {y: __STATE__check + 1}}
  more: {type: selector, children: [a, b]}
  a: {type: action, assign: {z: 1}}
  b: {type: action, assign: {z: 2}}
)";

// The built-in latch (resources/templates/latch.yaml).
const char* kLatch = R"(nodes:
  root: {type: sequence, children: [example, after]}
  example: {type: t/latch, child: c}
  c: {type: sequence, children: [c1]}
  c1: {type: condition, S: x = 1, F: x = 2, R: default}
  after: {type: action, assign: {y: 1}}
)";

// A root sequence of `groups` selectors of ten actions each.
QString wideTree(int groups) {
    QString y = "nodes:\n  root:\n    type: sequence\n    children: [";
    for (int g = 0; g < groups; ++g) y += (g ? ", g" : "g") + QString::number(g);
    y += "]\n";
    for (int g = 0; g < groups; ++g) {
        y += QString("  g%1: {type: selector, children: [").arg(g);
        for (int k = 0; k < 10; ++k) y += QString(k ? ", n%1_%2" : "n%1_%2").arg(g).arg(k);
        y += "]}\n";
        for (int k = 0; k < 10; ++k)
            y += QString("  n%1_%2: {type: action, assign: {x: %2}}\n").arg(g).arg(k);
    }
    return y;
}

} // namespace

class TestGuiIncremental : public QObject {
    Q_OBJECT
  private slots:
    void init() {
        w_ = std::make_unique<MainWindow>();
        w_->setSaveQuestion([](const QString&) { return QMessageBox::Discard; });
        w_->show();
        QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    }
    void cleanup() { w_.reset(); }

    void anEditKeepsTheItemsOfUnchangedNodes() {
        load(kTree);
        const std::map<QString, NodeItem*> before = itemsByName();
        const std::map<QString, EdgeItem*> edgesBefore = edgesByChild();
        select("more");
        QVERIFY(w_->editActions()->addChild("condition"));
        const std::map<QString, NodeItem*> after = itemsByName();
        QCOMPARE(after.size(), before.size() + 1);
        for (const auto& [name, item] : before) QCOMPARE(after.at(name), item);
        QVERIFY(after.count("condition"));
        // The new node hangs from its parent's (kept) item, right of its new siblings.
        EdgeItem* e = scene()->edgeTo(after.at("condition"));
        QVERIFY(e);
        QCOMPARE(e->from(), after.at("more"));
        QVERIFY(after.at("condition")->pos().x() > after.at("b")->pos().x());
        QCOMPARE(scene()->edgeTo(after.at("a")), edgesBefore.at("a"));
        expectDrawnAsFresh();
        // Undo brings the old tree back with the same items again; the new node's item is gone.
        w_->session()->undoStack()->undo();
        QCOMPARE(itemsByName(), before);
        expectDrawnAsFresh();
    }

    // Items are matched in drawing order first, by name only where that order breaks (issue 13): a node
    // added before all the others, one deleted among them, and two broken children drawn with one name.
    void itemsAreKeptWhereTheDrawingOrderBreaks() {
        load(QStringLiteral(R"(nodes:
  root: {type: sequence, children: [first, mid, last, ghost]}
  first: {type: sequence, children: [f1, f2, ghost]}
  f1: {type: action, assign: {z: 1}}
  f2: {type: action, assign: {z: 2}}
  mid: {type: action, assign: {z: 3}}
  last: {type: selector, children: [l1, l2]}
  l1: {type: action, assign: {z: 4}}
  l2: {type: action, assign: {z: 5}}
)"));
        const std::vector<NodeItem*> drawn = scene()->nodeItems();
        QCOMPARE(std::count_if(drawn.begin(), drawn.end(), [](NodeItem* i) { return i->name() == "ghost"; }),
                 2);
        const std::set<NodeItem*> before(drawn.begin(), drawn.end());
        std::map<NodeItem*, QString> names; // read before an item may be deleted
        for (NodeItem* item : drawn) names[item] = item->name();
        select("root");
        QVERIFY(w_->editActions()->addChild("condition")); // drawn right of the root's children: late
        select("first");
        QVERIFY(w_->editActions()->insertParent("parallel")); // a new node early in the drawing order
        std::set<NodeItem*> after(scene()->nodeItems().begin(), scene()->nodeItems().end());
        QCOMPARE(after.size(), before.size() + 2);
        for (NodeItem* item : before) { // each kept for its own node
            QVERIFY2(after.count(item), qPrintable(names[item]));
            QCOMPARE(item->name(), names[item]);
        }
        expectDrawnAsFresh();
        select("mid");
        QVERIFY(w_->editActions()->deleteSelected(false));
        after = std::set<NodeItem*>(scene()->nodeItems().begin(), scene()->nodeItems().end());
        QCOMPARE(after.size(), before.size() + 1);
        for (NodeItem* item : before)
            if (names[item] != "mid") {
                QVERIFY2(after.count(item), qPrintable(names[item]));
                QCOMPARE(item->name(), names[item]);
            }
        expectDrawnAsFresh();
    }

    void aChangedNodeIsRedrawnInPlace() {
        load(kTree);
        select("go");
        QVERIFY(w_->editActions()->renameSelected("start"));
        const std::map<QString, NodeItem*> after = itemsByName();
        QVERIFY(!after.count("go"));
        QVERIFY(after.at("start")->label().join(' ').contains("start"));
        // `check` is the same node, `go`'s place is taken by `start`, and the edge follows.
        QCOMPARE(scene()->edgeTo(after.at("start"))->from(), after.at("root"));
        // Changing what a node shows (a condition's expression) restyles its item, the same one.
        NodeItem* check = after.at("check");
        select("check");
        QVERIFY(w_->session()->edit("Edit S", [](Document& doc, std::string&) {
            for (NodeDecl& d : doc.nodes)
                if (d.name == "check") d.body.set("S", Value::scalar("x > 100"));
            return true;
        }));
        QCOMPARE(itemsByName().at("check"), check);
        QVERIFY(check->label().join(' ').contains("x > 100"));
        expectDrawnAsFresh();
    }

    // Text typed into the text pane: nodes keep their names and places but show other fields, a hidden
    // instance other arguments. A rebuild copies the content of the items whose node is unchanged: these
    // must be made again from their new fields.
    void typedFieldChangesAreDrawn() {
        load(kLatch);
        const std::map<QString, NodeItem*> before = itemsByName();
        QVERIFY(before.at("example")->label().join(' ').contains("child: c"));
        typeOver("child: c}", 7, "d");          // the latch's argument
        typeOver("c: {type: sequence", 0, "d"); // and the node it names
        typeOver("S: x = 1", 7, "3");           // a member's expression
        typeOver("assign: {y: 1}", 12, "2");    // a node of the file
        QTRY_VERIFY(w_->session()->text().contains("assign: {y: 2}") && !w_->session()->isBuilding());
        const std::map<QString, NodeItem*> after = itemsByName();
        QVERIFY(after.at("example")->label().join(' ').contains("child: d"));
        QVERIFY(after.at("after")->label().join(' ').contains("y = 2"));
        QCOMPARE(after.at("after"), before.at("after")); // the same item, restyled
        expectDrawnAsFresh();
        // Expanded, the latch's members show the new child's fields too.
        w_->session()->expandAll();
        QVERIFY(itemsByName().at("c1")->label().join(' ').contains("x = 3"));
        typeOver("S: x = 3", 7, "4");
        QTRY_VERIFY(w_->session()->text().contains("S: x = 4") && !w_->session()->isBuilding());
        QVERIFY(itemsByName().at("c1")->label().join(' ').contains("x = 4"));
        expectDrawnAsFresh();
    }

    void theFrameOfAnExpandedInstanceFollowsAnEdit() {
        load(kLatch);
        w_->session()->expandAll();
        FrameItem* frame = scene()->frameFor(w_->session()->tree().instanceByName.at("example"));
        QVERIFY(frame);
        select("c");
        QVERIFY(w_->editActions()->addChild("action"));
        FrameItem* now = scene()->frameFor(w_->session()->tree().instanceByName.at("example"));
        // Kept, and still around the view child `c`, which moved over its wider subtree.
        QCOMPARE(now, frame);
        NodeItem* c = itemsByName().at("c");
        QVERIFY(now->outline().contains(c->mapRectToScene(c->rect())));
        NodeItem* added = itemsByName().at("action");
        QVERIFY(!now->outline().contains(added->mapRectToScene(added->rect()))); // below c: not plugged in
        QCOMPARE(scene()->frameItems().size(), std::size_t(1));
        expectDrawnAsFresh();
    }

    void aFrameShiftedByAnEditElsewhereMovesWithIt() {
        // A node with 400 children, drawn in wrapped rows, the last of them a latch: a parent inserted in
        // the first row makes that row deeper and pushes the latch's row, frame and all, down. The frame is
        // kept and moved along (not traced again): it must still hug its members exactly.
        QString y = R"(nodes:
  root: {type: selector, children: [a)";
        for (int i = 0; i < 398; ++i) y += QString(", p%1").arg(i);
        y += R"(, right]}
  a: {type: sequence, children: [a1]}
  a1: {type: condition, S: x = 1, R: default}
  right: {type: t/latch, child: b}
  b: {type: sequence, children: [b1]}
  b1: {type: condition, S: x = 2, R: default}
)";
        for (int i = 0; i < 398; ++i) y += QString("  p%1: {type: action, assign: {x: %1}}\n").arg(i);
        load(y);
        w_->session()->expandAll();
        FrameItem* frame = scene()->frameFor(w_->session()->tree().instanceByName.at("right"));
        QVERIFY(frame);
        const QRectF before = frame->outline().boundingRect();
        const QRectF badgeBefore = frame->badgeRect();
        // As a user does it: click a1 on the canvas, then Edit ▸ Insert Parent Sequence's Ctrl+Insert.
        TreeCanvas* canvas = w_->canvas();
        NodeItem* a1 = itemsByName().at("a1");
        canvas->centerOnNode(a1->treeNode());
        QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {},
                          canvas->mapFromScene(a1->sceneBoundingRect().center()));
        QCOMPARE(w_->session()->selectedNode(), a1->treeNode());
        const std::size_t nodesBefore = scene()->nodeItems().size();
        QTest::keyClick(canvas->viewport(), Qt::Key_Insert, Qt::ControlModifier);
        QCOMPARE(scene()->nodeItems().size(), nodesBefore + 1);
        QVERIFY(scene()->edgeTo(itemsByName().at("a1"))->from()->name() != "a"); // under the new sequence
        FrameItem* now = scene()->frameFor(w_->session()->tree().instanceByName.at("right"));
        QCOMPARE(now, frame);
        const QRectF after = now->outline().boundingRect();
        QVERIFY(after.top() > before.top());
        QCOMPARE(after.size(), before.size());
        QCOMPARE(now->badgeRect().size(), badgeBefore.size());
        QCOMPARE(now->badgeRect().top() - badgeBefore.top(), after.top() - before.top());
        NodeItem* b = itemsByName().at("b");
        QVERIFY(now->outline().contains(b->mapRectToScene(b->rect())));
        expectDrawnAsFresh();
    }

    void aZoomedOutFrameStillShowsItsBadge() {
        // Far out the frame drops its label, not the `-` badge a click there still hits.
        load(kLatch);
        w_->session()->expandAll();
        FrameItem* frame = scene()->frameFor(w_->session()->tree().instanceByName.at("example"));
        QVERIFY(frame);
        TreeCanvas* canvas = w_->canvas();
        canvas->setZoom(0.25, QRectF(canvas->viewport()->rect()).center());
        canvas->centerOn(frame->badgeRect().center());
        QCoreApplication::processEvents();
        const QImage shot = canvas->viewport()->grab().toImage();
        const QPoint at = canvas->mapFromScene(frame->badgeRect().center());
        QCOMPARE(shot.pixelColor(at).rgb(), colors::templateAccent().rgb());
    }

    void hidingALargeSubtreeDrawsTheRest() {
        // Many items go at once: the scene starts afresh (deleting them one by one is slower), and shows the
        // same as when it keeps items.
        load(wideTree(30));
        const std::size_t all = scene()->nodeItems().size();
        QCOMPARE(all, std::size_t(1 + 30 + 300));
        const int root = w_->session()->tree().find("root");
        w_->session()->setCollapsed(root, true);
        QCOMPARE(scene()->nodeItems().size(), std::size_t(1));
        QCOMPARE(sceneItems(NodeItem::Type), 1);
        QCOMPARE(sceneItems(EdgeItem::Type), 0);
        w_->session()->setCollapsed(root, false);
        QCOMPARE(scene()->nodeItems().size(), all);
        expectDrawnAsFresh();
        // A few go: the rest are kept.
        NodeItem* kept = itemsByName().at("n29_9");
        w_->session()->setCollapsed(w_->session()->tree().find("g0"), true);
        QCOMPARE(scene()->nodeItems().size(), all - 10);
        QCOMPARE(itemsByName().at("n29_9"), kept);
        expectDrawnAsFresh();
    }

    void theTextPaneReplacesOnlyTheLinesThatDiffer() {
        load(wideTree(20));
        QTextDocument* doc = w_->textEditor()->document();
        // A block keeps its revision until it is changed: the ones above `rev` were (re)written.
        auto newest = [doc] {
            int r = 0;
            for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) r = std::max(r, b.revision());
            return r;
        };
        auto rewrittenSince = [doc](int rev) {
            int n = 0;
            for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) n += b.revision() > rev;
            return n;
        };
        // The first structured edit rewrites the hand-written file in canonical style: every line.
        select("g19");
        QVERIFY(w_->editActions()->addChild("action"));
        QVERIFY(rewrittenSince(0) > 200);
        // A rename changes two lines far apart (the root's children near the top, g15's declaration far
        // below): those two lines are rewritten (each replacement touches the block after it too), not the
        // 150 between them.
        int rev = newest();
        select("g15");
        QVERIFY(w_->editActions()->renameSelected("gg15"));
        QVERIFY2(rewrittenSince(rev) <= 4, qPrintable(QString::number(rewrittenSince(rev))));
        QCOMPARE(w_->textSync()->editorText(), w_->session()->text());
        rev = newest();
        select("g10");
        QVERIFY(w_->editActions()->addChild("condition"));
        QVERIFY2(rewrittenSince(rev) > 0 && rewrittenSince(rev) < 8,
                 qPrintable(QString::number(rewrittenSince(rev))));
        QCOMPARE(w_->textSync()->editorText(), w_->session()->text());
        // Undo and redo land on the exact texts too.
        w_->session()->undoStack()->undo();
        QCOMPARE(w_->textSync()->editorText(), w_->session()->text());
        w_->session()->undoStack()->redo();
        QCOMPARE(w_->textSync()->editorText(), w_->session()->text());
    }

    void randomTextChangesShowExactly() {
        // setTextKeepingView through every kind of change: the pane always shows the new text.
        YamlEditor editor;
        QRandomGenerator rng(11);
        QStringList lines;
        for (int i = 0; i < 60; ++i) lines << QString("k%1: %2").arg(i).arg(rng.bounded(5));
        editor.setTextKeepingView(lines.join('\n'));
        for (int round = 0; round < 200; ++round) {
            const int changes = int(rng.bounded(5));
            for (int c = 0; c < changes; ++c) {
                const int at = int(rng.bounded(lines.size() + 1));
                const quint32 kind = rng.bounded(3);
                if (kind == 0)
                    lines.insert(at, QString("new %1").arg(rng.bounded(3)));
                else if (kind == 1 && at < lines.size())
                    lines.removeAt(at);
                else if (at < lines.size())
                    lines[at] += "x";
            }
            const QString text = lines.join('\n') + (round % 7 == 0 ? "\n" : "");
            editor.setTextKeepingView(text);
            QCOMPARE(editor.toPlainText(), text);
        }
    }

  private:
    TreeScene* scene() const { return w_->canvas()->treeScene(); }
    void load(const char* yaml) { load(QString::fromUtf8(yaml)); }
    void load(const QString& yaml) { QVERIFY(w_->session()->loadText(yaml, "/tmp/incremental.yaml")); }
    // In the text pane, the character `offset` characters into the first `text` is typed over with
    // `typed`: found as Ctrl+F would, then Shift+Right selects it and the keys replace it.
    void typeOver(const QString& text, int offset, const QString& typed) {
        YamlEditor* editor = w_->textEditor();
        editor->setFocus();
        QTest::keyClick(editor, Qt::Key_Home, Qt::ControlModifier);
        QVERIFY2(editor->find(text), qPrintable(text));
        QTest::keyClick(editor, Qt::Key_Left); // to the start of the match
        for (int i = 0; i < offset; ++i) QTest::keyClick(editor, Qt::Key_Right);
        for (int i = 0; i < typed.size(); ++i) QTest::keyClick(editor, Qt::Key_Right, Qt::ShiftModifier);
        QTest::keyClicks(editor, typed);
    }
    void select(const char* name) { w_->session()->selectByName(name); }

    std::map<QString, NodeItem*> itemsByName() const {
        std::map<QString, NodeItem*> out;
        for (NodeItem* item : scene()->nodeItems()) out[item->name()] = item;
        return out;
    }
    std::map<QString, EdgeItem*> edgesByChild() const {
        std::map<QString, EdgeItem*> out;
        for (NodeItem* item : scene()->nodeItems())
            if (EdgeItem* e = scene()->edgeTo(item)) out[item->name()] = e;
        return out;
    }
    int sceneItems(int type) const {
        int n = 0;
        for (QGraphicsItem* i : scene()->items()) n += i->type() == type;
        return n;
    }

    // What the kept items show is what a fresh drawing of the same tree shows: the same labels, places,
    // edges and frames, and nothing left over in the scene.
    void expectDrawnAsFresh() {
        TreeScene fresh(w_->session());
        fresh.rebuild();
        QCOMPARE(scene()->nodeItems().size(), fresh.nodeItems().size());
        for (std::size_t i = 0; i < fresh.nodeItems().size(); ++i) {
            const NodeItem* a = scene()->nodeItems()[i];
            const NodeItem* b = fresh.nodeItems()[i];
            QCOMPARE(a->label(), b->label());
            QCOMPARE(a->pos(), b->pos());
            QCOMPARE(a->rect(), b->rect());
            QCOMPARE(a->treeNode(), b->treeNode());
            QCOMPARE(a->fillColor(), b->fillColor());
            const EdgeItem* ea = scene()->edgeTo(a);
            const EdgeItem* eb = fresh.edgeTo(b);
            QCOMPARE(ea != nullptr, eb != nullptr);
            if (ea) {
                QCOMPARE(ea->from()->name(), eb->from()->name());
                QCOMPARE(ea->path(), eb->path());
            }
        }
        QCOMPARE(scene()->frameItems().size(), fresh.frameItems().size());
        for (std::size_t f = 0; f < fresh.frameItems().size(); ++f) {
            QCOMPARE(scene()->frameItems()[f]->label(), fresh.frameItems()[f]->label());
            QCOMPARE(scene()->frameItems()[f]->outline(), fresh.frameItems()[f]->outline());
            QCOMPARE(scene()->frameItems()[f]->zValue(), fresh.frameItems()[f]->zValue());
        }
        QCOMPARE(sceneItems(NodeItem::Type), int(fresh.nodeItems().size()));
        QCOMPARE(sceneItems(FrameItem::Type), int(fresh.frameItems().size()));
        QCOMPARE(sceneItems(EdgeItem::Type), sceneItems(EdgeItem::Type, &fresh));
    }
    static int sceneItems(int type, const QGraphicsScene* s) {
        int n = 0;
        for (QGraphicsItem* i : s->items()) n += i->type() == type;
        return n;
    }

    std::unique_ptr<MainWindow> w_;
};

QTEST_MAIN(TestGuiIncremental)
#include "test_gui_incremental.moc"
