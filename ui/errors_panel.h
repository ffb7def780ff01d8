// The Problems dock: every error and warning of the open document with its place, under a header line
// that says whether the tree can run. Activating a row (double-click or Enter) reports the place, for the
// text editor, and selects the node written there when there is one.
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
    static constexpr int DiagnosticIndexRole = Qt::UserRole + 2;

    explicit ErrorsPanel(DocumentSession* session, QWidget* parent = nullptr);

    int rowCount() const;
    // "Ready to run …" or "Cannot run: …" (the header line).
    QString headerText() const;
    QTreeWidget* list() const { return list_; }
    // The node (tree index) written at file:line(:column), -1 if none; a templated node gives its `$name`
    // node.
    int nodeAt(const QString& file, int line, int column) const;

  signals:
    // `file` is the path as the document knows it; line and column are 1-based (0 = unknown).
    void locationActivated(QString file, int line, int column);

  private:
    void rebuild();
    void activate(QTreeWidgetItem* item);

    DocumentSession* session_;
    QLabel* header_;
    QTreeWidget* list_;
};

} // namespace tp::ui
