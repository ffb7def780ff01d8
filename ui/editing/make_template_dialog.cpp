#include "make_template_dialog.h"

#include "checked_line_edit.h"
#include "document_session.h"
#include "field_checks.h"
#include "make_template_preview.h"

#include <QDialogButtonBox>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>

#include <map>
#include <set>

namespace tp::ui {

namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

QLabel* hint(const QString& text, QWidget* parent) {
    auto* l = new QLabel(text, parent);
    l->setWordWrap(true);
    l->setStyleSheet(QStringLiteral("QLabel { color: #6b6b6b; }"));
    return l;
}

QTreeWidget* choiceList(const QString& name, const QStringList& headers, QWidget* parent) {
    auto* t = new QTreeWidget(parent);
    t->setObjectName(name);
    t->setHeaderLabels(headers);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers); // only the argument column, see below
    t->setRootIsDecorated(true);
    t->header()->setStretchLastSection(true);
    t->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    t->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    return t;
}

// An identifier made from a node and a field name, for a value argument's default name.
QString argBase(const std::string& node, const std::string& field) {
    QString s = qs(node + "_" + field);
    for (QChar& c : s)
        if (!c.isLetterOrNumber() && c != QLatin1Char('_')) c = QLatin1Char('_');
    if (s.isEmpty() || s[0].isDigit()) s.prepend(QLatin1Char('_'));
    return s;
}

QString fieldKey(const std::string& node, const std::string& field) {
    return qs(node) + QLatin1Char('\n') + qs(field);
}

} // namespace

MakeTemplateDialog::MakeTemplateDialog(DocumentSession* session, const std::string& root, QWidget* parent)
    : QDialog(parent), session_(session), root_(root) {
    setObjectName(QStringLiteral("makeTemplateDialog"));
    setWindowTitle(tr("Make Template from %1").arg(qs(root)));
    const Document& doc = *session_->document();

    name_ = new CheckedLineEdit([this](const QString& s) {
        const Build* b = session_->build();
        static const TemplateLibrary none;
        const QString p =
            templateNameProblem(*session_->document(), b ? b->library.templates : none, s.trimmed());
        return FieldCheck{p, {}};
    });
    name_->setObjectName(QStringLiteral("templateName"));
    name_->setText(qs(freeTemplateName(doc, session_->build()->library.templates, root)));

    nodes_ = choiceList(QStringLiteral("nodeArguments"), {tr("Node"), tr("Type"), tr("Argument")}, this);
    fields_ = choiceList(QStringLiteral("valueArguments"), {tr("Field"), tr("Value"), tr("Argument")}, this);
    fields_->setRootIsDecorated(false);
    for (QTreeWidget* t : {nodes_, fields_})
        connect(t, &QTreeWidget::itemDoubleClicked, this, [t](QTreeWidgetItem* item, int column) {
            if (column == kArgColumn && item->checkState(0) == Qt::Checked) t->editItem(item, column);
        });
    fillNodes(nullptr, root);
    nodes_->expandAll();
    fillFields();

    preview_ = new QPlainTextEdit(this);
    preview_->setObjectName(QStringLiteral("preview"));
    preview_->setReadOnly(true);
    preview_->setLineWrapMode(QPlainTextEdit::NoWrap);
    preview_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    message_ = new QLabel(this);
    message_->setObjectName(QStringLiteral("problem"));
    message_->setWordWrap(true);
    message_->setStyleSheet(QStringLiteral("QLabel { color: #c62828; }"));

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    ok_ = buttons->button(QDialogButtonBox::Ok);
    ok_->setText(tr("Make Template"));
    connect(buttons, &QDialogButtonBox::accepted, this, &MakeTemplateDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &MakeTemplateDialog::reject);

    auto* left = new QVBoxLayout;
    auto* nameForm = new QFormLayout;
    auto* nameCell = new QVBoxLayout;
    nameCell->addWidget(name_);
    nameCell->addWidget(name_->createMessageLabel(this));
    nameForm->addRow(tr("Template name"), nameCell);
    left->addLayout(nameForm);
    left->addWidget(new QLabel(tr("<b>Node arguments</b>"), this));
    left->addWidget(
        hint(tr("Checked nodes stay in the tree with their subtrees; the templated node takes them "
                "as arguments. Double-click an argument to rename it."),
             this));
    left->addWidget(nodes_, 3);
    left->addWidget(new QLabel(tr("<b>Value arguments</b>"), this));
    left->addWidget(hint(tr("Checked fields of the nodes that move become arguments; the templated node "
                            "passes their values."),
                         this));
    left->addWidget(fields_, 2);
    auto* right = new QVBoxLayout;
    right->addWidget(new QLabel(tr("<b>Preview</b>"), this));
    right->addWidget(preview_, 1);
    auto* columns = new QHBoxLayout;
    columns->addLayout(left, 1);
    columns->addLayout(right, 1);
    auto* all = new QVBoxLayout(this);
    all->addLayout(columns, 1);
    all->addWidget(message_);
    all->addWidget(buttons);
    resize(960, 600);

    connect(name_, &QLineEdit::textChanged, this, &MakeTemplateDialog::refreshPreview);
    connect(nodes_, &QTreeWidget::itemChanged, this, &MakeTemplateDialog::nodeItemChanged);
    connect(fields_, &QTreeWidget::itemChanged, this, [this](QTreeWidgetItem* item, int column) {
        if (updating_) return;
        updating_ = true;
        if (column == 0 && item->checkState(0) == Qt::Checked && item->text(kArgColumn).isEmpty()) {
            const QStringList key = item->data(0, NameRole).toString().split(QLatin1Char('\n'));
            item->setText(kArgColumn, freeArgName(argBase(key[0].toStdString(), key[1].toStdString())));
        } else if (column == 0 && item->checkState(0) != Qt::Checked) {
            item->setText(kArgColumn, {});
        }
        updating_ = false;
        refreshPreview();
    });
    refreshPreview();
}

QString MakeTemplateDialog::cannotMakeFrom(const DocumentSession* session, const std::string& root) {
    const Document* doc = session ? session->document() : nullptr;
    if (!doc) return tr("No file is open.");
    if (session->textHasErrors()) return tr("The YAML text has errors: fix them first.");
    const NodeDecl* d = root.empty() ? nullptr : doc->findNode(root);
    if (!d) return tr("Select a node of the file (not one a template makes) to make a template from.");
    if (d->isTemplated())
        return tr("`%1` is a templated node: a template is made from a subtree of primary nodes.")
            .arg(qs(root));
    return {};
}

bool MakeTemplateDialog::apply(DocumentSession* session, const MakeTemplateSpec& spec, QString* error) {
    if (const QString why = cannotMakeFrom(session, spec.root); !why.isEmpty()) {
        if (error) *error = why;
        return false;
    }
    const bool ok = session->edit(
        tr("Make template %1").arg(qs(spec.templateName)),
        [&spec](Document& d, std::string& e) { return makeTemplate(d, spec, &e); }, error);
    if (ok) session->selectByName(spec.root);
    return ok;
}

void MakeTemplateDialog::fillNodes(QTreeWidgetItem* parent, const std::string& node) {
    const Document& doc = *session_->document();
    for (const std::string& c : childrenOf(doc.nodes, node)) {
        const NodeDecl* d = doc.findNode(c);
        auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(nodes_);
        item->setText(0, qs(c));
        item->setText(1, d ? qs(d->type()) : QString());
        item->setData(0, NameRole, qs(c));
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable |
                       Qt::ItemIsEditable);
        item->setCheckState(0, Qt::Unchecked);
        fillNodes(item, c);
    }
}

void MakeTemplateDialog::nodeItemChanged(QTreeWidgetItem* item, int column) {
    if (updating_) return;
    updating_ = true;
    if (column == 0) {
        if (item->checkState(0) == Qt::Checked && item->text(kArgColumn).isEmpty())
            item->setText(kArgColumn, freeArgName(QStringLiteral("child")));
        else if (item->checkState(0) != Qt::Checked)
            item->setText(kArgColumn, {});
        // Below a node argument everything stays with it: nothing there can be an argument of its own.
        for (QTreeWidgetItemIterator it(nodes_); *it; ++it) {
            bool under = false;
            for (QTreeWidgetItem* p = (*it)->parent(); p && !under; p = p->parent())
                under = p->checkState(0) == Qt::Checked;
            if (under && (*it)->checkState(0) == Qt::Checked) {
                (*it)->setCheckState(0, Qt::Unchecked);
                (*it)->setText(kArgColumn, {});
            }
            (*it)->setDisabled(under);
        }
        fillFields();
    }
    updating_ = false;
    refreshPreview();
}

std::vector<std::string> MakeTemplateDialog::movedNodes() const {
    const Document& doc = *session_->document();
    std::set<std::string> kept;
    for (const auto& [node, arg] : spec().nodeArgs)
        for (const std::string& k : subtree(doc.nodes, node)) kept.insert(k);
    std::vector<std::string> out;
    for (const std::string& n : subtree(doc.nodes, root_))
        if (!kept.count(n)) out.push_back(n);
    return out;
}

void MakeTemplateDialog::fillFields() {
    // The list follows the nodes that move; a field keeps its check and its name while it is listed.
    std::map<QString, QString> checked;
    for (int i = 0; i < fields_->topLevelItemCount(); ++i)
        if (QTreeWidgetItem* item = fields_->topLevelItem(i); item->checkState(0) == Qt::Checked)
            checked[item->data(0, NameRole).toString()] = item->text(kArgColumn);
    const bool was = updating_;
    updating_ = true;
    fields_->clear();
    const Document& doc = *session_->document();
    for (const std::string& m : movedNodes()) {
        const NodeDecl* d = doc.findNode(m);
        if (!d) continue;
        for (const Value::Entry* e : argumentFields(*d)) {
            auto* item = new QTreeWidgetItem(fields_);
            const QString key = fieldKey(m, e->key);
            item->setText(0, qs(m) + QLatin1Char('.') + qs(e->key));
            item->setText(1, QStringLiteral("= ") + flowText(e->value));
            item->setToolTip(0, fieldLabel(m, *e));
            item->setToolTip(1, fieldLabel(m, *e));
            item->setData(0, NameRole, key);
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable |
                           Qt::ItemIsEditable);
            auto it = checked.find(key);
            item->setCheckState(0, it != checked.end() ? Qt::Checked : Qt::Unchecked);
            if (it != checked.end()) item->setText(kArgColumn, it->second);
        }
    }
    updating_ = was;
}

QString MakeTemplateDialog::freeArgName(const QString& base) const {
    std::set<QString> used;
    for (QTreeWidget* t : {nodes_, fields_})
        for (QTreeWidgetItemIterator it(t); *it; ++it)
            if ((*it)->checkState(0) == Qt::Checked) used.insert((*it)->text(kArgColumn));
    if (!used.count(base)) return base;
    for (int i = 2;; ++i)
        if (QString n = base + QString::number(i); !used.count(n)) return n;
}

MakeTemplateSpec MakeTemplateDialog::spec() const {
    MakeTemplateSpec s;
    s.templateName = name_->text().trimmed().toStdString();
    s.root = root_;
    for (QTreeWidgetItemIterator it(nodes_); *it; ++it)
        if ((*it)->checkState(0) == Qt::Checked && !(*it)->isDisabled())
            s.nodeArgs.emplace_back((*it)->data(0, NameRole).toString().toStdString(),
                                    (*it)->text(kArgColumn).trimmed().toStdString());
    for (int i = 0; i < fields_->topLevelItemCount(); ++i) {
        QTreeWidgetItem* item = fields_->topLevelItem(i);
        if (item->checkState(0) != Qt::Checked) continue;
        const QStringList key = item->data(0, NameRole).toString().split(QLatin1Char('\n'));
        s.valueArgs.push_back(
            {key[0].toStdString(), key[1].toStdString(), item->text(kArgColumn).trimmed().toStdString()});
    }
    return s;
}

QString MakeTemplateDialog::previewText() const {
    return preview_->toPlainText();
}

void MakeTemplateDialog::refreshPreview() {
    if (updating_) return;
    const MakeTemplateSpec s = spec();
    problem_.clear();
    if (!name_->isValid()) problem_ = name_->message();
    for (const auto& [node, arg] : s.nodeArgs)
        if (problem_.isEmpty() && arg.empty())
            problem_ = tr("the node argument %1 needs a name").arg(qs(node));
    for (const auto& v : s.valueArgs)
        if (problem_.isEmpty() && v.arg.empty())
            problem_ = tr("the value argument %1.%2 needs a name").arg(qs(v.node), qs(v.field));
    MakeTemplatePreview p;
    if (problem_.isEmpty()) {
        p = previewMakeTemplate(*session_->document(), s);
        if (!p.ok) problem_ = p.error;
    }
    QStringList moved, kept;
    for (const std::string& m : movedNodes()) moved << qs(m);
    for (const auto& [node, arg] : s.nodeArgs)
        for (const std::string& k : subtree(session_->document()->nodes, node)) kept << qs(k);
    const QString summary =
        tr("# Into the template: %1\n").arg(moved.join(QStringLiteral(", "))) +
        (kept.isEmpty() ? QString() : tr("# Staying in the tree: %1\n").arg(kept.join(QStringLiteral(", "))));
    if (p.ok)
        preview_->setPlainText(summary + tr("\n# The new template\n") + p.templateYaml +
                               tr("\n# The templated node that takes the place of %1\n").arg(qs(root_)) +
                               p.instanceYaml);
    else
        preview_->setPlainText(tr("# Nothing to show: %1").arg(problem_));
    message_->setText(problem_);
    message_->setVisible(!problem_.isEmpty());
    ok_->setEnabled(problem_.isEmpty());
}

bool MakeTemplateDialog::checkNode(const std::string& node, bool on, const QString& arg) {
    for (QTreeWidgetItemIterator it(nodes_); *it; ++it)
        if ((*it)->data(0, NameRole).toString() == qs(node)) {
            if ((*it)->isDisabled()) return false;
            (*it)->setCheckState(0, on ? Qt::Checked : Qt::Unchecked);
            if (on && !arg.isEmpty()) (*it)->setText(kArgColumn, arg);
            return true;
        }
    return false;
}

bool MakeTemplateDialog::checkField(const std::string& node, const std::string& field, bool on,
                                    const QString& arg) {
    const QString key = fieldKey(node, field);
    for (int i = 0; i < fields_->topLevelItemCount(); ++i)
        if (QTreeWidgetItem* item = fields_->topLevelItem(i); item->data(0, NameRole).toString() == key) {
            item->setCheckState(0, on ? Qt::Checked : Qt::Unchecked);
            if (on && !arg.isEmpty()) item->setText(kArgColumn, arg);
            return true;
        }
    return false;
}

void MakeTemplateDialog::accept() {
    refreshPreview();
    if (!problem_.isEmpty()) return;
    QString error;
    if (!apply(session_, spec(), &error)) {
        message_->setText(error);
        message_->show();
        return;
    }
    QDialog::accept();
}

} // namespace tp::ui
