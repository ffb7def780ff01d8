#include "samples_panel.h"

#include "document_session.h"
#include "yaml_reader.h"

#include <QAbstractTableModel>
#include <QFileDialog>
#include <QFileInfo>
#include <QFont>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QShortcut>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

namespace tp::ui {

namespace {

const QColor kShownSample(255, 236, 179); // the same amber as "changed in this tick" in the memory dock

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

QString cellOf(const Value& v) {
    if (v.isScalar()) return qs(v.text());
    if (v.isList()) { // not a valid sample value, but show what is there rather than nothing
        QStringList parts;
        for (const Value& i : v.items()) parts << qs(i.text());
        return QStringLiteral("[") + parts.join(QStringLiteral(", ")) + QStringLiteral("]");
    }
    return {};
}

// A sample value on the JavaScript memory, as YAML flow text that reads back as the same value: 5, true,
// 'text', {a: 1}, [1, 2].
QString flowCell(const Value& v) {
    switch (v.kind()) {
    case Value::Kind::Null:
        return QStringLiteral("null");
    case Value::Kind::Scalar:
        if (!v.quoted) return qs(v.text());
        return QStringLiteral("'") + qs(v.text()).replace(QStringLiteral("'"), QStringLiteral("''")) +
               QStringLiteral("'");
    case Value::Kind::List: {
        QStringList parts;
        for (const Value& i : v.items()) parts << flowCell(i);
        return QStringLiteral("[") + parts.join(QStringLiteral(", ")) + QStringLiteral("]");
    }
    case Value::Kind::Map: {
        QStringList parts;
        for (const auto& e : v.entries()) parts << qs(e.key) + QStringLiteral(": ") + flowCell(e.value);
        return QStringLiteral("{") + parts.join(QStringLiteral(", ")) + QStringLiteral("}");
    }
    }
    return {};
}

} // namespace

// A view of session->samples() itself (no copy), with columns that only grow while a document is open:
// clearing the last value of a variable keeps its column, so an edit never reshapes the table under the
// editor (a model reset inside setData would tear down the open editor).
class SamplesModel : public QAbstractTableModel {
  public:
    using EditFn = std::function<bool(int row, const QString& variable, const QString& text)>;

    SamplesModel(DocumentSession* s, EditFn edit, QObject* parent)
        : QAbstractTableModel(parent), session_(s), edit_(std::move(edit)) {}

    const Value* samples() const {
        if (!session_->hasDocument()) return nullptr;
        const Value& v = session_->samples();
        return v.isList() ? &v : nullptr;
    }
    // The row count as last announced (the session's list may already be longer or shorter).
    int rowCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : rows_; }
    int columnCount(const QModelIndex& parent = {}) const override {
        return parent.isValid() ? 0 : static_cast<int>(columns_.size());
    }
    const QStringList& columns() const { return columns_; }

    QString cell(int row, int column) const {
        const Value* v = samples();
        if (!v || row < 0 || row >= static_cast<int>(v->items().size()) || column < 0 ||
            column >= columns_.size())
            return {};
        const Value& sample = v->items()[static_cast<std::size_t>(row)];
        const Value* x = sample.isMap() ? sample.find(columns_[column].toStdString()) : nullptr;
        if (!x) return {};
        return session_->isJavaScript() ? flowCell(*x) : cellOf(*x);
    }

    QVariant data(const QModelIndex& index, int role) const override {
        if (!index.isValid()) return {};
        const bool shown = index.row() == highlighted_;
        switch (role) {
        case Qt::DisplayRole:
        case Qt::EditRole:
            return cell(index.row(), index.column());
        case Qt::BackgroundRole:
            return shown ? QVariant(kShownSample) : QVariant();
        case Qt::FontRole:
            if (shown) {
                QFont f;
                f.setBold(true);
                return f;
            }
            return {};
        case Qt::TextAlignmentRole: // numbers right; the JavaScript memory's values read from the left
            return session_->isJavaScript() ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                            : QVariant(Qt::AlignRight | Qt::AlignVCenter);
        case Qt::ToolTipRole:
            return cell(index.row(), index.column()).isEmpty()
                       ? tr("Not set by this sample: %1 keeps its value").arg(columns_[index.column()])
                       : QString();
        default:
            return {};
        }
    }
    QVariant headerData(int section, Qt::Orientation o, int role) const override {
        if (o == Qt::Horizontal)
            return role == Qt::DisplayRole ? QVariant(columns_.value(section)) : QVariant();
        if (role == Qt::DisplayRole)
            return section == highlighted_ ? QStringLiteral("\u25b6 %1").arg(section + 1)
                                           : QString::number(section + 1);
        if (role == Qt::ToolTipRole) return tr("Applied at the start of tick %1").arg(section + 1);
        if (role == Qt::FontRole && section == highlighted_) {
            QFont f;
            f.setBold(true);
            return f;
        }
        return {};
    }
    Qt::ItemFlags flags(const QModelIndex& index) const override {
        return QAbstractTableModel::flags(index) | (index.isValid() ? Qt::ItemIsEditable : Qt::NoItemFlags);
    }
    bool setData(const QModelIndex& index, const QVariant& value, int role) override {
        if (role != Qt::EditRole || !index.isValid()) return false;
        return edit_(index.row(), columns_[index.column()], value.toString());
    }

    // The document changed, or a new scenario replaced the old one: columns from scratch.
    void resetColumns() {
        beginResetModel();
        columns_.clear();
        addKeys(columns_);
        rows_ = liveRows();
        endResetModel();
    }
    // The samples changed: a reset only when rows or columns did, else one dataChanged for all cells.
    void samplesChanged() {
        QStringList after = columns_;
        addKeys(after);
        const int rows = liveRows();
        if (after.size() != columns_.size() || rows != rows_) {
            beginResetModel();
            columns_ = after;
            rows_ = rows;
            endResetModel();
        } else if (rows_ > 0 && !columns_.isEmpty()) {
            emit dataChanged(index(0, 0), index(rows_ - 1, static_cast<int>(columns_.size()) - 1));
        }
    }
    void addVariable(const QString& name) {
        if (name.isEmpty() || columns_.contains(name)) return;
        beginInsertColumns({}, static_cast<int>(columns_.size()), static_cast<int>(columns_.size()));
        columns_ << name;
        endInsertColumns();
    }
    void setHighlighted(int row) {
        if (row == highlighted_) return;
        const int old = highlighted_;
        highlighted_ = row;
        for (int r : {old, row})
            if (r >= 0 && r < rows_) {
                if (!columns_.isEmpty())
                    emit dataChanged(index(r, 0), index(r, static_cast<int>(columns_.size()) - 1));
                emit headerDataChanged(Qt::Vertical, r, r);
            }
    }
    int highlighted() const { return highlighted_; }

  private:
    int liveRows() const {
        const Value* v = samples();
        return v ? static_cast<int>(v->items().size()) : 0;
    }
    // Appends the variables the samples set that are not in `columns` yet, in order of first appearance.
    void addKeys(QStringList& columns) const {
        const Value* v = samples();
        if (!v) return;
        for (const Value& s : v->items())
            if (s.isMap())
                for (const auto& e : s.entries())
                    if (QString k = qs(e.key); !columns.contains(k)) columns << k;
    }

    DocumentSession* session_;
    EditFn edit_;
    QStringList columns_;
    int rows_ = 0;
    int highlighted_ = -1;
};

SamplesPanel::SamplesPanel(DocumentSession* session, QWidget* parent)
    : QWidget(parent), session_(session), table_(new QTableView(this)), status_(new QLabel(this)) {
    model_ = new SamplesModel(
        session, [this](int row, const QString& var, const QString& text) { return setCell(row, var, text); },
        this);
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::AnyKeyPressed);
    table_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->horizontalHeader()->setDefaultSectionSize(90);
    table_->setWordWrap(false);

    auto button = [this](const QString& text, const QString& tip, auto slot) {
        auto* b = new QToolButton(this);
        b->setText(text);
        b->setToolTip(tip);
        b->setAutoRaise(true);
        connect(b, &QToolButton::clicked, this, slot);
        return b;
    };
    auto* add = button(tr("+ Add"), tr("Add a sample: a copy of the selected one, or an empty one"),
                       &SamplesPanel::addSample);
    removeButton_ = button(tr("\u2212 Remove"), tr("Remove the selected samples (Delete)"),
                           &SamplesPanel::removeSelected);
    upButton_ = button(tr("\u2191 Up"), tr("Move the selected sample one tick earlier"),
                       &SamplesPanel::moveSelectedUp);
    downButton_ = button(tr("\u2193 Down"), tr("Move the selected sample one tick later"),
                         &SamplesPanel::moveSelectedDown);
    auto* var = button(tr("Add variable\u2026"), tr("Add a column for a variable no sample sets yet"),
                       &SamplesPanel::chooseVariable);
    auto* open =
        button(tr("Open input file\u2026"), tr("Replace the scenario with the samples of an input file"),
               &SamplesPanel::chooseInputFile);

    auto* del = new QShortcut(QKeySequence::Delete, table_, nullptr, nullptr, Qt::WidgetShortcut);
    connect(del, &QShortcut::activated, this, &SamplesPanel::removeSelected);

    auto* bar = new QHBoxLayout;
    bar->setSpacing(0);
    for (QToolButton* b : {add, removeButton_, upButton_, downButton_, var}) bar->addWidget(b);
    bar->addStretch(1);
    bar->addWidget(open);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addLayout(bar);
    layout->addWidget(table_, 1);
    layout->addWidget(status_);
    status_->setMargin(2);
    status_->setWordWrap(true);

    connect(session_, &DocumentSession::documentChanged, this, [this] {
        model_->resetColumns();
        updateHighlight();
    });
    connect(session_, &DocumentSession::samplesChanged, this, [this] {
        model_->samplesChanged();
        updateHighlight();
    });
    connect(session_, &DocumentSession::tickChanged, this, &SamplesPanel::updateHighlight);
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &SamplesPanel::updateButtons);
    connect(model_, &QAbstractItemModel::modelReset, this, &SamplesPanel::updateButtons);
    model_->resetColumns();
    updateHighlight();
}

SamplesPanel::~SamplesPanel() = default;

int SamplesPanel::rowCount() const {
    return model_->rowCount();
}

QStringList SamplesPanel::columns() const {
    return model_->columns();
}

QString SamplesPanel::cellText(int row, const QString& variable) const {
    return model_->cell(row, static_cast<int>(model_->columns().indexOf(variable)));
}

int SamplesPanel::highlightedRow() const {
    return model_->highlighted();
}

QString SamplesPanel::statusText() const {
    return status_->text();
}

int SamplesPanel::currentRow() const {
    const QModelIndex i = table_->currentIndex();
    return i.isValid() ? i.row() : -1;
}

void SamplesPanel::updateButtons() {
    const int row = currentRow();
    removeButton_->setEnabled(row >= 0);
    upButton_->setEnabled(row > 0);
    downButton_->setEnabled(row >= 0 && row + 1 < rowCount());
}

void SamplesPanel::updateHighlight() {
    const int row = session_->hasDocument() ? session_->shownSampleIndex() : -1;
    const bool moved = row != model_->highlighted();
    model_->setHighlighted(row);
    if (moved && row >= 0) table_->scrollTo(model_->index(row, 0), QAbstractItemView::EnsureVisible);
    const std::size_t tick = session_->shownTick();
    const int n = rowCount();
    QString text;
    if (row >= 0)
        text = tr("Tick %1 applied sample %2 of %3.").arg(tick).arg(row + 1).arg(n);
    else if (n == 0)
        text = tr("No samples: inputs keep their initial values.");
    else if (tick == 0)
        text = tr("Tick 0: the initial memory; sample 1 is applied by tick 1.");
    else // the engine applies no sample after the last one: the memory goes on as the tree leaves it
        text = tr("Tick %1: the samples end at tick %2; later ticks apply no sample, so every input keeps "
                  "its last value.")
                   .arg(tick)
                   .arg(n);
    status_->setText(text);
    status_->setStyleSheet({});
}

void SamplesPanel::commit(const Value& samples, int row) {
    session_->setSamples(samples);
    // setSamples resets the model when rows change: put the cursor back where the user expects it.
    if (row >= 0 && row < rowCount()) {
        const int column = std::max(0, table_->currentIndex().column());
        table_->setCurrentIndex(model_->index(row, column));
        table_->selectRow(row);
    }
    updateButtons();
}

bool SamplesPanel::setCell(int row, const QString& variable, const QString& rawText) {
    if (!session_->hasDocument() || row < 0 || row >= rowCount() || variable.isEmpty()) return false;
    const QString text = rawText.trimmed();
    const Build* b = session_->build();
    const int slot = b ? b->program.slot(variable.toStdString()) : -1;
    // The JavaScript memory's variables take any YAML value; node states (and the numeric memory) numbers.
    if (!text.isEmpty() && session_->isJavaScript() && (slot < 0 || session_->isTextSlot(slot)))
        return setValueCell(row, variable, text);
    if (!text.isEmpty() && !parseNumber(text.toStdString())) {
        status_->setText(tr("\u201c%1\u201d is not a number: the sample was not changed.").arg(text));
        status_->setStyleSheet(QStringLiteral("QLabel { color: #a01010; }"));
        return false;
    }
    Value all = session_->samples();
    Value& sample = all.items()[static_cast<std::size_t>(row)];
    if (!sample.isMap()) sample = Value::map(sample.loc); // a `~` sample becomes a map
    const std::string key = variable.toStdString();
    if (text.isEmpty()) {
        if (!sample.remove(key)) return true; // nothing to clear
    } else if (Value* v = sample.find(key); v && v->isScalar()) {
        if (v->text() == text.toStdString()) return true;
        v->setText(text.toStdString()); // in place: keeps the key's position in the sample
        v->quoted = false;
    } else {
        sample.set(key, Value::scalar(text.toStdString()));
    }
    commit(all, row);
    return true;
}

bool SamplesPanel::setValueCell(int row, const QString& variable, const QString& text) {
    Diagnostics diags;
    std::optional<Value> value = readYaml(text.toStdString(), "sample", diags);
    if (!value || diags.hasErrors()) {
        const QString why = diags.all().empty() ? tr("it does not read as YAML")
                                                : QString::fromStdString(diags.all().front().message);
        status_->setText(
            tr("\u201c%1\u201d is not a value (%2): the sample was not changed.").arg(text, why));
        status_->setStyleSheet(QStringLiteral("QLabel { color: #a01010; }"));
        return false;
    }
    Value all = session_->samples();
    Value& sample = all.items()[static_cast<std::size_t>(row)];
    if (!sample.isMap()) sample = Value::map(sample.loc);
    const std::string key = variable.toStdString();
    if (Value* v = sample.find(key)) {
        if (flowCell(*v) == flowCell(*value)) return true;
        *v = std::move(*value); // in place: keeps the key's position in the sample
    } else {
        sample.set(key, std::move(*value));
    }
    commit(all, row);
    return true;
}

void SamplesPanel::addSample() {
    if (!session_->hasDocument()) return;
    Value all = session_->samples();
    if (!all.isList()) all = Value::list(all.loc);
    auto& items = all.items();
    int row = currentRow();
    if (row >= 0 && row < static_cast<int>(items.size())) {
        Value copy = items[static_cast<std::size_t>(row)];
        items.insert(items.begin() + row + 1, std::move(copy));
        ++row;
    } else {
        items.push_back(Value::map());
        row = static_cast<int>(items.size()) - 1;
    }
    commit(all, row);
}

void SamplesPanel::removeSelected() {
    if (!session_->hasDocument() || rowCount() == 0) return;
    std::vector<int> rows;
    for (const QModelIndex& i : table_->selectionModel()->selectedRows()) rows.push_back(i.row());
    if (rows.empty() && currentRow() >= 0) rows.push_back(currentRow());
    if (rows.empty()) return;
    std::sort(rows.begin(), rows.end());
    Value all = session_->samples();
    auto& items = all.items();
    for (auto it = rows.rbegin(); it != rows.rend(); ++it)
        if (*it < static_cast<int>(items.size())) items.erase(items.begin() + *it);
    commit(all, std::min(rows.front(), static_cast<int>(items.size()) - 1));
}

void SamplesPanel::moveSelectedUp() {
    const int row = currentRow();
    if (row <= 0 || row >= rowCount()) return;
    Value all = session_->samples();
    std::swap(all.items()[static_cast<std::size_t>(row)], all.items()[static_cast<std::size_t>(row - 1)]);
    commit(all, row - 1);
}

void SamplesPanel::moveSelectedDown() {
    const int row = currentRow();
    if (row < 0 || row + 1 >= rowCount()) return;
    Value all = session_->samples();
    std::swap(all.items()[static_cast<std::size_t>(row)], all.items()[static_cast<std::size_t>(row + 1)]);
    commit(all, row + 1);
}

void SamplesPanel::addVariable(const QString& name) {
    model_->addVariable(name.trimmed());
}

bool SamplesPanel::openInputFile(const QString& path) {
    if (!session_->hasDocument()) return false;
    const bool ok = session_->loadSamplesFile(path);
    if (ok) {
        model_->resetColumns(); // a new scenario: the old one's columns mean nothing now
        updateHighlight();
    } else {
        status_->setText(tr("Could not read samples from %1.").arg(QFileInfo(path).fileName()));
        status_->setStyleSheet(QStringLiteral("QLabel { color: #a01010; }"));
    }
    return ok;
}

void SamplesPanel::chooseInputFile() {
    const QString dir = QFileInfo(session_->path()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open input file"), dir,
                                                      tr("YAML files (*.yaml *.yml);;All files (*)"));
    if (!path.isEmpty()) openInputFile(path);
}

void SamplesPanel::chooseVariable() {
    QStringList names;
    if (const Build* b = session_->build()) {
        const auto nodes = session_->tree().nodes.size();
        for (std::size_t s = nodes; s < b->program.slotNames.size(); ++s)
            if (QString n = qs(b->program.slotNames[s]); !model_->columns().contains(n)) names << n;
    }
    bool ok = false;
    const QString name =
        QInputDialog::getItem(this, tr("Add variable"), tr("Variable:"), names, 0, true, &ok);
    if (ok) addVariable(name);
}

} // namespace tp::ui
