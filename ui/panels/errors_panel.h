// The Problems dock: every error and warning of the open document with its place, under a line that says
// which memory the document runs on and why (numbers, or ABTM-2's JavaScript) and a header line that says
// whether the tree can run. After them come the evaluation errors of the run so far (a condition or action
// that threw on the JavaScript memory: "tick 3: node `x`: ReferenceError: ..."), which follow the run as
// it is stepped. Activating a row (double-click or Enter) reports the place, for the text editor, and
// selects the node written there when there is one; an evaluation error also shows its tick.
#pragma once

#include <QString>
#include <QWidget>

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace tp::ui {

class DocumentSession;

class ErrorsPanel : public QWidget {
    Q_OBJECT
  public:
    enum Column { SeverityColumn, FileColumn, LineColumn, ColumnColumn, MessageColumn };
    // On SeverityColumn: the row's index into session->diagnostics().all() (rows are sorted by place).
    // -1 on an evaluation error's row.
    static constexpr int DiagnosticIndexRole = Qt::UserRole + 2;
    // On SeverityColumn of an evaluation error's row: its index into session->runErrors() (-1 otherwise).
    static constexpr int RunErrorIndexRole = Qt::UserRole + 3;
    // At most this many evaluation errors are listed (the latest); the header counts them all.
    static constexpr int kMaxRunErrorRows = 1000;

    explicit ErrorsPanel(DocumentSession* session, QWidget* parent = nullptr);

    int rowCount() const;
    // "Ready to run …" or "Cannot run: …" (the header line).
    QString headerText() const;
    // "runs on JavaScript memory: the document's `memory: javascript` (file.yaml:1:9)" (the first line).
    QString memoryText() const;
    int runErrorRowCount() const { return runErrorRows_; }
    QTreeWidget* list() const { return list_; }
    // The node (tree index) written at file:line(:column), -1 if none; a templated node gives its `$name`
    // node.
    int nodeAt(const QString& file, int line, int column) const;

  signals:
    // `file` is the path as the document knows it; line and column are 1-based (0 = unknown).
    void locationActivated(QString file, int line, int column);

  private:
    void rebuild();
    // Brings the evaluation errors' rows in line with the run (after a tick, a step back, a reset).
    void refreshRunErrors();
    void updateHeader();
    void activate(QTreeWidgetItem* item);

    DocumentSession* session_;
    QLabel* memory_;
    QLabel* header_;
    int diagnosticRows_ = 0, errors_ = 0, warnings_ = 0;
    int runErrorRows_ = 0;
    std::size_t shownRunErrors_ = 0; // the run's error count the rows were made for
    std::size_t shownLastTick_ = 0;  // and the tick of its last one
    QTreeWidget* list_;
};

} // namespace tp::ui
