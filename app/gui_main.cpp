// treeplate: the desktop editor and debugger. `treeplate [FILE]`.
#include "about_dialog.h"
#include "app_icon.h"
#include "main_window.h"

#include "version_info.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
    // --version before QApplication, so that it works without a display (over ssh, in a package check).
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--version") == 0 || std::strcmp(argv[i], "-v") == 0) {
            std::fputs(tp::ui::versionReport().toLocal8Bit().constData(), stdout);
            return 0;
        }
    QApplication app(argc, argv);
    QApplication::setApplicationName("Treeplate");
    QApplication::setOrganizationName("Treeplate");
    QApplication::setApplicationVersion(QString::fromLatin1(tp::treeplateVersion()));
    QApplication::setWindowIcon(tp::ui::appIcon());
    // The desktop entry's id: the task bar groups the window under the entry and shows its icon.
    QGuiApplication::setDesktopFileName(tp::ui::kDesktopId);
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Editor and step-by-step debugger for behavior trees with memory and node templates.");
    parser.addHelpOption();
    parser.addOption(
        {{"v", "version"}, "Print the version, the libraries' versions and where the examples are."});
    parser.addPositionalArgument("file", "A tree file (ABTM-1 or ABTM-2 YAML) to open.");
    parser.process(app);
    tp::ui::MainWindow window;
    window.show();
    if (!parser.positionalArguments().isEmpty()) window.openFile(parser.positionalArguments().first());
    // After a crash: offer the autosaved copies (once the window is up, so the question has a parent).
    QTimer::singleShot(0, &window, [&window] { window.offerRestore(); });
    return app.exec();
}
