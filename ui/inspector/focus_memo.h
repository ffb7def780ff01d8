// Where the keyboard focus is inside a widget that is about to be rebuilt, to put it back in the rebuilt
// one: the focused field (by object name), its cursor and selection, and text typed but not yet committed.
// Rebuilding a form on every document change must not take the field away from the user typing in it.
#pragma once

#include <QString>

#include <optional>

class QWidget;

namespace tp::ui {

class FocusMemo {
  public:
    // Nothing is remembered when the focus is outside `root` (a rebuild then never moves it).
    static FocusMemo capture(const QWidget* root);
    bool empty() const { return field_.isEmpty(); }
    QString field() const { return field_; }
    // Gives the focus back to the widget of `root` with the remembered name, if there is one. Text that was
    // being typed is put back (CheckedLineEdit: as a pending edit, so it is still checked and committed).
    bool restore(QWidget* root) const;

  private:
    QString field_;
    int cursor_ = -1;
    int selectionStart_ = -1, selectionLength_ = 0;
    std::optional<QString> pending_;
    int row_ = -1; // an item view's current row
};

} // namespace tp::ui
