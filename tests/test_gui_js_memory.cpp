// Documents on ABTM-2's JavaScript memory in the real main window, driven as a user would (offscreen):
// the Memory dock shows strings, booleans and objects (a tree: pose ▸ position ▸ x) with the changed
// values marked, step back shows the old objects, a literal typed into the value's editor is queued for
// the next tick (a wrong one is refused with the reason), the Errors dock says which memory the document
// runs on and lists what threw, the Details dock shows a node's errors, and a sample cell takes a YAML
// value. A picture of the window with an object open is saved (savePng) for a look by eye.
#include "details_panel.h"
#include "document_session.h"
#include "errors_panel.h"
#include "gui_test_util.h"
#include "main_window.h"
#include "memory_model.h"
#include "memory_panel.h"
#include "samples_panel.h"

#include <QAbstractItemModelTester>
#include <QCheckBox>
#include <QDockWidget>
#include <QFile>
#include <QFont>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTreeView>
#include <QTreeWidget>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using namespace tp::testutil;

namespace {

// The brief's document, with `mode` left as it is until n > 2, so that an edit of it shows in the run.
const char* kRobot = R"yaml(memory: javascript
vars: {pose: "ROS.geometry_msgs.Pose()", mode: "'idle'", n: 0, flags: "[true, false]"}
nodes:
  root: {type: sequence, children: [move, check]}
  move: {type: action, expr: "pose.position.x += 0.5; n++; if (n > 2) mode = 'moving';"}
  check: {type: condition, expr: "mode === 'moving' && pose.position.x >= 1", true_state: S, false_state: R}
)yaml";

const char* kThrows = R"yaml(memory: javascript
vars: {n: 0}
nodes:
  root: {type: sequence, children: [count, bad]}
  count: {type: action, expr: "n++;"}
  bad: {type: action, expr: "undefinedThing.x = 1"}
)yaml";

const char* kSampled = R"yaml(memory: javascript
vars: {v: 0, w: 0}
nodes:
  root: {type: action, expr: "w = v;"}
samples: [{v: 1}, {v: 2}]
)yaml";

// The editor a view opened for its current index (the visible line edit inside the viewport).
QLineEdit* openEditor(QAbstractItemView* view) {
    for (QLineEdit* e : view->viewport()->findChildren<QLineEdit*>())
        if (e->isVisible()) return e;
    return nullptr;
}

} // namespace

class TestGuiJsMemory : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void memoryShowsObjectsAndStrings();
    void editingAVariableTakesALiteral();
    void evaluationErrorsAreListed();
    void samplesTakeYamlValues();
    void numericDocumentStaysATable();
    void deliveryExampleScreenshot();

  private:
    bool open(const char* yaml, const char* name) {
        const QString path = dir_.filePath(QString::fromLatin1(name));
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly)) return false;
        f.write(yaml);
        f.close();
        return w_->openFile(path);
    }
    MemoryPanel* memory() const { return w_->memoryPanel(); }
    QModelIndex at(const char* path, int column = MemoryModel::ValueColumn) const {
        return memory()->indexOfPath(QString::fromLatin1(path), column);
    }
    QString text(const char* path) const { return at(path).data(MemoryModel::ValueTextRole).toString(); }
    bool changed(const char* path) const { return at(path).data(MemoryModel::ChangedRole).toBool(); }
    void step() { QTest::keyClick(w_, Qt::Key_F10); }
    void stepBack() { QTest::keyClick(w_, Qt::Key_F10, Qt::ShiftModifier); }
    // Clicks a row's name and opens it with the Right key, as a user does with the keyboard.
    void expand(const char* path) {
        QTreeView* tree = memory()->treeView();
        const QModelIndex name = at(path, MemoryModel::NameColumn);
        QVERIFY(name.isValid());
        tree->scrollTo(name);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, tree->visualRect(name).center());
        QCOMPARE(tree->currentIndex().siblingAtColumn(0), name);
        QTest::keyClick(tree, Qt::Key_Right);
        QVERIFY(tree->isExpanded(name));
    }
    // Double-clicks a variable's value, types `typed` into the editor and presses Enter.
    void typeValue(const char* variable, const char* typed) {
        QTreeView* tree = memory()->treeView();
        const QModelIndex value = at(variable);
        QVERIFY(value.isValid());
        const QRect cell = tree->visualRect(value);
        QVERIFY(cell.isValid());
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, cell.center());
        QTest::mouseDClick(tree->viewport(), Qt::LeftButton, {}, cell.center());
        QLineEdit* editor = openEditor(tree);
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, QString::fromLatin1(typed));
        QTest::keyClick(editor, Qt::Key_Return); // the delegate commits through a queued call
    }

    MainWindow* w_ = nullptr;
    QTemporaryDir dir_;
};

void TestGuiJsMemory::init() {
    w_ = new MainWindow;
    w_->resize(1400, 900);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
}

void TestGuiJsMemory::cleanup() {
    delete w_;
    w_ = nullptr;
}

void TestGuiJsMemory::memoryShowsObjectsAndStrings() {
    QVERIFY(open(kRobot, "robot.yaml"));
    DocumentSession* s = w_->session();
    QVERIFY2(s->runnable(), qPrintable(QString::fromStdString(s->diagnostics().formatAll())));
    QVERIFY(s->isJavaScript());
    QAbstractItemModelTester sourceTester(memory()->model(),
                                          QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester proxyTester(memory()->proxy(),
                                         QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(memory()->currentView(), static_cast<QAbstractItemView*>(memory()->treeView()));
    QVERIFY(memory()->treeView()->isVisible());
    QVERIFY(!memory()->view()->isVisible());

    // Tick 0: the initial values, each of its kind.
    QCOMPARE(at("mode").data(MemoryModel::KindRole).toString(), QStringLiteral("string"));
    QCOMPARE(at("mode").data().toString(), QStringLiteral("\"idle\""));
    QCOMPARE(at("n").data(MemoryModel::NumberRole).toDouble(), 0.0);
    QCOMPARE(at("pose").data(MemoryModel::KindRole).toString(), QStringLiteral("object"));
    QCOMPARE(at("flags").data(MemoryModel::KindRole).toString(), QStringLiteral("array"));
    QVERIFY(memory()->model()->hasChildren(memory()->model()->indexOfPath("pose", 0)));
    QVERIFY(!memory()->model()->hasChildren(memory()->model()->indexOfPath("mode", 0)));

    // Open pose ▸ position, and the flags array.
    expand("pose");
    expand("pose.position");
    expand("flags");
    QCOMPARE(text("pose.position.x"), QStringLiteral("0"));
    QCOMPARE(at("pose.position.x", MemoryModel::NameColumn).data().toString(), QStringLiteral("x"));
    QCOMPARE(at("pose.position.x", MemoryModel::NameColumn).data(Qt::ToolTipRole).toString(),
             QStringLiteral("pose.position.x"));
    QCOMPARE(at("flags[1]", MemoryModel::NameColumn).data().toString(), QStringLiteral("[1]"));
    QCOMPARE(at("flags[1]").data(MemoryModel::KindRole).toString(), QStringLiteral("boolean"));
    QCOMPARE(text("flags[1]"), QStringLiteral("false"));

    // Tick 1: x = 0.5, n = 1; the object, its position and x are marked, not y nor the orientation.
    step();
    QCOMPARE(s->shownTick(), std::size_t(1));
    QCOMPARE(text("pose.position.x"), QStringLiteral("0.5"));
    QCOMPARE(at("pose.position.x").data(MemoryModel::NumberRole).toDouble(), 0.5);
    QVERIFY(changed("pose"));
    QVERIFY(changed("pose.position"));
    QVERIFY(changed("pose.position.x"));
    QVERIFY(!changed("pose.position.y"));
    QVERIFY(!changed("pose.orientation"));
    QVERIFY(changed("n"));
    QVERIFY(!changed("mode"));
    QVERIFY(!changed("flags"));
    QVERIFY(at("pose.position.x").data(Qt::FontRole).value<QFont>().bold());
    QVERIFY(at("pose.position.x").data(Qt::BackgroundRole).isValid());
    QVERIFY(!at("pose.position.y").data(Qt::BackgroundRole).isValid());

    // Tick 2, then back: the old object, still open.
    step();
    QCOMPARE(text("pose.position.x"), QStringLiteral("1"));
    QVERIFY(changed("pose.position.x"));
    stepBack();
    QCOMPARE(s->shownTick(), std::size_t(1));
    QCOMPARE(text("pose.position.x"), QStringLiteral("0.5"));
    QVERIFY(changed("pose.position.x"));
    QVERIFY(memory()->treeView()->isExpanded(at("pose.position", 0)));
    stepBack();
    QCOMPARE(text("pose.position.x"), QStringLiteral("0"));
    QVERIFY(!changed("pose.position.x"));
    QVERIFY(!changed("pose"));

    // Tick 3 (replayed, then ticked): mode becomes the string 'moving', check succeeds.
    step();
    step();
    step();
    QCOMPARE(s->shownTick(), std::size_t(3));
    QCOMPARE(at("mode").data().toString(), QStringLiteral("\"moving\""));
    QVERIFY(changed("mode"));
    QCOMPARE(text("pose.position.x"), QStringLiteral("1.5"));
    QCOMPARE(s->shownState(s->tree().find("check")), State::Success);

    // The filter and the __STATE__ switch still apply to the variables; members come with theirs.
    QTest::keyClicks(memory()->filterEdit(), "pos");
    QCOMPARE(memory()->rowCount(), 1);
    QVERIFY(at("pose.position.x").isValid());
    memory()->filterEdit()->clear();
    QCOMPARE(memory()->rowCount(), 4);
    memory()->stateCheckBox()->setChecked(true);
    QCOMPARE(memory()->rowCount(), 4 + static_cast<int>(s->tree().nodes.size()));
    QVERIFY(at("__STATE__check").data().toString().contains("SUCCESS"));
    memory()->stateCheckBox()->setChecked(false);

    // The Errors dock's first line says which memory, and why.
    QVERIFY2(w_->errorsPanel()->memoryText().contains("JavaScript memory"),
             qPrintable(w_->errorsPanel()->memoryText()));
    QVERIFY(w_->errorsPanel()->memoryText().contains("memory: javascript"));
    QCOMPARE(w_->errorsPanel()->runErrorRowCount(), 0);

    memory()->treeView()->scrollToTop();
    w_->resizeDocks({w_->findChild<QDockWidget*>("memoryDock")}, {520}, Qt::Horizontal);
    QVERIFY(savePng(w_, "window-js-memory"));
    QVERIFY(savePng(memory(), "panel_memory_js"));
}

void TestGuiJsMemory::editingAVariableTakesALiteral() {
    QVERIFY(open(kRobot, "robot.yaml"));
    DocumentSession* s = w_->session();
    QVERIFY(s->runnable());
    QSignalSpy written(memory()->model(), &MemoryModel::textWritten);
    QSignalSpy rejected(memory()->model(), &MemoryModel::editRejected);
    step(); // tick 1: mode 'idle', check R
    QCOMPARE(s->shownState(s->tree().find("check")), State::Running);

    // A wrong literal is refused with the reason; nothing is queued.
    typeValue("mode", "{x:");
    QTRY_COMPARE(rejected.count(), 1);
    QVERIFY(s->pendingTexts().empty());
    QCOMPARE(written.count(), 0);
    QVERIFY2(memory()->statusText().contains("not a value"), qPrintable(memory()->statusText()));
    QVERIFY2(memory()->statusText().contains("Error"), qPrintable(memory()->statusText())); // SyntaxError
    QCOMPARE(at("mode").data().toString(), QStringLiteral("\"idle\""));

    // A good one is queued for the next tick, shown in italics with its arrow.
    typeValue("mode", "'moving'");
    QTRY_COMPARE(written.count(), 1);
    QCOMPARE(s->pendingTexts().size(), std::size_t(1));
    QCOMPARE(s->pendingTexts()[0].second, std::string("\"moving\""));
    QCOMPARE(at("mode").data(MemoryModel::PendingRole).toString(), QStringLiteral("\"moving\""));
    QVERIFY(at("mode").data().toString().contains(QStringLiteral("\u2192 \"moving\" (next tick)")));
    QVERIFY(at("mode").data(Qt::FontRole).value<QFont>().italic());
    QVERIFY(memory()->statusText().contains("1 queued"));
    QCOMPARE(at("mode").data(MemoryModel::ValueTextRole).toString(), QStringLiteral("\"idle\"")); // not yet

    // Tick 2 applies it before the tree runs: check sees 'moving' (and x = 1) and succeeds.
    step();
    QCOMPARE(s->shownTick(), std::size_t(2));
    QVERIFY(s->pendingTexts().empty());
    QCOMPARE(at("mode").data(MemoryModel::ValueTextRole).toString(), QStringLiteral("\"moving\""));
    QVERIFY(changed("mode"));
    QCOMPARE(s->shownState(s->tree().find("check")), State::Success);
    bool recorded = false;
    for (const auto& [slot, t] : s->shownTextChanges())
        recorded |= slot == s->build()->program.slot("mode") && t == "\"moving\"";
    QVERIFY(recorded);

    // An object literal, and a ROS message: members appear under the row.
    typeValue("flags", "{a: [1, 2], b: 'x'}");
    QTRY_COMPARE(written.count(), 2);
    step();
    QCOMPARE(at("flags").data(MemoryModel::KindRole).toString(), QStringLiteral("object"));
    QCOMPARE(text("flags.a[1]"), QStringLiteral("2"));
    QCOMPARE(text("flags.b"), QStringLiteral("\"x\""));
    QVERIFY(changed("flags.a[1]"));
}

void TestGuiJsMemory::evaluationErrorsAreListed() {
    QVERIFY(open(kThrows, "throws.yaml"));
    DocumentSession* s = w_->session();
    QVERIFY2(s->runnable(), qPrintable(QString::fromStdString(s->diagnostics().formatAll())));
    ErrorsPanel* errors = w_->errorsPanel();
    QVERIFY(errors->memoryText().contains("JavaScript memory"));
    QCOMPARE(errors->runErrorRowCount(), 0);
    step();
    step();
    QCOMPARE(s->runErrors().size(), std::size_t(2));
    QCOMPARE(s->shownErrors().size(), std::size_t(1));
    QCOMPARE(errors->runErrorRowCount(), 2);
    const int bad = s->tree().find("bad");
    QCOMPARE(s->shownState(bad), State::Failure); // an action that throws fails
    QTreeWidget* list = errors->list();
    QTreeWidgetItem* first = list->topLevelItem(list->topLevelItemCount() - 2);
    QVERIFY2(first->text(ErrorsPanel::MessageColumn).startsWith("tick 1: node `bad`: ReferenceError"),
             qPrintable(first->text(ErrorsPanel::MessageColumn)));
    QCOMPARE(first->data(ErrorsPanel::LineColumn, Qt::UserRole).toInt(), 6);
    QVERIFY(errors->headerText().contains("2 evaluation errors"));

    // Activating it shows tick 1 and selects the node; Details lists its errors.
    w_->findChild<QDockWidget*>("errorsDock")->raise();
    QApplication::processEvents();
    list->scrollToItem(first);
    const QRect r = list->visualItemRect(first);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, r.center());
    QTest::mouseDClick(list->viewport(), Qt::LeftButton, {}, r.center());
    QCOMPARE(s->selectedNode(), bad);
    QCOMPARE(s->shownTick(), std::size_t(1));
    const QString details = w_->detailsPanel()->text();
    QVERIFY2(details.contains("Evaluation errors (1)"), qPrintable(details));
    QVERIFY(details.contains("tick 1"));
    QVERIFY(details.contains("ReferenceError: identifier"));
    QVERIFY(savePng(errors, "panel_errors_js"));

    // Reset: the run's errors are gone with it.
    QTest::keyClick(w_, Qt::Key_R, Qt::ControlModifier);
    QCOMPARE(s->shownTick(), std::size_t(0));
    QCOMPARE(errors->runErrorRowCount(), 0);
    QVERIFY(!w_->detailsPanel()->text().contains("Evaluation errors"));
}

void TestGuiJsMemory::samplesTakeYamlValues() {
    QVERIFY(open(kSampled, "sampled.yaml"));
    DocumentSession* s = w_->session();
    QVERIFY(s->runnable());
    SamplesPanel* samples = w_->samplesPanel();
    QCOMPARE(samples->rowCount(), 2);
    QCOMPARE(samples->cellText(0, "v"), QStringLiteral("1"));

    // Objects, lists, strings and booleans are values here; a broken one is refused with the reason.
    QVERIFY(samples->setCell(0, "v", "{a: [1, 2], b: 'x'}"));
    QCOMPARE(samples->cellText(0, "v"), QStringLiteral("{a: [1, 2], b: 'x'}"));
    QVERIFY(samples->setCell(1, "v", "'text'"));
    QVERIFY(!samples->setCell(1, "v", "{a:"));
    QVERIFY2(samples->statusText().contains("not a value"), qPrintable(samples->statusText()));
    QCOMPARE(samples->cellText(1, "v"), QStringLiteral("'text'"));

    step();
    QCOMPARE(text("w"), QStringLiteral("{\"a\":[1,2],\"b\":\"x\"}"));
    step();
    QCOMPARE(text("w"), QStringLiteral("\"text\""));
    QCOMPARE(at("w").data(MemoryModel::KindRole).toString(), QStringLiteral("string"));

    // Typed into the cell's editor, as a user does.
    QTableView* table = samples->table();
    w_->findChild<QDockWidget*>("samplesDock")->raise();
    QApplication::processEvents();
    const int column = static_cast<int>(samples->columns().indexOf("v"));
    const QModelIndex cell = table->model()->index(0, column);
    const QRect rect = table->visualRect(cell);
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, rect.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, rect.center());
    QLineEdit* editor = openEditor(table);
    QVERIFY(editor);
    editor->selectAll();
    QTest::keyClicks(editor, "true");
    QTest::keyClick(editor, Qt::Key_Return);
    QTRY_COMPARE(samples->cellText(0, "v"), QStringLiteral("true"));
}

void TestGuiJsMemory::numericDocumentStaysATable() {
    QVERIFY(w_->openFile(example("latch.yaml")));
    DocumentSession* s = w_->session();
    QVERIFY(!s->isJavaScript());
    QCOMPARE(memory()->currentView(), static_cast<QAbstractItemView*>(memory()->view()));
    QVERIFY(memory()->view()->isVisible());
    QVERIFY(!memory()->treeView()->isVisible());
    QVERIFY(s->shownTexts().empty());
    QVERIFY(w_->errorsPanel()->memoryText().contains("numeric memory"));
    QCOMPARE(memory()->indexOf("x", MemoryModel::ValueColumn).data(MemoryModel::KindRole).toString(),
             QStringLiteral("number"));
    QVERIFY(!memory()->model()->hasChildren(memory()->model()->index(s->build()->program.slot("x"), 0)));
}

// The README's picture: the bundled JavaScript example stepped to tick 3, its ROS pose open in the Memory
// panel; the values are checked before the picture is taken.
void TestGuiJsMemory::deliveryExampleScreenshot() {
    QVERIFY(w_->openFile(tp::testutil::example("delivery_js.yaml")));
    w_->resize(1400, 860);
    for (int i = 0; i < 3; ++i) step();
    QTRY_COMPARE(w_->session()->shownTick(), std::size_t(3));
    expand("pose");
    expand("pose.position");
    QCOMPARE(text("pose.position.x"), QStringLiteral("2"));
    QCOMPARE(text("pose.position.y"), QStringLiteral("0.5"));
    QVERIFY(changed("pose.position.y"));
    QCOMPARE(text("mode"), QStringLiteral("\"moving\""));
    QVERIFY(savePng(w_, "delivery-js"));
}

QTEST_MAIN(TestGuiJsMemory)
#include "test_gui_js_memory.moc"
