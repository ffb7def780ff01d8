#include "atomic_file.h"

#include <QSaveFile>

namespace tp::ui {

bool writeFileAtomically(const QString& path, const std::function<bool(QIODevice&)>& write, QString* reason) {
    QSaveFile file(path);
    if (file.open(QIODevice::WriteOnly) && write(file) && file.commit()) return true;
    if (reason) *reason = file.errorString();
    file.cancelWriting();
    return false;
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* reason) {
    return writeFileAtomically(
        path, [&](QIODevice& f) { return f.write(bytes) == bytes.size(); }, reason);
}

} // namespace tp::ui
