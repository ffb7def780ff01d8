#include "assignment_table.h"

#include "checked_line_edit.h"
#include "row_buttons.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <set>

namespace tp::ui {

AssignmentTable::AssignmentTable(const QString& name, QWidget* parent,
                                 std::optional<QStringList> templateArguments)
    : QWidget(parent), name_(name), templateArguments_(std::move(templateArguments)) {
    setObjectName(name);
    table_ = new QTableWidget(0, 2, this);
    table_->setObjectName(name + QStringLiteral(".table"));
    table_->setHorizontalHeaderLabels({tr("target"), tr("expression")});
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Interactive);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setColumnWidth(0, 110);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers); // the cells are line edits of their own
    table_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    const RowButtons rowButtons =
        makeRowButtons(this, name,
                       {tr("Add an assignment"), tr("Remove the selected assignment"),
                        tr("Run the selected assignment earlier"), tr("Run the selected assignment later")});
    add_ = rowButtons.add;
    remove_ = rowButtons.remove;
    up_ = rowButtons.up;
    down_ = rowButtons.down;
    message_ = new QLabel(this);
    message_->setObjectName(name + QStringLiteral(".message"));
    message_->setWordWrap(true);
    message_->setTextFormat(Qt::PlainText);
    message_->setStyleSheet(QStringLiteral("QLabel { color: #c62828; }"));
    message_->hide();

    auto* buttons = new QVBoxLayout;
    buttons->setSpacing(0);
    for (QToolButton* b : {add_, remove_, up_, down_}) buttons->addWidget(b);
    buttons->addStretch();
    auto* row = new QHBoxLayout;
    row->addWidget(table_, 1, Qt::AlignTop);
    row->addLayout(buttons);
    auto* col = new QVBoxLayout(this);
    col->setContentsMargins(0, 0, 0, 0);
    col->addLayout(row);
    col->addWidget(message_);

    connect(add_, &QToolButton::clicked, this, &AssignmentTable::addRow);
    connect(remove_, &QToolButton::clicked, this, &AssignmentTable::removeCurrentRow);
    connect(up_, &QToolButton::clicked, this, [this] { moveCurrentRow(-1); });
    connect(down_, &QToolButton::clicked, this, [this] { moveCurrentRow(+1); });
    setCurrent(-1);
    fitHeight();
}

void AssignmentTable::setAssignments(const Assignments& a) {
    table_->setRowCount(0);
    for (const auto& [target, expr] : a)
        insertRow(table_->rowCount(), QString::fromStdString(target), QString::fromStdString(expr));
    shown_ = a;
    setCurrent(-1);
    updateMessage();
    fitHeight();
}

int AssignmentTable::rowCount() const {
    return table_->rowCount();
}

CheckedLineEdit* AssignmentTable::targetEdit(int row) const {
    return qobject_cast<CheckedLineEdit*>(table_->cellWidget(row, 0));
}

CheckedLineEdit* AssignmentTable::expressionEdit(int row) const {
    return qobject_cast<CheckedLineEdit*>(table_->cellWidget(row, 1));
}

void AssignmentTable::insertRow(int row, const QString& target, const QString& expr) {
    table_->insertRow(row);
    // An empty cell is not wrong, only incomplete (a row being filled in): the table says so below.
    const std::optional<QStringList> args = templateArguments_;
    auto* t = new CheckedLineEdit([args](const QString& s) {
        if (s.trimmed().isEmpty()) return FieldCheck{};
        if (!args) return checkVariableName(s);
        const FieldCheck c = checkTemplateText(s, *args);
        return c.ok() ? checkVariableName(asExpanded(s)) : c;
    });
    auto* e = new CheckedLineEdit([args](const QString& s) {
        if (!args) return checkExpression(s, true);
        const FieldCheck c = checkTemplateText(s, *args);
        return c.ok() ? checkExpression(asExpanded(s), true) : c;
    });
    t->setPlaceholderText(tr("variable"));
    e->setPlaceholderText(tr("expression"));
    t->setCommittedText(target);
    e->setCommittedText(expr);
    table_->setCellWidget(row, 0, t);
    table_->setCellWidget(row, 1, e);
    for (CheckedLineEdit* c : {t, e}) {
        c->setFrame(false);
        c->installEventFilter(this);
        connect(c, &CheckedLineEdit::committed, this, &AssignmentTable::tryHandOn);
        connect(c, &CheckedLineEdit::messageChanged, this, &AssignmentTable::updateMessage);
    }
    renameCells();
}

void AssignmentTable::renameCells() {
    for (int r = 0; r < table_->rowCount(); ++r) {
        targetEdit(r)->setObjectName(QStringLiteral("%1.target.%2").arg(name_).arg(r));
        expressionEdit(r)->setObjectName(QStringLiteral("%1.expr.%2").arg(name_).arg(r));
    }
}

void AssignmentTable::addRow() {
    const int row = table_->rowCount();
    insertRow(row, {}, {});
    fitHeight();
    setCurrent(row);
    targetEdit(row)->setFocus();
    updateMessage();
}

void AssignmentTable::removeCurrentRow() {
    if (current_ < 0 || current_ >= table_->rowCount()) return;
    table_->removeRow(current_);
    renameCells();
    setCurrent(std::min(current_, table_->rowCount() - 1));
    fitHeight();
    tryHandOn();
}

void AssignmentTable::moveCurrentRow(int delta) {
    const int from = current_, to = current_ + delta;
    if (from < 0 || to < 0 || to >= table_->rowCount()) return;
    // Cell widgets cannot move between rows: swap their texts (committed and typed alike).
    for (int c = 0; c < 2; ++c) {
        auto* a = qobject_cast<CheckedLineEdit*>(table_->cellWidget(from, c));
        auto* b = qobject_cast<CheckedLineEdit*>(table_->cellWidget(to, c));
        const QString ca = a->committedText(), ta = a->text();
        a->setCommittedText(b->committedText());
        a->setText(b->text());
        b->setCommittedText(ca);
        b->setText(ta);
    }
    setCurrent(to);
    tryHandOn();
}

bool AssignmentTable::eventFilter(QObject* watched, QEvent* e) {
    if (e->type() == QEvent::FocusIn)
        for (int r = 0; r < table_->rowCount(); ++r)
            if ((watched == targetEdit(r) || watched == expressionEdit(r)) && r != current_) setCurrent(r);
    return QWidget::eventFilter(watched, e);
}

void AssignmentTable::setCurrent(int row) {
    current_ = row;
    // Only the selection shows it: moving the table's current index would move the focus among the cells.
    if (row >= 0)
        table_->selectionModel()->select(table_->model()->index(row, 0),
                                         QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    else
        table_->clearSelection();
    remove_->setEnabled(row >= 0);
    up_->setEnabled(row > 0);
    down_->setEnabled(row >= 0 && row + 1 < table_->rowCount());
}

std::optional<Assignments> AssignmentTable::collect() {
    Assignments out;
    std::set<std::string> targets;
    for (int r = 0; r < table_->rowCount(); ++r) {
        const QString t = targetEdit(r)->text().trimmed(), x = expressionEdit(r)->text().trimmed();
        if (t.isEmpty() && x.isEmpty()) continue; // a row just added
        if (t.isEmpty() || x.isEmpty()) return std::nullopt;
        if (!targetEdit(r)->isValid() || !expressionEdit(r)->isValid()) return std::nullopt;
        if (!targets.insert(t.toStdString()).second) return std::nullopt;
        out.emplace_back(t.toStdString(), x.toStdString());
    }
    return out;
}

void AssignmentTable::tryHandOn() {
    updateMessage();
    std::optional<Assignments> a = collect();
    if (!a || *a == shown_) return;
    shown_ = *a;
    emit changed(*a);
}

void AssignmentTable::updateMessage() {
    QString m;
    bool error = true;
    std::set<QString> targets;
    for (int r = 0; r < table_->rowCount() && m.isEmpty(); ++r) {
        CheckedLineEdit *t = targetEdit(r), *x = expressionEdit(r);
        const QString target = t->text().trimmed(), expr = x->text().trimmed();
        if (target.isEmpty() && expr.isEmpty()) continue;
        if (!t->isValid())
            m = tr("row %1, target: %2").arg(r + 1).arg(t->message());
        else if (!x->isValid())
            m = tr("row %1, expression: %2").arg(r + 1).arg(x->message());
        else if (!targets.insert(target).second)
            m = tr("row %1: `%2` is assigned twice").arg(r + 1).arg(target);
        else if (target.isEmpty() || expr.isEmpty()) {
            m = target.isEmpty() ? tr("row %1: which variable does it assign?").arg(r + 1)
                                 : tr("row %1: what does it assign to `%2`?").arg(r + 1).arg(target);
            error = false;
        } else if (!x->message().isEmpty()) {
            m = tr("row %1: %2").arg(r + 1).arg(x->message());
            error = false;
        }
    }
    message_->setText(m);
    message_->setStyleSheet(QStringLiteral("QLabel { color: %1; }").arg(error ? "#c62828" : "#6b6b6b"));
    message_->setVisible(!m.isEmpty());
}

void AssignmentTable::fitHeight() {
    // Every row visible: the panel scrolls, not the table.
    int h = table_->horizontalHeader()->sizeHint().height() + 2 * table_->frameWidth();
    for (int r = 0; r < table_->rowCount(); ++r) h += table_->rowHeight(r);
    if (table_->rowCount() == 0) h += table_->verticalHeader()->defaultSectionSize() / 2;
    table_->setFixedHeight(h);
}

} // namespace tp::ui
