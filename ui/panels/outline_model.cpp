#include "outline_model.h"

#include "colors.h"
#include "document_session.h"
#include "node_type.h"

#include <QPainter>
#include <QPixmap>

namespace tp::ui {
namespace {

// The state mark: a filled disc in the state's colour, hollow when the shown tick did not reach the node.
QPixmap stateMark(State s, bool ticked) {
    static QPixmap cache[4][2];
    QPixmap& pm = cache[static_cast<int>(s) & 3][ticked ? 1 : 0];
    if (pm.isNull()) {
        pm = QPixmap(12, 12);
        pm.fill(Qt::transparent);
        QPainter p(&pm);
        p.setRenderHint(QPainter::Antialiasing);
        const QColor c = colors::state(s);
        p.setPen(QPen(c.darker(120), 1.5));
        p.setBrush(ticked ? c : QColor(Qt::transparent));
        p.drawEllipse(QRectF(1.5, 1.5, 9, 9));
    }
    return pm;
}

QString stateWords(State s) {
    switch (s) {
    case State::Running:
        return OutlineModel::tr("running");
    case State::Success:
        return OutlineModel::tr("success");
    case State::Failure:
        return OutlineModel::tr("failure");
    case State::Undefined:
        break;
    }
    return OutlineModel::tr("not run yet");
}

} // namespace

OutlineModel::OutlineModel(DocumentSession* session, QObject* parent)
    : QAbstractItemModel(parent), session_(session) {
    auto changed = [this] {
        beginResetModel();
        reset();
        endResetModel();
    };
    connect(session_, &DocumentSession::documentChanged, this, changed);
    connect(session_, &DocumentSession::viewChanged, this, changed);
    reset();
}

void OutlineModel::reset() {
    const ViewTree& view = session_->viewTree();
    const int n = static_cast<int>(view.items.size());
    top_.clear();
    row_.assign(n, 0);
    byNode_.assign(session_->hasDocument() ? session_->tree().nodes.size() : 0, -1);
    for (int i = 0; i < n; ++i) {
        const ViewItem& item = view.items[i];
        if (item.parent < 0) row_[i] = static_cast<int>(top_.size()), top_.push_back(i);
        for (int k = 0; k < static_cast<int>(item.children.size()); ++k) row_[item.children[k]] = k;
        const int node = item.kind == ViewItem::Kind::Node ? item.index : item.node; // -1: Broken
        if (node >= 0 && node < static_cast<int>(byNode_.size())) byNode_[node] = i;
    }
}

QModelIndex OutlineModel::index(int row, int column, const QModelIndex& parent) const {
    if (row < 0 || column < 0 || column >= ColumnCount) return {};
    const std::vector<int>& rows =
        parent.isValid() ? session_->viewTree().items[itemOf(parent)].children : top_;
    if (row >= static_cast<int>(rows.size())) return {};
    return createIndex(row, column, static_cast<quintptr>(rows[row]));
}

QModelIndex OutlineModel::parent(const QModelIndex& child) const {
    if (!child.isValid()) return {};
    const int p = session_->viewTree().items[itemOf(child)].parent;
    return p < 0 ? QModelIndex() : createIndex(row_[p], 0, static_cast<quintptr>(p));
}

int OutlineModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid()) return static_cast<int>(top_.size());
    if (parent.column() != 0) return 0;
    return static_cast<int>(session_->viewTree().items[itemOf(parent)].children.size());
}

int OutlineModel::columnCount(const QModelIndex&) const {
    return ColumnCount;
}

QVariant OutlineModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    const ViewItem& item = session_->viewTree().items[itemOf(index)];
    const Tree& tree = session_->tree();
    if (item.kind == ViewItem::Kind::Broken) {
        // A child the file names that could not be made: its name, "error", and the reason on hover.
        const BrokenChild& b = tree.broken[item.index];
        if (role == TreeNodeRole) return -1;
        if (role == Qt::DisplayRole && index.column() == Name) return QString::fromStdString(b.name);
        if (role == Qt::DisplayRole && index.column() == Kind) return tr("error");
        if (role == Qt::ToolTipRole) return QString::fromStdString(b.problem);
        if (role == Qt::ForegroundRole) return QColor(colors::state(State::Failure)).darker(130);
        return {};
    }
    const bool hidden = item.kind == ViewItem::Kind::Instance;
    const int node = hidden ? item.node : item.index;
    if (role == TreeNodeRole) return node;
    const TemplateInstance* inst = nullptr;
    if (hidden)
        inst = &tree.instances[item.index];
    else if (node >= 0 && tree.nodes[node].instance >= 0)
        inst = &tree.instances[tree.nodes[node].instance];
    switch (role) {
    case Qt::DisplayRole:
        switch (index.column()) {
        case Name:
            return QString::fromStdString(hidden ? inst->name : tree.nodes[node].name);
        case Kind: {
            QString kind = hidden ? tr("<%1>").arg(QString::fromStdString(inst->templateName))
                                  : QString::fromStdString(std::string(nodeTypeName(tree.nodes[node].type)));
            if (item.collapsed) kind += tr(" (%n hidden)", nullptr, item.hiddenCount);
            return kind;
        }
        case Template:
            return inst ? QString::fromStdString(inst->templateName) : QString();
        }
        break;
    case Qt::DecorationRole:
        if (index.column() == Name && node >= 0)
            return stateMark(session_->shownState(node), session_->tickedInShownTick(node));
        break;
    case Qt::ToolTipRole:
        if (node >= 0) {
            QString tip = tr("%1 — %2 at tick %3%4")
                              .arg(index.siblingAtColumn(Name).data().toString(),
                                   stateWords(session_->shownState(node)))
                              .arg(session_->shownTick())
                              .arg(session_->tickedInShownTick(node) ? QString() : tr(" (not ticked)"));
            if (inst)
                tip +=
                    tr("\nin templated node %1 (template %2)")
                        .arg(QString::fromStdString(inst->name), QString::fromStdString(inst->templateName));
            return tip;
        }
        break;
    default:
        break;
    }
    return {};
}

QVariant OutlineModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
    case Name:
        return tr("Name");
    case Kind:
        return tr("Kind");
    case Template:
        return tr("Template");
    }
    return {};
}

QModelIndex OutlineModel::indexForNode(int treeNode) const {
    if (!session_->hasDocument()) return {};
    const Tree& tree = session_->tree();
    // A member of a hidden templated node, or a node below a collapsed one, shows as its drawn ancestor.
    for (int v = treeNode; v >= 0 && v < static_cast<int>(byNode_.size()); v = tree.nodes[v].parent)
        if (const int item = byNode_[v]; item >= 0)
            return createIndex(row_[item], 0, static_cast<quintptr>(item));
    return {};
}

} // namespace tp::ui
