#include "shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QSet>
#include <QTableWidget>
#include <QVBoxLayout>

namespace tp::ui {

namespace {

struct Row {
    QString menu, command, keys;
};

// "&Undo Rename c to ready\tCtrl+Z" -> "Undo Rename c to ready".
QString plain(QString text) {
    text = text.section(QLatin1Char('\t'), 0, 0);
    text.replace(QStringLiteral("&&"), QStringLiteral("\x01"));
    text.remove(QLatin1Char('&'));
    text.replace(QStringLiteral("\x01"), QStringLiteral("&"));
    if (text.endsWith(QStringLiteral("…"))) text.chop(1);
    return text;
}

QString keysOf(const QAction* a) {
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts())
        if (!k.isEmpty()) keys << k.toString(QKeySequence::NativeText);
    return keys.join(QStringLiteral(", "));
}

void collect(const QMenu* menu, const QString& path, QList<Row>& rows, QSet<const QAction*>& listed) {
    for (QAction* a : menu->actions()) {
        if (a->isSeparator()) continue;
        if (QMenu* sub = a->menu()) {
            collect(sub, path + QStringLiteral(" ▸ ") + plain(sub->title()), rows, listed);
            continue;
        }
        listed.insert(a);
        if (const QString keys = keysOf(a); !keys.isEmpty()) rows.append({path, plain(a->text()), keys});
    }
}

} // namespace

ShortcutsDialog::ShortcutsDialog(QMainWindow* window)
    : QDialog(window), window_(window), table_(new QTableWidget(this)) {
    setObjectName(QStringLiteral("shortcutsDialog"));
    setWindowTitle(tr("Keyboard Shortcuts"));
    table_->setColumnCount(3);
    table_->setHorizontalHeaderLabels({tr("Menu"), tr("Command"), tr("Keys")});
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
    table_->setAlternatingRowColors(true);
    table_->setShowGrid(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->horizontalHeader()->setStretchLastSection(true);
    // The canvas's own keys are read in its keyPressEvent, not actions: said here.
    auto* canvasKeys = new QLabel(
        tr("On the canvas: E expands or hides the selected templated node, C collapses or expands its "
           "subtree; the wheel zooms about the cursor, dragging the background pans."),
        this);
    canvasKeys->setWordWrap(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(table_, 1);
    layout->addWidget(canvasKeys);
    layout->addWidget(buttons);
    resize(560, 620);
}

void ShortcutsDialog::refresh() {
    QList<Row> rows;
    QSet<const QAction*> listed;
    for (QAction* a : window_->menuBar()->actions())
        if (QMenu* m = a->menu()) collect(m, plain(m->title()), rows, listed);
    // Keys of commands in no menu, such as the canvas's E and C. Template tabs' canvases repeat the tree
    // canvas's commands: each command once.
    QSet<QString> seen;
    for (const Row& r : rows) seen.insert(r.command + QLatin1Char('\t') + r.keys);
    for (const QAction* a : window_->findChildren<QAction*>()) {
        if (listed.contains(a) || a->menu()) continue;
        const QString keys = keysOf(a);
        const QString command = plain(a->text());
        if (keys.isEmpty() || seen.contains(command + QLatin1Char('\t') + keys)) continue;
        seen.insert(command + QLatin1Char('\t') + keys);
        rows.append({tr("Canvas"), command, keys});
    }
    table_->setRowCount(static_cast<int>(rows.size()));
    for (int i = 0; i < rows.size(); ++i) {
        table_->setItem(i, 0, new QTableWidgetItem(rows[i].menu));
        table_->setItem(i, 1, new QTableWidgetItem(rows[i].command));
        table_->setItem(i, 2, new QTableWidgetItem(rows[i].keys));
    }
    table_->resizeColumnsToContents();
}

int ShortcutsDialog::rowCount() const {
    return table_->rowCount();
}

QString ShortcutsDialog::rowText(int row) const {
    QStringList cells;
    for (int c = 0; c < 3; ++c) cells << (table_->item(row, c) ? table_->item(row, c)->text() : QString());
    return cells.join(QLatin1Char('\t'));
}

void ShortcutsDialog::showEvent(QShowEvent* e) {
    refresh();
    QDialog::showEvent(e);
}

} // namespace tp::ui
