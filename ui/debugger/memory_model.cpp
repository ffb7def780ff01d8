#include "memory_model.h"

#include "document_session.h"
#include "js_memory.h"
#include "state_colors.h"
#include "value_text.h"

#include <QBrush>
#include <QFont>
#include <QIcon>
#include <QJsonArray>
#include <QJsonObject>
#include <QPainter>
#include <QPixmap>

#include <cstdlib>
#include <optional>

namespace tp::ui {

namespace {

const QColor kChangedBackground(255, 236, 179); // light amber: "this tick touched it"
const QColor kPendingBackground(222, 233, 252); // light blue: "waiting for the next tick"

QString number(double v) {
    return QString::fromStdString(formatNumber(v));
}

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

// A value text for one row: never more than a few hundred characters converted, however big the object.
QString rowText(const std::string& text) {
    constexpr std::size_t kMax = 300;
    if (text.size() <= kMax) return qs(text);
    return valuetext::shortened(QString::fromUtf8(text.data(), kMax + 1), static_cast<int>(kMax));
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
    : QAbstractItemModel(parent), session_(session) {
    connect(session_, &DocumentSession::documentChanged, this, &MemoryModel::resetFromDocument);
    connect(session_, &DocumentSession::tickChanged, this, &MemoryModel::refreshTick);
    // New samples can bring new variables (more slots); otherwise only what is queued may differ.
    connect(session_, &DocumentSession::samplesChanged, this, &MemoryModel::refreshTick);
    resetFromDocument();
}

QModelIndex MemoryModel::index(int row, int column, const QModelIndex& parent) const {
    if (row < 0 || column < 0 || column >= ColumnCount) return {};
    if (!parent.isValid()) return row < rows_ ? createIndex(row, column, quintptr(0)) : QModelIndex();
    if (parent.column() != 0 || !hasChildren(parent)) return {};
    const std::vector<int>& kids = parent.internalId() == 0
                                       ? slotChildren(parent.row())
                                       : memberChildren(static_cast<int>(parent.internalId()) - 1);
    if (row >= static_cast<int>(kids.size())) return {};
    return createIndex(row, column, quintptr(kids[static_cast<std::size_t>(row)] + 1));
}

QModelIndex MemoryModel::parent(const QModelIndex& child) const {
    if (!child.isValid() || child.internalId() == 0) return {};
    const Member& m = members_[child.internalId() - 1];
    if (m.parent < 0) return createIndex(m.slot, 0, quintptr(0));
    return memberIndex(m.parent, 0);
}

int MemoryModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid()) return rows_;
    if (parent.column() != 0 || !hasChildren(parent)) return 0;
    if (parent.internalId() == 0) return static_cast<int>(slotChildren(parent.row()).size());
    return static_cast<int>(memberChildren(static_cast<int>(parent.internalId()) - 1).size());
}

int MemoryModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() && parent.column() != 0 ? 0 : ColumnCount;
}

bool MemoryModel::hasChildren(const QModelIndex& parent) const {
    if (!parent.isValid()) return rows_ > 0;
    if (parent.column() != 0) return false;
    if (parent.internalId() != 0) {
        const Member& m = members_[parent.internalId() - 1];
        return m.built ? !m.children.empty() : valuetext::hasMembers(m.value);
    }
    const int slot = parent.row();
    if (slot >= rows_ || !session_->isTextSlot(slot)) return false;
    // Members already made answer; otherwise the text says (no parsing).
    if (auto it = variables_.find(slot); it != variables_.end()) return !it->second.children.empty();
    return valuetext::hasMembers(slotText(slot));
}

std::string MemoryModel::slotText(int slot) const {
    const std::vector<std::string>& texts = session_->shownTexts();
    return slot >= 0 && slot < static_cast<int>(texts.size()) ? texts[static_cast<std::size_t>(slot)]
                                                              : std::string();
}

const std::vector<int>& MemoryModel::slotChildren(int slot) const {
    auto it = variables_.find(slot);
    if (it == variables_.end()) {
        Variable v;
        v.text = slotText(slot);
        v.value = valuetext::parse(v.text).value_or(QJsonValue(QJsonValue::Undefined));
        v.changedNow = slot < static_cast<int>(changed_.size()) && changed_[static_cast<std::size_t>(slot)];
        if (v.changedNow && session_->shownTick() > 0) {
            const std::vector<std::string> before = session_->textsAt(session_->shownTick() - 1);
            if (slot < static_cast<int>(before.size()))
                v.before = valuetext::parse(before[static_cast<std::size_t>(slot)])
                               .value_or(QJsonValue(QJsonValue::Undefined));
        }
        it = variables_.emplace(slot, std::move(v)).first;
        std::vector<int> kids;
        makeMembers(it->second.value, -1, slot, 0, kids);
        it->second.children = std::move(kids);
    }
    return it->second.children;
}

const std::vector<int>& MemoryModel::memberChildren(int id) const {
    if (!members_[static_cast<std::size_t>(id)].built) {
        std::vector<int> kids; // members_ grows below: no reference into it is held across
        const Member m = members_[static_cast<std::size_t>(id)];
        makeMembers(m.value, id, m.slot, 0, kids);
        members_[static_cast<std::size_t>(id)].children = std::move(kids);
        members_[static_cast<std::size_t>(id)].built = true;
    }
    return members_[static_cast<std::size_t>(id)].children;
}

void MemoryModel::makeMembers(const QJsonValue& v, int parent, int slot, int from,
                              std::vector<int>& out) const {
    auto add = [&](int row, QString key, bool isIndex, QJsonValue value) {
        Member m;
        m.parent = parent;
        m.slot = slot;
        m.row = row;
        m.key = std::move(key);
        m.isIndex = isIndex;
        m.value = std::move(value);
        members_.push_back(std::move(m));
        members_.back().changed = memberChanged(members_.back());
        out.push_back(static_cast<int>(members_.size()) - 1);
    };
    if (v.isObject()) {
        const QJsonObject o = v.toObject();
        int row = 0;
        for (auto it = o.begin(); it != o.end(); ++it, ++row)
            if (row >= from) add(row, it.key(), false, it.value());
    } else if (v.isArray()) {
        const QJsonArray a = v.toArray();
        for (int i = from; i < static_cast<int>(a.size()); ++i) add(i, QString::number(i), true, a.at(i));
    }
}

bool MemoryModel::memberChanged(const Member& m) const {
    auto it = variables_.find(m.slot);
    if (it == variables_.end() || !it->second.changedNow) return false;
    // The value at the same path before the tick: a key that was not there is a change.
    std::vector<const Member*> chain;
    for (const Member* p = &m;; p = &members_[static_cast<std::size_t>(p->parent)]) {
        chain.push_back(p);
        if (p->parent < 0) break;
    }
    QJsonValue before = it->second.before;
    for (auto c = chain.rbegin(); c != chain.rend(); ++c) {
        if ((*c)->isIndex)
            before = before.isArray() ? before.toArray().at((*c)->row) : QJsonValue(QJsonValue::Undefined);
        else
            before =
                before.isObject() ? before.toObject().value((*c)->key) : QJsonValue(QJsonValue::Undefined);
    }
    return before != m.value;
}

QString MemoryModel::memberPath(int id) const {
    QString path;
    int top = -1;
    for (int p = id; p >= 0; p = members_[static_cast<std::size_t>(p)].parent) {
        const Member& m = members_[static_cast<std::size_t>(p)];
        path.prepend(m.isIndex ? QStringLiteral("[%1]").arg(m.key) : QStringLiteral(".") + m.key);
        top = m.slot;
    }
    const Build* b = session_->build();
    if (!b || top < 0 || top >= static_cast<int>(b->program.slotNames.size())) return path;
    return qs(b->program.slotNames[static_cast<std::size_t>(top)]) + path;
}

QModelIndex MemoryModel::memberIndex(int id, int column) const {
    return createIndex(members_[static_cast<std::size_t>(id)].row, column, quintptr(id + 1));
}

void MemoryModel::updateMembers(const QModelIndex& parent, const QJsonValue& value, int slot, int parentId) {
    // Looked up each time: making members grows members_.
    auto kids = [&]() -> std::vector<int>& {
        return parentId < 0 ? variables_[slot].children
                            : members_[static_cast<std::size_t>(parentId)].children;
    };
    const bool isArray = value.isArray();
    const QJsonObject object = value.toObject();
    const QJsonArray array = value.toArray();
    const QStringList keys = value.isObject() ? object.keys() : QStringList();
    const int count = isArray ? static_cast<int>(array.size()) : static_cast<int>(keys.size());
    const int had = static_cast<int>(kids().size());
    // The rows whose key is still there in the same place are kept (and stay expanded).
    int kept = 0;
    while (kept < had && kept < count) {
        const Member& m = members_[static_cast<std::size_t>(kids()[static_cast<std::size_t>(kept)])];
        if (m.isIndex != isArray || (!isArray && m.key != keys[kept])) break;
        ++kept;
    }
    if (kept < had) {
        beginRemoveRows(parent, kept, had - 1);
        kids().resize(static_cast<std::size_t>(kept));
        endRemoveRows();
    }
    for (int r = 0; r < kept; ++r) {
        const int id = kids()[static_cast<std::size_t>(r)];
        members_[static_cast<std::size_t>(id)].value = isArray ? array.at(r) : object.value(keys[r]);
        if (members_[static_cast<std::size_t>(id)].built)
            updateMembers(memberIndex(id, 0), members_[static_cast<std::size_t>(id)].value, slot, id);
    }
    if (count > kept) {
        beginInsertRows(parent, kept, count - 1);
        std::vector<int> fresh;
        makeMembers(value, parentId, slot, kept, fresh);
        kids().insert(kids().end(), fresh.begin(), fresh.end());
        endInsertRows();
    }
}

void MemoryModel::refreshFlags(int slot, int parentId) {
    const std::vector<int> ids =
        parentId < 0 ? variables_[slot].children : members_[static_cast<std::size_t>(parentId)].children;
    if (ids.empty()) return;
    for (int id : ids)
        members_[static_cast<std::size_t>(id)].changed =
            memberChanged(members_[static_cast<std::size_t>(id)]);
    emit dataChanged(createIndex(0, NameColumn, quintptr(ids.front() + 1)),
                     createIndex(static_cast<int>(ids.size()) - 1, ValueColumn, quintptr(ids.back() + 1)));
    for (int id : ids)
        if (members_[static_cast<std::size_t>(id)].built) refreshFlags(slot, id);
}

void MemoryModel::resetFromDocument() {
    beginResetModel();
    const Build* b = session_->build();
    rows_ = b ? static_cast<int>(b->program.slotNames.size()) : 0;
    changed_.assign(static_cast<std::size_t>(rows_), 0);
    changedSlots_.clear();
    hasPending_.assign(static_cast<std::size_t>(rows_), 0);
    pendingValue_.assign(static_cast<std::size_t>(rows_), 0.0);
    pendingText_.assign(session_->isJavaScript() ? static_cast<std::size_t>(rows_) : 0, QString());
    pendingSlots_.clear();
    members_.clear();
    variables_.clear();
    if (b) {
        for (const auto& [slot, v] : session_->shownChanges())
            if (slot >= 0 && slot < rows_) changed_[slot] = 1, changedSlots_.push_back(slot);
        for (const auto& [slot, t] : session_->shownTextChanges())
            if (slot >= 0 && slot < rows_ && !changed_[slot])
                changed_[slot] = 1, changedSlots_.push_back(slot);
        for (const auto& [slot, v] : session_->pendingWrites())
            if (slot >= 0 && slot < rows_)
                hasPending_[slot] = 1, pendingValue_[slot] = v, pendingSlots_.push_back(slot);
        for (const auto& [slot, t] : session_->pendingTexts())
            if (slot >= 0 && slot < static_cast<int>(pendingText_.size()) && !hasPending_[slot])
                hasPending_[slot] = 1, pendingText_[slot] = qs(t), pendingSlots_.push_back(slot);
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
    for (const auto& [slot, t] : session_->shownTextChanges())
        if (slot >= 0 && slot < rows_ && !changed_[slot]) changed_[slot] = 1, changedSlots_.push_back(slot);
    for (int s : pendingSlots_) hasPending_[s] = 0;
    pendingSlots_.clear();
    for (const auto& [slot, v] : session_->pendingWrites())
        if (slot >= 0 && slot < rows_) {
            if (!hasPending_[slot]) pendingSlots_.push_back(slot);
            hasPending_[slot] = 1;
            pendingValue_[slot] = v;
        }
    for (const auto& [slot, t] : session_->pendingTexts())
        if (slot >= 0 && slot < static_cast<int>(pendingText_.size())) {
            if (!hasPending_[slot]) pendingSlots_.push_back(slot);
            hasPending_[slot] = 1;
            pendingText_[slot] = qs(t);
        }
    if (rows_ == 0) return;
    // One signal for the whole range: views repaint their viewport once, whatever the memory size. The
    // scope column never changes, so it is left out.
    emit dataChanged(index(0, NameColumn), index(rows_ - 1, ValueColumn),
                     {Qt::DisplayRole, Qt::EditRole, Qt::FontRole, Qt::BackgroundRole, Qt::DecorationRole,
                      Qt::ToolTipRole, ChangedRole, PendingRole, NumberRole, ValueTextRole, KindRole});
    if (variables_.empty()) return;

    // The members made so far follow the new values. Slots first: views may ask for more while rows move.
    std::vector<int> tracked;
    tracked.reserve(variables_.size());
    for (const auto& [slot, v] : variables_) tracked.push_back(slot);
    std::optional<std::vector<std::string>> before; // read once, when a tick changed an object
    for (int slot : tracked) {
        Variable& var = variables_[slot];
        const bool wasChanged = var.changedNow;
        var.changedNow = changed_[static_cast<std::size_t>(slot)];
        std::string text = slotText(slot);
        const bool textChanged = text != var.text;
        if (!textChanged && !wasChanged && !var.changedNow) continue;
        var.before = QJsonValue(QJsonValue::Undefined);
        if (var.changedNow && session_->shownTick() > 0) {
            if (!before) before = session_->textsAt(session_->shownTick() - 1);
            if (slot < static_cast<int>(before->size()))
                var.before = valuetext::parse((*before)[static_cast<std::size_t>(slot)])
                                 .value_or(QJsonValue(QJsonValue::Undefined));
        }
        if (textChanged) {
            var.text = std::move(text);
            var.value = valuetext::parse(var.text).value_or(QJsonValue(QJsonValue::Undefined));
            const QJsonValue value = var.value;
            updateMembers(index(slot, 0), value, slot, -1);
        }
        refreshFlags(slot, -1);
    }
}

void MemoryModel::refreshPending() {
    std::vector<int> touched = pendingSlots_;
    for (int s : pendingSlots_) hasPending_[s] = 0;
    pendingSlots_.clear();
    auto mark = [&](int slot) {
        if (!hasPending_[slot]) pendingSlots_.push_back(slot), touched.push_back(slot);
        hasPending_[slot] = 1;
    };
    for (const auto& [slot, v] : session_->pendingWrites())
        if (slot >= 0 && slot < rows_) mark(slot), pendingValue_[slot] = v;
    for (const auto& [slot, t] : session_->pendingTexts())
        if (slot >= 0 && slot < static_cast<int>(pendingText_.size())) mark(slot), pendingText_[slot] = qs(t);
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

QModelIndex MemoryModel::indexOfPath(const QString& path, int column) const {
    // `name`, then `.key` or `[i]` steps.
    qsizetype end = 0;
    while (end < path.size() && path[end] != QLatin1Char('.') && path[end] != QLatin1Char('[')) ++end;
    const int slot = rowOf(path.left(end));
    if (slot < 0) return {};
    QModelIndex at = index(slot, 0);
    for (qsizetype i = end; i < path.size() && at.isValid();) {
        const bool isIndex = path[i] == QLatin1Char('[');
        qsizetype j = i + 1;
        while (j < path.size() && path[j] != QLatin1Char('.') && path[j] != QLatin1Char('[') &&
               path[j] != QLatin1Char(']'))
            ++j;
        const QString key = path.mid(i + 1, j - i - 1);
        i = isIndex && j < path.size() ? j + 1 : j;
        QModelIndex found;
        for (int r = 0, n = rowCount(at); r < n && !found.isValid(); ++r) {
            const QModelIndex c = index(r, 0, at);
            const Member& m = members_[c.internalId() - 1];
            if (m.isIndex == isIndex && m.key == key) found = c;
        }
        at = found;
    }
    return at.isValid() ? at.siblingAtColumn(column) : QModelIndex();
}

QVariant MemoryModel::memberData(const Member& m, int id, int column, int role) const {
    switch (role) {
    case SlotRole:
        return m.slot;
    case ChangedRole:
        return m.changed;
    case IsStateRole:
        return false;
    case NumberRole:
        return m.value.isDouble() ? QVariant(m.value.toDouble()) : QVariant();
    case ValueTextRole:
        return valuetext::textOf(m.value);
    case KindRole:
        return valuetext::kindName(valuetext::kindOf(m.value));
    case PathRole:
        return memberPath(id);
    case PendingRole:
        return {};
    default:
        break;
    }
    if ((role == Qt::BackgroundRole) && m.changed && column != ScopeColumn) return QBrush(kChangedBackground);
    if (role == Qt::FontRole && m.changed && column != ScopeColumn) {
        QFont f;
        f.setBold(true);
        return f;
    }
    switch (column) {
    case NameColumn:
        if (role == Qt::DisplayRole) return m.isIndex ? QStringLiteral("[%1]").arg(m.key) : m.key;
        if (role == Qt::DecorationRole) return m.changed ? changedIcon() : blankIcon();
        if (role == Qt::ToolTipRole) return memberPath(id);
        break;
    case ValueColumn:
        if (role == Qt::DisplayRole || role == Qt::EditRole)
            return valuetext::shortened(valuetext::textOf(m.value));
        if (role == Qt::ToolTipRole) {
            QString tip =
                memberPath(id) + QStringLiteral(": ") + valuetext::kindName(valuetext::kindOf(m.value));
            if (m.changed) tip += QStringLiteral(". ") + tr("Changed in tick %1.").arg(session_->shownTick());
            return tip;
        }
        break;
    case ScopeColumn:
        if (role == Qt::ForegroundRole) return QBrush(QColor(110, 110, 110));
        break;
    default:
        break;
    }
    return {};
}

bool MemoryModel::isStateRow(int row) const {
    const Build* b = session_->build();
    return b && row >= 0 && row < rows_ && row < static_cast<int>(b->program.slotNames.size()) &&
           row < static_cast<int>(session_->tree().nodes.size());
}

QVariant MemoryModel::data(const QModelIndex& index, int role) const {
    const Build* b = session_->build();
    if (!b || !index.isValid()) return {};
    if (index.internalId() != 0) {
        const int id = static_cast<int>(index.internalId()) - 1;
        if (id >= static_cast<int>(members_.size())) return {};
        return memberData(members_[static_cast<std::size_t>(id)], id, index.column(), role);
    }
    if (index.row() >= rows_) return {};
    const int slot = index.row();
    const Program& prog = b->program;
    // A repaint can come between a new document and this model's reset: never read past the new program.
    if (slot >= static_cast<int>(prog.slotNames.size()) || slot >= static_cast<int>(changed_.size()))
        return {};
    const bool isState = slot < static_cast<int>(session_->tree().nodes.size());
    const bool isText = session_->isTextSlot(slot);
    const std::vector<double>& mem = session_->shownMemory();
    const double value = slot < static_cast<int>(mem.size()) ? mem[slot] : prog.initial[slot];
    const std::string text = isText ? slotText(slot) : std::string();
    const bool changed = changed_[slot];
    const bool pending = hasPending_[slot];
    const QString pendingText = !pending ? QString()
                                : isText ? pendingText_[static_cast<std::size_t>(slot)]
                                         : number(pendingValue_[slot]);

    switch (role) {
    case SlotRole:
        return slot;
    case ChangedRole:
        return changed;
    case PendingRole:
        return !pending ? QVariant() : isText ? QVariant(pendingText) : QVariant(pendingValue_[slot]);
    case IsStateRole:
        return isState;
    case NumberRole:
        if (isText) {
            if (valuetext::kindOf(text) != valuetext::Kind::Number) return {};
            return std::strtod(text.c_str(), nullptr);
        }
        return value;
    case ValueTextRole:
        return isText ? qs(text) : number(value);
    case KindRole:
        return isText ? valuetext::kindName(valuetext::kindOf(text)) : QStringLiteral("number");
    case PathRole:
        return qs(prog.slotNames[slot]);
    default:
        break;
    }

    switch (index.column()) {
    case NameColumn:
        if (role == Qt::DisplayRole) return qs(prog.slotNames[slot]);
        if (role == Qt::DecorationRole) return changed ? changedIcon() : blankIcon();
        if (role == Qt::FontRole && changed) {
            QFont f;
            f.setBold(true);
            return f;
        }
        if (role == Qt::BackgroundRole && changed) return QBrush(kChangedBackground);
        if (role == Qt::ToolTipRole) // the full name, which a narrow column elides
            return isState ? tr("%1: the state of node %2 (0 RUNNING, 1 SUCCESS, 2 FAILURE, 3 UNDEFINED)")
                                 .arg(qs(prog.slotNames[slot]), qs(session_->tree().nodes[slot].name))
                           : qs(prog.slotNames[slot]);
        break;
    case ValueColumn:
        if (role == Qt::DisplayRole) {
            QString shown = isText ? rowText(text) : number(value);
            if (isState) shown += QStringLiteral(" (%1)").arg(statecolors::name(stateFromValue(value)));
            if (pending)
                shown += QStringLiteral(" \u2192 %1 ").arg(valuetext::shortened(pendingText, 100)) +
                         tr("(next tick)");
            return shown;
        }
        if (role == Qt::EditRole) {
            if (isText) return pending ? pendingText : qs(text);
            return number(pending ? pendingValue_[slot] : value);
        }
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
            QString tip =
                isText ? valuetext::kindName(valuetext::kindOf(text)) + QStringLiteral(".") : QString();
            auto add = [&tip](const QString& more) {
                tip += (tip.isEmpty() ? QString() : QStringLiteral(" ")) + more;
            };
            if (changed) add(tr("Changed in tick %1.").arg(session_->shownTick()));
            if (pending)
                add(tr("%1 is written before the next tick.").arg(valuetext::shortened(pendingText, 100)));
            else if (session_->runnable())
                add(isText ? tr("Double-click to set a value for the next tick (5, 'text', true, {x: 1}, "
                                "[1, 2], ROS.std_msgs.Float32()).")
                           : tr("Double-click to set a value for the next tick."));
            return tip;
        }
        break;
    case ScopeColumn:
        if (role == Qt::DisplayRole)
            return isState ? tr("state")
                           : (slot < static_cast<int>(prog.slotScope.size()) ? qs(prog.slotScope[slot])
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
    Qt::ItemFlags f = QAbstractItemModel::flags(index);
    if (index.isValid() && index.internalId() == 0 && index.column() == ValueColumn && session_->runnable())
        f |= Qt::ItemIsEditable;
    return f;
}

bool MemoryModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid() || index.internalId() != 0 ||
        index.column() != ValueColumn || index.row() >= rows_ || !session_->runnable())
        return false;
    const int slot = index.row();
    if (session_->isTextSlot(slot)) {
        const QString text = value.toString().trimmed();
        std::string error;
        const std::optional<std::string> v = evaluateJsLiteral(text.toStdString(), error);
        if (!v) {
            emit editRejected(text, qs(error));
            return false;
        }
        session_->writeText(slot, *v);
        refreshPending();
        emit textWritten(slot, qs(*v));
        return true;
    }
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
        emit editRejected(text, tr("not a number"));
        return false;
    }
    session_->writeVariable(slot, *v);
    refreshPending();
    emit variableWritten(slot, *v);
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
    if (sourceParent.isValid()) return true; // a member: shown when its variable is
    if (!showState_) {
        const auto* memory = qobject_cast<const MemoryModel*>(sourceModel());
        if (memory ? memory->isStateRow(sourceRow)
                   : sourceModel()->index(sourceRow, 0, sourceParent).data(MemoryModel::IsStateRole).toBool())
            return false;
    }
    return QSortFilterProxyModel::filterAcceptsRow(sourceRow, sourceParent);
}

bool MemoryFilterModel::lessThan(const QModelIndex& left, const QModelIndex& right) const {
    if (left.parent().isValid()) return left.row() < right.row(); // members keep their object's order
    if (left.column() == MemoryModel::ValueColumn) {
        // Numbers by value, before the values that are not numbers (JavaScript memory), those by text.
        const QVariant a = left.data(MemoryModel::NumberRole), b = right.data(MemoryModel::NumberRole);
        if (a.isValid() && b.isValid()) return a.toDouble() < b.toDouble();
        if (a.isValid() != b.isValid()) return a.isValid();
        return left.data(MemoryModel::ValueTextRole).toString() <
               right.data(MemoryModel::ValueTextRole).toString();
    }
    return QSortFilterProxyModel::lessThan(left, right);
}

} // namespace tp::ui
