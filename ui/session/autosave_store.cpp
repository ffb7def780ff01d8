#include "autosave_store.h"

#include "atomic_file.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QStandardPaths>

#include <algorithm>

namespace tp::ui {
namespace {

constexpr char kHeader[] = "# treeplate autosave "; // then {"original": ..., "saved": ...} on one line
const QLatin1String kSuffix(".autosave.yaml");

QString absolute(const QString& path) {
    return QDir::cleanPath(QFileInfo(path).absoluteFilePath());
}

// The key of `originalPath` in own_: its absolute path, "" for the untitled document.
QString keyOf(const QString& originalPath) {
    return originalPath.isEmpty() ? QString() : absolute(originalPath);
}

// The n-th name (from 1) a copy of `key` may take: the first unless a copy or another instance has it.
QString candidate(const QString& dir, const QString& key, int n) {
    QString stem = QStringLiteral("untitled");
    if (!key.isEmpty()) {
        QString name = QFileInfo(key).fileName();
        if (name.isEmpty()) name = QStringLiteral("document");
        const QByteArray hash = QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha1).toHex();
        stem = name + QLatin1Char('.') + QLatin1String(hash.left(8));
    }
    if (n > 1) stem += QStringLiteral("-%1").arg(n);
    return dir + QLatin1Char('/') + stem + kSuffix;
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

AutosaveStore::~AutosaveStore() = default;

bool AutosaveStore::lock(const QString& copy, QString* error) {
    auto lock = std::make_unique<QLockFile>(lockPathFor(copy));
    // Held for as long as the document is open, hours maybe: only a dead owner makes a lock stale, not
    // its age (QLockFile's default of 30 s is for short operations).
    lock->setStaleLockTime(0);
    if (!lock->tryLock(0)) {
        if (error && lock->error() != QLockFile::LockFailedError)
            *error = lock->error() == QLockFile::PermissionError
                         ? QStringLiteral("cannot create its lock file (permission denied)")
                         : QStringLiteral("cannot create its lock file");
        return false;
    }
    locks_[copy] = std::move(lock);
    return true;
}

QString AutosaveStore::takeFreeName(const QString& key, QString* error) {
    for (int n = 1; n <= 1000; ++n) {
        const QString copy = candidate(dir_, key, n);
        if (locks_.count(copy)) continue; // a pending copy this store holds
        if (QString reason; !lock(copy, &reason)) {
            if (!reason.isEmpty()) {
                *error = reason;
                return {};
            }
            continue; // another running instance's copy
        }
        if (!QFileInfo::exists(copy)) return copy;
        locks_.erase(copy); // a crashed run's copy, still to be offered: never written over
    }
    *error = QStringLiteral("no free name");
    return {};
}

bool AutosaveStore::isOwn(const QString& copy) const {
    return std::find(own_.cbegin(), own_.cend(), copy) != own_.cend();
}

QString AutosaveStore::copyPathFor(const QString& originalPath) const {
    const QString key = keyOf(originalPath);
    const QString copy = own_.value(key);
    return copy.isEmpty() ? candidate(dir_, key, 1) : copy;
}

QString AutosaveStore::save(const QString& originalPath, const QString& text, QString* error) {
    const QString key = keyOf(originalPath);
    QString copy = own_.value(key);
    auto failed = [&](const QString& reason) {
        if (error)
            *error =
                QStringLiteral("Cannot write the autosave copy %1: %2")
                    .arg(QDir::toNativeSeparators(copy.isEmpty() ? candidate(dir_, key, 1) : copy), reason);
        return QString();
    };
    if (!QDir().mkpath(dir_)) return failed(QStringLiteral("cannot create its folder"));
    const bool fresh = copy.isEmpty();
    if (fresh) {
        QString reason;
        copy = takeFreeName(key, &reason);
        if (copy.isEmpty()) return failed(reason);
    }
    const QJsonObject header{
        {QLatin1String("original"), key},
        {QLatin1String("saved"), QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)}};
    // Compact JSON escapes newlines: the header stays one line whatever the path.
    const QByteArray data =
        QByteArray(kHeader) + QJsonDocument(header).toJson(QJsonDocument::Compact) + '\n' + text.toUtf8();
    if (QString reason; !writeFileAtomically(copy, data, &reason)) {
        if (fresh) locks_.erase(copy);
        return failed(reason);
    }
    own_.insert(key, copy);
    return copy;
}

void AutosaveStore::discard(const QString& originalPath) {
    const QString copy = own_.take(keyOf(originalPath));
    if (copy.isEmpty()) return;
    QFile::remove(copy); // before the lock goes: another instance must not take the name with the file
    locks_.erase(copy);
}

void AutosaveStore::discard(const AutosaveEntry& entry) {
    const QString& copy = entry.copyPath;
    if (!locks_.count(copy) && !lock(copy)) return; // a running instance's: not ours to remove
    own_.removeIf([&](const QHash<QString, QString>::iterator& it) { return it.value() == copy; });
    QFile::remove(copy);
    locks_.erase(copy);
}

QList<AutosaveEntry> AutosaveStore::pending() {
    QList<AutosaveEntry> out;
    const QFileInfoList files = QDir(dir_).entryInfoList({QLatin1Char('*') + kSuffix}, QDir::Files);
    for (const QFileInfo& file : files) {
        const QString path = file.absoluteFilePath();
        if (isOwn(path)) continue;
        // Locked before reading: a copy a running instance holds is neither offered nor deleted.
        if (!locks_.count(path) && !lock(path)) continue;
        Copy c = readCopy(path);
        if (!c.ok) {
            locks_.erase(path);
            continue;
        }
        if (!c.original.isEmpty()) {
            const QFileInfo original(c.original);
            if (original.exists() && original.lastModified() > c.saved) {
                QFile::remove(path);
                locks_.erase(path);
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
