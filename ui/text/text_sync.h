// Keeps the YAML text pane and the document in step (issue 4): the pane shows the session's text; what the
// user types becomes the document a moment after typing stops (one undoable command per burst); the text's
// diagnostics are underlined; selecting a node highlights its declaration; moving the cursor in the text
// selects the node declared there.
#pragma once

#include <QObject>

namespace tp::ui {

class DocumentSession;
class YamlEditor;

class TextSync : public QObject {
    Q_OBJECT
  public:
    TextSync(DocumentSession* session, YamlEditor* editor, QObject* parent = nullptr);

    // Hands typing not yet taken over to the session now (before undo, redo, save or a structured edit), so
    // that nothing typed is lost or overwritten.
    void flush();

    // What the pane shows, exactly (no-break spaces kept, the document's line ends).
    QString editorText() const;

  private:
    void showText();
    void showDiagnostics();
    void showSelection(int node);
    void onCursorLine(int line);

    DocumentSession* session_;
    YamlEditor* editor_;
    bool pending_ = false; // typed since the last flush
    // The session's text the pane shows when nothing is pending (reading the pane back costs a pass over
    // every block).
    QString shown_;
};

} // namespace tp::ui
