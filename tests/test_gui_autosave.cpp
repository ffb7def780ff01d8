// Autosave with more than one Treeplate running. Another instance is this program started again with
// `--instance`: it writes an autosave copy through AutosaveStore and holds it until its stdin closes; killed,
// it is a crash (its lock stays on disk, stale). Windows start as the app starts one (shown, then
// offerRestore) and the restore question is the real message box, answered with Enter or a click on No.
#include "autosave_store.h"
#include "document_session.h"
#include "main_window.h"
#include "yaml_editor.h"

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <cstdio>
#include <memory>
#include <vector>

using namespace tp::ui;

namespace {

const QString kTree = QStringLiteral("nodes:\n"
                                     "  root: {type: sequence, children: [go]}\n"
                                     "  go: {type: action, assign: {y: 1}}\n");

// `--instance DIR ORIGINAL TEXT` (ORIGINAL "" for an untitled document): prints the copy's path (or the
// error) and keeps running, holding the copy's lock, until its stdin closes.
int runInstance(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    AutosaveStore store(QString::fromUtf8(argv[2]));
    QString error;
    const QString copy = store.save(QString::fromUtf8(argv[3]), QString::fromUtf8(argv[4]), &error);
    std::printf("%s\n", (copy.isEmpty() ? QStringLiteral("error: ") + error : copy).toUtf8().constData());
    std::fflush(stdout);
    while (std::getchar() != EOF) {
    }
    return 0;
}

QString readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

bool writeFile(const QString& path, const QString& text) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(text.toUtf8()) >= 0;
}

} // namespace

class TestGuiAutosave : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void init();
    void cleanup();

    void onlyCopiesNoRunningInstanceHoldsAreOffered();
    void untitledDocumentsOfFourInstancesKeepFourCopies();

  private:
    // Another Treeplate whose unsaved work `text` is autosaved as `original`; returns the copy's path.
    QString startInstance(const QString& original, const QString& text);
    void crash(const QString& copy); // kills the instance holding `copy`
    // A window as the app starts one; each restore question it asks goes into `asked` and is answered
    // with the next of `answers` (Yes: Enter, the default button; No: a click on No).
    std::unique_ptr<MainWindow> startWindow(QStringList* asked, QList<QMessageBox::StandardButton> answers);
    QStringList copies() const; // the autosave copies on disk, by name
    void edit(MainWindow* w, const QString& typed);

    QString store_;
    QTemporaryDir work_;
    std::vector<std::pair<QString, std::unique_ptr<QProcess>>> instances_; // copy -> its instance
};

void TestGuiAutosave::initTestCase() {
    QStandardPaths::setTestModeEnabled(true); // the autosave folder goes under ~/.qttest
    QApplication::setApplicationName("treeplate-test-autosave");
    store_ = AutosaveStore::defaultDirectory();
}

void TestGuiAutosave::init() {
    QDir(store_).removeRecursively();
}

void TestGuiAutosave::cleanup() {
    for (auto& [copy, p] : instances_) {
        p->closeWriteChannel();
        if (!p->waitForFinished(5000)) p->kill();
        p->waitForFinished();
    }
    instances_.clear();
}

QString TestGuiAutosave::startInstance(const QString& original, const QString& text) {
    auto p = std::make_unique<QProcess>();
    p->setProcessChannelMode(QProcess::ForwardedErrorChannel);
    p->start(QCoreApplication::applicationFilePath(), {QStringLiteral("--instance"), store_, original, text});
    while (!p->canReadLine() && p->waitForReadyRead(10000)) {
    }
    const QString copy = QString::fromUtf8(p->readLine()).trimmed();
    instances_.emplace_back(copy, std::move(p));
    return copy;
}

void TestGuiAutosave::crash(const QString& copy) {
    for (auto& [held, p] : instances_)
        if (held == copy) {
            p->kill(); // SIGKILL: nothing is cleaned up
            QVERIFY(p->waitForFinished());
            return;
        }
    QFAIL("no such instance");
}

std::unique_ptr<MainWindow> TestGuiAutosave::startWindow(QStringList* asked,
                                                         QList<QMessageBox::StandardButton> answers) {
    auto w = std::make_unique<MainWindow>();
    w->setSaveQuestion([](const QString&) { return QMessageBox::Discard; });
    w->show();
    if (!QTest::qWaitForWindowExposed(w.get())) qWarning("window not exposed");
    QTimer user; // the restore question is modal: answer it from inside its event loop
    connect(&user, &QTimer::timeout, this, [&] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box || !box->isVisible()) return;
        asked->append(box->windowTitle() + QStringLiteral(": ") + box->text());
        if (!answers.isEmpty() && answers.takeFirst() == QMessageBox::Yes)
            QTest::keyClick(box, Qt::Key_Return);
        else
            QTest::mouseClick(box->button(QMessageBox::No), Qt::LeftButton);
    });
    user.start(10);
    w->offerRestore();
    return w;
}

QStringList TestGuiAutosave::copies() const {
    return QDir(store_).entryList({QStringLiteral("*.autosave.yaml")}, QDir::Files, QDir::Name);
}

void TestGuiAutosave::edit(MainWindow* w, const QString& typed) {
    YamlEditor* ed = w->textEditor();
    ed->setFocus();
    ed->moveCursor(QTextCursor::End);
    QTest::keyClicks(ed, typed);
    w->autosaveNow(); // what the minute's timer does
}

void TestGuiAutosave::onlyCopiesNoRunningInstanceHoldsAreOffered() {
    const QString a = QFileInfo(work_.filePath("a.yaml")).absoluteFilePath();
    const QString b = QFileInfo(work_.filePath("b.yaml")).absoluteFilePath();
    QVERIFY(writeFile(a, kTree) && writeFile(b, kTree));
    const QString aWork = kTree + "# a: unsaved in a running Treeplate\n";
    const QString bWork = kTree + "# b: unsaved when its Treeplate crashed\n";
    const QString aCopy = startInstance(a, aWork), bCopy = startInstance(b, bWork);
    QVERIFY2(aCopy.endsWith(".autosave.yaml") && bCopy.endsWith(".autosave.yaml"), qPrintable(aCopy + bCopy));
    crash(bCopy);
    QVERIFY(QFile::exists(AutosaveStore::lockPathFor(bCopy))); // left behind by the crash
    const QString aOnDisk = readAll(aCopy);

    // Only the crashed instance's work is offered; Enter restores it.
    QStringList asked;
    auto w1 = startWindow(&asked, {QMessageBox::Yes});
    QCOMPARE(asked.size(), 1);
    QVERIFY2(asked[0].startsWith("Restore unsaved work: ") && asked[0].contains(b), qPrintable(asked[0]));
    QCOMPARE(w1->session()->path(), b);
    QCOMPARE(w1->session()->text(), bWork);
    QVERIFY(w1->isWindowModified());
    QCOMPARE(readAll(aCopy), aOnDisk); // the running instance's copy is left alone
    QVERIFY(QFile::exists(AutosaveStore::lockPathFor(aCopy)));
    QVERIFY(QFile::exists(bCopy)); // now w1's copy of its restored work

    // A window started while both are running (w1 holds its restored copy) is asked nothing.
    asked.clear();
    auto w2 = startWindow(&asked, {});
    QCOMPARE(asked, QStringList());
    QVERIFY(!w2->session()->hasDocument());
    w2.reset();

    // The other instance crashes too: its work is offered now; declined, it goes, as before.
    crash(aCopy);
    auto w3 = startWindow(&asked, {QMessageBox::No});
    QCOMPARE(asked.size(), 1);
    QVERIFY2(asked[0].contains(a), qPrintable(asked[0]));
    QVERIFY(!w3->session()->hasDocument());
    QVERIFY(!QFile::exists(aCopy));
    QVERIFY(!QFile::exists(AutosaveStore::lockPathFor(aCopy)));
    QCOMPARE(copies(), QStringList{QFileInfo(bCopy).fileName()});
    QCOMPARE(readAll(a), kTree); // originals are never written
    QCOMPARE(readAll(b), kTree);
}

void TestGuiAutosave::untitledDocumentsOfFourInstancesKeepFourCopies() {
    // Two windows of this process and two other processes, each with an untitled document.
    QStringList asked;
    auto w1 = startWindow(&asked, {});
    auto w2 = startWindow(&asked, {});
    QCOMPARE(asked, QStringList());
    for (MainWindow* w : {w1.get(), w2.get()}) {
        w->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(w));
        QTest::keyClick(w, Qt::Key_N, Qt::ControlModifier); // File > New
        QVERIFY(w->session()->isUntitled());
        edit(w, w == w1.get() ? "# first window" : "# second window");
    }
    const QString third = startInstance(QString(), kTree + "# third instance\n");
    const QString fourth = startInstance(QString(), kTree + "# fourth instance\n");
    QCOMPARE(copies().size(), 4);
    QStringList found;
    for (const QString& name : copies()) {
        const QString text = readAll(QDir(store_).filePath(name));
        QVERIFY2(name.startsWith("untitled"), qPrintable(name));
        for (const char* mark : {"first window", "second window", "third instance", "fourth instance"})
            if (text.contains(mark)) found << mark;
    }
    found.sort();
    QCOMPARE(found, QStringList({"first window", "fourth instance", "second window", "third instance"}));
    // Autosaving again replaces a window's own copy.
    edit(w1.get(), " again");
    QCOMPARE(copies().size(), 4);

    // The third crashes: a window started now is offered its work only, and restores it.
    crash(third);
    auto w3 = startWindow(&asked, {QMessageBox::Yes});
    QCOMPARE(asked.size(), 1);
    QVERIFY2(asked[0].contains("an untitled tree"), qPrintable(asked[0]));
    QVERIFY(w3->session()->isUntitled());
    QCOMPARE(w3->session()->text(), kTree + "# third instance\n");
    QCOMPARE(copies().size(), 4); // the restored copy became w3's

    // The first two windows go without closing (a crash, but within this process): the next start is
    // offered both; declined, they go. The copies of the running w3 and fourth instance stay.
    w1.reset();
    w2.reset();
    asked.clear();
    auto w4 = startWindow(&asked, {QMessageBox::No, QMessageBox::No});
    QCOMPARE(asked.size(), 2);
    QCOMPARE(copies().size(), 2);
    QVERIFY(copies().contains(QFileInfo(fourth).fileName()));
}

int main(int argc, char** argv) {
    if (argc == 5 && qstrcmp(argv[1], "--instance") == 0) return runInstance(argc, argv);
    QApplication app(argc, argv);
    TestGuiAutosave test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_gui_autosave.moc"
