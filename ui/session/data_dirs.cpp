#include "data_dirs.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QStringList>

namespace tp::ui {

namespace {

// The folder of the running program. Read from /proc so that `treeplate --version` can say where the data
// is before a QApplication exists.
QString programDir() {
    const QFileInfo self(QStringLiteral("/proc/self/exe"));
    if (self.exists()) return QFileInfo(self.canonicalFilePath()).absolutePath();
    return QCoreApplication::instance() ? QCoreApplication::applicationDirPath() : QString();
}

bool holdsData(const QString& dir) {
    return !dir.isEmpty() && QFileInfo(dir + QStringLiteral("/examples")).isDir();
}

} // namespace

QString dataDir() {
    QStringList candidates;
    if (const QString bin = programDir(); !bin.isEmpty())
        candidates << QDir::cleanPath(bin + QStringLiteral("/../share/treeplate"));
    candidates << QStringLiteral(TREEPLATE_SOURCE_DATA_DIR);
    candidates << QStandardPaths::locateAll(QStandardPaths::GenericDataLocation, QStringLiteral("treeplate"),
                                            QStandardPaths::LocateDirectory);
    for (const QString& c : candidates)
        if (holdsData(c)) return c;
    return {};
}

QString examplesDir() {
    const QString d = dataDir();
    return d.isEmpty() ? d : d + QStringLiteral("/examples");
}

QString templatesDir() {
    const QString d = dataDir();
    return d.isEmpty() ? d : d + QStringLiteral("/templates");
}

} // namespace tp::ui
