// The Memory dock (the "blackboard"): every variable with its value at the shown tick, what that tick
// changed, and what is queued for the next one. Double-click a value to set it: the write is applied
// before the next tick and recorded as part of it (DocumentSession::writeVariable).
//
// A numeric document is shown in a table; a document on the JavaScript memory in a tree of the same model,
// so that objects and arrays open into their members. Only the one that fits the document is shown.
#pragma once

#include <QWidget>

class QCheckBox;
class QLabel;
class QLineEdit;
class QTableView;
class QTreeView;
class QAbstractItemView;
class QModelIndex;

namespace tp::ui {

class DocumentSession;
class MemoryModel;
class MemoryFilterModel;

class MemoryPanel : public QWidget {
    Q_OBJECT
  public:
    explicit MemoryPanel(DocumentSession* session, QWidget* parent = nullptr);

    MemoryModel* model() const { return model_; }
    MemoryFilterModel* proxy() const { return proxy_; }
    QTableView* view() const { return view_; }
    // The tree of a JavaScript-memory document (objects and arrays expand).
    QTreeView* treeView() const { return tree_; }
    // The view shown for the current document: view() or treeView().
    QAbstractItemView* currentView() const;
    QLineEdit* filterEdit() const { return filter_; }
    QCheckBox* stateCheckBox() const { return showState_; }
    // Rows shown (after the filter and the __STATE__ switch).
    int rowCount() const;
    // The shown (proxy) index of a variable's cell, invalid when it is filtered out or unknown.
    QModelIndex indexOf(const QString& name, int column) const;
    // The same for a member of an object or array: `pose.position.x`, `flags[0]`.
    QModelIndex indexOfPath(const QString& path, int column) const;
    QString statusText() const;

  private:
    void updateStatus();
    void chooseView();

    DocumentSession* session_;
    MemoryModel* model_;
    MemoryFilterModel* proxy_;
    QLineEdit* filter_;
    QCheckBox* showState_;
    QTableView* view_;
    QTreeView* tree_;
    QLabel* status_;
    QString rejected_;       // the last refused edit, shown until the next change
    QString rejectedReason_; // why it was refused
};

} // namespace tp::ui
