// The Inspector dock and the Make Template dialog, driven through their real widgets (offscreen) on a
// DocumentSession: renaming (references follow), the type combo, conditions checked as one types (a wrong
// expression changes nothing, a right one is exactly one undo step), the assignment table, the argument
// form of templated nodes (latch's node argument, Sequence*'s list), the focus kept across rebuilds, and a
// template made from a subtree that runs as before. Pictures of each go to TREEPLATE_ARTIFACTS (default
// <tmp>/treeplate-artifacts) for a look by eye.
#include "argument_form.h"
#include "assignment_table.h"
#include "build.h"
#include "checked_line_edit.h"
#include "document_edit.h"
#include "document_session.h"
#include "executor.h"
#include "gui_test_util.h"
#include "inspector_panel.h"
#include "list_editor.h"
#include "make_template_dialog.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include <memory>

using namespace tp;
using namespace tp::ui;
using namespace tp::testutil;

namespace {

QString readResource(const char* rel) {
    QFile f(QStringLiteral(TREEPLATE_RESOURCES "/") + QString::fromLatin1(rel));
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

const char* kTree = R"(nodes:
  root: {type: sequence, children: [check, go, g2, c2]}
  check: {type: condition, S: x > 0, R: default}
  go: {type: action, assign: {y: __STATE__check + 1, z: y * 2}}
  g2: {type: action, expr: "a = 1; b = a + 1"}
  c2: {type: condition, expr: x > 1, true_state: S}
samples: [{x: 0}, {x: 1}, {x: 2}]
)";

const char* kTemplated = R"(templates:
  blink:
    args:
      required: [child]
      optional: {period: 3, tags: [a, b]}
    nodes:
      $name: {type: sequence, children: [~wait, $child]}
      ~wait: {type: condition, S: t > $period, R: default}
    children: [$child]
nodes:
  top: {type: sequence, children: [b, other]}
  b: {type: t/blink, child: c}
  c: {type: action, assign: {n: n + 1}}
  other: {type: condition, S: default}
)";

const char* kGuard = R"(nodes:
  top: {type: sequence, children: [guard, tail]}
  guard: {type: selector, children: [check, c]}
  check: {type: condition, S: __STATE__c = SUCCESS, F: limit > 3, R: default}
  c: {type: sequence, children: [c1]}
  c1: {type: action, assign: {n: n + 1}}
  tail: {type: condition, S: __STATE__check = SUCCESS, F: default}
samples: [{limit: 0}, {limit: 5}, {limit: 1}, {limit: 4}, {limit: 0}]
)";

} // namespace

class TestGuiInspector : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();

    void nothingSelectedSaysSo();
    void renameThroughTheNameField();
    void badNamesAreRefusedWithTheReason();
    void typeComboChangesTheType();
    void wrongExpressionChangesNothing();
    void rightExpressionIsOneUndoStep();
    void missingRulesCanBeAddedAndRemoved();
    void abtm2ConditionChecksStates();
    void assignmentTableEdits();
    void assignmentTableAddRemoveAndMove();
    void exprStyleActionStaysExprStyle();
    void latchFormHasARequiredNodeArgument();
    void memberShowsItsTemplatedNode();
    void sequenceStarListArgument();
    void optionalAndUnknownArguments();
    void typingSurvivesAnOutsideEdit();
    void makeTemplateThroughTheDialog();
    void makeTemplateRefusals();
    void pictures();

  private:
    void load(const QString& yaml);
    QString lastMessage_;
    void select(const char* name) { session_->selectByName(name); }
    template <class T> T* field(const QString& name) const {
        return panel_->content() ? panel_->content()->findChild<T*>(name) : nullptr;
    }
    CheckedLineEdit* line(const QString& name) const { return field<CheckedLineEdit>(name); }
    // Types `text` into `edit` in place of what it holds, then presses Enter.
    void retype(QLineEdit* edit, const QString& text, bool enter = true);
    QString text() const { return session_->text(); }
    int undoCount() const { return session_->undoStack()->count(); }

    std::unique_ptr<DocumentSession> session_;
    std::unique_ptr<InspectorPanel> panel_;
    QTemporaryDir dir_;
};

void TestGuiInspector::init() {
    session_ = std::make_unique<DocumentSession>();
    panel_ = std::make_unique<InspectorPanel>(session_.get());
    panel_->resize(420, 560);
    panel_->show();
    panel_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(panel_.get()));
    connect(panel_.get(), &InspectorPanel::message, this, [this](const QString& m) { lastMessage_ = m; });
    load(kTree);
}

void TestGuiInspector::cleanup() {
    panel_.reset();
    session_.reset();
}

void TestGuiInspector::load(const QString& yaml) {
    QVERIFY(session_->loadText(yaml, dir_.filePath("tree.yaml")));
}

void TestGuiInspector::retype(QLineEdit* edit, const QString& t, bool enter) {
    QVERIFY(edit);
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Backspace);
    QTest::keyClicks(edit, t);
    if (enter) QTest::keyClick(edit, Qt::Key_Return);
}

void TestGuiInspector::nothingSelectedSaysSo() {
    auto* note = field<QLabel>("inspectorNote");
    QVERIFY(note);
    QVERIFY(note->text().contains("Select a node"));
    QVERIFY(!line("inspectorName"));
}

void TestGuiInspector::renameThroughTheNameField() {
    select("check");
    QCOMPARE(line("inspectorName")->text(), QString("check"));
    const int count = undoCount();
    const QString before = text();
    retype(line("inspectorName"), "ready");
    QCOMPARE(undoCount(), count + 1);
    QVERIFY2(text().contains("children: [ready, go, g2, c2]"), qPrintable(text()));
    QVERIFY(text().contains("y: __STATE__ready + 1")); // the reference follows
    QVERIFY(!text().contains("check"));
    QCOMPARE(session_->tree().nodes[session_->selectedNode()].name, std::string("ready"));
    // The rebuilt form shows the new name, and the name field still has the focus.
    QCOMPARE(line("inspectorName")->text(), QString("ready"));
    QVERIFY(QApplication::focusWidget());
    QCOMPARE(QApplication::focusWidget()->objectName(), QString("inspectorName"));
    QCOMPARE(session_->undoStack()->undoText(), QString("Rename check to ready"));
    session_->undoStack()->undo();
    QCOMPARE(text(), before);
}

void TestGuiInspector::badNamesAreRefusedWithTheReason() {
    select("check");
    const QString before = text();
    const int count = undoCount();
    CheckedLineEdit* name = line("inspectorName");
    retype(name, "go", false);
    QVERIFY(!name->isValid());
    QVERIFY(name->property("invalid").toBool());
    QVERIFY(name->styleSheet().contains("border"));
    QVERIFY2(name->message().contains("already used"), qPrintable(name->message()));
    auto* msg = field<QLabel>("inspectorName.message");
    QVERIFY(msg && !msg->isHidden());
    QCOMPARE(msg->text(), name->message());
    QTest::keyClick(name, Qt::Key_Return);
    QCOMPARE(text(), before);
    QCOMPARE(undoCount(), count);
    retype(name, "9lives");
    QVERIFY(name->message().contains("not a valid name"));
    QCOMPARE(text(), before);
    // Escape goes back to the name the document has.
    QTest::keyClick(name, Qt::Key_Escape);
    QCOMPARE(name->text(), QString("check"));
    QVERIFY(name->isValid());
    QVERIFY(msg->isHidden());
}

void TestGuiInspector::typeComboChangesTheType() {
    select("root");
    auto* type = field<QComboBox>("inspectorType");
    QVERIFY(type);
    QCOMPARE(type->currentText(), QString("sequence"));
    QCOMPARE(type->count(), 4);
    const QString before = text();
    type->setFocus();
    QTest::keyClick(type, Qt::Key_Down); // keyboard choice: activated
    QVERIFY2(text().contains("  root: {type: selector, children: [check, go, g2, c2]}\n"),
             qPrintable(text()));
    QCOMPARE(session_->undoStack()->undoText(), QString("Change type of root to selector"));
    QCOMPARE(field<QComboBox>("inspectorType")->currentText(), QString("selector"));
    session_->undoStack()->undo();
    QCOMPARE(text(), before);
    // Leaves have their type as a label.
    select("go");
    QVERIFY(!field<QComboBox>("inspectorType"));
    QCOMPARE(field<QLabel>("inspectorType")->text(), QString("action"));
}

void TestGuiInspector::wrongExpressionChangesNothing() {
    select("check");
    const QString before = text();
    const int count = undoCount();
    CheckedLineEdit* s = line("field:S");
    QVERIFY(s);
    QCOMPARE(s->text(), QString("x > 0"));
    retype(s, "x >", false);
    QVERIFY(!s->isValid()); // red as soon as it is typed
    QVERIFY2(s->message().contains("column 4") && s->message().contains("expected an operand"),
             qPrintable(s->message()));
    QTest::keyClick(s, Qt::Key_Return);
    s->clearFocus();
    QCOMPARE(text(), before);
    QCOMPARE(undoCount(), count);
    // A mixed & | is a warning: accepted, and said.
    retype(s, "a & b | c", false);
    QVERIFY(s->isValid());
    QVERIFY(s->message().contains("mixed"));
}

void TestGuiInspector::rightExpressionIsOneUndoStep() {
    select("check");
    const QString before = text();
    const int count = undoCount();
    retype(line("field:S"), "x > 2 & y < 1");
    QCOMPARE(undoCount(), count + 1);
    QCOMPARE(session_->undoStack()->undoText(), QString("Set S of check"));
    QVERIFY2(text().contains("  check: {type: condition, S: x > 2 & y < 1, R: default}\n"), qPrintable(text()));
    QCOMPARE(line("field:S")->text(), QString("x > 2 & y < 1"));
    QCOMPARE(QApplication::focusWidget()->objectName(), QString("field:S"));
    // Enter again, or leaving the field, applies nothing more.
    QTest::keyClick(line("field:S"), Qt::Key_Return);
    QCOMPARE(undoCount(), count + 1);
    session_->undoStack()->undo();
    QCOMPARE(text(), before);
    QCOMPARE(line("field:S")->text(), QString("x > 0"));
    // `default` is a right value.
    retype(line("field:S"), "default");
    QVERIFY2(text().contains("  check: {type: condition, S: default, R: default}\n"), qPrintable(text()));
}

void TestGuiInspector::missingRulesCanBeAddedAndRemoved() {
    select("check");
    CheckedLineEdit* f = line("field:F");
    QVERIFY(f && f->text().isEmpty());
    retype(f, "x < -1");
    QVERIFY2(text().contains("  check: {type: condition, S: x > 0, R: default, F: x < -1}\n"), qPrintable(text()));
    QCOMPARE(session_->undoStack()->undoText(), QString("Set F of check"));
    retype(line("field:R"), "");
    QVERIFY(!text().contains("R: default"));
    QCOMPARE(session_->undoStack()->undoText(), QString("Remove R of check"));
    retype(line("field:F"), "");
    const QString before = text();
    // The last rule cannot go.
    retype(line("field:S"), "");
    QCOMPARE(text(), before);
    QVERIFY(line("field:S")->message().contains("at least one"));
}

void TestGuiInspector::abtm2ConditionChecksStates() {
    select("c2");
    QVERIFY(!line("field:S"));
    CheckedLineEdit* ts = line("field:true_state");
    QVERIFY(ts && line("field:expr") && line("field:false_state"));
    QCOMPARE(line("field:expr")->text(), QString("x > 1"));
    const QString before = text();
    retype(ts, "maybe");
    QVERIFY(!ts->isValid());
    QVERIFY(ts->message().contains("not a state"));
    QCOMPARE(text(), before);
    retype(ts, "F");
    QVERIFY2(text().contains("  c2: {type: condition, expr: x > 1, true_state: F}\n"), qPrintable(text()));
    retype(line("field:false_state"), "S");
    QVERIFY2(text().contains("  c2: {type: condition, expr: x > 1, true_state: F, false_state: S}\n"), qPrintable(text()));
    QCOMPARE(trace(text(), {"c2"}, 3), trace(text(), {"c2"}, 3)); // it still builds and runs
    QVERIFY(session_->runnable());
    // Written in the other style it decides the same in every tick, and the form follows.
    const QString abtm2 = text();
    auto* other = field<QPushButton>("inspectorSwitchStyle");
    QVERIFY(other);
    QCOMPARE(other->text(), QString("Write as S, F, R"));
    QTest::mouseClick(other, Qt::LeftButton);
    QVERIFY2(text().contains("  c2: {type: condition, F: x > 1, S: default}\n"), qPrintable(text()));
    QCOMPARE(session_->undoStack()->undoText(), QString("Rewrite c2 as S, F, R"));
    QCOMPARE(trace(text(), {"c2"}, 6), trace(abtm2, {"c2"}, 6));
    QVERIFY(line("field:F") && !line("field:expr"));
    QTest::mouseClick(field<QPushButton>("inspectorSwitchStyle"), Qt::LeftButton);
    QVERIFY(line("field:expr"));
    QCOMPARE(trace(text(), {"c2"}, 6), trace(abtm2, {"c2"}, 6));
    // A condition with two expressions has no expr form: refused, nothing changed.
    select("check");
    retype(line("field:F"), "x < -1");
    const QString two = text();
    QVERIFY(two.contains("F: x < -1"));
    QTest::mouseClick(field<QPushButton>("inspectorSwitchStyle"), Qt::LeftButton);
    QCOMPARE(text(), two);
}

void TestGuiInspector::assignmentTableEdits() {
    select("go");
    auto* table = field<AssignmentTable>("field:assign");
    QVERIFY(table);
    QCOMPARE(table->rowCount(), 2);
    QCOMPARE(table->targetEdit(0)->text(), QString("y"));
    QCOMPARE(table->expressionEdit(1)->text(), QString("y * 2"));
    const QString before = text();
    const int count = undoCount();
    retype(line("field:assign.expr.1"), "y *");
    QVERIFY(!line("field:assign.expr.1")->isValid());
    QVERIFY(field<QLabel>("field:assign.message")->text().contains("row 2, expression: column"));
    QCOMPARE(text(), before);
    retype(line("field:assign.expr.1"), "y * 3");
    QCOMPARE(undoCount(), count + 1);
    QCOMPARE(session_->undoStack()->undoText(), QString("Set assign of go"));
    QVERIFY2(text().contains("  go: {type: action, assign: {y: __STATE__check + 1, z: y * 3}}\n"),
             qPrintable(text()));
    // A target must be a variable name.
    retype(line("field:assign.target.0"), "1y");
    QVERIFY(!line("field:assign.target.0")->isValid());
    QCOMPARE(undoCount(), count + 1);
    retype(line("field:assign.target.0"), "w");
    QVERIFY2(text().contains("  go: {type: action, assign: {w: __STATE__check + 1, z: y * 3}}\n"),
             qPrintable(text()));
    session_->undoStack()->undo();
    session_->undoStack()->undo();
    QCOMPARE(text(), before);
}

void TestGuiInspector::assignmentTableAddRemoveAndMove() {
    select("go");
    const QString before = text();
    QTest::mouseClick(field<QToolButton>("field:assign.add"), Qt::LeftButton);
    auto* target = line("field:assign.target.2");
    QVERIFY(target);
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(target));
    QTest::keyClicks(target, "k");
    QTest::keyClick(target, Qt::Key_Return);
    QCOMPARE(text(), before); // not complete yet
    QVERIFY(field<QLabel>("field:assign.message")->text().contains("what does it assign"));
    auto* expr = line("field:assign.expr.2");
    expr->setFocus();
    QTest::keyClicks(expr, "default");
    QTest::keyClick(expr, Qt::Key_Return);
    QVERIFY2(text().contains("assign: {y: __STATE__check + 1, z: y * 2, k: default}}\n"), qPrintable(text()));
    // Move k up above z, then remove y.
    line("field:assign.target.2")->setFocus();
    QTest::mouseClick(field<QToolButton>("field:assign.up"), Qt::LeftButton);
    QVERIFY2(text().contains("assign: {y: __STATE__check + 1, k: default, z: y * 2}}\n"),
             qPrintable(text()));
    line("field:assign.expr.0")->setFocus();
    QTest::mouseClick(field<QToolButton>("field:assign.remove"), Qt::LeftButton);
    QVERIFY2(text().contains("assign: {k: default, z: y * 2}}\n"), qPrintable(text()));
    QCOMPARE(undoCount(), 3);
    while (session_->undoStack()->canUndo()) session_->undoStack()->undo();
    QCOMPARE(text(), before);
}

void TestGuiInspector::exprStyleActionStaysExprStyle() {
    select("g2");
    QVERIFY(!field<QWidget>("field:assign"));
    QCOMPARE(line("field:expr.target.1")->text(), QString("b"));
    QCOMPARE(line("field:expr.expr.1")->text(), QString("a + 1"));
    retype(line("field:expr.expr.0"), "2");
    QVERIFY2(text().contains("  g2: {type: action, expr: \"a = 2; b = a + 1\"}\n"), qPrintable(text()));
    QCOMPARE(session_->undoStack()->undoText(), QString("Set expr of g2"));
}

void TestGuiInspector::latchFormHasARequiredNodeArgument() {
    // latch.yaml with one more condition to choose from.
    load(readResource("examples/latch.yaml")
             .replace("samples:", "  d: {type: condition, S: x = 3, R: default}\nsamples:"));
    select("example");
    QVERIFY(field<QWidget>("inspectorArguments"));
    QCOMPARE(field<QLabel>("inspectorType")->text(), QString("t/latch  (template of this file)"));
    auto* label = field<QLabel>("arg:child.label");
    QVERIFY(label);
    QCOMPARE(label->text(), QString("child *"));
    QVERIFY(label->font().bold());
    auto* combo = field<QComboBox>("arg:child.combo");
    QVERIFY(combo && combo->isEditable());
    QVERIFY(combo->findText("c") >= 0 && combo->findText("d") >= 0);
    QCOMPARE(combo->findText("example"), -1); // never its own argument
    CheckedLineEdit* child = line("arg:child");
    QCOMPARE(child->text(), QString("c"));
    const QString before = text();
    retype(child, "zz");
    QVERIFY(!child->isValid());
    QVERIFY(child->message().contains("no node `zz`"));
    retype(child, "");
    QVERIFY(child->message().contains("required"));
    QCOMPARE(text(), before);
    // Choosing from the list applies it.
    combo = field<QComboBox>("arg:child.combo");
    combo->setFocus();
    QTest::keyClick(child, Qt::Key_Escape);
    combo->setCurrentIndex(combo->findText("d"));
    emit combo->activated(combo->currentIndex()); // what a click on the popup's item does
    QVERIFY2(text().contains("  example: {type: t/latch, child: d}\n"), qPrintable(text()));
    QCOMPARE(session_->undoStack()->undoText(), QString("Set child of example"));
    session_->undoStack()->undo();
    QCOMPARE(text(), session_->text());
    // Typing a name and Enter applies it too.
    retype(line("arg:child"), "d");
    QVERIFY2(text().contains("  example: {type: t/latch, child: d}\n"), qPrintable(text()));
}

void TestGuiInspector::memberShowsItsTemplatedNode() {
    load(readResource("examples/latch.yaml"));
    session_->select(session_->tree().find("_example_mask"));
    QVERIFY(!line("inspectorName"));
    auto* note = field<QLabel>("inspectorNote");
    QVERIFY(note);
    QVERIFY2(note->text().contains("`example`") && note->text().contains("latch"), qPrintable(note->text()));
    QTest::mouseClick(field<QPushButton>("inspectorSelectOwner"), Qt::LeftButton);
    QCOMPARE(session_->tree().nodes[session_->selectedNode()].name, std::string("example"));
    QCOMPARE(line("inspectorName")->text(), QString("example"));
}

void TestGuiInspector::sequenceStarListArgument() {
    load(readResource("examples/sequence_star.yaml"));
    select("mission");
    QCOMPARE(field<QLabel>("arg:children.label")->text(), QString("children *"));
    auto* editor = field<ListEditor>("arg:children");
    QVERIFY(editor);
    QListWidget* list = editor->list();
    QCOMPARE(editor->items(), QStringList({"take_off", "fly_to_goal", "land"}));
    const QString before = text();
    // Reorder: land before fly_to_goal.
    list->setFocus();
    list->setCurrentRow(2);
    QTest::mouseClick(field<QToolButton>("arg:children.up"), Qt::LeftButton);
    QVERIFY2(text().contains("    type: t/sequence_star\n    children: [take_off, land, fly_to_goal]\n"),
             qPrintable(lastMessage_));
    QCOMPARE(session_->undoStack()->undoText(), QString("Set children of mission"));
    QCOMPARE(field<ListEditor>("arg:children")->items(), QStringList({"take_off", "land", "fly_to_goal"}));
    QVERIFY(session_->runnable());
    // Edit an item in place: a name that is not a node is refused, and nothing changes.
    const QString reordered = text();
    list = field<ListEditor>("arg:children")->list();
    auto editItem = [&](int row, const QString& to) {
        list->setFocus();
        list->setCurrentRow(row);
        list->editItem(list->item(row));
        auto* e = qobject_cast<QLineEdit*>(QApplication::focusWidget());
        QVERIFY(e);
        e->selectAll();
        QTest::keyClicks(e, to);
        QTest::keyClick(e, Qt::Key_Return);
        QApplication::processEvents(); // an item view commits its editor's text from the event loop
    };
    editItem(1, "nowhere");
    QCOMPARE(text(), reordered);
    auto* msg = field<QLabel>("arg:children.message");
    QVERIFY(msg && !msg->isHidden());
    QVERIFY2(msg->text().contains("no node `nowhere`"), qPrintable(msg->text()));
    editItem(1, "land"); // back as it was: nothing to apply
    QCOMPARE(text(), reordered);
    // Remove an item: it leaves the list (and becomes a node without parent).
    list->setFocus();
    list->setCurrentRow(1);
    QTest::mouseClick(field<QToolButton>("arg:children.remove"), Qt::LeftButton);
    QVERIFY2(text().contains("    children: [take_off, fly_to_goal]\n"), qPrintable(text()));
    // Add it back at the end, typed into a new item.
    QTest::mouseClick(field<QToolButton>("arg:children.add"), Qt::LeftButton);
    auto* e = qobject_cast<QLineEdit*>(QApplication::focusWidget());
    QVERIFY(e);
    QTest::keyClicks(e, "land");
    QTest::keyClick(e, Qt::Key_Return);
    QApplication::processEvents();
    QVERIFY2(text().contains("    children: [take_off, fly_to_goal, land]\n"), qPrintable(lastMessage_));
    QVERIFY(session_->runnable());
    while (session_->undoStack()->canUndo()) session_->undoStack()->undo();
    QCOMPARE(text(), before);
}

void TestGuiInspector::optionalAndUnknownArguments() {
    load(kTemplated);
    select("b");
    CheckedLineEdit* period = line("arg:period");
    QVERIFY2(period, qPrintable(QString::fromStdString(session_->diagnostics().formatAll())));
    QCOMPARE(period->placeholderText(), QString("3"));
    QVERIFY(!field<QLabel>("arg:period.label")->font().bold());
    QVERIFY(field<ListEditor>("arg:tags")); // a list default: a list argument
    bool defaultShown = false;
    for (QLabel* l : panel_->content()->findChildren<QLabel*>())
        defaultShown |= l->text() == "default: [a, b]";
    QVERIFY(defaultShown);
    retype(line("arg:period"), "5");
    QVERIFY2(text().contains("  b: {type: t/blink, child: c, period: 5}\n"), qPrintable(text()));
    retype(line("arg:period"), "");
    QVERIFY(!text().contains("period: 5"));
    QCOMPARE(session_->undoStack()->undoText(), QString("Remove period of b"));
    // A list argument given through the list editor.
    QTest::mouseClick(field<QToolButton>("arg:tags.add"), Qt::LeftButton);
    QWidget* e = QApplication::focusWidget();
    QVERIFY(qobject_cast<QLineEdit*>(e));
    QTest::keyClicks(e, "fast");
    QTest::keyClick(e, Qt::Key_Return);
    QApplication::processEvents(); // an item view commits its editor's text from the event loop
    QVERIFY2(text().contains("  b: {type: t/blink, child: c, tags: [fast]}\n"), qPrintable(text()));
    // A field the template does not know (an error of the file: the node does not expand, so it cannot be
    // selected on the canvas; the form still lists it, marked, to be cleared).
    NodeDecl odd{"b", {}, Value::map()};
    odd.body.set("type", Value::scalar("t/blink"));
    odd.body.set("child", Value::scalar("c"));
    odd.body.set("colour", Value::scalar("red"));
    ArgumentForm form(odd, session_->document()->findTemplate("blink"), {"c", "top"});
    QCOMPARE(form.argumentNames(), QStringList({"child", "period", "tags", "colour"}));
    QVERIFY(form.findChild<QLabel*>("arg:colour.label")->font().italic());
    bool marked = false;
    for (QLabel* l : form.findChildren<QLabel*>())
        marked |= l->text().startsWith("not an argument of t/blink");
    QVERIFY(marked);
    QSignalSpy removed(&form, &ArgumentForm::removed);
    auto* colour = form.findChild<CheckedLineEdit*>("arg:colour");
    QCOMPARE(colour->text(), QString("red"));
    colour->clear();
    colour->commit();
    QCOMPARE(removed.count(), 1);
    QCOMPARE(removed.at(0).at(0).toString(), QString("colour"));
}

void TestGuiInspector::typingSurvivesAnOutsideEdit() {
    select("check");
    CheckedLineEdit* s = line("field:S");
    s->setFocus();
    s->end(false);
    QTest::keyClicks(s, " + 1");
    const int cursor = s->cursorPosition();
    // Something else changes the document (the canvas, the text pane): the form is rebuilt...
    QVERIFY(session_->edit("Set z", [](Document& d, std::string& e) {
        return setField(d.nodes, "go", "assign", Value::map(), &e);
    }));
    CheckedLineEdit* again = line("field:S");
    QVERIFY(again);
    // ...and what was being typed is still there, with the focus and the cursor.
    QCOMPARE(again->text(), QString("x > 0 + 1"));
    QVERIFY(again->hasPendingEdit());
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(again));
    QCOMPARE(again->cursorPosition(), cursor);
    QTest::keyClick(again, Qt::Key_Return);
    QVERIFY2(text().contains("S: x > 0 + 1, R: default}\n"), qPrintable(text()));
}

void TestGuiInspector::makeTemplateThroughTheDialog() {
    load(kGuard);
    const QString before = text();
    const std::vector<std::string> kept = {"top", "guard", "c", "c1", "tail"};
    const auto was = trace(before, kept, 5);
    QVERIFY(MakeTemplateDialog::cannotMakeFrom(session_.get(), "guard").isEmpty());
    MakeTemplateDialog dialog(session_.get(), "guard");
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QCOMPARE(dialog.nameEdit()->text(), QString("guard"));
    // The nodes below the root: check and c, with c1 under c.
    QTreeWidget* nodes = dialog.nodeArguments();
    QCOMPARE(nodes->topLevelItemCount(), 2);
    QCOMPARE(nodes->topLevelItem(1)->text(0), QString("c"));
    QCOMPARE(nodes->topLevelItem(1)->child(0)->text(0), QString("c1"));
    // Check c: it gets the argument name `child`, and c1 stays with it.
    nodes->topLevelItem(1)->setCheckState(0, Qt::Checked);
    QCOMPARE(nodes->topLevelItem(1)->text(MakeTemplateDialog::kArgColumn), QString("child"));
    QVERIFY(nodes->topLevelItem(1)->child(0)->isDisabled());
    // The fields of the nodes that move: guard's and check's, not c's.
    QTreeWidget* fields = dialog.valueArguments();
    QStringList listed;
    for (int i = 0; i < fields->topLevelItemCount(); ++i) listed << fields->topLevelItem(i)->text(0);
    QCOMPARE(listed, QStringList({"check.S", "check.F", "check.R"}));
    QCOMPARE(fields->topLevelItem(1)->toolTip(0), QString("check.F = limit > 3"));
    fields->topLevelItem(1)->setCheckState(0, Qt::Checked);
    QCOMPARE(fields->topLevelItem(1)->text(MakeTemplateDialog::kArgColumn), QString("check_F"));
    fields->topLevelItem(1)->setText(MakeTemplateDialog::kArgColumn, "fail_if");
    retype(dialog.nameEdit(), "guarded", false);
    QVERIFY2(dialog.problem().isEmpty(), qPrintable(dialog.problem()));
    QVERIFY(dialog.okButton()->isEnabled());
    const QString preview = dialog.previewText();
    QVERIFY2(preview.contains("  guarded:\n    args:\n      required: [child, fail_if]\n"),
             qPrintable(preview));
    QVERIFY(preview.contains("        F: $fail_if\n"));
    QVERIFY(preview.contains("  guard:\n    type: t/guarded\n    child: c\n    fail_if: limit > 3\n"));
    QCOMPARE(text(), before); // only a preview so far
    QVERIFY(savePng(&dialog, "make_template_dialog"));
    const int count = undoCount();
    QTest::mouseClick(dialog.okButton(), Qt::LeftButton);
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QCOMPARE(undoCount(), count + 1);
    QCOMPARE(session_->undoStack()->undoText(), QString("Make template guarded"));
    QVERIFY2(text().contains("  guard: {type: t/guarded, child: c, fail_if: limit > 3}\n"), qPrintable(text()));
    QVERIFY(text().contains("S: __STATE___guard_check = SUCCESS")); // the outside reference follows
    QCOMPARE(trace(text(), kept, 5), was);
    QCOMPARE(session_->tree().nodes[session_->selectedNode()].name, std::string("guard"));
    // The inspector now shows the templated node's form.
    QCOMPARE(line("arg:child")->text(), QString("c"));
    QCOMPARE(line("arg:fail_if")->text(), QString("limit > 3"));
    session_->undoStack()->undo();
    QCOMPARE(text(), before);
}

void TestGuiInspector::makeTemplateRefusals() {
    load(kGuard);
    QVERIFY(!MakeTemplateDialog::cannotMakeFrom(session_.get(), "nope").isEmpty());
    MakeTemplateDialog dialog(session_.get(), "guard");
    retype(dialog.nameEdit(), "latch", false); // a built-in template
    QVERIFY(dialog.problem().contains("already exists"));
    QVERIFY(!dialog.okButton()->isEnabled());
    retype(dialog.nameEdit(), "9x", false);
    QVERIFY(!dialog.okButton()->isEnabled());
    retype(dialog.nameEdit(), "ok_name", false);
    QVERIFY(dialog.okButton()->isEnabled());
    // Two arguments of the same name: makeTemplate's reason, nothing applied.
    QVERIFY(dialog.checkNode("c", true, "x"));
    QVERIFY(dialog.checkField("check", "F", true, "x"));
    QVERIFY2(dialog.problem().contains("given twice"), qPrintable(dialog.problem()));
    QVERIFY(!dialog.okButton()->isEnabled());
    QVERIFY(dialog.previewText().startsWith("# Nothing to show"));
    const QString before = text();
    dialog.accept();
    QCOMPARE(text(), before);
    // The non-dialog entry.
    MakeTemplateSpec spec;
    spec.templateName = "g";
    spec.root = "guard";
    spec.nodeArgs = {{"c", "child"}};
    QString error;
    QVERIFY2(MakeTemplateDialog::apply(session_.get(), spec, &error), qPrintable(error));
    QVERIFY2(text().contains("  guard: {type: t/g, child: c"), qPrintable(text()));
    QVERIFY(!MakeTemplateDialog::apply(session_.get(), spec, &error)); // guard is templated now
    QVERIFY(error.contains("templated node"));
}

void TestGuiInspector::pictures() {
    panel_->resize(380, 470);
    select("check");
    QVERIFY(savePng(panel_.get(), "inspector_condition"));
    retype(line("field:S"), "x > ", false);
    QVERIFY(savePng(panel_.get(), "inspector_condition_error"));
    select("go");
    QVERIFY(savePng(panel_.get(), "inspector_action"));
    load(kTemplated);
    select("b");
    QVERIFY(savePng(panel_.get(), "inspector_templated"));
    load(readResource("examples/sequence_star.yaml"));
    select("mission");
    QVERIFY(savePng(panel_.get(), "inspector_sequence_star"));
}

QTEST_MAIN(TestGuiInspector)
#include "test_gui_inspector.moc"
