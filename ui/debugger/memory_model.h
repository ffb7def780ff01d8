// The memory of the shown tick: one top-level row per memory slot (row == slot), columns name, value and
// scope. Values the shown tick changed are marked (ChangedRole, bold, amber background); writes queued
// for the next tick are shown in italics ("0 → 5 (next tick)"). Editing a value queues such a write.
//
// On the JavaScript memory a variable may hold any value (a string, true, null, an object, an array):
// objects and arrays are rows that expand into their members (`pose` ▸ `position` ▸ `x`), parsed from the
// value text with QJsonDocument. Members are made only when a view asks for them, so a big object costs
// nothing until it is opened; a new tick updates the members made so far in place (rows are inserted or
// removed only where keys came or went), so what is expanded stays expanded while stepping.
//
// A new tick only emits dataChanged over the rows (never a reset), so that stepping through a memory of
// 10,000 variables stays cheap; the model is reset only when the document or its slot count changes.
#pragma once

#include <QAbstractItemModel>
#include <QJsonValue>
#include <QSortFilterProxyModel>

#include <string>
#include <unordered_map>
#include <vector>

namespace tp::ui {

class DocumentSession;

class MemoryModel : public QAbstractItemModel {
    Q_OBJECT
  public:
    enum Column { NameColumn, ValueColumn, ScopeColumn, ColumnCount };
    enum Role {
        SlotRole = Qt::UserRole + 1, // int: the memory slot (== source row of the top-level row)
        ChangedRole,                 // bool: the shown tick changed this value
        PendingRole,   // the queued write, invalid if none: double, or the value text (JavaScript memory)
        IsStateRole,   // bool: a __STATE__ variable (the slot of a node's state)
        NumberRole,    // double: the value at the shown tick (invalid when it is not a number)
        ValueTextRole, // QString: the value as text (a number, or the JavaScript value text)
        KindRole,      // QString: "number", "string", "boolean", "null", "undefined", "object", "array"
        PathRole,      // QString: `pose.position.x`, `flags[0]` (a top-level row: its name)
    };

    explicit MemoryModel(DocumentSession* session, QObject* parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    bool hasChildren(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    // Row `row` of the top level is a node's `__STATE__` slot (IsStateRole, without building a QVariant:
    // the filter asks it of every row after each edit).
    bool isStateRow(int row) const;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    // ValueColumn of a top-level row, EditRole: a number as the file format writes one (12, -1.5, true,
    // SUCCESS, 2*3); on the JavaScript memory a variable takes a JavaScript or JSON literal (5, 'abc',
    // {x: 1}, [1, 2], ROS.std_msgs.Float32()), checked by evaluateJsLiteral. Anything else is refused
    // (returns false, emits editRejected with the reason). Members of objects are not edited one by one.
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

    // The row (== slot) of a variable, -1 if the memory has no such variable.
    int rowOf(const QString& name) const;
    // The index of a variable or of a member of one: `pose`, `pose.position.x`, `flags[1]` (invalid if
    // there is no such value at the shown tick).
    QModelIndex indexOfPath(const QString& path, int column) const;
    // Re-reads the queued writes (setData does this itself; call it after writing through the session).
    void refreshPending();

  signals:
    void editRejected(const QString& text, const QString& reason);
    // An edit was accepted and queued through DocumentSession::writeVariable / writeText.
    void variableWritten(int slot, double value);
    void textWritten(int slot, const QString& valueText);

  private:
    // A member of an object or array, made when a view first asks for it.
    struct Member {
        int parent = -1; // member id of the parent, -1: the top-level row `slot`
        int slot = 0;
        int row = 0;
        QString key; // the object key, or the array index
        bool isIndex = false;
        QJsonValue value;
        bool changed = false;
        bool built = false; // children made
        std::vector<int> children;
    };
    // The members made of one variable, and the text they were made from.
    struct Variable {
        std::string text;
        QJsonValue value;
        QJsonValue before; // the value before the shown tick, when the tick changed it
        bool changedNow = false;
        std::vector<int> children;
    };

    void resetFromDocument();
    void refreshTick();
    std::string slotText(int slot) const;
    const std::vector<int>& slotChildren(int slot) const;
    const std::vector<int>& memberChildren(int id) const;
    // Members of `v` from row `from` on, appended to `out` (their ids).
    void makeMembers(const QJsonValue& v, int parent, int slot, int from, std::vector<int>& out) const;
    bool memberChanged(const Member& m) const;
    QString memberPath(int id) const;
    QModelIndex memberIndex(int id, int column) const;
    // Brings built members in line with `value`; rows are removed and inserted where the keys differ.
    void updateMembers(const QModelIndex& parent, const QJsonValue& value, int slot, int parentId);
    // Re-marks the changed members under `parentId` (-1: the variable itself) and repaints them.
    void refreshFlags(int slot, int parentId);
    QVariant memberData(const Member& m, int id, int column, int role) const;

    DocumentSession* session_;
    int rows_ = 0;
    std::vector<char> changed_;        // per slot: changed by the shown tick
    std::vector<int> changedSlots_;    // the slots set in changed_, to clear them cheaply
    std::vector<char> hasPending_;     // per slot
    std::vector<double> pendingValue_; // per slot, valid where hasPending_
    std::vector<QString> pendingText_; // per slot on the JavaScript memory
    std::vector<int> pendingSlots_;
    mutable std::vector<Member> members_; // ids are indices; members of removed rows stay unused
    mutable std::unordered_map<int, Variable> variables_;
};

// Filters the memory by name (case-insensitive substring) and hides the __STATE__ variables unless asked.
// Members of objects always show under a variable that is shown.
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
