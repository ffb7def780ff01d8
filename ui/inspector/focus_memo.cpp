#include "focus_memo.h"

#include "checked_line_edit.h"

#include <QAbstractItemView>
#include <QApplication>
#include <QComboBox>
#include <QLineEdit>

namespace tp::ui {

namespace {

QLineEdit* lineEditOf(QWidget* w) {
    if (auto* e = qobject_cast<QLineEdit*>(w)) return e;
    if (auto* c = qobject_cast<QComboBox*>(w)) return c->lineEdit();
    return nullptr;
}

} // namespace

FocusMemo FocusMemo::capture(const QWidget* root) {
    FocusMemo m;
    QWidget* focus = QApplication::focusWidget();
    if (!focus || !root || (focus != root && !root->isAncestorOf(focus))) return m;
    // The nearest named widget: an item view's editor and a combo box's line edit have no names of their own.
    QWidget* named = focus;
    while (named && named != root && named->objectName().isEmpty()) named = named->parentWidget();
    if (!named || named == root) return m;
    m.field_ = named->objectName();
    if (QLineEdit* e = lineEditOf(named); e && (e == focus || named == focus->parentWidget())) {
        m.cursor_ = e->cursorPosition();
        m.selectionStart_ = e->selectionStart();
        m.selectionLength_ = e->selectedText().size();
        if (auto* c = qobject_cast<CheckedLineEdit*>(e); c && c->hasPendingEdit()) m.pending_ = c->text();
    }
    if (auto* v = qobject_cast<QAbstractItemView*>(named); v && v->currentIndex().isValid())
        m.row_ = v->currentIndex().row();
    return m;
}

bool FocusMemo::restore(QWidget* root) const {
    if (field_.isEmpty() || !root) return false;
    QWidget* w = root->findChild<QWidget*>(field_);
    if (!w || !w->isEnabled()) return false;
    if (auto* v = qobject_cast<QAbstractItemView*>(w);
        v && row_ >= 0 && v->model() && row_ < v->model()->rowCount(v->rootIndex()))
        v->setCurrentIndex(v->model()->index(row_, 0, v->rootIndex()));
    QLineEdit* e = lineEditOf(w);
    if (e && pending_) e->setText(*pending_);
    w->setFocus(Qt::OtherFocusReason);
    if (e && cursor_ >= 0) {
        if (selectionStart_ >= 0 && selectionLength_ > 0)
            e->setSelection(selectionStart_, selectionLength_);
        else
            e->setCursorPosition(cursor_);
    }
    return true;
}

} // namespace tp::ui
