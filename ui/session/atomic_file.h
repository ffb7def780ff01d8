// Writing a file whole or not at all (QSaveFile: a temporary file renamed over the old one on commit), so
// that a refused or interrupted write never damages what is on disk. Every file Treeplate writes goes here.
#pragma once

#include <QByteArray>
#include <QString>

#include <functional>
#include <iosfwd>

class QIODevice;

namespace tp::ui {

// `write` fills the file; false (or a failed commit) leaves the old file as it was, with the reason in
// `reason` (QSaveFile's message; may be null).
bool writeFileAtomically(const QString& path, const std::function<bool(QIODevice&)>& write, QString* reason);
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* reason);
// The same for a writer of a std::ostream (core's streaming writers): what it writes goes to the file in
// 64 KiB pieces, so a large file is never held whole in memory.
bool writeStreamAtomically(const QString& path, const std::function<void(std::ostream&)>& write,
                           QString* reason);

} // namespace tp::ui
