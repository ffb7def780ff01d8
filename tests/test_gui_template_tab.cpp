// A template on its own canvas tab (offscreen, real widgets): the Latch example's `latch` drawn as its node
// collection with the argument slot `$child` as a placeholder; the canvas commands run on the tab change
// the template inside the document's YAML, the instance `example` in the open tree follows at once, and one
// undo on the document's stack gives back the exact previous text; renaming the template (instances
// follow, the tab follows); a built-in template is read-only until copied into the document; placeholders
// refuse edits; a template that disappears says so; the Inspector edits the template's nodes from its tab
// (`$arg` texts checked as in an instance) and the window's Inspector dock shows the form of the tab in
// front. The tab is saved as PNG (TREEPLATE_ARTIFACTS).
#include "checked_line_edit.h"
#include "document_io.h"
#include "document_session.h"
#include "edge_item.h"
#include "edit_actions.h"
#include "gui_test_util.h"
#include "inspector_panel.h"
#include "main_window.h"
#include "node_item.h"
#include "template_preview.h"
#include "template_tab.h"
#include "tree_canvas.h"
#include "tree_scene.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTabWidget>
#include <QUndoStack>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using namespace tp::testutil;

namespace {

// A tree that uses the built-in latch and sequence_star (it declares no template).
const char* kBuiltinUser = R"(nodes:
  root: {type: t/sequence_star, children: [hold, c]}
  hold: {type: t/latch, child: d}
  c: {type: condition, S: x = 1, R: default}
  d: {type: condition, S: x = 2, R: default}
)";

// An own template no library has.
const char* kOwnOnly = R"(templates:
  blink:
    args: {required: [child]}
    nodes:
      $name: {type: sequence, children: [~on, $child]}
      ~on: {type: action, assign: {lamp: 1}}
    children: [$child]
nodes:
  root: {type: t/blink, child: c}
  c: {type: condition, S: default}
)";

} // namespace

class TestGuiTemplateTab : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();

    void drawsTheCollectionWithPlaceholders();
    void insertParentChangesTheTemplateAndItsInstances();
    void addChildRenameAndDelete();
    void renameTemplateInstancesAndTabFollow();
    void builtinTemplateIsReadOnlyUntilCopied();
    void placeholdersRefuseEdits();
    void listArgumentsAndUnpackNote();
    void removedTemplateIsReported();
    void everyTemplateOfAnAbtmFileOpens();
    void inspectorEditsTheTemplatesNodes();
    void inspectorOnABuiltinOrAnArgument();
    void windowShowsTheInspectorOfTheTabInFront();
    void inspectorRefusesWhatWouldBreakTheTree();

  private:
    template <typename T> T* field(const char* name) const {
        QWidget* c = tab_->inspector()->content();
        return c ? c->findChild<T*>(name) : nullptr;
    }
    // Types `text` into the field in place of what it holds and presses Enter.
    static void retype(QLineEdit* edit, const QString& text) {
        edit->setFocus();
        edit->selectAll();
        QTest::keyClicks(edit, text);
        QTest::keyClick(edit, Qt::Key_Return);
    }
    QString text() const { return main_->text(); }
    EditActions* edit() const { return tab_->editActions(); }
    void select(const char* name) { tab_->preview()->selectByName(name); }
    NodeItem* item(const char* name) const {
        for (NodeItem* it : tab_->canvas()->treeScene()->nodeItems())
            if (it->name() == QString(name)) return it;
        return nullptr;
    }
    void openTab(const QString& templateName) {
        tab_ = std::make_unique<TemplateTab>(main_.get(), templateName);
        tab_->resize(900, 520);
        tab_->show();
        QVERIFY(QTest::qWaitForWindowExposed(tab_.get()));
        connect(edit(), &EditActions::message, this, [this](const QString& m) { lastMessage_ = m; });
    }

    std::unique_ptr<DocumentSession> main_;
    std::unique_ptr<TemplateTab> tab_;
    QString lastMessage_;
};

void TestGuiTemplateTab::init() {
    main_ = std::make_unique<DocumentSession>();
    QVERIFY(main_->open(example("latch.yaml")));
    lastMessage_.clear();
    openTab("latch");
}

void TestGuiTemplateTab::cleanup() {
    tab_.reset();
    main_.reset();
}

void TestGuiTemplateTab::drawsTheCollectionWithPlaceholders() {
    QCOMPARE(tab_->templateName(), QString("latch"));
    QCOMPARE(tab_->title(), QString("<latch>"));
    QVERIFY(!tab_->isReadOnly());
    QVERIFY(tab_->exists());
    QVERIFY(!tab_->findChild<QPushButton*>("copyIntoDocument")->isVisible());
    QCOMPARE(tab_->canvas()->treeScene()->nodeItems().size(), std::size_t(3));
    NodeItem* root = item("$name");
    NodeItem* mask = item("~mask");
    NodeItem* child = item("$child");
    QVERIFY(root && mask && child);
    QVERIFY(!root->isPlaceholder() && !mask->isPlaceholder());
    QCOMPARE(root->nodeType(), NodeType::Skipper);
    QVERIFY(mask->label().join(' ').contains("__STATE__$child = SUCCESS")); // the template as written
    QVERIFY(child->isPlaceholder());
    QCOMPARE(child->label(), QStringList({"$child", "(argument)"}));
    QVERIFY(child->fillColor() != mask->fillColor());
    // Drawn in order below `$name`: the mask, then the argument.
    QVERIFY(mask->pos().y() > root->pos().y() && mask->pos().x() < child->pos().x());
    QVERIFY(tab_->noteLabel()->text().contains("Dashed boxes are its arguments"));
    QVERIFY(savePng(tab_.get(), "template-tab-latch"));
}

void TestGuiTemplateTab::insertParentChangesTheTemplateAndItsInstances() {
    const QString before = text();
    tab_->canvas()->zoomOut(); // the user's zoom: kept across edits
    const double zoom = tab_->canvas()->zoom();
    select("~mask");
    QCOMPARE(edit()->selectedDeclaration(), std::string("~mask"));
    QVERIFY(edit()->action("insertParent")->isEnabled());
    edit()->action("insertParent")->trigger();
    const QString after = text();
    // A patch of the template's text: its comment and flow style stay.
    QVERIFY2(after.contains("  latch:                       # remembers the first S or F of its child\n"
                            "    args: {required: [child]}\n    nodes:\n"
                            "      $name: {type: skipper, children: [~sequence, $child]}\n"
                            "      ~sequence: {type: sequence, children: [~mask]}\n"
                            "      ~mask: {type: condition, "),
             qPrintable(after));
    QCOMPARE(main_->undoStack()->count(), 1);
    QCOMPARE(main_->undoStack()->undoText(), QString("Insert ~sequence above ~mask in template latch"));
    // The instance in the open tree follows at once.
    const Tree& tree = main_->tree();
    const int seq = tree.find("_example_sequence");
    QVERIFY(seq >= 0);
    QCOMPARE(tree.nodes[seq].type, NodeType::Sequence);
    QCOMPARE(tree.nodes[tree.nodes[seq].children.at(0)].name, std::string("_example_mask"));
    QVERIFY(main_->runnable());
    // The tab draws the new template, the new node selected, the zoom kept.
    QVERIFY(item("~sequence"));
    QCOMPARE(edit()->selectedDeclaration(), std::string("~sequence"));
    QCOMPARE(tab_->canvas()->zoom(), zoom);
    QVERIFY(savePng(tab_.get(), "template-tab-latch-inserted"));
    main_->undoStack()->undo();
    QCOMPARE(text(), before);
    QCOMPARE(main_->tree().find("_example_sequence"), -1);
    QVERIFY(!item("~sequence"));
}

void TestGuiTemplateTab::addChildRenameAndDelete() {
    const QString before = text();
    select("$name");
    QVERIFY(edit()->addChild("action"));
    QVERIFY2(text().contains("      $name: {type: skipper, children: [~mask, $child, ~action]}\n"),
             qPrintable(text()));
    QVERIFY2(text().contains("R: default}\n      ~action: {type: action, assign: {}}\n"), qPrintable(text()));
    QVERIFY(main_->tree().find("_example_action") >= 0);
    QVERIFY(item("~action"));
    main_->undoStack()->undo();
    QCOMPARE(text(), before);

    // Renaming: the template's references and the document's to what the instance makes follow.
    select("~mask");
    edit()->setNameQuestion(
        [](const QString& current) { return current == "~mask" ? QString("~gate") : QString(); });
    edit()->action("rename")->trigger();
    QVERIFY2(text().contains("      $name: {type: skipper, children: [~gate, $child]}\n      ~gate: {type: condition, "),
             qPrintable(text()));
    // Below the comment header, which names the mask and stays as written.
    QVERIFY(!text().mid(text().indexOf("\ntemplates:")).contains("mask"));
    QVERIFY(main_->tree().find("_example_gate") >= 0);
    QCOMPARE(main_->tree().find("_example_mask"), -1);
    QCOMPARE(edit()->selectedDeclaration(), std::string("~gate"));
    main_->undoStack()->undo();
    QCOMPARE(text(), before);

    select("~mask");
    edit()->action("deleteSubtree")->trigger();
    QVERIFY2(
        text().contains("      $name: {type: skipper, children: [$child]}\n    children:"),
        qPrintable(text()));
    QCOMPARE(main_->tree().find("_example_mask"), -1);
    QCOMPARE(main_->undoStack()->undoText(), QString("Delete ~mask in template latch"));
    QCOMPARE(edit()->selectedDeclaration(), std::string("$name"));
    // `$name` stays: the instances' parents tick it.
    QVERIFY(!edit()->deleteSelected(false));
    QVERIFY(lastMessage_.contains("$name"));
    main_->undoStack()->undo();
    QCOMPARE(text(), before);
    QCOMPARE(main_->undoStack()->index(), 0);
}

void TestGuiTemplateTab::renameTemplateInstancesAndTabFollow() {
    const QString before = text();
    QSignalSpy titles(tab_.get(), &TemplateTab::titleChanged);
    QSignalSpy removed(tab_.get(), &TemplateTab::templateRemoved);
    edit()->setNameQuestion([](const QString&) { return QString("memo"); });
    tab_->renameTemplate();
    QVERIFY2(text().contains("templates:\n  memo:                       # remembers the first S or F of its child\n"), qPrintable(text()));
    QVERIFY(text().contains("type: t/memo"));
    QVERIFY(!text().contains("latch:"));
    QCOMPARE(main_->undoStack()->undoText(), QString("Rename template latch to memo"));
    QCOMPARE(main_->tree().instances.at(0).templateName, std::string("memo"));
    // The tab follows the template (not the built-in latch, which is still there under the old name).
    QCOMPARE(tab_->templateName(), QString("memo"));
    QCOMPARE(edit()->templateScope(), QString("memo"));
    QVERIFY(!tab_->isReadOnly());
    QCOMPARE(titles.size(), 1);
    QCOMPARE(titles.at(0).at(0).toString(), QString("<memo>"));
    select("~mask");
    QVERIFY(edit()->addChild("action") == false); // a condition has no children
    QVERIFY(edit()->insertParent("selector"));
    QVERIFY2(text().contains("      ~selector: {type: selector, children: [~mask]}\n"), qPrintable(text()));
    QCOMPARE(main_->undoStack()->undoText(), QString("Insert ~selector above ~mask in template memo"));
    main_->undoStack()->undo();
    // Undoing the rename: the tab follows it back.
    main_->undoStack()->undo();
    QCOMPARE(text(), before);
    QCOMPARE(tab_->templateName(), QString("latch"));
    QCOMPARE(edit()->templateScope(), QString("latch"));
    QCOMPARE(titles.size(), 2);
    // Renamed by typing in the text: followed as well.
    QString typed = before;
    typed.replace("latch", "keep");
    main_->setText(typed);
    QTRY_COMPARE(tab_->templateName(), QString("keep")); // typing is read off the UI thread
    QCOMPARE(removed.size(), 0);
    // A clash is refused, nothing changes.
    const QString now = text();
    QVERIFY(!edit()->renameTemplate("keep", "latch")); // the built-in latch would be hidden
    QCOMPARE(text(), now);
    QCOMPARE(tab_->templateName(), QString("keep"));
}

void TestGuiTemplateTab::builtinTemplateIsReadOnlyUntilCopied() {
    tab_.reset();
    main_->loadText(kBuiltinUser, "/tmp/builtin-user.yaml");
    openTab("latch");
    QVERIFY(tab_->isReadOnly());
    QCOMPARE(tab_->title(), QString("<latch> (built-in)"));
    QVERIFY(tab_->noteLabel()->text().contains("read-only"));
    auto* copy = tab_->findChild<QPushButton*>("copyIntoDocument");
    QVERIFY(copy->isVisible());
    QVERIFY(item("~mask") && item("$child") && item("$child")->isPlaceholder());
    const QString before = text();
    select("~mask");
    QCOMPARE(edit()->selectedDeclaration(), std::string("~mask"));
    QVERIFY(!edit()->action("insertParent")->isEnabled());
    QVERIFY(!edit()->action("rename")->isEnabled());
    QVERIFY(edit()->action("copy")->isEnabled()); // its nodes can still be copied
    QVERIFY(!edit()->insertParent("sequence"));
    QVERIFY2(lastMessage_.contains("built-in templates are read-only: copy it into the document first"),
             qPrintable(lastMessage_));
    select("$name");
    QVERIFY(!edit()->addChild("action"));
    QVERIFY(!edit()->renameTemplate("latch", "mine"));
    QCOMPARE(text(), before);
    QCOMPARE(main_->undoStack()->count(), 0);
    QVERIFY(savePng(tab_.get(), "template-tab-builtin"));

    // Copied into the document: editable, and still one undo step each.
    QTest::mouseClick(copy, Qt::LeftButton);
    QVERIFY2(text().startsWith("templates:\n  latch:\n    args:\n      required: [child]\n    nodes:\n"),
             qPrintable(text()));
    QVERIFY(!tab_->isReadOnly());
    QCOMPARE(tab_->title(), QString("<latch>"));
    QVERIFY(!copy->isVisible());
    select("~mask");
    QVERIFY(edit()->insertParent("sequence"));
    // Both the document's latch `hold` and those inside the built-in sequence_star use it now.
    QVERIFY(main_->tree().find("_hold_sequence") >= 0);
    QVERIFY(main_->tree().find("__root_latch_0_sequence") >= 0);
    main_->undoStack()->undo();
    main_->undoStack()->undo();
    QCOMPARE(text(), before);
    QVERIFY(tab_->isReadOnly());
}

void TestGuiTemplateTab::placeholdersRefuseEdits() {
    const QString before = text();
    select("$child");
    QCOMPARE(edit()->selectedDeclaration(), std::string());
    QVERIFY(!edit()->action("deleteSubtree")->isEnabled());
    QVERIFY(!edit()->addChild("action"));
    QVERIFY2(lastMessage_.contains("$child is an argument of template latch"), qPrintable(lastMessage_));
    QVERIFY(!edit()->insertParent("sequence"));
    QVERIFY(!edit()->deleteSelected(false));
    QVERIFY(!edit()->renameSelected("~x"));
    QVERIFY(!edit()->moveNode("$child", tab_->preview()->tree().find("~mask")));
    QVERIFY(!edit()->moveNode("~mask", tab_->preview()->tree().find("$child")));
    QCOMPARE(text(), before);
    QCOMPARE(main_->undoStack()->count(), 0);
    // Its context menu says what it is, and offers no edits.
    QMenu menu;
    const int node = tab_->preview()->tree().find("$child");
    emit tab_->canvas()->contextMenuAboutToShow(&menu, node);
    QVERIFY(menu.actions().size() >= 1);
    QVERIFY(menu.actions().last()->text().contains("argument"));
    QVERIFY(!menu.actions().last()->isEnabled());
}

void TestGuiTemplateTab::listArgumentsAndUnpackNote() {
    tab_.reset();
    main_->loadText(kBuiltinUser, "/tmp/builtin-user.yaml");
    openTab("sequence_star");
    // `children: $latches` (a list argument) is drawn as one placeholder; `unpack` makes the rest.
    NodeItem* root = item("$name");
    NodeItem* latches = item("$latches");
    QVERIFY(root && latches);
    QVERIFY(latches->isPlaceholder());
    EdgeItem* toLatches = tab_->canvas()->treeScene()->edgeTo(latches);
    QVERIFY(toLatches && toLatches->from() == root);
    QVERIFY(tab_->noteLabel()->text().contains("unpack"));
    // Its Inspector says where that list comes from.
    select("$latches");
    auto* note = tab_->inspector()->content()->findChild<QLabel*>("inspectorNote");
    QVERIFY(note && note->text().contains("construct"));
    QVERIFY(savePng(tab_.get(), "template-tab-sequence-star"));

    // The preview document itself: a templated node inside the collection gets its node arguments as
    // placeholders, a non-node argument does not.
    Diagnostics d;
    auto parsed = parseDocument(R"(templates:
  wrap:
    args: {required: [child, reset]}
    nodes:
      $name: {type: sequence, children: [~inner]}
      ~inner: {type: t/latch_reset, child: $child, reset: $reset}
    children: [$child]
)",
                                "/tmp/wrap.yaml", d);
    QVERIFY(parsed && !parsed->templates.empty());
    const TemplatePreview p = makeTemplatePreview(parsed->templates[0], *parsed, builtinTemplates());
    QCOMPARE(p.placeholders, std::vector<std::string>({"$child"}));
    QVERIFY(p.hasNameNode && !p.hasUnpack);
    QVERIFY2(QString::fromStdString(p.yaml).contains("  $child:\n    type: condition\n    S: default\n"
                                                     "    class: placeholder\n"),
             p.yaml.c_str());

    // On its tab the inner templated node is drawn hidden, the argument it is passed below it.
    tab_.reset();
    main_->loadText(
        QString::fromStdString(saveDocument(*parsed)) +
            "nodes:\n  w: {type: t/wrap, child: c, reset: r}\n  c: {type: condition, S: default}\n",
        "/tmp/wrap.yaml");
    QVERIFY2(main_->runnable(), qPrintable(main_->notRunnableReason()));
    openTab("wrap");
    NodeItem* inner = item("~inner");
    QVERIFY(inner && inner->kind() == NodeItem::Kind::Instance);
    QVERIFY(item("$child") && item("$child")->isPlaceholder());
    QVERIFY(!item("$reset"));
    EdgeItem* toChild = tab_->canvas()->treeScene()->edgeTo(item("$child"));
    QVERIFY(toChild && toChild->from() == inner);
    select("~inner");
    QCOMPARE(edit()->selectedDeclaration(), std::string("~inner"));
    QVERIFY(edit()->action("inlineInstance")->isEnabled() == false); // inlining is for the document's nodes
    QVERIFY(savePng(tab_.get(), "template-tab-nested"));
}

void TestGuiTemplateTab::removedTemplateIsReported() {
    // latch.yaml's own latch deleted: the instance now uses the built-in one, and so does the tab.
    QSignalSpy removed(tab_.get(), &TemplateTab::templateRemoved);
    auto dropTemplates = [](Document& doc, std::string&) {
        doc.templates.clear();
        return true;
    };
    QVERIFY(main_->edit("Delete template", dropTemplates));
    QCOMPARE(removed.size(), 0);
    QVERIFY(tab_->exists());
    QVERIFY(tab_->isReadOnly());
    QCOMPARE(tab_->title(), QString("<latch> (built-in)"));

    // A template no library has: its tab is told.
    tab_.reset();
    main_->loadText(kOwnOnly, "/tmp/own-only.yaml");
    openTab("blink");
    QVERIFY(item("~on") && item("$child"));
    QSignalSpy gone(tab_.get(), &TemplateTab::templateRemoved);
    QVERIFY(main_->edit("Delete template", dropTemplates));
    QCOMPARE(gone.size(), 1);
    QVERIFY(!tab_->exists());
    select("~on");
    QVERIFY(!edit()->insertParent("sequence"));
    QVERIFY(lastMessage_.contains("no template blink"));
    main_->undoStack()->undo(); // back: the tab shows it again
    QVERIFY(tab_->exists());
    QVERIFY(!tab_->isReadOnly());
}

void TestGuiTemplateTab::everyTemplateOfAnAbtmFileOpens() {
    // ABTM-1's own example, its unfinished `...children` sketch included.
    tab_.reset();
    QVERIFY(main_->open(example("../../../shared/examples/abtm/test_template_parser.yaml")));
    const std::vector<TemplateDecl> templates = main_->document()->templates;
    QVERIFY(templates.size() >= 3);
    for (const TemplateDecl& t : templates) {
        openTab(QString::fromStdString(t.name));
        QVERIFY2(tab_->exists() && !tab_->isReadOnly(), t.name.c_str());
        QVERIFY2(item("$name"), t.name.c_str());
    }
    openTab("seq_w_latches");
    // Two inner latches, each with its own argument below it.
    QVERIFY(item("~latch1") && item("~latch1")->kind() == NodeItem::Kind::Instance);
    QVERIFY(item("$child1") && item("$child1")->isPlaceholder());
    QVERIFY(item("$child2") && item("$child2")->isPlaceholder());
    QVERIFY(savePng(tab_.get(), "template-tab-seq-w-latches"));
    // The nested latch expanded: the argument hangs below its member `~seq` (ABTM-1's latch).
    tab_->preview()->expandAll();
    QVERIFY(item("_~latch1_seq"));
    QVERIFY(savePng(tab_.get(), "template-tab-seq-w-latches-expanded"));
}

void TestGuiTemplateTab::inspectorEditsTheTemplatesNodes() {
    // The condition `~mask` of the latch, selected on its tab: its form edits the template in the document,
    // one undo step on the document's stack, and the instance in the tree follows.
    const QString before = text();
    select("~mask");
    QCOMPARE(tab_->inspector()->target().declaration, std::string("~mask"));
    auto* f = field<CheckedLineEdit>("field:F");
    QVERIFY(f && f->isEnabled());
    QCOMPARE(f->text(), QString("__STATE__$child = FAILURE"));
    // Argument texts read as in an instance: `$child` is a name there, and a wrong expression is refused.
    retype(f, "__STATE__$child = FAILURE & $child_ok");
    QVERIFY2(text().contains("F: __STATE__$child = FAILURE & $child_ok, R: default}\n"), qPrintable(text()));
    QCOMPARE(main_->undoStack()->undoText(), QString("Set F of ~mask in template latch"));
    QVERIFY(main_->tree().find("_example_mask") >= 0);
    const std::string mask =
        main_->tree().nodes[main_->tree().find("_example_mask")].fields.find("F")->text();
    QCOMPARE(mask, std::string("__STATE__c = FAILURE & c_ok"));
    const QString applied = text();
    f = field<CheckedLineEdit>("field:F");
    QVERIFY(f);
    retype(f, "__STATE__$child =");
    QVERIFY(!f->isValid());
    QCOMPARE(text(), applied);
    // Renaming keeps the `~`, and every use in the template follows.
    auto* name = field<CheckedLineEdit>("inspectorName");
    QVERIFY(name);
    retype(name, "~gate");
    QVERIFY2(text().contains("children: [~gate, $child]") && text().contains("      ~gate: {type: condition, "),
             qPrintable(text()));
    QCOMPARE(tab_->inspector()->target().declaration, std::string("~gate"));
    QVERIFY(main_->tree().find("_example_gate") >= 0);
    name = field<CheckedLineEdit>("inspectorName");
    retype(name, "gate two");
    QVERIFY(!name->isValid());
    // Two undos give back the file as it was.
    main_->undoStack()->undo();
    main_->undoStack()->undo();
    QCOMPARE(text(), before);
}

void TestGuiTemplateTab::inspectorOnABuiltinOrAnArgument() {
    // An argument slot is only described.
    select("$child");
    QVERIFY(tab_->inspector()->content()->findChild<QLabel*>("inspectorNote"));
    QVERIFY(tab_->inspector()->content()->findChild<QLabel*>("inspectorNote")->text().contains("argument"));
    QVERIFY(!field<CheckedLineEdit>("inspectorName"));
    // A built-in template's form is shown, read-only, until it is copied into the document.
    QVERIFY(main_->loadText(kBuiltinUser, "/tmp/builtin-user.yaml"));
    openTab("latch");
    QVERIFY(tab_->isReadOnly());
    select("~mask");
    QVERIFY(field<CheckedLineEdit>("field:S"));
    QVERIFY(!tab_->inspector()->content()->isEnabled());
    QVERIFY(tab_->inspector()->content()->findChild<QLabel*>("inspectorNote")->text().contains("copy it"));
    QVERIFY(tab_->copyIntoDocument());
    select("~mask");
    QVERIFY(tab_->inspector()->content()->isEnabled());
    retype(field<CheckedLineEdit>("field:S"), "__STATE__$child = SUCCESS | go");
    QVERIFY2(text().contains("S: __STATE__$child = SUCCESS | go"), qPrintable(text()));
}

void TestGuiTemplateTab::windowShowsTheInspectorOfTheTabInFront() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openFile(example("latch.yaml")));
    auto* stack = w.findChild<QDockWidget*>("inspectorDock")->findChild<QStackedWidget*>();
    QVERIFY(stack);
    QCOMPARE(stack->currentWidget(), static_cast<QWidget*>(w.inspectorPanel()));
    w.openTemplate("latch");
    auto* tabs = w.findChild<QTabWidget*>();
    auto* tab = qobject_cast<TemplateTab*>(tabs->currentWidget());
    QVERIFY(tab);
    QCOMPARE(stack->currentWidget(), static_cast<QWidget*>(tab->inspector()));
    tab->preview()->selectByName("~mask");
    w.resize(1400, 800);
    QVERIFY(tab->inspector()->content()->findChild<CheckedLineEdit*>("field:S")->isVisible());
    QVERIFY(savePng(&w, "template-tab-inspector"));
    tabs->setCurrentIndex(0);
    QCOMPARE(stack->currentWidget(), static_cast<QWidget*>(w.inspectorPanel()));
    tabs->setCurrentIndex(1);
    // Typing not yet committed goes into the template when the tab is closed; the form leaves the dock.
    tab->preview()->selectByName("~mask");
    auto* r = tab->inspector()->content()->findChild<CheckedLineEdit*>("field:R");
    r->setFocus();
    r->selectAll();
    QTest::keyClicks(r, "x > 5");
    emit tabs->tabCloseRequested(1);
    QVERIFY2(w.session()->text().contains("F: __STATE__$child = FAILURE, R: x > 5}\n"), qPrintable(w.session()->text()));
    QCOMPARE(stack->count(), 1);
    QCOMPARE(stack->currentWidget(), static_cast<QWidget*>(w.inspectorPanel()));
}

void TestGuiTemplateTab::inspectorRefusesWhatWouldBreakTheTree() {
    select("~mask");
    const QString before = text();
    // An argument the template does not have is red while it is typed, and never applied.
    auto* s = field<CheckedLineEdit>("field:S");
    retype(s, "__STATE__$child = SUCCESS & $nosuch > 0");
    QVERIFY(!s->isValid());
    QVERIFY2(s->message().contains("`$nosuch` is not an argument") && s->message().contains("child"),
             qPrintable(s->message()));
    QCOMPARE(text(), before);
    // A name the instance would make twice, or one the tree has: refused with the reason.
    auto* name = field<CheckedLineEdit>("inspectorName");
    retype(name, "c");
    QCOMPARE(text(), before);
    QVERIFY2(name->message().contains("would break"), qPrintable(name->message()));
    QVERIFY(main_->runnable());
    name = field<CheckedLineEdit>("inspectorName");
    name->setFocus();
    name->selectAll();
    QTest::keyClicks(name, "$foo");
    QVERIFY(!name->isValid());
    QVERIFY(name->message().contains("argument"));
    // While the document's text does not read, the form says so and refuses; once it reads, it edits again.
    main_->setText(before + "bad: [x\n");
    QTRY_VERIFY(!main_->isBuilding());
    QVERIFY(main_->textHasErrors());
    QVERIFY(!tab_->inspector()->content()->isEnabled());
    main_->setText(before);
    QTRY_VERIFY(!main_->isBuilding());
    select("~mask");
    QTRY_VERIFY(tab_->inspector()->content()->isEnabled());
}

QTEST_MAIN(TestGuiTemplateTab)
#include "gui_test_util.h"
#include "test_gui_template_tab.moc"
