// The +, −, ↑, ↓ buttons beside an editable list (ListEditor, AssignmentTable): small auto-raised tool
// buttons named `<name>.add`, `.remove`, `.up`, `.down`, each with its tooltip.
#pragma once

#include <QString>

class QToolButton;
class QWidget;

namespace tp::ui {

struct RowButtons {
    QToolButton *add, *remove, *up, *down;
};

// `tips`: what add, remove, up and down do, in that order.
RowButtons makeRowButtons(QWidget* owner, const QString& name, const QString (&tips)[4]);

} // namespace tp::ui
