// Help ▸ About Treeplate as a user opens it (Alt+H, A): it shows the project's version, Qt's and the other
// libraries' versions and where the examples are; its About Qt button and Help ▸ About Qt show Qt's box;
// the window has Treeplate's icon in every size; run from the build, the data is the source tree's.
#include "about_dialog.h"
#include "app_icon.h"
#include "data_dirs.h"
#include "gui_test_util.h"
#include "main_window.h"
#include "version_info.h"

#include <QAbstractButton>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QTimer>
#include <QtTest>

using namespace tp;
using namespace tp::ui;
using tp::testutil::example;
using tp::testutil::popupOtherThan;

namespace {

// Calls `check` on the modal box `trigger` opens, then closes the box (`trigger` returns only then). The box
// is closed even when a check fails, so a failure never leaves the test waiting on it.
void onModalBox(const std::function<void()>& trigger, const std::function<void(QMessageBox*)>& check) {
    bool seen = false, done = false;
    QTimer::singleShot(0, [&] {
        QMessageBox* box = nullptr;
        for (int i = 0; i < 100 && !box; ++i) {
            box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (!box) QTest::qWait(20);
        }
        struct Close {
            QMessageBox* box;
            bool& done;
            ~Close() {
                if (box) box->close();
                done = true;
            }
        } close{box, done};
        seen = box != nullptr;
        if (box) check(box);
    });
    trigger();
    QTRY_VERIFY(done);
    QVERIFY2(seen, "no message box opened");
}

} // namespace

class TestGuiAbout : public QObject {
    Q_OBJECT
  private slots:
    void init();
    void cleanup();
    void aboutByKeysShowsTheVersions();
    void aboutQtFromTheDialogAndTheMenu();
    void theWindowHasTheIcon();
    void theBuildFindsTheSourceTreesData();
    void versionReportIsTheProjectVersion();

  private:
    MainWindow* w_ = nullptr;
};

void TestGuiAbout::init() {
    w_ = new MainWindow;
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_));
    QVERIFY(w_->openFile(example("latch.yaml")));
}

void TestGuiAbout::cleanup() {
    delete w_;
    w_ = nullptr;
}

void TestGuiAbout::aboutByKeysShowsTheVersions() {
    QTest::keyClick(w_, Qt::Key_H, Qt::AltModifier);
    QMenu* help = popupOtherThan(nullptr);
    QVERIFY(help);
    QTest::keyClick(help, Qt::Key_A);
    AboutDialog* d = nullptr;
    QTRY_VERIFY((d = w_->findChild<AboutDialog*>()) && d->isVisible());
    QCOMPARE(d->windowTitle(), QStringLiteral("About Treeplate"));
    auto* label = d->findChild<QLabel*>("aboutText");
    QVERIFY(label);
    const QString text = label->text();
    QVERIFY2(text.contains(QStringLiteral("Treeplate ") + TREEPLATE_PROJECT_VERSION), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Qt 6.")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Qt ") + qVersion()), qPrintable(text));
    for (const char* lib : {"yaml-cpp 0.", "Graphviz ", "Duktape 2."})
        QVERIFY2(text.contains(QLatin1String(lib)), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral(TREEPLATE_RESOURCES)), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("behavior trees")), qPrintable(text));
    QVERIFY(tp::testutil::savePng(d, QStringLiteral("about_dialog")));
    // Escape closes it, as any dialog.
    QTest::keyClick(d, Qt::Key_Escape);
    QTRY_VERIFY(!d->isVisible());
}

void TestGuiAbout::aboutQtFromTheDialogAndTheMenu() {
    w_->findChild<QAction*>("about")->trigger();
    AboutDialog* d = nullptr;
    QTRY_VERIFY((d = w_->findChild<AboutDialog*>()) && d->isVisible());
    auto* button = d->findChild<QPushButton*>("aboutQtButton");
    QVERIFY(button);
    onModalBox([&] { QTest::mouseClick(button, Qt::LeftButton); },
               [](QMessageBox* box) {
                   QCOMPARE(box->windowTitle(), QStringLiteral("About Qt"));
                   QVERIFY(box->text().contains(QLatin1String(qVersion())));
               });
    QTest::keyClick(d, Qt::Key_Escape);
    QTRY_VERIFY(!d->isVisible());
    // Help ▸ About Qt, through the menu: Alt+H, Q (the window active again, as after a click on it).
    w_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(w_));
    QTest::keyClick(w_, Qt::Key_H, Qt::AltModifier);
    QMenu* help = popupOtherThan(nullptr);
    QVERIFY(help);
    onModalBox([&] { QTest::keyClick(help, Qt::Key_Q); },
               [](QMessageBox* box) { QCOMPARE(box->windowTitle(), QStringLiteral("About Qt")); });
}

void TestGuiAbout::theWindowHasTheIcon() {
    const QIcon icon = w_->windowIcon();
    QVERIFY(!icon.isNull());
    const QList<QSize> sizes = icon.availableSizes();
    for (int s : {16, 32, 48, 256}) QVERIFY2(sizes.contains(QSize(s, s)), qPrintable(QString::number(s)));
    // The icon is ours: the tile's dark slate in the middle of the top edge's row, the SUCCESS green child
    // at the bottom left (resources/icons/treeplate.svg).
    const QImage img = icon.pixmap(QSize(256, 256)).toImage();
    QCOMPARE(img.size(), QSize(256, 256));
    QCOMPARE(img.pixelColor(128, 20), QColor(0x2f, 0x35, 0x42));
    QCOMPARE(img.pixelColor(58, 190), QColor(0x33, 0xc8, 0x33));
    QCOMPARE(appIcon().cacheKey(), appIcon().cacheKey()); // made once
}

void TestGuiAbout::theBuildFindsTheSourceTreesData() {
    // The test runs from the build tree: nothing is installed beside it, so the source tree's resources/.
    QCOMPARE(QFileInfo(dataDir()).canonicalFilePath(), QFileInfo(TREEPLATE_RESOURCES).canonicalFilePath());
    QVERIFY(QFileInfo::exists(examplesDir() + "/latch.yaml"));
    QVERIFY(QFileInfo::exists(templatesDir() + "/latch.yaml"));
}

void TestGuiAbout::versionReportIsTheProjectVersion() {
    QCOMPARE(QString::fromLatin1(treeplateVersion()), QStringLiteral(TREEPLATE_PROJECT_VERSION));
    const QStringList lines = versionReport().split(QLatin1Char('\n'));
    QVERIFY(lines.size() >= 3);
    QCOMPARE(lines[0], QStringLiteral("treeplate ") + TREEPLATE_PROJECT_VERSION);
    QVERIFY2(lines[1].startsWith(QStringLiteral("Qt ") + qVersion() + ", yaml-cpp "), qPrintable(lines[1]));
    QCOMPARE(lines[2], QStringLiteral("Examples and templates: ") + dataDir());
}

QTEST_MAIN(TestGuiAbout)
#include "test_gui_about.moc"
