#include "outline_panel.h"

#include "document_session.h"
#include "outline_model.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QTreeView>
#include <QVBoxLayout>

namespace tp::ui {

OutlinePanel::OutlinePanel(DocumentSession* session, QWidget* parent)
    : QWidget(parent), session_(session), model_(new OutlineModel(session, this)),
      proxy_(new QSortFilterProxyModel(this)), filter_(new QLineEdit(this)), view_(new QTreeView(this)) {
    setObjectName("outlinePanel");
    filter_->setObjectName("outlineFilter");
    filter_->setPlaceholderText(tr("Filter by name"));
    filter_->setClearButtonEnabled(true);
    view_->setObjectName("outlineView");
    // Filtering keeps the ancestors of every match, so a match is seen where it is in the tree.
    proxy_->setRecursiveFilteringEnabled(true);
    proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
    proxy_->setFilterKeyColumn(OutlineModel::Name);
    proxy_->setSourceModel(model_);
    view_->setModel(proxy_);
    view_->setUniformRowHeights(true); // what keeps 100,000 rows quick
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    view_->setAllColumnsShowFocus(true);
    view_->header()->setStretchLastSection(true);
    view_->header()->setSectionResizeMode(OutlineModel::Name, QHeaderView::Interactive);
    view_->setColumnWidth(OutlineModel::Name, 170);
    view_->setColumnWidth(OutlineModel::Kind, 90);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->setSpacing(2);
    layout->addWidget(filter_);
    layout->addWidget(view_);

    connect(filter_, &QLineEdit::textChanged, this, &OutlinePanel::setFilter);
    connect(view_->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) {
                if (syncing_ || !current.isValid()) return;
                const int node = current.data(OutlineModel::TreeNodeRole).toInt();
                if (node >= 0 && node != session_->selectedNode()) session_->select(node);
            });
    connect(session_, &DocumentSession::selectionChanged, this, &OutlinePanel::showSelection);
    // The rows are made again: open the first levels and the selected node's row.
    connect(model_, &QAbstractItemModel::modelReset, this, [this] {
        expandFirstLevels();
        showSelection(session_->selectedNode());
    });
    // The marks follow the shown tick; only the rows on screen are painted again.
    connect(session_, &DocumentSession::tickChanged, view_->viewport(), qOverload<>(&QWidget::update));
    expandFirstLevels();
}

void OutlinePanel::expandFirstLevels() {
    if (!filter_->text().isEmpty()) {
        view_->expandAll(); // only the matches and their ancestors are left
        return;
    }
    // Two levels: the root and its children's rows. expandToDepth would walk every row of a big tree.
    const QModelIndex root = proxy_->index(0, 0);
    if (root.isValid()) view_->expand(root);
}

void OutlinePanel::setFilter(const QString& text) {
    proxy_->setFilterFixedString(text);
    expandFirstLevels();
    showSelection(session_->selectedNode());
}

void OutlinePanel::showSelection(int treeNode) {
    const QModelIndex index = proxy_->mapFromSource(model_->indexForNode(treeNode));
    syncing_ = true;
    if (index.isValid()) {
        view_->setCurrentIndex(index); // opens nothing by itself: scrollTo expands the ancestors
        view_->scrollTo(index);
    } else {
        view_->selectionModel()->clearSelection();
    }
    syncing_ = false;
}

} // namespace tp::ui
