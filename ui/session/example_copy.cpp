#include "example_copy.h"

#include "build.h"
#include "example_files.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace tp::ui {

bool isBundledExample(const QString& path) {
    const QString dir = exampleDir();
    // By its folder, so that a file not written yet is asked about too.
    return !dir.isEmpty() && !path.isEmpty() &&
           QFileInfo(QFileInfo(path).absolutePath()).canonicalFilePath() == dir;
}

namespace {

// `from` copied to `to`, unless something is there already or the copy itself goes there.
void copyOne(const QString& from, const QString& to, const QString& shown, CopiedCompanions& out) {
    if (to == out.copyTarget) {
        if (out.error.isEmpty())
            out.error = QObject::tr("%1 was not copied: the copy has its name").arg(shown);
        return;
    }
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
    // Canonical, as the build's paths of imports and scripts are (an example opened through a symlink).
    const QString fromPath = QFileInfo(examplePath).canonicalPath();
    const QString toCanonical = QFileInfo(QFileInfo(copyPath).absolutePath()).canonicalFilePath();
    const QDir from(fromPath.isEmpty() ? QFileInfo(examplePath).absolutePath() : fromPath);
    const QDir to(toCanonical.isEmpty() ? QFileInfo(copyPath).absolutePath() : toCanonical);
    if (from == to) return out; // saved in its own folder: everything is there
    out.copyTarget = to.filePath(QFileInfo(copyPath).fileName());
    QStringList files;
    if (build) {
        for (const std::string& f : build->library.importedFiles) files << QString::fromStdString(f);
        for (const ScriptRef& s : build->library.scripts)
            if (!s.path.empty()) files << QString::fromStdString(s.path);
    }
    files.removeDuplicates();
    for (const QString& f : files) {
        const QString rel = from.relativeFilePath(QFileInfo(f).absoluteFilePath());
        // Only what lies in the example's folder: a file found in a folder above it (where a relative import
        // also looks) is not copied, nor found from the copy; no bundled example imports one.
        if (rel.startsWith(QLatin1String("..")) || QDir::isAbsolutePath(rel)) continue;
        copyOne(f, to.filePath(rel), rel, out);
    }
    // The input samples keep their name: the example's comments give it.
    const QString samples = QFileInfo(examplePath).completeBaseName() + "_input.yaml";
    if (QFileInfo::exists(from.filePath(samples)))
        copyOne(from.filePath(samples), to.filePath(samples), samples, out);
    return out;
}

} // namespace tp::ui
