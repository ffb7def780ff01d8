#include "memory_panel.h"

#include "document_session.h"
#include "memory_model.h"
#include "memory_name_delegate.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QTableView>
#include <QTreeView>
#include <QVBoxLayout>

namespace tp::ui {

MemoryPanel::MemoryPanel(DocumentSession* session, QWidget* parent)
    : QWidget(parent), session_(session), model_(new MemoryModel(session, this)),
      proxy_(new MemoryFilterModel(this)), filter_(new QLineEdit(this)),
      showState_(new QCheckBox(tr("Show __STATE__ variables"), this)), view_(new QTableView(this)),
      tree_(new QTreeView(this)), status_(new QLabel(this)) {
    proxy_->setSourceModel(model_);

    filter_->setPlaceholderText(tr("Filter variables"));
    filter_->setClearButtonEnabled(true);
    showState_->setToolTip(tr("The state of every node is a variable too: __STATE__<node>"));

    view_->setModel(proxy_);
    view_->setSortingEnabled(true);
    view_->sortByColumn(-1, Qt::AscendingOrder); // memory order (declaration order) until a header is clicked
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked);
    view_->setWordWrap(false);
    view_->verticalHeader()->hide();
    // Fixed row heights: no per-row size hints to compute for 10,000 variables.
    view_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    view_->verticalHeader()->setDefaultSectionSize(view_->fontMetrics().height() + 6);
    // Fixed widths, never "resize to contents": that would measure 10,000 rows. The names take the room
    // (numbers are short); long ones (nested template members) keep their distinct ends.
    view_->setTextElideMode(Qt::ElideMiddle);
    view_->setItemDelegateForColumn(MemoryModel::NameColumn, new MemoryNameDelegate(view_));
    view_->horizontalHeader()->setStretchLastSection(false);
    view_->horizontalHeader()->setSectionResizeMode(MemoryModel::NameColumn, QHeaderView::Stretch);
    view_->setColumnWidth(MemoryModel::ValueColumn, 110);
    view_->setColumnWidth(MemoryModel::ScopeColumn, 70);

    tree_->setModel(proxy_);
    tree_->setSortingEnabled(true);
    tree_->sortByColumn(-1, Qt::AscendingOrder);
    tree_->setSelectionBehavior(QAbstractItemView::SelectRows);
    tree_->setEditTriggers(view_->editTriggers());
    tree_->setWordWrap(false);
    tree_->setUniformRowHeights(true); // no per-row size hints, as in the table
    tree_->setTextElideMode(Qt::ElideMiddle);
    tree_->setItemDelegateForColumn(MemoryModel::NameColumn, new MemoryNameDelegate(tree_));
    tree_->setAllColumnsShowFocus(true);
    // The values take the room here: objects are long, and names are short members under their variable.
    tree_->setIndentation(14);
    tree_->header()->setStretchLastSection(false);
    tree_->header()->setSectionResizeMode(MemoryModel::ValueColumn, QHeaderView::Stretch);
    tree_->setColumnWidth(MemoryModel::NameColumn, 180);
    tree_->setColumnWidth(MemoryModel::ScopeColumn, 60);
    tree_->hide();

    status_->setMargin(2);
    status_->setWordWrap(true);

    auto* top = new QHBoxLayout;
    top->addWidget(filter_, 1);
    top->addWidget(showState_);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addLayout(top);
    layout->addWidget(view_, 1);
    layout->addWidget(tree_, 1);
    layout->addWidget(status_);

    connect(filter_, &QLineEdit::textChanged, this, [this](const QString& t) {
        proxy_->setNameFilter(t);
        updateStatus();
    });
    connect(showState_, &QCheckBox::toggled, this, [this](bool on) {
        proxy_->setShowStateVariables(on);
        updateStatus();
    });
    connect(model_, &MemoryModel::editRejected, this, [this](const QString& text, const QString& reason) {
        rejected_ = text;
        rejectedReason_ = reason;
        updateStatus();
    });
    connect(model_, &MemoryModel::variableWritten, this, [this] {
        rejected_ = QString();
        updateStatus();
    });
    connect(model_, &MemoryModel::textWritten, this, [this] {
        rejected_ = QString();
        updateStatus();
    });
    connect(model_, &QAbstractItemModel::modelReset, this, &MemoryPanel::updateStatus);
    connect(session_, &DocumentSession::documentChanged, this, &MemoryPanel::chooseView);
    connect(session_, &DocumentSession::tickChanged, this, [this] {
        rejected_.clear();
        updateStatus();
    });
    chooseView();
    updateStatus();
}

void MemoryPanel::chooseView() {
    const bool tree = session_->isJavaScript();
    const bool focused = view_->hasFocus() || tree_->hasFocus();
    view_->setVisible(!tree);
    tree_->setVisible(tree);
    if (focused) currentView()->setFocus();
}

QAbstractItemView* MemoryPanel::currentView() const {
    if (session_->isJavaScript()) return tree_;
    return view_;
}

QModelIndex MemoryPanel::indexOfPath(const QString& path, int column) const {
    return proxy_->mapFromSource(model_->indexOfPath(path, column));
}

int MemoryPanel::rowCount() const {
    return proxy_->rowCount();
}

QModelIndex MemoryPanel::indexOf(const QString& name, int column) const {
    const int row = model_->rowOf(name);
    if (row < 0) return {};
    return proxy_->mapFromSource(model_->index(row, column));
}

QString MemoryPanel::statusText() const {
    return status_->text();
}

void MemoryPanel::updateStatus() {
    if (!rejected_.isNull()) {
        status_->setText(session_->isJavaScript() && rejectedReason_ != tr("not a number")
                             ? tr("\u201c%1\u201d is not a value (%2): nothing was written")
                                   .arg(rejected_, rejectedReason_)
                             : tr("\u201c%1\u201d is not a number: nothing was written").arg(rejected_));
        status_->setStyleSheet(QStringLiteral("QLabel { color: #a01010; }"));
        return;
    }
    status_->setStyleSheet({});
    const int shown = proxy_->rowCount(), all = model_->rowCount();
    QString text =
        shown == all ? tr("%1 variables").arg(all) : tr("%1 of %2 variables shown").arg(shown).arg(all);
    if (!proxy_->showStateVariables() && session_->hasDocument())
        text += QStringLiteral(" (") + tr("%1 __STATE__ hidden").arg(session_->tree().nodes.size()) +
                QStringLiteral(")");
    text += QStringLiteral(" \u00b7 ") + tr("tick %1").arg(session_->shownTick());
    const auto pending = session_->pendingCount();
    if (pending > 0) text += QStringLiteral(" \u00b7 ") + tr("%1 queued for the next tick").arg(pending);
    status_->setText(text);
}

} // namespace tp::ui
