// Autosave copies of unsaved work, so that a crash loses at most the last few seconds of editing. The
// copies live in the store's own directory and nothing here ever writes to an original file. A copy is
// `<fileName>.<hash>.autosave.yaml` (the hash of the original's absolute path tells same-named files of
// different folders apart) or `untitled.autosave.yaml`, with `-2`, `-3`, ... before `.autosave.yaml` when
// that name is taken; its first line is a YAML comment recording the original path and the time, the
// rest is the text as it was. The editor saves a copy while a document is modified, discards it after a
// successful save or a clean close, and at start-up offers what an earlier run left (pending).
//
// Several Treeplates may run at once on one folder, so every copy has a lock (QLockFile `<copy>.lock`)
// held by the store that uses it: a store writes only copies it holds, takes a name only when no copy has
// it and no one holds it, and lists as pending only copies whose lock it can take. The lock of a crashed
// run is stale (its process is gone) and can be taken: its copy is pending as before.
#pragma once

#include <QDateTime>
#include <QHash>
#include <QList>
#include <QString>

#include <map>
#include <memory>

class QLockFile;

namespace tp::ui {

struct AutosaveEntry {
    QString originalPath; // absolute; empty for an untitled document
    QString copyPath;
    QDateTime saved; // when the copy was written
    QString text;    // the document as it was then
};

class AutosaveStore {
  public:
    static QString defaultDirectory(); // <AppDataLocation>/autosave
    static QString lockPathFor(const QString& copyPath) { return copyPath + QLatin1String(".lock"); }

    explicit AutosaveStore(const QString& directory = defaultDirectory());
    ~AutosaveStore(); // releases the locks; the copies stay (they are what a crash leaves)

    QString directory() const { return dir_; }
    // The copy this store writes for `originalPath` ("" stands for its untitled document), else the first
    // name such a copy would take.
    QString copyPathFor(const QString& originalPath) const;

    // Writes (or replaces) the copy atomically: an interrupted save leaves the previous copy. The first
    // save of a document takes a free name and its lock, kept until discard. Returns the copy's path, or
    // "" with the reason in `error` (which may be null).
    QString save(const QString& originalPath, const QString& text, QString* error = nullptr);
    // Removes the copy this store wrote for `originalPath`, if there is one, and releases its lock.
    void discard(const QString& originalPath);
    // Removes a pending copy (e.g. one the user chose not to restore), unless a running instance holds it.
    void discard(const AutosaveEntry& entry);

    // The copies left by earlier runs (not those this store wrote, nor those another running instance
    // holds), newest first. Their locks stay with this store until they are discarded or the store goes,
    // so two instances never offer the same copy. A copy older than its original file is out of date (the
    // original was saved after it): it is deleted, not listed. Files of the directory that are not copies
    // are left alone.
    QList<AutosaveEntry> pending();
    // The document text of a copy as it is on disk now ("" when it is gone or unreadable).
    QString restoreText(const AutosaveEntry& entry) const;

  private:
    // Takes the lock of `copy` (a stale one included); false when another running instance holds it or
    // it cannot be created (`error`, which may be null, then says why).
    bool lock(const QString& copy, QString* error = nullptr);
    QString takeFreeName(const QString& key, QString* error);
    bool isOwn(const QString& copy) const;

    QString dir_;
    std::map<QString, std::unique_ptr<QLockFile>> locks_; // copy path -> its lock, held by this store
    QHash<QString, QString> own_; // absolute original ("" untitled) -> the copy this store writes for it
};

} // namespace tp::ui
