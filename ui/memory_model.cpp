#include "memory_model.h"

#include "document_session.h"
#include "state_colors.h"

#include <QBrush>
#include <QFont>
#include <QIcon>
#include <QPainter>
#include <QPixmap>

namespace tp::ui {

namespace {

const QColor kChangedBackground(255, 236, 179); // light amber: "this tick touched it"
const QColor kPendingBackground(222, 233, 252); // light blue: "waiting for the next tick"

QString number(double v) {
    return QString::fromStdString(formatNumber(v));
}

QIcon dotIcon(const QColor& c) {
    QPixmap pm(10, 10);
    pm.fill(Qt::transparent);
    if (c.isValid()) {
        QPainter p(&pm);
        p.setRenderHint(QPainter::Antialiasing);
        p.setPen(c.darker(130));
        p.setBrush(c);
        p.drawEllipse(QRectF(1.5, 1.5, 7, 7));
    }
    return QIcon(pm);
}

// Made on first use: pixmaps need the GUI application, which static initialisation would precede.
// A triangle, not a dot: the value column's dots are node states, and RUNNING is amber too.
const QIcon& changedIcon() {
    static const QIcon icon = [] {
        QPixmap pm(10, 10);
        pm.fill(Qt::transparent);
        QPainter p(&pm);
        p.setRenderHint(QPainter::Antialiasing);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(190, 100, 0));
        const QPointF tri[] = {{2, 1}, {9, 5}, {2, 9}};
        p.drawPolygon(tri, 3);
        return QIcon(pm);
    }();
    return icon;
}
const QIcon& blankIcon() { // keeps the names of unchanged rows aligned with the marked ones
    static const QIcon icon = dotIcon(QColor());
    return icon;
}
const QIcon& stateIcon(State s) {
    static const QIcon icons[4] = {
        dotIcon(statecolors::color(State::Running)), dotIcon(statecolors::color(State::Success)),
        dotIcon(statecolors::color(State::Failure)), dotIcon(statecolors::color(State::Undefined))};
    return icons[static_cast<int>(s)];
}

} // namespace

MemoryModel::MemoryModel(DocumentSession* session, QObject* parent)
    : QAbstractTableModel(parent), session_(session) {
    connect(session_, &DocumentSession::documentChanged, this, &MemoryModel::resetFromDocument);
    connect(session_, &DocumentSession::tickChanged, this, &MemoryModel::refreshTick);
    // New samples can bring new variables (more slots); otherwise only what is queued may differ.
    connect(session_, &DocumentSession::samplesChanged, this, &MemoryModel::refreshTick);
    resetFromDocument();
}

int MemoryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : rows_;
}

int MemoryModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

void MemoryModel::resetFromDocument() {
    beginResetModel();
    const Build* b = session_->build();
    rows_ = b ? static_cast<int>(b->program.slotNames.size()) : 0;
    changed_.assign(static_cast<std::size_t>(rows_), 0);
    changedSlots_.clear();
    hasPending_.assign(static_cast<std::size_t>(rows_), 0);
    pendingValue_.assign(static_cast<std::size_t>(rows_), 0.0);
    pendingSlots_.clear();
    if (b) {
        for (const auto& [slot, v] : session_->shownChanges())
            if (slot >= 0 && slot < rows_) changed_[slot] = 1, changedSlots_.push_back(slot);
        for (const auto& [slot, v] : session_->pendingWrites())
            if (slot >= 0 && slot < rows_)
                hasPending_[slot] = 1, pendingValue_[slot] = v, pendingSlots_.push_back(slot);
    }
    endResetModel();
}

void MemoryModel::refreshTick() {
    const Build* b = session_->build();
    if (!b || static_cast<int>(b->program.slotNames.size()) != rows_) {
        resetFromDocument();
        return;
    }
    for (int s : changedSlots_) changed_[s] = 0;
    changedSlots_.clear();
    for (const auto& [slot, v] : session_->shownChanges())
        if (slot >= 0 && slot < rows_ && !changed_[slot]) changed_[slot] = 1, changedSlots_.push_back(slot);
    for (int s : pendingSlots_) hasPending_[s] = 0;
    pendingSlots_.clear();
    for (const auto& [slot, v] : session_->pendingWrites())
        if (slot >= 0 && slot < rows_) {
            if (!hasPending_[slot]) pendingSlots_.push_back(slot);
            hasPending_[slot] = 1;
            pendingValue_[slot] = v;
        }
    if (rows_ == 0) return;
    // One signal for the whole range: views repaint their viewport once, whatever the memory size. The
    // scope column never changes, so it is left out.
    emit dataChanged(index(0, NameColumn), index(rows_ - 1, ValueColumn),
                     {Qt::DisplayRole, Qt::EditRole, Qt::FontRole, Qt::BackgroundRole, Qt::DecorationRole,
                      Qt::ToolTipRole, ChangedRole, PendingRole, NumberRole});
}

void MemoryModel::refreshPending() {
    std::vector<int> touched = pendingSlots_;
    for (int s : pendingSlots_) hasPending_[s] = 0;
    pendingSlots_.clear();
    for (const auto& [slot, v] : session_->pendingWrites())
        if (slot >= 0 && slot < rows_) {
            if (!hasPending_[slot]) pendingSlots_.push_back(slot), touched.push_back(slot);
            hasPending_[slot] = 1;
            pendingValue_[slot] = v;
        }
    for (int s : touched)
        emit dataChanged(
            index(s, ValueColumn), index(s, ValueColumn),
            {Qt::DisplayRole, Qt::EditRole, Qt::FontRole, Qt::BackgroundRole, Qt::ToolTipRole, PendingRole});
}

int MemoryModel::rowOf(const QString& name) const {
    const Build* b = session_->build();
    if (!b) return -1;
    const int slot = b->program.slot(name.toStdString());
    return slot < rows_ ? slot : -1;
}

QVariant MemoryModel::data(const QModelIndex& index, int role) const {
    const Build* b = session_->build();
    if (!b || !index.isValid() || index.row() >= rows_) return {};
    const int slot = index.row();
    const Program& prog = b->program;
    // A repaint can come between a new document and this model's reset: never read past the new program.
    if (slot >= static_cast<int>(prog.slotNames.size()) || slot >= static_cast<int>(changed_.size()))
        return {};
    const bool isState = slot < static_cast<int>(session_->tree().nodes.size());
    const std::vector<double>& mem = session_->shownMemory();
    const double value = slot < static_cast<int>(mem.size()) ? mem[slot] : prog.initial[slot];
    const bool changed = changed_[slot];
    const bool pending = hasPending_[slot];

    switch (role) {
    case SlotRole:
        return slot;
    case ChangedRole:
        return changed;
    case PendingRole:
        return pending ? QVariant(pendingValue_[slot]) : QVariant();
    case IsStateRole:
        return isState;
    case NumberRole:
        return value;
    default:
        break;
    }

    switch (index.column()) {
    case NameColumn:
        if (role == Qt::DisplayRole) return QString::fromStdString(prog.slotNames[slot]);
        if (role == Qt::DecorationRole) return changed ? changedIcon() : blankIcon();
        if (role == Qt::FontRole && changed) {
            QFont f;
            f.setBold(true);
            return f;
        }
        if (role == Qt::BackgroundRole && changed) return QBrush(kChangedBackground);
        if (role == Qt::ToolTipRole) // the full name, which a narrow column elides
            return isState ? tr("%1: the state of node %2 (0 RUNNING, 1 SUCCESS, 2 FAILURE, 3 UNDEFINED)")
                                 .arg(QString::fromStdString(prog.slotNames[slot]),
                                      QString::fromStdString(session_->tree().nodes[slot].name))
                           : QString::fromStdString(prog.slotNames[slot]);
        break;
    case ValueColumn:
        if (role == Qt::DisplayRole) {
            QString text = number(value);
            if (isState) text += QStringLiteral(" (%1)").arg(statecolors::name(stateFromValue(value)));
            if (pending)
                text += QStringLiteral(" \u2192 %1 ").arg(number(pendingValue_[slot])) + tr("(next tick)");
            return text;
        }
        if (role == Qt::EditRole) return number(pending ? pendingValue_[slot] : value);
        if (role == Qt::DecorationRole && isState) return stateIcon(stateFromValue(value));
        if (role == Qt::FontRole && (changed || pending)) {
            QFont f;
            f.setBold(changed);
            f.setItalic(pending);
            return f;
        }
        if (role == Qt::BackgroundRole && pending) return QBrush(kPendingBackground);
        if (role == Qt::BackgroundRole && changed) return QBrush(kChangedBackground);
        if (role == Qt::ToolTipRole) {
            QString tip = changed ? tr("Changed in tick %1.").arg(session_->shownTick()) : QString();
            if (pending)
                tip += (tip.isEmpty() ? QString() : QStringLiteral(" ")) +
                       tr("%1 is written before the next tick.").arg(number(pendingValue_[slot]));
            else if (session_->runnable())
                tip += (tip.isEmpty() ? QString() : QStringLiteral(" ")) +
                       tr("Double-click to set a value for the next tick.");
            return tip;
        }
        break;
    case ScopeColumn:
        if (role == Qt::DisplayRole)
            return isState ? tr("state")
                           : (slot < static_cast<int>(prog.slotScope.size())
                                  ? QString::fromStdString(prog.slotScope[slot])
                                  : QString());
        if (role == Qt::ForegroundRole) return QBrush(QColor(110, 110, 110));
        break;
    default:
        break;
    }
    return {};
}

QVariant MemoryModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case NameColumn:
        return tr("Variable");
    case ValueColumn:
        return tr("Value");
    case ScopeColumn:
        return tr("Scope");
    default:
        return {};
    }
}

Qt::ItemFlags MemoryModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && index.column() == ValueColumn && session_->runnable()) f |= Qt::ItemIsEditable;
    return f;
}

bool MemoryModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid() || index.column() != ValueColumn || index.row() >= rows_ ||
        !session_->runnable())
        return false;
    std::optional<double> v;
    QString text;
    if (value.typeId() == QMetaType::Double || value.typeId() == QMetaType::Int) {
        v = value.toDouble();
        text = value.toString();
    } else {
        text = value.toString().trimmed();
        // parseNumber reads "" as 0 (an unset initial value); here an empty cell is a mistake, not a 0.
        if (!text.isEmpty()) v = parseNumber(text.toStdString());
    }
    if (!v) {
        emit editRejected(text);
        return false;
    }
    session_->writeVariable(index.row(), *v);
    refreshPending();
    emit variableWritten(index.row(), *v);
    return true;
}

MemoryFilterModel::MemoryFilterModel(QObject* parent) : QSortFilterProxyModel(parent) {
    setFilterCaseSensitivity(Qt::CaseInsensitive);
    setFilterKeyColumn(MemoryModel::NameColumn);
}

void MemoryFilterModel::setShowStateVariables(bool show) {
    if (show == showState_) return;
    showState_ = show;
    invalidateFilter();
}

void MemoryFilterModel::setNameFilter(const QString& text) {
    setFilterFixedString(text);
}

bool MemoryFilterModel::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const {
    if (!showState_ &&
        sourceModel()->index(sourceRow, 0, sourceParent).data(MemoryModel::IsStateRole).toBool())
        return false;
    return QSortFilterProxyModel::filterAcceptsRow(sourceRow, sourceParent);
}

bool MemoryFilterModel::lessThan(const QModelIndex& left, const QModelIndex& right) const {
    if (left.column() == MemoryModel::ValueColumn)
        return left.data(MemoryModel::NumberRole).toDouble() < right.data(MemoryModel::NumberRole).toDouble();
    return QSortFilterProxyModel::lessThan(left, right);
}

} // namespace tp::ui
