// The Breakpoints dock: one row per breakpoint ("c — becomes S"). Run stops at the tick where one fires
// (DocumentSession does the stopping); the rows of the breakpoints that fired at the last stop are marked
// until the next stop, Reset or a change of the document. Add breakpoints for the selected node from the "Add
// for selected node" menu; Delete (or the Remove button) removes the selected rows; double-click selects the
// node.
#pragma once

#include "document_session.h"

#include <QWidget>

class QLabel;
class QListWidget;
class QListWidgetItem;
class QToolButton;

namespace tp::ui {

class BreakpointsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit BreakpointsPanel(DocumentSession* session, QWidget* parent = nullptr);

    int rowCount() const;
    QString rowText(int row) const;
    QListWidget* list() const { return list_; }
    QToolButton* addButton() const { return add_; }

  public slots:
    // Adds a breakpoint of `kind` on the selected node (nothing when no node is selected or it exists).
    void addForSelectedNode(tp::ui::Breakpoint::Kind kind);
    void removeSelected();

  private:
    void rebuild();
    void updateButtons();

    DocumentSession* session_;
    QListWidget* list_;
    QToolButton* add_;
    QToolButton* remove_;
    QLabel* hint_;
};

} // namespace tp::ui
