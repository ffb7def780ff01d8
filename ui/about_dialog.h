// Help ▸ About Treeplate, and the same facts as `treeplate --version` prints them.
#pragma once

#include <QDialog>
#include <QString>

namespace tp::ui {

// "Qt 6.4.2, yaml-cpp 0.7.0, Graphviz 2.43.0, Duktape 2.7.0": the libraries this program runs on.
QString libraryVersions();

// What `treeplate --version` prints: the program and its version, the libraries, where the examples and
// templates were found. Needs no QApplication.
QString versionReport();

// The version, what Treeplate is, its libraries and where its data is, with a button for About Qt.
class AboutDialog : public QDialog {
    Q_OBJECT
  public:
    explicit AboutDialog(QWidget* parent = nullptr);
};

} // namespace tp::ui
