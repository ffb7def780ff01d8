// The memory of the shown tick as a table: one row per memory slot (row == slot), columns name, value and
// scope. Values the shown tick changed are marked (ChangedRole, bold, amber background); writes queued
// for the next tick are shown in italics ("0 → 5 (next tick)"). Editing a value queues such a write.
//
// A new tick only emits dataChanged over the rows (never a reset), so that stepping through a memory of
// 10,000 variables stays cheap; the model is reset only when the document or its slot count changes.
#pragma once

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>

#include <vector>

namespace tp::ui {

class DocumentSession;

class MemoryModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { NameColumn, ValueColumn, ScopeColumn, ColumnCount };
    enum Role {
        SlotRole = Qt::UserRole + 1, // int: the memory slot (== source row)
        ChangedRole,                 // bool: the shown tick changed this value
        PendingRole,                 // QVariant(double) of the queued write, invalid if none
        IsStateRole,                 // bool: a __STATE__ variable (the slot of a node's state)
        NumberRole,                  // double: the value at the shown tick
    };

    explicit MemoryModel(DocumentSession* session, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    // ValueColumn, EditRole: a number as the file format writes one (12, -1.5, true, SUCCESS, 2*3).
    // Anything else is refused (returns false, emits editRejected).
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    // The row (== slot) of a variable, -1 if the memory has no such variable.
    int rowOf(const QString& name) const;
    // Re-reads the queued writes (setData does this itself; call it after writing through the session).
    void refreshPending();

  signals:
    void editRejected(const QString& text);
    // An edit was accepted and queued through DocumentSession::writeVariable.
    void variableWritten(int slot, double value);

  private:
    void resetFromDocument();
    void refreshTick();

    DocumentSession* session_;
    int rows_ = 0;
    std::vector<char> changed_;        // per slot: changed by the shown tick
    std::vector<int> changedSlots_;    // the slots set in changed_, to clear them cheaply
    std::vector<char> hasPending_;     // per slot
    std::vector<double> pendingValue_; // per slot, valid where hasPending_
    std::vector<int> pendingSlots_;
};

// Filters the memory by name (case-insensitive substring) and hides the __STATE__ variables unless asked.
class MemoryFilterModel : public QSortFilterProxyModel {
    Q_OBJECT
  public:
    explicit MemoryFilterModel(QObject* parent = nullptr);

    bool showStateVariables() const { return showState_; }
    void setShowStateVariables(bool show);
    void setNameFilter(const QString& text);

  protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;
    bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;

  private:
    bool showState_ = false;
};

} // namespace tp::ui
