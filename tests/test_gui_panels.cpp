// The debugger's dock panels (errors, memory, samples, breakpoints, details, find) driven through a real
// DocumentSession on the bundled examples, shown offscreen. Each panel is also saved as a PNG in a
// typical state (TREEPLATE_ARTIFACTS, default <tmp>/treeplate-artifacts) for a look by eye.
#include "breakpoints_panel.h"
#include "details_panel.h"
#include "document_session.h"
#include "errors_panel.h"
#include "find_bar.h"
#include "memory_model.h"
#include "memory_panel.h"
#include "samples_panel.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFont>
#include <QHeaderView>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QToolButton>
#include <QTreeWidget>

using namespace tp;
using namespace tp::ui;

namespace {

QString resource(const char* rel) {
    return QStringLiteral(TREEPLATE_RESOURCES "/") + QString::fromLatin1(rel);
}

QString artifactsDir() {
    QString dir = qEnvironmentVariable("TREEPLATE_ARTIFACTS", QDir::tempPath() + "/treeplate-artifacts");
    QDir().mkpath(dir);
    return dir;
}

// Grabs a shown widget into <artifacts>/<name>.png; returns false when it could not be written.
bool savePng(QWidget* w, const QString& name) {
    QApplication::processEvents();
    return w->grab().save(artifactsDir() + "/" + name + ".png");
}

void showSized(QWidget* w, int width, int height) {
    w->resize(width, height);
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
}

int nodeIndex(const DocumentSession& s, const char* name) {
    return s.tree().find(name);
}

void steps(DocumentSession& s, int n) {
    for (int i = 0; i < n; ++i) s.step();
}

double memoryOf(const DocumentSession& s, const char* name) {
    const int slot = s.build()->program.slot(name);
    return slot < 0 ? std::nan("") : s.shownMemory()[static_cast<std::size_t>(slot)];
}

QStringList sampleColumn(const DocumentSession& s, const char* var) {
    QStringList out;
    for (const Value& v : s.samples().items()) {
        const Value* x = v.isMap() ? v.find(var) : nullptr;
        out << (x ? QString::fromStdString(x->text()) : QString());
    }
    return out;
}

// The editor a view opened for its current index (the focused line edit inside the viewport).
QLineEdit* openEditor(QAbstractItemView* view) {
    for (QLineEdit* e : view->viewport()->findChildren<QLineEdit*>())
        if (e->isVisible()) return e;
    return nullptr;
}

} // namespace

class TestGuiPanels : public QObject {
    Q_OBJECT

  private slots:
    void memoryShowsValuesAndChanges();
    void memoryStateSwitchAndFilter();
    void memoryEditQueuesWrite();
    void memoryTickIsCheapForManyVariables();
    void samplesHighlightAndEdit();
    void samplesReorderChangesTheRun();
    void samplesOpenInputFile();
    void breakpointsAddRemoveAndHit();
    void detailsOfHiddenTemplatedNode();
    void detailsOfMemberAndListArguments();
    void findWalksThroughMatches();
    void findReachesHiddenMembers();
    void errorsListBrokenFile();
    void errorsReadyHeader();
};

void TestGuiPanels::memoryShowsValuesAndChanges() {
    DocumentSession s;
    QVERIFY(s.open(resource("examples/latch.yaml")));
    MemoryPanel panel(&s);
    QAbstractItemModelTester sourceTester(panel.model(),
                                          QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester proxyTester(panel.proxy(),
                                         QAbstractItemModelTester::FailureReportingMode::QtTest);
    showSized(&panel, 460, 260);

    // Looked up each time: the __STATE__ switch below re-filters, which moves the proxy rows.
    auto x = [&] { return panel.indexOf("x", MemoryModel::ValueColumn); };
    QVERIFY(x().isValid());
    QCOMPARE(x().data(MemoryModel::NumberRole).toDouble(), 0.0);
    QCOMPARE(x().data(MemoryModel::ChangedRole).toBool(), false);

    steps(s, 2); // samples x: 0, 0 — nothing changes x
    QCOMPARE(x().data(MemoryModel::ChangedRole).toBool(), false);
    s.step(); // tick 3: x = 1
    QCOMPARE(x().data(Qt::DisplayRole).toString(), QStringLiteral("1"));
    QCOMPARE(x().data(MemoryModel::ChangedRole).toBool(), true);
    QVERIFY(x().data(Qt::FontRole).value<QFont>().bold());
    QVERIFY(x().data(Qt::BackgroundRole).isValid());
    QVERIFY(savePng(&panel, "panel_memory"));
    s.step(); // tick 4: x = 2
    QCOMPARE(x().data(MemoryModel::NumberRole).toDouble(), 2.0);
    QCOMPARE(x().data(MemoryModel::ChangedRole).toBool(), true);

    // Tick 4: the mask decides, `c` is not ticked, so its state does not change (SPEC §8).
    panel.stateCheckBox()->setChecked(true);
    const QModelIndex stateC = panel.indexOf("__STATE__c", MemoryModel::ValueColumn);
    QVERIFY(stateC.isValid());
    QCOMPARE(stateC.data(MemoryModel::NumberRole).toDouble(), 1.0);
    QCOMPARE(stateC.data(MemoryModel::ChangedRole).toBool(), false);
    QVERIFY(stateC.data(Qt::DisplayRole).toString().contains("SUCCESS"));

    s.step(); // tick 5: x = 0
    QCOMPARE(x().data(MemoryModel::NumberRole).toDouble(), 0.0);
    QCOMPARE(x().data(MemoryModel::ChangedRole).toBool(), true);
    s.stepBack();
    s.stepBack(); // back to tick 3, from history
    QCOMPARE(s.shownTick(), std::size_t(3));
    QCOMPARE(x().data(MemoryModel::NumberRole).toDouble(), 1.0);
    QCOMPARE(x().data(MemoryModel::ChangedRole).toBool(), true);
    QVERIFY(panel.statusText().contains("tick 3"));
}

void TestGuiPanels::memoryStateSwitchAndFilter() {
    DocumentSession s;
    QVERIFY(s.open(resource("../../shared/examples/abtm/flight_test.yaml")));
    MemoryPanel panel(&s);
    QAbstractItemModelTester tester(panel.proxy(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    showSized(&panel, 460, 360);

    const int slotCount = static_cast<int>(s.build()->program.slotNames.size());
    const int nodes = static_cast<int>(s.tree().nodes.size());
    QVERIFY(nodes > 10);
    QCOMPARE(panel.model()->rowCount(), slotCount);
    QCOMPARE(panel.rowCount(), slotCount - nodes); // __STATE__ hidden by default
    QVERIFY(!panel.stateCheckBox()->isChecked());
    QTest::mouseClick(panel.stateCheckBox(), Qt::LeftButton, {}, panel.stateCheckBox()->rect().center());
    QVERIFY(panel.stateCheckBox()->isChecked());
    QCOMPARE(panel.rowCount(), slotCount);
    panel.stateCheckBox()->setChecked(false);
    QCOMPARE(panel.rowCount(), slotCount - nodes);

    // Case-insensitive substring of the name.
    QTest::keyClicks(panel.filterEdit(), "CMD_FLIGHT");
    QCOMPARE(panel.rowCount(), 2); // cmd_flight_start, cmd_flight_start_response
    for (int r = 0; r < panel.rowCount(); ++r)
        QVERIFY(panel.proxy()->index(r, 0).data().toString().startsWith("cmd_flight_start"));
    QVERIFY(panel.statusText().contains("2 of"));
    QVERIFY(panel.statusText().contains("__STATE__ hidden"));
    panel.stateCheckBox()->setChecked(true); // the filter applies to __STATE__ names too
    QTest::keyClicks(panel.filterEdit(), "_start");
    QCOMPARE(panel.filterEdit()->text(), QStringLiteral("CMD_FLIGHT_start"));
    QCOMPARE(panel.rowCount(), 2);
    panel.filterEdit()->clear();
    QTest::keyClicks(panel.filterEdit(), "__state__on_");
    QCOMPARE(panel.rowCount(), 8); // on_start_tree, on_enter_tree, on_skip(_if, _act), on_go(_if, _act)
    panel.filterEdit()->clear();
    QCOMPARE(panel.rowCount(), slotCount);

    // Scope from the ABTM-1 `variables:` sections.
    const QModelIndex scope = panel.indexOf("cmd_emergency_land", MemoryModel::ScopeColumn);
    QCOMPARE(scope.data().toString(), QStringLiteral("output_no_send_zero"));
    QCOMPARE(panel.indexOf("start_tree", MemoryModel::ScopeColumn).data().toString(),
             QStringLiteral("input"));
    QCOMPARE(panel.indexOf("__STATE__main", MemoryModel::ScopeColumn).data().toString(),
             QStringLiteral("state"));
    QCOMPARE(panel.indexOf("START_FLIGHT_ERROR", MemoryModel::ValueColumn).data().toString(),
             QStringLiteral("5"));

    // A typical picture: tick 1 of the flight with its input file, __STATE__ shown, tick 1's changes marked.
    QVERIFY(s.loadSamplesFile(resource("../../shared/examples/abtm/flight_input.yaml")));
    s.step();
    panel.view()->scrollToTop();
    QVERIFY(panel.indexOf("start_tree", MemoryModel::ValueColumn).data(MemoryModel::ChangedRole).toBool());
    QVERIFY(savePng(&panel, "panel_memory_flight"));
}

void TestGuiPanels::memoryEditQueuesWrite() {
    DocumentSession s;
    QVERIFY(s.open(resource("examples/latch.yaml")));
    MemoryPanel panel(&s);
    QAbstractItemModelTester tester(panel.proxy(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    showSized(&panel, 520, 260);
    steps(s, 2);
    QSignalSpy written(panel.model(), &MemoryModel::variableWritten);
    QSignalSpy rejected(panel.model(), &MemoryModel::editRejected);

    // Refused: not a number, and empty.
    const QModelIndex x = panel.indexOf("x", MemoryModel::ValueColumn);
    QVERIFY(x.flags() & Qt::ItemIsEditable);
    QVERIFY(!panel.proxy()->setData(x, QStringLiteral("abc")));
    QVERIFY(!panel.proxy()->setData(x, QStringLiteral("  ")));
    QCOMPARE(rejected.count(), 2);
    QVERIFY(s.pendingWrites().empty());
    QVERIFY(panel.statusText().contains("not a number"));

    // Double-click the value, type 7, Enter.
    QTableView* view = panel.view();
    const QRect cell = view->visualRect(x);
    QVERIFY(cell.isValid());
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, cell.center());
    QLineEdit* editor = openEditor(view);
    QVERIFY(editor);
    QCOMPARE(editor->text(), QStringLiteral("0"));
    editor->selectAll();
    QTest::keyClicks(editor, "7");
    QTest::keyClick(editor, Qt::Key_Return); // the delegate commits through a queued call
    QTRY_COMPARE(written.count(), 1);
    QCOMPARE(s.pendingWrites().size(), std::size_t(1));
    QCOMPARE(s.pendingWrites()[0].second, 7.0);
    QCOMPARE(x.data(MemoryModel::PendingRole).toDouble(), 7.0);
    QCOMPARE(x.data(MemoryModel::NumberRole).toDouble(), 0.0); // not yet: before the next tick
    QVERIFY(x.data().toString().contains(QStringLiteral("\u2192 7 (next tick)")));
    QVERIFY(x.data(Qt::FontRole).value<QFont>().italic());
    QVERIFY(panel.statusText().contains("1 queued"));
    QVERIFY(savePng(&panel, "panel_memory_pending"));

    // The next tick applies it after the sample (x: 1), and the trace records it as part of tick 3.
    s.step();
    QCOMPARE(s.shownTick(), std::size_t(3));
    QCOMPARE(x.data(MemoryModel::NumberRole).toDouble(), 7.0);
    QCOMPARE(x.data(MemoryModel::ChangedRole).toBool(), true);
    QVERIFY(!x.data(MemoryModel::PendingRole).isValid());
    QVERIFY(s.pendingWrites().empty());
    const int slotX = s.build()->program.slot("x");
    bool recorded = false;
    for (const auto& [slot, v] : s.shownChanges()) recorded |= slot == slotX && v == 7.0;
    QVERIFY(recorded);
    // With x = 7, `c` is neither S nor F: RUNNING, and so is the latch.
    QCOMPARE(s.shownState(nodeIndex(s, "c")), State::Running);
    s.stepBack();
    s.step(); // replayed from history: still 7
    QCOMPARE(x.data(MemoryModel::NumberRole).toDouble(), 7.0);

    // A state name is a number too (SPEC §1): queue __STATE__c = UNDEFINED.
    panel.stateCheckBox()->setChecked(true);
    const QModelIndex stateC = panel.indexOf("__STATE__c", MemoryModel::ValueColumn);
    QVERIFY(panel.proxy()->setData(stateC, QStringLiteral("UNDEFINED")));
    QCOMPARE(stateC.data(MemoryModel::PendingRole).toDouble(), 3.0);
}

void TestGuiPanels::memoryTickIsCheapForManyVariables() {
    // 10,000 variables, one action that changes a few of them per tick.
    QString yaml = QStringLiteral("vars:\n");
    for (int i = 0; i < 10000; ++i) yaml += QStringLiteral("  v%1: %1\n").arg(i);
    yaml += QStringLiteral("nodes:\n  root: {type: action, assign: {v0: v0 + 1, v5000: v5000 * 2}}\n");
    DocumentSession s;
    QVERIFY(s.loadText(yaml, "many.yaml"));
    QVERIFY(s.runnable());
    MemoryPanel panel(&s);
    showSized(&panel, 460, 400);
    QCOMPARE(panel.rowCount(), 10000);
    QSignalSpy resets(panel.model(), &QAbstractItemModel::modelReset);
    QSignalSpy changes(panel.model(), &QAbstractItemModel::dataChanged);

    QElapsedTimer clock;
    clock.start();
    constexpr int kTicks = 20;
    for (int i = 0; i < kTicks; ++i) {
        s.step();
        QApplication::processEvents(); // include the repaint
    }
    const double msPerTick = static_cast<double>(clock.elapsed()) / kTicks;
    qInfo("memory panel, 10,000 variables: %.2f ms per tick (model update + repaint)", msPerTick);
    QCOMPARE(resets.count(), 0);
    QCOMPARE(changes.count(), kTicks); // one dataChanged per tick, whatever the memory size
    QCOMPARE(panel.indexOf("v0", MemoryModel::ValueColumn).data(MemoryModel::NumberRole).toDouble(), 20.0);
    QVERIFY(panel.indexOf("v5000", MemoryModel::ValueColumn).data(MemoryModel::ChangedRole).toBool());
    QVERIFY(!panel.indexOf("v1", MemoryModel::ValueColumn).data(MemoryModel::ChangedRole).toBool());
    QVERIFY2(msPerTick < 100, "stepping a 10,000-variable memory should stay interactive");
}

void TestGuiPanels::samplesHighlightAndEdit() {
    DocumentSession s;
    QVERIFY(s.open(resource("examples/latch.yaml")));
    SamplesPanel panel(&s);
    QAbstractItemModelTester tester(panel.table()->model(),
                                    QAbstractItemModelTester::FailureReportingMode::QtTest);
    showSized(&panel, 420, 260);

    QCOMPARE(panel.rowCount(), 5);
    QCOMPARE(panel.columns(), QStringList{"x"});
    QCOMPARE(panel.highlightedRow(), -1); // tick 0 applied nothing
    steps(s, 3);
    QCOMPARE(panel.highlightedRow(), 2);
    QAbstractItemModel* m = panel.table()->model();
    QVERIFY(m->index(2, 0).data(Qt::BackgroundRole).isValid());
    QVERIFY(!m->index(1, 0).data(Qt::BackgroundRole).isValid());
    QVERIFY(m->headerData(2, Qt::Vertical).toString().contains("3"));
    QVERIFY(panel.statusText().contains("sample 3 of 5"));
    QVERIFY(savePng(&panel, "panel_samples"));

    // Add: a copy of the selected sample, right after it.
    panel.table()->selectRow(2);
    panel.addSample();
    QCOMPARE(panel.rowCount(), 6);
    QCOMPARE(sampleColumn(s, "x"), (QStringList{"0", "0", "1", "1", "2", "0"}));
    QCOMPARE(panel.table()->currentIndex().row(), 3);
    // Remove it again (the Delete key on the table).
    panel.table()->setFocus();
    QTest::keyClick(panel.table(), Qt::Key_Delete);
    QCOMPARE(panel.rowCount(), 5);
    QCOMPARE(sampleColumn(s, "x"), (QStringList{"0", "0", "1", "2", "0"}));
    // No selection: an empty sample at the end.
    panel.table()->clearSelection();
    panel.table()->setCurrentIndex({});
    panel.addSample();
    QCOMPARE(panel.rowCount(), 6);
    QCOMPARE(sampleColumn(s, "x").last(), QString());

    // Edit a cell: a number is accepted, text is refused, "" unsets.
    QVERIFY(!panel.setCell(5, "x", "banana"));
    QVERIFY(panel.statusText().contains("not a number"));
    QVERIFY(panel.setCell(5, "x", "2"));
    QCOMPARE(sampleColumn(s, "x").last(), QStringLiteral("2"));
    QVERIFY(panel.setCell(0, "x", ""));
    QCOMPARE(sampleColumn(s, "x").first(), QString());
    QCOMPARE(panel.cellText(0, "x"), QString());
    QCOMPARE(panel.columns(), QStringList{"x"});

    // Edit through the view: type over a cell.
    const QModelIndex cell = m->index(1, 0);
    panel.table()->setCurrentIndex(cell);
    panel.table()->edit(cell);
    QLineEdit* editor = openEditor(panel.table());
    QVERIFY(editor);
    editor->selectAll();
    QTest::keyClicks(editor, "4");
    QTest::keyClick(editor, Qt::Key_Return);
    QTRY_COMPARE(sampleColumn(s, "x")[1], QStringLiteral("4"));
    QCOMPARE(panel.highlightedRow(), 2); // the shown tick (3) is kept

    // A new variable column, then a value for it: a new variable for the memory too.
    panel.addVariable("y");
    QCOMPARE(panel.columns(), (QStringList{"x", "y"}));
    QVERIFY(panel.setCell(4, "y", "1"));
    QVERIFY(s.build()->program.slot("y") >= 0);
    QCOMPARE(panel.cellText(4, "y"), QStringLiteral("1"));
}

void TestGuiPanels::samplesReorderChangesTheRun() {
    DocumentSession s;
    QVERIFY(s.open(resource("examples/latch.yaml")));
    SamplesPanel panel(&s);
    showSized(&panel, 420, 260);
    steps(s, 2);
    // Swap samples 3 and 4 (x: 1, x: 2): tick 3 now sees x = 2 and the latch fails.
    panel.table()->selectRow(3);
    panel.moveSelectedUp();
    QCOMPARE(sampleColumn(s, "x"), (QStringList{"0", "0", "2", "1", "0"}));
    QCOMPARE(panel.table()->currentIndex().row(), 2);
    s.step();
    QCOMPARE(memoryOf(s, "x"), 2.0);
    QCOMPARE(s.shownState(nodeIndex(s, "example")), State::Failure);
    QCOMPARE(panel.highlightedRow(), 2);
    panel.moveSelectedDown();
    QCOMPARE(sampleColumn(s, "x"), (QStringList{"0", "0", "1", "2", "0"}));
    // A fresh run uses the new order from the start.
    s.reset();
    steps(s, 3);
    QCOMPARE(memoryOf(s, "x"), 1.0);
    QCOMPARE(s.shownState(nodeIndex(s, "example")), State::Success);
    // Move up at the top and down at the bottom change nothing.
    panel.table()->selectRow(0);
    panel.moveSelectedUp();
    panel.table()->selectRow(4);
    panel.moveSelectedDown();
    QCOMPARE(sampleColumn(s, "x"), (QStringList{"0", "0", "1", "2", "0"}));
}

void TestGuiPanels::samplesOpenInputFile() {
    DocumentSession s;
    QVERIFY(s.open(resource("../../shared/examples/abtm/flight_test.yaml")));
    SamplesPanel panel(&s);
    showSized(&panel, 420, 200);
    QVERIFY(!panel.openInputFile(resource("examples/does_not_exist.yaml")));
    QVERIFY(panel.statusText().contains("Could not read"));
    QVERIFY(panel.openInputFile(resource("../../shared/examples/abtm/flight_input.yaml")));
    QCOMPARE(panel.rowCount(), 2);
    QCOMPARE(panel.columns(), QStringList{"start_tree"});
    QCOMPARE(panel.cellText(1, "start_tree"), QStringLiteral("-1"));
    s.step();
    QCOMPARE(memoryOf(s, "start_tree"), 1.0);
    QCOMPARE(panel.highlightedRow(), 0);
}

void TestGuiPanels::breakpointsAddRemoveAndHit() {
    DocumentSession s;
    QVERIFY(s.open(resource("examples/latch.yaml")));
    BreakpointsPanel panel(&s);
    showSized(&panel, 360, 200);
    QCOMPARE(panel.rowCount(), 0);
    QVERIFY(!panel.addButton()->isEnabled()); // nothing selected
    panel.addForSelectedNode(Breakpoint::Kind::BecomesSuccess);
    QCOMPARE(panel.rowCount(), 0);

    const int c = nodeIndex(s, "c"), example = nodeIndex(s, "example");
    s.select(c);
    QVERIFY(panel.addButton()->isEnabled());
    // From the button's menu: Becomes SUCCESS, Becomes FAILURE, Becomes RUNNING, Changes state.
    const QList<QAction*> kinds = panel.addButton()->menu()->actions();
    QCOMPARE(kinds.size(), 4);
    kinds[0]->trigger();
    kinds[0]->trigger(); // the same one twice is one breakpoint
    QCOMPARE(panel.rowCount(), 1);
    QCOMPARE(panel.rowText(0), QStringLiteral("c \u2014 becomes S"));
    s.select(example);
    kinds[3]->trigger();
    panel.addForSelectedNode(Breakpoint::Kind::BecomesFailure);
    QCOMPARE(panel.rowCount(), 3);
    QCOMPARE(panel.rowText(1), QStringLiteral("example \u2014 changes"));
    QCOMPARE(panel.rowText(2), QStringLiteral("example \u2014 becomes F"));
    QCOMPARE(s.breakpoints().size(), std::size_t(3));

    // Delete removes the selected row; the next row is selected for another Delete.
    panel.list()->setFocus();
    panel.list()->setCurrentRow(1);
    QTest::keyClick(panel.list(), Qt::Key_Delete);
    QCOMPARE(panel.rowCount(), 2);
    QCOMPARE(panel.rowText(1), QStringLiteral("example \u2014 becomes F"));
    QCOMPARE(s.breakpoints()[1].kind, Breakpoint::Kind::BecomesFailure);
    QCOMPARE(panel.list()->currentRow(), 1);
    QTest::mouseClick(panel.findChildren<QToolButton*>().at(1), Qt::LeftButton); // Remove
    QCOMPARE(panel.rowCount(), 1);

    // Run stops when `c` becomes S (tick 3) and the row says so.
    QSignalSpy hits(&s, &DocumentSession::breakpointHit);
    s.setRate(0);
    s.setRunning(true);
    QTRY_VERIFY_WITH_TIMEOUT(!s.isRunning(), 5000);
    QCOMPARE(hits.count(), 1);
    QCOMPARE(s.shownTick(), std::size_t(3));
    QVERIFY(panel.rowText(0).contains("hit at tick 3"));
    QVERIFY(savePng(&panel, "panel_breakpoints"));

    // Double-click selects the node.
    s.select(example);
    const QRect r = panel.list()->visualItemRect(panel.list()->item(0));
    // QTest's widget double-click is the DblClick event alone; views want the press before it.
    QTest::mouseClick(panel.list()->viewport(), Qt::LeftButton, {}, r.center());
    QTest::mouseDClick(panel.list()->viewport(), Qt::LeftButton, {}, r.center());
    QCOMPARE(s.selectedNode(), c);
}

void TestGuiPanels::detailsOfHiddenTemplatedNode() {
    DocumentSession s;
    QVERIFY(s.open(resource("examples/latch.yaml")));
    DetailsPanel panel(&s);
    showSized(&panel, 420, 420);
    QVERIFY(panel.text().contains("No node selected"));

    const int example = nodeIndex(s, "example");
    s.select(example);
    QVERIFY(!s.isInstanceExpanded(s.tree().instanceByName.at("example")));
    QString t = panel.text();
    QVERIFY2(t.contains("Templated node example"), qPrintable(t));
    QVERIFY(t.contains(QRegularExpression("Template:\\s*latch")));
    QVERIFY(t.contains(QRegularExpression("Arguments:\\s*child: c")));
    QVERIFY(t.contains(QRegularExpression("Members:\\s*2 nodes")));
    QVERIFY(t.contains(QRegularExpression("View children:\\s*c")));
    QVERIFY(t.contains("hidden (drawn as one node)"));
    QVERIFY(t.contains(QRegularExpression("Type:\\s*skipper")));
    QVERIFY(t.contains(QRegularExpression("From:\\s*the file")));
    QVERIFY(t.contains("tick 0: not ticked yet"));

    steps(s, 5);
    t = panel.text();
    // R, R, S, S, S (SPEC §8), oldest first.
    const QRegularExpressionMatch m =
        QRegularExpression("History:\\s*((?:[RSFU]\\s+){5})ticks 1\u20135").match(t);
    QVERIFY2(m.hasMatch(), qPrintable(t));
    QCOMPARE(m.captured(1).simplified(), QStringLiteral("R R S S S"));
    QVERIFY(t.contains(QRegularExpression("State:\\s*SUCCESS")));
    // Coloured as Groot does: amber R, green S.
    QVERIFY(panel.html().contains("#dc8c14"));
    QVERIFY(panel.html().contains("#33c833"));
    QVERIFY(savePng(&panel, "panel_details"));

    // `c` at tick 5: the mask decided, c was not ticked and keeps S; its variable x with its value.
    s.select(nodeIndex(s, "c"));
    t = panel.text();
    QVERIFY(t.contains("not ticked in tick 5: keeps its last state"));
    QVERIFY(t.contains(QRegularExpression("Variables:\\s*x = 0")));
    QVERIFY(t.contains(QRegularExpression("S:\\s*x = 1")));
    QVERIFY(t.contains(QRegularExpression("History:\\s*R\\s+R\\s+S\\s+S\\s+S\\s+ticks 1")));

    // Expanding the templated node is reflected.
    s.select(example);
    s.setInstanceExpanded(s.tree().instanceByName.at("example"), true);
    QVERIFY(panel.text().contains("expanded (its members are drawn)"));
}

void TestGuiPanels::detailsOfMemberAndListArguments() {
    DocumentSession s;
    QVERIFY(s.open(resource("examples/latch.yaml")));
    DetailsPanel panel(&s);
    s.select(nodeIndex(s, "_example_mask"));
    QString t = panel.text();
    QVERIFY2(t.contains(
                 QRegularExpression("From template:\\s*latch \\(a member of the templated node example\\)")),
             qPrintable(t));
    QVERIFY(t.contains(QRegularExpression("S:\\s*__STATE__c = SUCCESS")));
    QVERIFY(!t.contains("Templated node"));

    // Sequence*: a list argument is shown as written.
    DocumentSession q;
    QVERIFY(q.open(resource("examples/sequence_star.yaml")));
    DetailsPanel star(&q);
    showSized(&star, 420, 420);
    q.select(q.tree().find("mission"));
    t = star.text();
    QVERIFY2(t.contains(QRegularExpression("Template:\\s*sequence_star")), qPrintable(t));
    QVERIFY(t.contains("children: [take_off, fly_to_goal, land]"));
    QVERIFY(t.contains(QRegularExpression("View children:\\s*take_off, fly_to_goal, land")));

    // Nested templates (ABTM-1's parser test): a latch written by seq_w_latches.
    DocumentSession n;
    QVERIFY(n.open(resource("../../shared/examples/abtm/test_template_parser.yaml")));
    QVERIFY(n.runnable());
    DetailsPanel nested(&n);
    n.select(n.tree().find("_seq_latches_latch1"));
    t = nested.text();
    QVERIFY2(t.contains(QRegularExpression("Templated node _seq_latches_latch1\\s+Template:\\s*latch")),
             qPrintable(t));
    QVERIFY(t.contains(QRegularExpression("Arguments:\\s*child: on_go_act1")));
    QVERIFY(t.contains(QRegularExpression("From template:\\s*seq_w_latches \\(a member of the templated node "
                                          "seq_latches\\)")));
    n.select(n.tree().find("__seq_latches_latch1_cond"));
    t = nested.text();
    QVERIFY2(t.contains(QRegularExpression("From template:\\s*latch \\(a member of the templated node "
                                           "_seq_latches_latch1\\)")),
             qPrintable(t));
    QVERIFY(t.contains(QRegularExpression("Inside:\\s*seq_latches")));
}

void TestGuiPanels::findWalksThroughMatches() {
    DocumentSession s;
    QVERIFY(s.open(resource("examples/latch.yaml")));
    FindBar bar(&s);
    showSized(&bar, 520, 40);
    QSignalSpy activated(&bar, &FindBar::matchActivated);
    QSignalSpy closed(&bar, &FindBar::closed);
    const int example = nodeIndex(s, "example"), mask = nodeIndex(s, "_example_mask"), c = nodeIndex(s, "c");

    bar.activate();
    QVERIFY(bar.lineEdit()->hasFocus() || !QApplication::focusWidget()); // offscreen may not give focus
    // "x": example and _example_mask by name, c because it reads x; in tree order.
    QTest::keyClicks(bar.lineEdit(), "X");
    QCOMPARE(bar.matchCount(), 3);
    QCOMPARE(bar.matches(), (std::vector<int>{example, mask, c}));
    QCOMPARE(bar.currentMatch(), 0); // typing jumps to the first
    QCOMPARE(activated.count(), 1);
    QCOMPARE(activated.last().at(0).toInt(), example);
    QCOMPARE(s.selectedNode(), example);
    QCOMPARE(bar.statusText(), QStringLiteral("1 of 3"));

    QTest::keyClick(bar.lineEdit(), Qt::Key_Return);
    QCOMPARE(activated.last().at(0).toInt(), mask);
    QTest::keyClick(bar.lineEdit(), Qt::Key_Enter);
    QCOMPARE(activated.last().at(0).toInt(), c);
    QCOMPARE(s.selectedNode(), c);
    QCOMPARE(bar.statusText(), QStringLiteral("3 of 3 \u00b7 uses x"));
    QVERIFY(savePng(&bar, "panel_find"));
    QTest::keyClick(bar.lineEdit(), Qt::Key_Return); // wraps
    QCOMPARE(activated.last().at(0).toInt(), example);
    QTest::keyClick(bar.lineEdit(), Qt::Key_Return, Qt::ShiftModifier); // backwards, wrapping
    QCOMPARE(activated.last().at(0).toInt(), c);
    QCOMPARE(bar.currentMatch(), 2);
    QCOMPARE(activated.count(), 5);

    // By template (the templated node, not its members) and by type.
    bar.lineEdit()->clear();
    QTest::keyClicks(bar.lineEdit(), "t/latch");
    QCOMPARE(bar.matches(), std::vector<int>{example});
    bar.lineEdit()->clear();
    QTest::keyClicks(bar.lineEdit(), "condition");
    QCOMPARE(bar.matches(), (std::vector<int>{mask, c}));
    QVERIFY(bar.statusText().contains("type condition"));
    bar.lineEdit()->clear();
    QTest::keyClicks(bar.lineEdit(), "zzz");
    QCOMPARE(bar.matchCount(), 0);
    QCOMPARE(bar.currentMatch(), -1);
    QCOMPARE(bar.statusText(), QStringLiteral("No matches"));
    const int before = activated.count();
    QTest::keyClick(bar.lineEdit(), Qt::Key_Return);
    QCOMPARE(activated.count(), before);

    QTest::keyClick(bar.lineEdit(), Qt::Key_Escape);
    QVERIFY(!bar.isVisible());
    QCOMPARE(closed.count(), 1);
    bar.activate();
    QVERIFY(bar.isVisible());
    QCOMPARE(bar.lineEdit()->selectedText(), QStringLiteral("zzz")); // typing replaces the last search
}

void TestGuiPanels::findReachesHiddenMembers() {
    DocumentSession s;
    QVERIFY(s.open(resource("../../shared/examples/abtm/flight_test.yaml")));
    FindBar bar(&s);
    QSignalSpy activated(&bar, &FindBar::matchActivated);
    QTest::keyClicks(bar.lineEdit(), "sig_GO");
    QCOMPARE(bar.matches(), std::vector<int>{s.tree().find("on_go_if")});

    // Members of hidden templated nodes are found and emitted as themselves.
    DocumentSession q;
    QVERIFY(q.open(resource("examples/sequence_star.yaml")));
    FindBar star(&q);
    QSignalSpy starActivated(&star, &FindBar::matchActivated);
    QTest::keyClicks(star.lineEdit(), "mask");
    QVERIFY(star.matchCount() >= 3);    // one latch mask per step
    QCOMPARE(starActivated.count(), 4); // each keystroke jumps to the first match
    const int node = starActivated.last().at(0).toInt();
    const TreeNode& member = q.tree().nodes[static_cast<std::size_t>(node)];
    QVERIFY(QString::fromStdString(member.name).contains("mask"));
    QVERIFY(member.instance >= 0);
    QVERIFY(!q.isInstanceExpanded(member.instance)); // the bar leaves the view alone
    QCOMPARE(q.selectedNode(), node);
    // A document reload re-indexes and keeps the search.
    QVERIFY(q.open(resource("examples/latch.yaml")));
    QCOMPARE(star.matches(), std::vector<int>{q.tree().find("_example_mask")});
}

void TestGuiPanels::errorsListBrokenFile() {
    const QString yaml = QStringLiteral("nodes:\n"
                                        "  root: {type: sequence, children: [a, missing]}\n"
                                        "  a:\n"
                                        "    type: condition\n"
                                        "    S: x = (1\n"
                                        "    R: default\n"
                                        "  b: {type: warp}\n");
    DocumentSession s;
    s.loadText(yaml, "broken.yaml");
    ErrorsPanel panel(&s);
    showSized(&panel, 640, 220);
    QSignalSpy located(&panel, &ErrorsPanel::locationActivated);

    const auto& diags = s.diagnostics().all();
    QVERIFY(s.diagnostics().errorCount() >= 2);
    QCOMPARE(panel.rowCount(), static_cast<int>(diags.size()));
    QVERIFY2(panel.headerText().contains("cannot run", Qt::CaseInsensitive), qPrintable(panel.headerText()));
    for (int r = 0; r < panel.rowCount(); ++r) {
        const QTreeWidgetItem* it = panel.list()->topLevelItem(r);
        const int di = it->data(ErrorsPanel::SeverityColumn, ErrorsPanel::DiagnosticIndexRole).toInt();
        QVERIFY(di >= 0 && di < static_cast<int>(diags.size()));
        const Diagnostic& d = diags[static_cast<std::size_t>(di)];
        QCOMPARE(it->text(ErrorsPanel::MessageColumn), QString::fromStdString(d.message));
        QCOMPARE(it->data(ErrorsPanel::LineColumn, Qt::UserRole).toInt(), d.loc.line);
        QCOMPARE(it->data(ErrorsPanel::ColumnColumn, Qt::UserRole).toInt(), d.loc.column);
        QCOMPARE(it->text(ErrorsPanel::SeverityColumn),
                 d.severity == Severity::Error ? QStringLiteral("error") : QStringLiteral("warning"));
        QCOMPARE(it->text(ErrorsPanel::FileColumn), QStringLiteral("broken.yaml"));
        if (r > 0) // in the order they are written
            QVERIFY(panel.list()->topLevelItem(r - 1)->data(ErrorsPanel::LineColumn, Qt::UserRole).toInt() <=
                    d.loc.line);
    }
    // The expression error is on line 5, inside `x = (1`; the unknown child on line 2.
    int exprRow = -1, childRow = -1, exprDiag = -1;
    for (int r = 0; r < panel.rowCount(); ++r) {
        const QTreeWidgetItem* it = panel.list()->topLevelItem(r);
        const int line = it->data(ErrorsPanel::LineColumn, Qt::UserRole).toInt();
        if (line == 5 && exprRow < 0)
            exprRow = r,
            exprDiag = it->data(ErrorsPanel::SeverityColumn, ErrorsPanel::DiagnosticIndexRole).toInt();
        if (line == 2 && it->text(ErrorsPanel::MessageColumn).contains("missing")) childRow = r;
    }
    QVERIFY2(exprRow >= 0, qPrintable(QString::fromStdString(s.diagnostics().formatAll())));
    QVERIFY(childRow >= 0);
    QVERIFY(diags[static_cast<std::size_t>(exprDiag)].loc.column > 4);
    QVERIFY(savePng(&panel, "panel_errors"));

    // Double-click a row: its place, for the text editor.
    QTreeWidgetItem* item = panel.list()->topLevelItem(exprRow);
    const QRect r = panel.list()->visualItemRect(item);
    QTest::mouseClick(panel.list()->viewport(), Qt::LeftButton, {}, r.center());
    QTest::mouseDClick(panel.list()->viewport(), Qt::LeftButton, {}, r.center());
    QCOMPARE(located.count(), 1);
    QCOMPARE(located.last().at(0).toString(), QStringLiteral("broken.yaml"));
    QCOMPARE(located.last().at(1).toInt(), 5);
    QCOMPARE(located.last().at(2).toInt(), diags[static_cast<std::size_t>(exprDiag)].loc.column);

    // A place where a node is written selects that node.
    const int a = s.tree().find("a");
    if (a >= 0) {
        const SourceLoc& loc = s.tree().nodes[static_cast<std::size_t>(a)].loc;
        QCOMPARE(panel.nodeAt("broken.yaml", loc.line, loc.column), a);
    }
    QCOMPARE(panel.nodeAt("broken.yaml", 1, 1), -1);
}

void TestGuiPanels::errorsReadyHeader() {
    DocumentSession s;
    QVERIFY(s.open(resource("examples/latch.yaml")));
    ErrorsPanel panel(&s);
    QVERIFY(panel.headerText().contains("Ready to run"));
    QCOMPARE(panel.rowCount(), static_cast<int>(s.diagnostics().all().size()));
    // Reloading another document refreshes the list.
    s.loadText("nodes:\n  r: {type: sequence, children: []}\n", "empty_children.yaml");
    QVERIFY(panel.rowCount() >= 1);
    QVERIFY(!panel.headerText().contains("Ready to run"));
}

QTEST_MAIN(TestGuiPanels)
#include "test_gui_panels.moc"
