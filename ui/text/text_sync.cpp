#include "text_sync.h"

#include "document_session.h"
#include "yaml_editor.h"

#include <QTextBlock>

namespace tp::ui {

TextSync::TextSync(DocumentSession* session, YamlEditor* editor, QObject* parent)
    : QObject(parent), session_(session), editor_(editor) {
    connect(editor_, &YamlEditor::textEdited, this, [this] { pending_ = true; });
    connect(editor_, &YamlEditor::editingPaused, this, &TextSync::flush);
    connect(editor_, &YamlEditor::cursorLineChanged, this, &TextSync::onCursorLine);
    connect(session_, &DocumentSession::aboutToChangeText, this, &TextSync::flush);
    connect(session_, &DocumentSession::textChanged, this, &TextSync::showText);
    connect(session_, &DocumentSession::diagnosticsChanged, this, &TextSync::showDiagnostics);
    connect(session_, &DocumentSession::selectionChanged, this, &TextSync::showSelection);
    connect(session_, &DocumentSession::placesChanged, this,
            [this] { showSelection(session_->selectedNode()); });
    showText();
    showDiagnostics();
}

QString TextSync::editorText() const {
    // The blocks' own text: toPlainText() would turn no-break spaces into spaces. Lines end as the
    // document's did (the editor reads \r\n as \n).
    const QString eol =
        session_->text().contains(QStringLiteral("\r\n")) ? QStringLiteral("\r\n") : QStringLiteral("\n");
    QString out;
    for (QTextBlock b = editor_->document()->begin(); b.isValid(); b = b.next()) {
        if (b != editor_->document()->begin()) out += eol;
        out += b.text();
    }
    return out;
}

void TextSync::flush() {
    if (!pending_) return;
    pending_ = false;
    shown_ = editorText();
    session_->setText(shown_);
}

void TextSync::showText() {
    // Typing is handed over on aboutToChangeText, before anything else changes the text; what the session
    // has now is the truth.
    if (pending_ ? editorText() != session_->text() : shown_ != session_->text())
        editor_->setTextKeepingView(session_->text());
    pending_ = false;
    shown_ = session_->text();
    showSelection(session_->selectedNode());
}

void TextSync::showDiagnostics() {
    QList<EditorDiagnostic> out;
    const std::string path = session_->path().toStdString();
    for (const Diagnostic& d : session_->diagnostics().all()) {
        // Diagnostics of imported files have no place in this text.
        if (d.loc.line <= 0 || d.loc.fileName() != path) continue;
        out.append({d.loc.line, std::max(1, d.loc.column), 0, d.severity == Severity::Error,
                    QString::fromStdString(d.message)});
    }
    editor_->setDiagnostics(out);
    editor_->setStatusBanner(session_->textHasErrors()
                                 ? tr("The text does not read as YAML: the canvas shows the last good tree.")
                                 : QString());
}

void TextSync::showSelection(int node) {
    const auto [first, last] = session_->declarationLines(node);
    editor_->highlightLines(first, last);
}

void TextSync::onCursorLine(int line) {
    if (pending_ || session_->textHasErrors()) return; // lines of the last good text no longer match
    if (int node = session_->nodeAtLine(line); node >= 0) session_->select(node);
}

} // namespace tp::ui
