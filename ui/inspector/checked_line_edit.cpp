#include "checked_line_edit.h"

#include <QKeyEvent>
#include <QLabel>

namespace tp::ui {

namespace {
const char* kInvalidStyle = "QLineEdit { border: 2px solid #c62828; border-radius: 3px; padding: 1px 3px; }";
const char* kErrorColor = "#c62828";
const char* kWarningColor = "#a15c00";
} // namespace

CheckedLineEdit::CheckedLineEdit(Check check, QWidget* parent)
    : QLineEdit(parent), checker_(std::move(check)) {
    connect(this, &QLineEdit::textChanged, this, [this] {
        extra_.clear();
        recheck();
    });
    connect(this, &QLineEdit::editingFinished, this, &CheckedLineEdit::commit);
    recheck();
}

void CheckedLineEdit::setCommittedText(const QString& text) {
    committed_ = text;
    if (this->text() != text) {
        setText(text);
        setCursorPosition(0); // a long expression shows its beginning
    } else {
        recheck();
    }
}

QString CheckedLineEdit::message() const {
    if (!extra_.isEmpty()) return extra_;
    return check_.ok() ? check_.warning : check_.error;
}

void CheckedLineEdit::refuse(const QString& reason) {
    committed_ = previous_;
    extra_ = reason;
    showState();
}

QLabel* CheckedLineEdit::createMessageLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setWordWrap(true);
    label->setTextFormat(Qt::PlainText);
    label->setObjectName(objectName() + QStringLiteral(".message"));
    auto show = [label](const QString& m, bool error) {
        label->setText(m);
        label->setStyleSheet(
            QStringLiteral("QLabel { color: %1; }").arg(QLatin1String(error ? kErrorColor : kWarningColor)));
        label->setVisible(!m.isEmpty());
    };
    connect(this, &CheckedLineEdit::messageChanged, label, show);
    show(message(), !isValid());
    return label;
}

void CheckedLineEdit::keyPressEvent(QKeyEvent* e) {
    if (e->key() == Qt::Key_Escape && hasPendingEdit()) {
        setText(committed_);
        e->accept();
        return;
    }
    QLineEdit::keyPressEvent(e);
}

void CheckedLineEdit::recheck() {
    check_ = checker_ ? checker_(text()) : FieldCheck{};
    showState();
}

void CheckedLineEdit::showState() {
    const bool invalid = !isValid();
    setStyleSheet(invalid ? QLatin1String(kInvalidStyle) : QString());
    setProperty("invalid", invalid);
    setToolTip(message());
    emit messageChanged(message(), invalid);
}

void CheckedLineEdit::commit() {
    if (!hasPendingEdit() || !isValid()) return;
    previous_ = committed_;
    committed_ = text();
    emit committed(committed_);
}

} // namespace tp::ui
