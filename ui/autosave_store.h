// Autosave copies of unsaved work, so that a crash loses at most the last few seconds of editing. The
// copies live in the store's own directory and nothing here ever writes to an original file. A copy is
// `<fileName>.<hash>.autosave.yaml` (the hash of the original's absolute path tells same-named files of
// different folders apart); its first line is a YAML comment recording the original path and the time,
// the rest is the text as it was. The editor saves a copy while a document is modified, discards it after
// a successful save or a clean close, and at start-up offers what an earlier run left (pending).
#pragma once

#include <QDateTime>
#include <QList>
#include <QSet>
#include <QString>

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

    explicit AutosaveStore(const QString& directory = defaultDirectory());

    QString directory() const { return dir_; }
    // Where the copy of `originalPath` goes; "" stands for this process's untitled document.
    QString copyPathFor(const QString& originalPath) const;

    // Writes (or replaces) the copy atomically: an interrupted save leaves the previous copy. Returns the
    // copy's path, or "" with the reason in `error` (which may be null).
    QString save(const QString& originalPath, const QString& text, QString* error = nullptr);
    // Removes the copy, if there is one.
    void discard(const QString& originalPath);
    void discard(const AutosaveEntry& entry); // a pending copy, e.g. one the user chose not to restore

    // The copies left by earlier runs (not those this store wrote), newest first. A copy older than its
    // original file is out of date (the original was saved after it): it is deleted, not listed. Files of
    // the directory that are not copies are left alone.
    QList<AutosaveEntry> pending() const;
    // The document text of a copy as it is on disk now ("" when it is gone or unreadable).
    QString restoreText(const AutosaveEntry& entry) const;

  private:
    QString dir_;
    QSet<QString> own_; // copies this store wrote and has not discarded
};

} // namespace tp::ui
