// The bundled examples that File > Open Example lists: where they are and what each is called.
#pragma once

#include <QList>
#include <QString>

namespace tp::ui {

struct ExampleFile {
    QString path;  // absolute
    QString title; // the file's first comment line, for the menu
};

// The folder of the bundled examples, data_dirs.h's examplesDir() (installed beside the program, else the
// source tree's resources/examples), as a canonical path. Empty when there is none.
QString exampleDir();

// The examples in `dir` (default: exampleDir()), in the order that teaches: the paper's Latch and
// Sequence* first, then the others by file name. A file is listed when it is a .yaml whose name does not
// end in `_input.yaml` (input samples, loaded beside their tree with File > Open Input Samples).
QList<ExampleFile> exampleFiles(const QString& dir = exampleDir());

// The text of `path`'s first line without its leading `#` when that line is a comment; else its file
// name without the extension.
QString exampleTitle(const QString& path);

} // namespace tp::ui
