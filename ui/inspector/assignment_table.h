// An action's assignments as an editable table (target | expression), in the order they run. Each cell
// is checked as the user types (a target is a variable name, an expression compiles); the whole list is
// handed on when a cell is committed and every row is complete and right, or when a row is removed or
// moved. Rows are added empty and join the list once both cells are filled.
#pragma once

#include "field_checks.h"

#include <QWidget>

#include <optional>

class QLabel;
class QTableWidget;
class QToolButton;

namespace tp::ui {

class CheckedLineEdit;

class AssignmentTable : public QWidget {
    Q_OBJECT
  public:
    // It is named `<name>`, its table `<name>.table`, its cells `<name>.target.<row>` and
    // `<name>.expr.<row>`, the buttons
    // `<name>.add`, `.remove`, `.up`, `.down`, the message under it `<name>.message`.
    // `templateArguments`: the cells are a template's, whose `$x` must name these arguments and which are
    // checked as they read in an instance (asExpanded).
    explicit AssignmentTable(const QString& name, QWidget* parent = nullptr,
                             std::optional<QStringList> templateArguments = std::nullopt);

    void setAssignments(const Assignments& a); // the document's value: no signal
    int rowCount() const;
    CheckedLineEdit* targetEdit(int row) const;
    CheckedLineEdit* expressionEdit(int row) const;
    QTableWidget* table() const { return table_; }
    QLabel* messageLabel() const { return message_; }

    void addRow(); // an empty row at the end, its target focused
    void removeCurrentRow();
    void moveCurrentRow(int delta);
    int currentRow() const { return current_; }

  signals:
    void changed(const Assignments& a);

  protected:
    bool eventFilter(QObject* watched, QEvent* e) override;

  private:
    void insertRow(int row, const QString& target, const QString& expr);
    void renameCells();
    void setCurrent(int row);
    // The rows as a list when all are complete and right; otherwise nullopt with the reason shown.
    std::optional<Assignments> collect();
    void tryHandOn();
    void updateMessage();
    void fitHeight();

    QString name_;
    std::optional<QStringList> templateArguments_;
    QTableWidget* table_;
    QToolButton *add_, *remove_, *up_, *down_;
    QLabel* message_;
    Assignments shown_;
    int current_ = -1;
};

} // namespace tp::ui
