// treeplate: the desktop editor and debugger. `treeplate [FILE]`.
#include "main_window.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName("Treeplate");
    QApplication::setOrganizationName("Treeplate");
    QApplication::setApplicationVersion("0.1.0");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Editor and step-by-step debugger for behavior trees with memory and node templates.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("file", "A tree file (ABTM-1 or ABTM-2 YAML) to open.");
    parser.process(app);
    tp::ui::MainWindow window;
    window.show();
    if (!parser.positionalArguments().isEmpty()) window.openFile(parser.positionalArguments().first());
    // After a crash: offer the autosaved copies (once the window is up, so the question has a parent).
    QTimer::singleShot(0, &window, [&window] { window.offerRestore(); });
    return app.exec();
}
