// Big and hostile files in the app: a big file opens off the UI thread with a progress dialog whose Cancel
// leaves the open document as it was; the window keeps handling events meanwhile; a file that hits a
// budget (an alias bomb) opens as far as it can with the error listed.
#include "background_open.h"
#include "document_session.h"
#include "errors_panel.h"
#include "gui_test_util.h"
#include "main_window.h"

#include <QFile>
#include <QLabel>
#include <QProgressDialog>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>

using namespace tp::ui;
using namespace tp::testutil;

namespace {

// A flat sequence of `count` conditions: about 55 bytes a node.
QString writeFlatTree(const QTemporaryDir& dir, int count) {
    QByteArray text = "vars: {x: 0}\nnodes:\n  root: {type: sequence, children: [";
    for (int i = 0; i < count; ++i) text += (i ? ", c" : "c") + QByteArray::number(i);
    text += "]}\n";
    for (int i = 0; i < count; ++i) text += "  c" + QByteArray::number(i) + ": {type: condition, S: x = 0}\n";
    const QString path = dir.filePath(QStringLiteral("flat%1.yaml").arg(count));
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size()) return {};
    return path;
}

QProgressDialog* visibleProgress(QWidget* w) {
    for (QProgressDialog* d : w->findChildren<QProgressDialog*>())
        if (d->isVisible()) return d;
    return nullptr;
}

} // namespace

class TestGuiBigFiles : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void cancelLeavesTheOpenDocument();
    void bigFileOpensWhileTheWindowKeepsWorking();
    void aliasBombOpensWithItsError();

  private:
    MainWindow* w_ = nullptr;
    QTemporaryDir dir_;
};

void TestGuiBigFiles::init() {
    w_ = new MainWindow;
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(w_->openFile(example("latch.yaml")));
}

void TestGuiBigFiles::cleanup() {
    delete w_;
    w_ = nullptr;
}

void TestGuiBigFiles::cancelLeavesTheOpenDocument() {
    const QString big = writeFlatTree(dir_, 300'000); // ~16 MB: several seconds to build
    QVERIFY(!big.isEmpty());
    QVERIFY(QFileInfo(big).size() >= backgroundOpenBytes());
    const int latchNodes = static_cast<int>(w_->session()->tree().nodes.size());
    // While the file is being read, the user sees the dialog and presses its Cancel button.
    bool sawDialog = false;
    QString label;
    QTimer watcher;
    QObject::connect(&watcher, &QTimer::timeout, [&] {
        QProgressDialog* d = visibleProgress(w_);
        if (!d || sawDialog) return;
        sawDialog = true;
        label = d->labelText();
        savePng(d, "dialog-opening-big-file"); // a window of its own: not in the main window's grab
        QPushButton* cancel = d->findChild<QPushButton*>();
        QVERIFY(cancel);
        QTest::mouseClick(cancel, Qt::LeftButton);
    });
    watcher.start(20);
    QVERIFY(!w_->openFile(big));
    watcher.stop();
    QVERIFY(sawDialog);
    QVERIFY2(label.contains(QStringLiteral("flat300000.yaml")), qPrintable(label));
    // Nothing changed: the Latch is still the document, with its nodes; the status bar says so.
    QVERIFY(w_->session()->path().endsWith(QStringLiteral("latch.yaml")));
    QCOMPARE(static_cast<int>(w_->session()->tree().nodes.size()), latchNodes);
    QVERIFY2(w_->statusBar()->currentMessage().contains(QStringLiteral("cancelled")),
             qPrintable(w_->statusBar()->currentMessage()));
    QVERIFY(!visibleProgress(w_));
}

void TestGuiBigFiles::bigFileOpensWhileTheWindowKeepsWorking() {
    const QString big = writeFlatTree(dir_, 60'000); // ~3.3 MB
    QVERIFY(QFileInfo(big).size() >= backgroundOpenBytes());
    // The event loop runs while the file is read: a timer of the window's thread keeps firing.
    int ticks = 0;
    QTimer heartbeat;
    QObject::connect(&heartbeat, &QTimer::timeout, [&] { ++ticks; });
    heartbeat.start(10);
    QVERIFY(w_->openFile(big));
    heartbeat.stop();
    QVERIFY2(ticks > 3, qPrintable(QString::number(ticks)));
    QCOMPARE(w_->session()->path(), big);
    QCOMPARE(w_->session()->tree().nodes.size(), std::size_t(60'001));
    QVERIFY(w_->session()->runnable());
    QVERIFY(!w_->session()->isModified());
}

void TestGuiBigFiles::aliasBombOpensWithItsError() {
    QByteArray text = "vars: {x: 0}\nnodes:\n  a: {type: action, assign: {x: 1}}\nlol0: &l0 [a]\n";
    for (int i = 1; i <= 9; ++i) {
        text += "lol" + QByteArray::number(i) + ": &l" + QByteArray::number(i) + " [";
        for (int k = 0; k < 10; ++k) text += (k ? ", *l" : "*l") + QByteArray::number(i - 1);
        text += "]\n";
    }
    const QString path = dir_.filePath(QStringLiteral("bomb.yaml"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
    f.close();
    QVERIFY(w_->openFile(path));
    ErrorsPanel* errors = w_->errorsPanel();
    QVERIFY(errors->headerText().contains(QStringLiteral("annot run")));
    bool listed = false;
    for (int i = 0; i < errors->list()->topLevelItemCount(); ++i) {
        const QTreeWidgetItem* row = errors->list()->topLevelItem(i);
        if (row->text(ErrorsPanel::MessageColumn).contains(QStringLiteral("aliases in this file copy in"))) {
            listed = true;
            QCOMPARE(row->text(ErrorsPanel::LineColumn), QStringLiteral("10"));
        }
    }
    QVERIFY(listed);
    // The tree is there as far as it could be read: node `a`.
    QVERIFY(w_->session()->tree().find("a") >= 0);
}

QTEST_MAIN(TestGuiBigFiles)
#include "test_gui_big_files.moc"
