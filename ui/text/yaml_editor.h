// The YAML text pane: the document's source in a monospace editor with line numbers, syntax colours
// (YamlHighlighter), the diagnostics as wavy underlines with a gutter marker and the message on hover,
// and the selected node's declaration softly highlighted.
//
// Undo is the application's (its QUndoStack records every edit as a new text): the editor's own undo is
// off and Ctrl+Z / Ctrl+Shift+Z are left to the window's actions. Hence two ways text changes:
//  - the user types, pastes, cuts or deletes: textEdited() at once, editingPaused() after a pause;
//  - the application calls setTextKeepingView() (undo, redo, a structured edit, loading): no signal.
// Use setTextKeepingView() for every programmatic change; setPlainText() would count as a user edit.
//
// Keys: Tab inserts two spaces (indents the lines of a multi-line selection; Shift+Tab outdents),
// Backspace in the indentation goes back two, Enter keeps the indentation and adds two after `key:`.
// Lines and columns are 1-based, columns counted in characters (UTF-16 code units) of the line.
#pragma once

#include <QHash>
#include <QList>
#include <QPair>
#include <QPlainTextEdit>
#include <QString>
#include <QTextEdit>

class QLabel;
class QTimer;

namespace tp::ui {

class YamlHighlighter;

struct EditorDiagnostic {
    int line;
    int column;
    int length = 0;    // 0: to the end of the token (word, quoted scalar) at column
    bool error = true; // false: a warning
    QString message;
};

class YamlEditor : public QPlainTextEdit {
    Q_OBJECT
  public:
    explicit YamlEditor(QWidget* parent = nullptr);

    // Replaces the text as one edit block, keeping the scroll position and the cursor's line and column
    // (clamped to the new text). Only what changed is replaced, so the rest keeps its highlighting.
    // Emits neither textEdited() nor cursorLineChanged(). Diagnostics and highlighted lines are
    // re-placed by their line numbers in the new text. Line ends \r\n and \r are read as \n.
    void setTextKeepingView(const QString& text);

    // Replaces the diagnostics. They follow the user's later edits until the next call.
    void setDiagnostics(const QList<EditorDiagnostic>& diagnostics);
    const QList<EditorDiagnostic>& diagnostics() const { return diagnostics_; }
    // The messages (one per line) of the diagnostics underlined under a viewport point, "" if none.
    QString diagnosticAt(QPoint viewportPos) const;
    // The messages of the diagnostics on a line, as the gutter's tooltip shows them.
    QString diagnosticsOnLine(int line) const;

    // A soft background on lines first..last (inclusive; 0, 0 clears), scrolled into view. The text
    // cursor stays where it is and cursorLineChanged() is not emitted; the next move of the cursor by
    // the user is reported even on the same line (so clicking back into the text re-syncs a selection).
    void highlightLines(int first, int last);
    QPair<int, int> highlightedLines() const { return {highlightFirst_, highlightLast_}; }

    // Moves the cursor to line:column (clamped), centres it and focuses the editor. Emits
    // cursorLineChanged() when the line changes, like a move by the user (it is one: a click elsewhere).
    void goTo(int line, int column);

    // A thin banner above the text that does not scroll (e.g. "The text has errors: the canvas shows the
    // last good tree."); "" hides it.
    void setStatusBanner(const QString& text);
    QString statusBanner() const;

    int pauseMs() const { return pauseMs_; }
    void setPauseMs(int ms);

    YamlHighlighter* highlighter() const { return highlighter_; }
    // The gutter's width in pixels (line numbers and the diagnostic markers).
    int gutterWidth() const;

  signals:
    void textEdited();
    // pauseMs after the last user edit (restarted by each one).
    void editingPaused();
    // The user moved the cursor to another line (1-based; the column is where the cursor is then).
    // Moves within a line, typing included, are not reported.
    void cursorLineChanged(int line, int column);

  protected:
    bool event(QEvent* event) override;
    bool viewportEvent(QEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;

  private:
    // A line diff goes this far (inserted plus deleted lines); beyond, the middle is replaced at once.
    static constexpr int kMaxDiffLines = 400;
    void replaceChangedLines(const QString& old, const QString& text);
    class Gutter;
    struct Placed { // a diagnostic as the document now places it (the cursor follows later edits)
        QTextCursor range;
        bool error;
        QString message;
    };

    void onTextChanged();
    void onCursorMoved();
    void placeDiagnostics();
    void placeHighlight();
    void updateExtraSelections();
    void layoutChrome(); // gutter, banner, viewport margins
    void paintGutter(QPaintEvent* event);
    QString gutterToolTip(int y) const;
    const QHash<int, bool>& markerLines() const; // block number -> has an error (else warnings only)
    void insertNewline();
    void indentLines(bool out);
    bool isProgrammatic() const { return programmatic_ > 0; }

    YamlHighlighter* highlighter_ = nullptr;
    Gutter* gutter_;
    QLabel* banner_;
    QTimer* pauseTimer_;
    int pauseMs_ = 300;
    int programmatic_ = 0;
    int lastLine_ = 0; // the line last reported by cursorLineChanged (0: report the next move)

    QList<EditorDiagnostic> diagnostics_;
    QList<Placed> placed_;
    int highlightFirst_ = 0, highlightLast_ = 0;
    QList<QTextEdit::ExtraSelection> highlightSelections_, diagnosticSelections_;
    mutable QHash<int, bool> markerLines_;
    mutable bool markersDirty_ = true;
    int bannerHeight_ = 0;
};

} // namespace tp::ui
