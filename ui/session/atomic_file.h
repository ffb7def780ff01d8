// Writing a file whole or not at all (QSaveFile: a temporary file renamed over the old one on commit), so
// that a refused or interrupted write never damages what is on disk. Every file Treeplate writes goes here.
#pragma once

#include <QByteArray>
#include <QString>

#include <functional>

class QIODevice;

namespace tp::ui {

// `write` fills the file; false (or a failed commit) leaves the old file as it was, with the reason in
// `reason` (QSaveFile's message; may be null).
bool writeFileAtomically(const QString& path, const std::function<bool(QIODevice&)>& write, QString* reason);
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* reason);

} // namespace tp::ui
