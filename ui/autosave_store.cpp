#include "autosave_store.h"

#include "atomic_file.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QStandardPaths>

#include <algorithm>

namespace tp::ui {
namespace {

constexpr char kHeader[] = "# treeplate autosave "; // then {"original": ..., "saved": ...} on one line
const QLatin1String kSuffix(".autosave.yaml");

QString absolute(const QString& path) {
    return QDir::cleanPath(QFileInfo(path).absoluteFilePath());
}

// The untitled document's key: unique to this process, so that two runs never share a copy (process ids
// alone are reused).
const QString& untitledKey() {
    static const QString key = QStringLiteral("untitled:%1:%2")
                                   .arg(QCoreApplication::applicationPid())
                                   .arg(QRandomGenerator::global()->generate64(), 16, 16, QLatin1Char('0'));
    return key;
}

struct Copy {
    bool ok = false;
    QString original;
    QDateTime saved;
    QString text;
};

// A copy written by save(); anything else (not ours, truncated, unreadable) is not ok.
Copy readCopy(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    const QByteArray all = f.readAll();
    const qsizetype headerSize = sizeof(kHeader) - 1;
    const qsizetype eol = all.indexOf('\n');
    if (!all.startsWith(kHeader) || eol < 0) return {};
    QJsonParseError parseError;
    const QJsonDocument header = QJsonDocument::fromJson(all.mid(headerSize, eol - headerSize), &parseError);
    if (parseError.error != QJsonParseError::NoError || !header.isObject()) return {};
    Copy c;
    c.original = header.object().value(QLatin1String("original")).toString();
    c.saved =
        QDateTime::fromString(header.object().value(QLatin1String("saved")).toString(), Qt::ISODateWithMs);
    if (!c.saved.isValid()) return {};
    c.text = QString::fromUtf8(all.mid(eol + 1));
    c.ok = true;
    return c;
}

} // namespace

QString AutosaveStore::defaultDirectory() {
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QLatin1String("/autosave");
}

AutosaveStore::AutosaveStore(const QString& directory)
    : dir_(QDir::cleanPath(QDir(directory).absolutePath())) {}

QString AutosaveStore::copyPathFor(const QString& originalPath) const {
    const bool untitled = originalPath.isEmpty();
    const QString key = untitled ? untitledKey() : absolute(originalPath);
    QString name = untitled ? QStringLiteral("untitled") : QFileInfo(key).fileName();
    if (name.isEmpty()) name = QStringLiteral("document");
    const QByteArray hash = QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha1).toHex().left(8);
    return dir_ + QLatin1Char('/') + name + QLatin1Char('.') + QLatin1String(hash) + kSuffix;
}

QString AutosaveStore::save(const QString& originalPath, const QString& text, QString* error) {
    const QString copy = copyPathFor(originalPath);
    auto failed = [&](const QString& reason) {
        if (error)
            *error = QStringLiteral("Cannot write the autosave copy %1: %2")
                         .arg(QDir::toNativeSeparators(copy), reason);
        return QString();
    };
    if (!QDir().mkpath(dir_)) return failed(QStringLiteral("cannot create its folder"));
    const QJsonObject header{
        {QLatin1String("original"), originalPath.isEmpty() ? QString() : absolute(originalPath)},
        {QLatin1String("saved"), QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)}};
    // Compact JSON escapes newlines: the header stays one line whatever the path.
    const QByteArray data =
        QByteArray(kHeader) + QJsonDocument(header).toJson(QJsonDocument::Compact) + '\n' + text.toUtf8();
    if (QString reason; !writeFileAtomically(copy, data, &reason)) return failed(reason);
    own_.insert(copy);
    return copy;
}

void AutosaveStore::discard(const QString& originalPath) {
    const QString copy = copyPathFor(originalPath);
    QFile::remove(copy);
    own_.remove(copy);
}

void AutosaveStore::discard(const AutosaveEntry& entry) {
    QFile::remove(entry.copyPath);
    own_.remove(entry.copyPath);
}

QList<AutosaveEntry> AutosaveStore::pending() const {
    QList<AutosaveEntry> out;
    const QFileInfoList files = QDir(dir_).entryInfoList({QLatin1Char('*') + kSuffix}, QDir::Files);
    for (const QFileInfo& file : files) {
        const QString path = file.absoluteFilePath();
        if (own_.contains(path)) continue;
        Copy c = readCopy(path);
        if (!c.ok) continue;
        if (!c.original.isEmpty()) {
            const QFileInfo original(c.original);
            if (original.exists() && original.lastModified() > c.saved) {
                QFile::remove(path);
                continue;
            }
        }
        out.append({c.original, path, c.saved, std::move(c.text)});
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const AutosaveEntry& a, const AutosaveEntry& b) { return a.saved > b.saved; });
    return out;
}

QString AutosaveStore::restoreText(const AutosaveEntry& entry) const {
    const Copy c = readCopy(entry.copyPath);
    return c.ok ? c.text : QString();
}

} // namespace tp::ui
