// The tree as drawn (the session's ViewTree), as a Qt item model for the Outline: one row per drawn item, so
// a hidden templated node is one row and a collapsed node has no rows below it, as on the canvas. Columns:
// name (with the shown tick's state as a coloured mark), kind, template. Rows are index lookups into the
// view tree, so a view asks only for what it shows: 100,000 nodes cost one pass when the view changes.
#pragma once

#include <QAbstractItemModel>

#include <vector>

namespace tp::ui {

class DocumentSession;

class OutlineModel : public QAbstractItemModel {
    Q_OBJECT
  public:
    enum Column { Name, Kind, Template, ColumnCount };
    static constexpr int TreeNodeRole = Qt::UserRole + 1; // the tree node a row selects (int)

    explicit OutlineModel(DocumentSession* session, QObject* parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // The row drawing `treeNode`, or that of its nearest drawn ancestor (invalid when none).
    QModelIndex indexForNode(int treeNode) const;

  private:
    void reset(); // the view tree changed
    int itemOf(const QModelIndex& index) const { return static_cast<int>(index.internalId()); }

    DocumentSession* session_;
    std::vector<int> top_;    // view items without a parent
    std::vector<int> row_;    // per view item: its row under its parent
    std::vector<int> byNode_; // per tree node: the view item drawing it (-1 none)
};

} // namespace tp::ui
