// Opening a big file off the UI thread: it is read, expanded and compiled by a worker while a progress
// dialog shows how far the reader is, with Cancel. The window keeps painting, and Cancel leaves the open
// document as it was. Small files open directly: a dialog that flashes for 0.1 s helps nobody.
#pragma once

#include "build.h"
#include "diagnostics.h"

#include <QString>

#include <memory>
#include <optional>

class QWidget;

struct OpenedFile {
    QString text;
    std::unique_ptr<tp::Build> build; // nullptr: the file could not be read (readErrors says why)
    tp::Diagnostics readErrors;
};

// Files at least this large open in the background (tests lower it).
qint64 backgroundOpenBytes();
void setBackgroundOpenBytes(qint64 bytes);

// Reads and builds `path` off the UI thread with a modal progress dialog over `parent`; nothing when the
// user cancelled.
std::optional<OpenedFile> openInBackground(QWidget* parent, const QString& path);
