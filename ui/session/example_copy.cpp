#include "example_copy.h"

#include "build.h"
#include "example_files.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace tp::ui {

bool isBundledExample(const QString& path) {
    const QString dir = exampleDir();
    return !dir.isEmpty() && !path.isEmpty() && QFileInfo(path).canonicalPath() == dir;
}

namespace {

// `from` copied to `to` unless something is there already.
void copyOne(const QString& from, const QString& to, const QString& shown, CopiedCompanions& out) {
    if (QFileInfo::exists(to)) {
        out.kept << shown;
        return;
    }
    if (!QDir().mkpath(QFileInfo(to).path()) || !QFile::copy(from, to)) {
        if (out.error.isEmpty())
            out.error = QObject::tr("could not write %1").arg(QDir::toNativeSeparators(to));
        return;
    }
    // The installed examples are read-only: the copy is the user's to edit.
    QFile(to).setPermissions(QFile(to).permissions() | QFileDevice::WriteOwner);
    out.copied << shown;
}

} // namespace

CopiedCompanions copyExampleCompanions(const QString& examplePath, const Build* build,
                                       const QString& copyPath) {
    CopiedCompanions out;
    const QDir from(QFileInfo(examplePath).absolutePath()), to(QFileInfo(copyPath).absolutePath());
    if (from == to) return out; // saved in its own folder: everything is there
    QStringList files;
    if (build) {
        for (const std::string& f : build->library.importedFiles) files << QString::fromStdString(f);
        for (const ScriptRef& s : build->library.scripts)
            if (!s.path.empty()) files << QString::fromStdString(s.path);
    }
    files.removeDuplicates();
    for (const QString& f : files) {
        const QString rel = from.relativeFilePath(QFileInfo(f).absoluteFilePath());
        // Only what lies in the example's folder: a built-in or system file is found from anywhere.
        if (rel.startsWith(QLatin1String("..")) || QDir::isAbsolutePath(rel)) continue;
        copyOne(f, to.filePath(rel), rel, out);
    }
    const QString samples = from.filePath(QFileInfo(examplePath).completeBaseName() + "_input.yaml");
    if (QFileInfo::exists(samples)) {
        const QString name = QFileInfo(copyPath).completeBaseName() + "_input.yaml";
        copyOne(samples, to.filePath(name), name, out);
    }
    return out;
}

} // namespace tp::ui
