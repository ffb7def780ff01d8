#include "text_command.h"

#include "document_session.h"

namespace tp::ui {

namespace {
constexpr qint64 kMergeWithinMs = 1000;
} // namespace

TextCommand::TextCommand(DocumentSession* session, const QString& name, QString before, QString after,
                         Kind kind)
    : QUndoCommand(name), session_(session), before_(std::move(before)), after_(std::move(after)),
      kind_(kind) {
    lastChange_.start();
}

void TextCommand::undo() {
    session_->applyText(before_);
}

void TextCommand::redo() {
    // Typing is read off the UI thread the first time (the pane already shows it); redo is at once.
    session_->applyText(after_, kind_ == Typing && firstRedo_);
    firstRedo_ = false;
}

bool TextCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const TextCommand*>(other);
    if (o->kind_ != Typing || kind_ != Typing || lastChange_.elapsed() > kMergeWithinMs) return false;
    after_ = o->after_;
    lastChange_.restart();
    // Typing back to where it started leaves nothing to undo.
    if (after_ == before_) setObsolete(true);
    return true;
}

} // namespace tp::ui
