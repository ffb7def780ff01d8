// The one undo command of the editor: the document's text before and after a change. Structured edits
// write the edited document as YAML and text-pane edits are text already, so undo gives back the exact
// bytes of before (comments included) and redo the exact bytes of after.
#pragma once

#include <QElapsedTimer>
#include <QString>
#include <QUndoCommand>

namespace tp::ui {

class DocumentSession;

class TextCommand : public QUndoCommand {
  public:
    enum Kind { Structured = 0, Typing = 1 };
    TextCommand(DocumentSession* session, const QString& name, QString before, QString after, Kind kind);

    void undo() override;
    void redo() override;
    // Typing merges into the previous typing command while the user keeps at it (under a second between
    // pauses), so Undo takes back a burst of typing, not one pause of it.
    int id() const override { return kind_ == Typing ? 1 : -1; }
    bool mergeWith(const QUndoCommand* other) override;
    const QString& after() const { return after_; }
    // The text the command's change makes is another: a structured edit's patch that did not read as the
    // edit is replaced by the edit in the canonical style, in the same undo step.
    void setAfter(QString after) { after_ = std::move(after); }

  private:
    DocumentSession* session_;
    QString before_, after_;
    Kind kind_;
    QElapsedTimer lastChange_;
    bool firstRedo_ = true;
};

} // namespace tp::ui
