#include "argument_form.h"

#include "checked_line_edit.h"
#include "expander.h"
#include "list_editor.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace tp::ui {

namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

QStringList itemsOf(const Value* v) {
    QStringList out;
    if (!v) return out;
    if (v->isScalar() && !v->text().empty()) out << qs(v->text());
    for (const Value& i : v->items()) out << flowText(i);
    return out;
}

QLabel* note(const QString& text, const char* color, QWidget* parent) {
    auto* l = new QLabel(text, parent);
    l->setWordWrap(true);
    l->setTextFormat(Qt::PlainText);
    l->setStyleSheet(QStringLiteral("QLabel { color: %1; }").arg(QLatin1String(color)));
    return l;
}

// Wraps a field and the lines under it into one cell of the form.
QWidget* cell(QWidget* field, std::initializer_list<QWidget*> below, QWidget* parent) {
    auto* w = new QWidget(parent);
    auto* v = new QVBoxLayout(w);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(2);
    v->addWidget(field);
    for (QWidget* b : below)
        if (b) v->addWidget(b);
    return w;
}

} // namespace

ArgumentForm::ArgumentForm(const NodeDecl& node, const TemplateDecl* t, const QStringList& nodeNames,
                           QWidget* parent)
    : QWidget(parent), templateType_(qs(node.type())) {
    form_ = new QFormLayout(this);
    form_->setContentsMargins(0, 0, 0, 0);
    form_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form_->setRowWrapPolicy(QFormLayout::DontWrapRows);
    QStringList others = nodeNames;
    others.removeAll(qs(node.name)); // a templated node is never its own argument
    std::vector<TemplateArgument> args = t ? templateArguments(*t) : std::vector<TemplateArgument>{};
    for (const TemplateArgument& a : args) addRow({a, true}, node.body.find(a.name), others);
    for (const Value::Entry& e : node.body.entries()) {
        if (e.key == "type" || e.key == "parent" || isViewField(e.key)) continue;
        bool known = false;
        for (const TemplateArgument& a : args) known = known || a.name == e.key;
        if (known) continue;
        TemplateArgument a;
        a.name = e.key;
        a.list = e.value.isList();
        addRow({a, false}, &e.value, others);
    }
    if (names_.isEmpty()) form_->addRow(note(tr("No arguments."), "#6b6b6b", this));
}

QStringList ArgumentForm::argumentNames() const {
    return names_;
}

void ArgumentForm::addRow(const Row& row, const Value* value, const QStringList& nodeNames) {
    const QString name = qs(row.arg.name);
    names_ << name;
    auto* label = new QLabel(row.arg.required ? name + QStringLiteral(" *") : name, this);
    label->setObjectName(QStringLiteral("arg:%1.label").arg(name));
    QFont f = label->font();
    f.setBold(row.arg.required);
    f.setItalic(!row.known);
    label->setFont(f);
    QStringList tip;
    tip << (row.arg.required ? tr("required") : row.known ? tr("optional") : tr("not an argument"));
    if (row.arg.list) tip << tr("a list");
    if (row.arg.node) tip << tr("names a node");
    label->setToolTip(tip.join(QStringLiteral(", ")));
    QWidget* field = row.arg.list ? listField(row, value, nodeNames)
                                  : lineField(row, value, row.arg.node ? &nodeNames : nullptr);
    form_->addRow(label, field);
}

QWidget* ArgumentForm::lineField(const Row& row, const Value* value, const QStringList* nodes) {
    const QString name = qs(row.arg.name);
    const bool required = row.arg.required;
    QStringList known = nodes ? *nodes : QStringList();
    auto* edit = new CheckedLineEdit([required, nodes = known, isNode = nodes != nullptr](const QString& s) {
        const QString t = s.trimmed();
        if (t.isEmpty())
            return required ? FieldCheck{tr("required: the templated node cannot expand without it"), {}}
                            : FieldCheck{};
        if (isNode && !nodes.contains(t))
            return FieldCheck{tr("there is no node `%1` in this file").arg(t), {}};
        return FieldCheck{};
    });
    edit->setObjectName(QStringLiteral("arg:%1").arg(name));
    if (!row.arg.required && !row.arg.defaultValue.isNull())
        edit->setPlaceholderText(flowText(row.arg.defaultValue));
    else if (!row.arg.required && row.known)
        edit->setPlaceholderText(tr("(optional)"));
    edit->setCommittedText(value ? flowText(*value) : QString());
    lines_[name] = edit;
    connect(edit, &CheckedLineEdit::committed, this, [this, name](const QString& text) {
        if (text.trimmed().isEmpty())
            emit removed(name);
        else
            emit valueSet(name, text.trimmed());
    });
    QWidget* field = edit;
    if (nodes) {
        auto* combo = new QComboBox(this);
        combo->setObjectName(QStringLiteral("arg:%1.combo").arg(name));
        combo->setEditable(true);
        combo->setInsertPolicy(QComboBox::NoInsert);
        combo->addItems(*nodes);
        const QString current = edit->text();
        combo->setLineEdit(edit); // the combo takes it over; its text is set below again
        edit->setCommittedText(current);
        connect(combo, &QComboBox::activated, edit, [edit] { edit->commit(); });
        field = combo;
    }
    QLabel* unknown =
        row.known
            ? nullptr
            : note(tr("not an argument of %1: the template ignores it").arg(templateType_), "#a15c00", this);
    return cell(field, {edit->createMessageLabel(this), unknown}, this);
}

QWidget* ArgumentForm::listField(const Row& row, const Value* value, const QStringList& nodeNames) {
    const QString name = qs(row.arg.name);
    auto* list = new ListEditor(QStringLiteral("arg:%1").arg(name), this);
    list->setItems(itemsOf(value));
    QLabel* message = note(QString(), "#c62828", this);
    message->setObjectName(QStringLiteral("arg:%1.message").arg(name));
    message->hide();
    listMessages_[name] = message;
    const bool required = row.arg.required;
    const QStringList nodes = row.arg.node ? nodeNames : QStringList();
    connect(list, &ListEditor::changed, this,
            [this, name, required, message, nodes](const QStringList& items) {
                message->hide();
                for (const QString& i : items) {
                    if (!nodes.isEmpty() && !nodes.contains(i))
                        return refuse(name, tr("there is no node `%1` in this file").arg(i));
                    if (!nodes.isEmpty() && items.count(i) > 1)
                        return refuse(name, tr("`%1` is listed twice: a node has one parent").arg(i));
                }
                if (!items.isEmpty())
                    emit listSet(name, items);
                else if (required)
                    refuse(name, tr("required: give at least one item"));
                else
                    emit removed(name);
            });
    QLabel* dflt = nullptr;
    if (!row.arg.required && !row.arg.defaultValue.isNull() && !value)
        dflt = note(tr("default: %1").arg(flowText(row.arg.defaultValue)), "#6b6b6b", this);
    QLabel* unknown =
        row.known
            ? nullptr
            : note(tr("not an argument of %1: the template ignores it").arg(templateType_), "#a15c00", this);
    return cell(list, {message, dflt, unknown}, this);
}

void ArgumentForm::refuse(const QString& argument, const QString& reason) {
    if (auto it = lines_.find(argument); it != lines_.end()) it->second->refuse(reason);
    if (auto it = listMessages_.find(argument); it != listMessages_.end()) {
        it->second->setText(reason);
        it->second->show();
    }
}

} // namespace tp::ui
