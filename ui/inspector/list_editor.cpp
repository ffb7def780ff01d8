#include "list_editor.h"

#include "row_buttons.h"

#include <QHBoxLayout>
#include <QListWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace tp::ui {

ListEditor::ListEditor(const QString& name, QWidget* parent) : QWidget(parent) {
    setObjectName(name);
    list_ = new QListWidget(this);
    list_->setObjectName(name + QStringLiteral(".list"));
    list_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked);
    const RowButtons rowButtons =
        makeRowButtons(this, name,
                       {tr("Add an item"), tr("Remove the selected item"), tr("Move the selected item up"),
                        tr("Move the selected item down")});
    add_ = rowButtons.add;
    remove_ = rowButtons.remove;
    up_ = rowButtons.up;
    down_ = rowButtons.down;
    auto* buttons = new QVBoxLayout;
    buttons->setSpacing(0);
    for (QToolButton* b : {add_, remove_, up_, down_}) buttons->addWidget(b);
    buttons->addStretch();
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(list_, 1, Qt::AlignTop);
    row->addLayout(buttons);

    connect(add_, &QToolButton::clicked, this, &ListEditor::addItem);
    connect(remove_, &QToolButton::clicked, this, &ListEditor::removeCurrent);
    connect(up_, &QToolButton::clicked, this, [this] { moveCurrent(-1); });
    connect(down_, &QToolButton::clicked, this, [this] { moveCurrent(+1); });
    connect(list_, &QListWidget::itemChanged, this, &ListEditor::itemEdited);
    connect(list_, &QListWidget::currentRowChanged, this, &ListEditor::updateButtons);
    // An added item left empty (the editor closed without text) is dropped again.
    connect(list_->itemDelegate(), &QAbstractItemDelegate::closeEditor, this, [this] {
        for (int i = list_->count() - 1; i >= 0; --i)
            if (list_->item(i)->text().trimmed().isEmpty()) delete list_->takeItem(i);
        updateButtons();
    });
    updateButtons();
}

void ListEditor::setItems(const QStringList& items) {
    filling_ = true;
    list_->clear();
    for (const QString& s : items) {
        auto* item = new QListWidgetItem(s, list_);
        item->setFlags(item->flags() | Qt::ItemIsEditable);
    }
    shown_ = items;
    filling_ = false;
    updateButtons();
}

QStringList ListEditor::items() const {
    QStringList out;
    for (int i = 0; i < list_->count(); ++i)
        if (const QString t = list_->item(i)->text().trimmed(); !t.isEmpty()) out << t;
    return out;
}

void ListEditor::addItem() {
    filling_ = true;
    auto* item = new QListWidgetItem(QString(), list_);
    item->setFlags(item->flags() | Qt::ItemIsEditable);
    filling_ = false;
    list_->setCurrentItem(item);
    list_->setFocus();
    list_->editItem(item);
}

void ListEditor::removeCurrent() {
    const int row = list_->currentRow();
    if (row < 0) return;
    delete list_->takeItem(row);
    emitIfChanged();
}

void ListEditor::moveCurrent(int delta) {
    const int row = list_->currentRow(), to = row + delta;
    if (row < 0 || to < 0 || to >= list_->count()) return;
    filling_ = true;
    QListWidgetItem* item = list_->takeItem(row);
    list_->insertItem(to, item);
    list_->setCurrentRow(to);
    filling_ = false;
    emitIfChanged();
}

void ListEditor::itemEdited(QListWidgetItem*) {
    // An item edited to nothing leaves the list now (items() skips it) and the view when its editor closes.
    if (!filling_) emitIfChanged();
}

void ListEditor::fitHeight() {
    // Room for the items and one more (up to a point): a short list should look short.
    const int row = list_->sizeHintForRow(0) > 0 ? list_->sizeHintForRow(0) : fontMetrics().height() + 4;
    const int rows = std::clamp(list_->count() + 1, 3, 8);
    const int buttons = add_->sizeHint().height() * 4; // as tall as the buttons beside it, at least
    list_->setFixedHeight(std::max(rows * row + 2 * list_->frameWidth() + 4, buttons));
}

void ListEditor::emitIfChanged() {
    updateButtons();
    const QStringList now = items();
    if (now == shown_) return;
    shown_ = now;
    emit changed(now);
}

void ListEditor::updateButtons() {
    fitHeight();
    const int row = list_->currentRow();
    remove_->setEnabled(row >= 0);
    up_->setEnabled(row > 0);
    down_->setEnabled(row >= 0 && row + 1 < list_->count());
}

} // namespace tp::ui
