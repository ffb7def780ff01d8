// Field names (object names) in the form, for tests and focus keeping:
//   inspectorName, inspectorType (a combo box for control nodes, else a label),
//   field:S / field:F / field:R / field:expr / field:true_state / field:false_state (conditions),
//   inspectorSwitchStyle (rewrites a condition in the other style),
//   field:assign and field:expr as AssignmentTable (actions; `field:expr.raw` when it does not split),
//   inspectorArguments (ArgumentForm, its fields arg:<name>), inspectorNote (a member's or the text's note).
#include "inspector_panel.h"

#include "argument_form.h"
#include "assignment_table.h"
#include "checked_line_edit.h"
#include "document_edit.h"
#include "focus_memo.h"
#include "template_preview.h"
#include "template_signature.h"

#include <QApplication>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace tp::ui {

namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

const char* kControlTypes[] = {"sequence", "selector", "skipper", "parallel"};

// The canonical name of a control type, or "" for any other type.
QString controlType(const std::string& t) {
    if (t == "fallback") return QStringLiteral("selector");
    if (t == "rssequence") return QStringLiteral("skipper");
    for (const char* c : kControlTypes)
        if (t == c) return QString::fromLatin1(c);
    return {};
}

QLabel* heading(const QString& text, QWidget* parent) {
    auto* l = new QLabel(text, parent);
    QFont f = l->font();
    f.setBold(true);
    l->setFont(f);
    l->setContentsMargins(0, 8, 0, 0);
    return l;
}

QLabel* hint(const QString& text, QWidget* parent, const char* color = "#6b6b6b") {
    auto* l = new QLabel(text, parent);
    l->setWordWrap(true);
    l->setTextFormat(Qt::PlainText);
    l->setStyleSheet(QStringLiteral("QLabel { color: %1; }").arg(QLatin1String(color)));
    return l;
}

QFormLayout* newForm() {
    auto* f = new QFormLayout;
    f->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    f->setRowWrapPolicy(QFormLayout::DontWrapRows);
    return f;
}

// A field with its message line under it, as one cell of a form.
QWidget* withMessage(CheckedLineEdit* edit, QWidget* parent) {
    auto* w = new QWidget(parent);
    auto* v = new QVBoxLayout(w);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(2);
    v->addWidget(edit);
    v->addWidget(edit->createMessageLabel(w));
    return w;
}

Value assignMap(const Assignments& a) {
    Value m = Value::map();
    for (const auto& [target, expr] : a) m.set(target, Value::scalar(expr));
    return m;
}

Assignments assignmentsOf(const Value& assign) {
    Assignments out;
    for (const auto& e : assign.entries()) out.emplace_back(e.key, e.value.text());
    return out;
}

// setField refuses `children`, which is structure for a control node; for a templated node it is an argument
// like any other (Sequence*'s). It is checked as setField checks arguments (a named node must not be above
// the node, nor another node's child), by setting it under a scratch key first.
bool setListArgument(Document& d, const std::string& node, const std::string& key, const Value& list,
                     std::string& error) {
    if (key != "children") return setField(d.nodes, node, key, list, &error);
    const std::string scratch = "\x01" + key;
    if (!setField(d.nodes, node, scratch, list, &error)) return false;
    for (NodeDecl& n : d.nodes)
        if (n.name == node) {
            n.body.remove(scratch);
            n.body.set(key, list);
        }
    return true;
}

} // namespace

InspectorPanel::InspectorPanel(DocumentSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
    setObjectName(QStringLiteral("inspectorPanel"));
    scroll_ = new QScrollArea(this);
    scroll_->setWidgetResizable(true);
    scroll_->setFrameShape(QFrame::NoFrame);
    auto* v = new QVBoxLayout(this);
    v->setContentsMargins(0, 0, 0, 0);
    v->addWidget(scroll_);
    connect(session_, &DocumentSession::selectionChanged, this, &InspectorPanel::refresh);
    connect(session_, &DocumentSession::documentChanged, this, &InspectorPanel::refresh);
    connect(session_, &DocumentSession::textChanged, this, &InspectorPanel::refresh);
    rebuild(FocusMemo());
}

InspectorPanel::~InspectorPanel() {
    // The form goes first, while this object is whole: a field losing the focus now commits nothing.
    rebuilding_ = true;
    delete scroll_->takeWidget();
}

void InspectorPanel::setTemplateScope(DocumentSession* document, std::function<QString()> templateName) {
    document_ = document;
    templateName_ = std::move(templateName);
    // Typing that does not read keeps the tab's drawing as it was: the form says so and waits.
    for (auto signal : {&DocumentSession::textChanged, &DocumentSession::documentChanged,
                        &DocumentSession::diagnosticsChanged})
        connect(document_, signal, this, &InspectorPanel::refresh);
    rebuild(FocusMemo());
}

QString InspectorPanel::firstError() const {
    const Diagnostics& diags = (inTemplate() ? document_ : session_)->diagnostics();
    for (const Diagnostic& d : diags.all()) {
        if (d.severity != Severity::Error) continue;
        const QString msg = qs(d.message);
        if (d.loc.line <= 0) return msg;
        return d.loc.column > 0 ? tr("line %1, column %2: %3").arg(d.loc.line).arg(d.loc.column).arg(msg)
                                : tr("line %1: %2").arg(d.loc.line).arg(msg);
    }
    return tr("no error reported");
}

const TemplateDecl* InspectorPanel::scopeTemplate() const {
    const Document* doc = document_ ? document_->document() : nullptr;
    return doc ? doc->findTemplate(templateName_().toStdString()) : nullptr;
}

QStringList InspectorPanel::scopeArguments() const {
    QStringList out;
    if (const TemplateDecl* t = scopeTemplate())
        for (const TemplateArgument& a : templateArguments(*t)) out << qs(a.name);
    return out;
}

FieldCheck InspectorPanel::checkText(const QString& text, const Check& check) const {
    if (!inTemplate()) return check(text);
    const FieldCheck c = checkTemplateText(text, scopeArguments());
    return c.ok() ? check(asExpanded(text)) : c;
}

void InspectorPanel::commitTyping() {
    if (!content_) return;
    if (auto* edit = qobject_cast<CheckedLineEdit*>(QApplication::focusWidget());
        edit && content_->isAncestorOf(edit))
        edit->commit();
}

void InspectorPanel::refresh() {
    if (applying_ || rebuilding_) return; // apply() rebuilds once the edit and its selection are done
    const InspectorTarget t = inspectorTarget(session_->tree(), session_->selectedNode());
    if (content_ && t.declaration == target_.declaration && t.member == target_.member &&
        session_->text() == shownText_ && (session_->document() != nullptr) == shownReadable_ &&
        (inTemplate() ? document_ : session_)->textHasErrors() == shownErrors_)
        return; // the same form: keep it, and whatever is being typed in it
    rebuild(FocusMemo::capture(this));
}

void InspectorPanel::rebuild(const FocusMemo& memo) {
    rebuilding_ = true;
    target_ = inspectorTarget(session_->tree(), session_->selectedNode());
    shownText_ = session_->text();
    shownErrors_ = (inTemplate() ? document_ : session_)->textHasErrors();
    shownReadable_ = session_->document() != nullptr;
    const int scrolled = scroll_->verticalScrollBar()->value();
    // The old form may be the sender of the signal that brought us here: it goes later, and out of sight
    // first (its fields' focus-out commits are ignored while rebuilding_).
    if (QWidget* old = scroll_->takeWidget()) {
        // Hiding a focused field would hand the focus to the next widget of the window (another dock):
        // the panel keeps it until the memo gives it to the new field.
        if (QWidget* f = QApplication::focusWidget(); f && old->isAncestorOf(f))
            setFocus(Qt::OtherFocusReason);
        old->hide();
        old->deleteLater();
    }
    content_ = new QWidget;
    content_->setObjectName(QStringLiteral("inspectorContent"));
    auto* page = new QVBoxLayout(content_);
    const Document* doc = session_->document();
    const NodeDecl* decl = doc && !target_.declaration.empty() ? doc->findNode(target_.declaration) : nullptr;
    const Value* cls = decl ? decl->body.find("class") : nullptr;
    if (!target_.member.empty()) {
        buildMember(page);
    } else if (decl && inTemplate() && cls && cls->isScalar() && cls->text() == kPlaceholderClass) {
        page->addWidget(heading(qs(decl->name), content_));
        // A slot is an argument, or a list the template constructs from one (sequence_star's `$latches`).
        const TemplateDecl* t = session_->build()->library.templates.find(templateName_().toStdString());
        bool argument = !t;
        for (const TemplateArgument& a : t ? templateArguments(*t) : std::vector<TemplateArgument>{})
            argument = argument || "$" + a.name == decl->name;
        auto* n =
            hint(argument ? tr("An argument of template %1: each templated node passes its own node here.")
                                .arg(templateName_())
                          : tr("Made by template %1 from its arguments (`construct`): each templated node "
                               "gets its own.")
                                .arg(templateName_()),
                 content_);
        n->setObjectName(QStringLiteral("inspectorNote"));
        page->addWidget(n);
    } else if (decl && inTemplate() && !scopeTemplate()) {
        auto* n = hint(tr("Template %1 is not this document's (built-in or imported): copy it into the "
                          "document to change it.")
                           .arg(templateName_()),
                       content_);
        n->setObjectName(QStringLiteral("inspectorNote"));
        page->addWidget(n);
        buildNode(page, *decl);
        content_->setEnabled(false);
    } else if (decl) {
        if (shownErrors_) {
            auto* n = hint(tr("The YAML text does not read (%1): fix it in the text pane to edit here.")
                               .arg(firstError()),
                           content_, "#c62828");
            n->setObjectName(QStringLiteral("inspectorNote"));
            page->addWidget(n);
        }
        buildNode(page, *decl);
    } else {
        // Nothing to edit: say why, above all when the file does not read.
        const bool unread = session_->hasDocument() && !doc;
        QString text = !session_->hasDocument() ? tr("No file is open.")
                       : unread ? tr("The file does not read (%1). Fix it in the YAML text (View \u25b8 YAML "
                                     "Text): the tree is drawn as soon as it reads.")
                                      .arg(firstError())
                                : tr("Select a node to edit it here.");
        if (doc && shownErrors_)
            text = tr("The YAML text does not read (%1): the canvas shows the last good tree; fix the text to "
                      "edit here.")
                       .arg(firstError());
        auto* n = hint(text, content_, unread || shownErrors_ ? "#c62828" : "#6b6b6b");
        n->setObjectName(QStringLiteral("inspectorNote"));
        page->addWidget(n);
    }
    page->addStretch();
    scroll_->setWidget(content_);
    // The new form has its height once laid out: scroll back to where the user was then.
    if (scrolled > 0)
        QTimer::singleShot(0, scroll_,
                           [this, scrolled] { scroll_->verticalScrollBar()->setValue(scrolled); });
    memo.restore(content_);
    rebuilding_ = false;
}

void InspectorPanel::buildMember(QVBoxLayout* page) {
    auto* title = heading(qs(target_.member), content_);
    page->addWidget(title);
    auto* n = hint(tr("Made by the templated node `%1` (template %2): it is not written in the file. Edit "
                      "the arguments of `%1`, or the template.")
                       .arg(qs(target_.owner), qs(target_.ownerTemplate)),
                   content_);
    n->setObjectName(QStringLiteral("inspectorNote"));
    page->addWidget(n);
    auto* go = new QPushButton(tr("Select %1").arg(qs(target_.owner)), content_);
    go->setObjectName(QStringLiteral("inspectorSelectOwner"));
    const std::string owner = target_.owner;
    connect(go, &QPushButton::clicked, this, [this, owner] { session_->selectByName(owner); });
    page->addWidget(go, 0, Qt::AlignLeft);
}

void InspectorPanel::buildNode(QVBoxLayout* page, const NodeDecl& decl) {
    const std::string node = decl.name;
    const QString qnode = qs(node);
    auto* form = newForm();
    page->addLayout(form);

    const Document* doc = session_->document();
    const bool templ = inTemplate();
    auto* name = new CheckedLineEdit(
        [doc = *doc, qnode, templ](const QString& s) { return checkNodeName(doc, qnode, s, templ); });
    name->setObjectName(QStringLiteral("inspectorName"));
    name->setCommittedText(qnode);
    connect(name, &CheckedLineEdit::committed, this, [this, node, name](const QString& text) {
        QString why;
        const std::string to = text.toStdString();
        const std::string t = inTemplate() ? templateName_().toStdString() : std::string();
        const auto rename = [&](Document& d, std::string& e) {
            return t.empty() ? renameNode(d, session_->tree(), node, to, &e)
                             : renameInTemplate(d, t, node, to, &e);
        };
        if (!apply(tr("Rename %1 to %2").arg(qs(node), text), rename, &why, to, true)) name->refuse(why);
    });
    form->addRow(tr("Name"), withMessage(name, content_));

    const QString control = controlType(decl.type());
    if (!control.isEmpty()) {
        auto* type = new QComboBox(content_);
        type->setObjectName(QStringLiteral("inspectorType"));
        for (const char* c : kControlTypes) type->addItem(QString::fromLatin1(c));
        type->setCurrentText(control);
        connect(type, &QComboBox::activated, this, [this, node, type] {
            const std::string to = type->currentText().toStdString();
            if (controlType(session_->document()->findNode(node)->type()).toStdString() == to) return;
            QString why;
            apply(
                tr("Change type of %1 to %2").arg(qs(node), qs(to)),
                [&](Document& d, std::string& e) { return changeType(d.nodes, node, to, &e); }, &why);
        });
        form->addRow(tr("Type"), type);
    } else {
        QString text = qs(decl.type());
        if (decl.isTemplated()) {
            const TemplateDecl* t = session_->build()->library.templates.find(decl.templateName());
            text += t ? (t->builtin                   ? tr("  (built-in template)")
                         : doc->findTemplate(t->name) ? tr("  (template of this file)")
                                                      : tr("  (imported template)"))
                      : tr("  (unknown template)");
        }
        auto* type = new QLabel(text, content_);
        type->setObjectName(QStringLiteral("inspectorType"));
        type->setTextInteractionFlags(Qt::TextSelectableByMouse);
        form->addRow(tr("Type"), type);
    }

    if (decl.isTemplated())
        buildArguments(page, decl);
    else if (decl.type() == "condition")
        buildCondition(form, decl);
    else if (decl.type() == "action")
        buildAction(page, decl);
    content_->setEnabled(!shownErrors_ && (!inTemplate() || scopeTemplate()));
}

void InspectorPanel::buildCondition(QFormLayout* form, const NodeDecl& decl) {
    const Value& b = decl.body;
    const bool abtm2 = !b.find("S") && !b.find("F") && !b.find("R") &&
                       (b.find("expr") || b.find("true_state") || b.find("false_state"));
    // The same form as the name: the labels line up.
    form->addRow(heading(abtm2 ? tr("Condition (expr, true_state, false_state)") : tr("Condition (S, F, R)"),
                         content_));
    form->addRow(hint(abtm2 ? tr("When expr is non-zero the node returns true_state (S if absent), "
                                 "otherwise false_state (R if absent).")
                            : tr("The first of F, S, R whose expression is non-zero decides; otherwise "
                                 "the one written `default`; otherwise R."),
                      content_));
    const std::string node = decl.name;
    // The other style, when it can say the same (one expression).
    auto* other = new QPushButton(
        abtm2 ? tr("Write as S, F, R") : tr("Write as expr, true_state, false_state"), content_);
    other->setObjectName(QStringLiteral("inspectorSwitchStyle"));
    connect(other, &QPushButton::clicked, this, [this, node, abtm2] {
        QString why;
        apply(
            abtm2 ? tr("Rewrite %1 as S, F, R").arg(qs(node))
                  : tr("Rewrite %1 as expr, true_state, false_state").arg(qs(node)),
            [&](Document& d, std::string& e) { return switchConditionStyle(d.nodes, node, &e); }, &why);
    });
    form->addRow(QString(), other);
    const char* const abtm1Keys[] = {"S", "F", "R"};
    const char* const abtm2Keys[] = {"expr", "true_state", "false_state"};
    for (const char* key : abtm2 ? abtm2Keys : abtm1Keys) {
        const bool state = std::string(key) != "expr" && abtm2;
        auto* edit = new CheckedLineEdit([this, state](const QString& s) {
            return state ? checkState(s, true)
                         : checkText(s, [](const QString& t) { return checkExpression(t, true); });
        });
        edit->setObjectName(QStringLiteral("field:%1").arg(QLatin1String(key)));
        const Value* v = b.find(key);
        edit->setCommittedText(v ? qs(v->text()) : QString());
        edit->setPlaceholderText(std::string(key) == "true_state"    ? tr("S (when absent)")
                                 : std::string(key) == "false_state" ? tr("R (when absent)")
                                                                     : tr("(absent)"));
        const std::string k = key;
        connect(edit, &CheckedLineEdit::committed, this, [this, node, k, edit](const QString& text) {
            QString why;
            if (!setOrRemove(node, k, text, &why)) edit->refuse(why);
        });
        form->addRow(QString::fromLatin1(key), withMessage(edit, content_));
    }
}

void InspectorPanel::buildAction(QVBoxLayout* page, const NodeDecl& decl) {
    page->addWidget(heading(tr("Action: assignments, in order"), content_));
    const std::string node = decl.name;
    const Value* assign = decl.body.find("assign");
    const Value* expr = decl.body.find("expr");
    auto table = [&](const std::string& key, const Assignments& rows) {
        auto* t = new AssignmentTable(QStringLiteral("field:%1").arg(qs(key)), content_,
                                      inTemplate() ? std::optional(scopeArguments()) : std::nullopt);
        t->setAssignments(rows);
        connect(t, &AssignmentTable::changed, this, [this, node, key, t](const Assignments& a) {
            QString why;
            const Value v = key == "assign" ? assignMap(a) : Value::scalar(joinAssignments(a));
            if (!apply(
                    tr("Set %1 of %2").arg(qs(key), qs(node)),
                    [&](Document& d, std::string& e) { return setField(d.nodes, node, key, v, &e); }, &why)) {
                t->messageLabel()->setText(why);
                t->messageLabel()->show();
            }
        });
        page->addWidget(t);
    };
    if (assign || !expr) table("assign", assign ? assignmentsOf(*assign) : Assignments{});
    if (!expr) return;
    if (assign) page->addWidget(hint(tr("Then, from `expr`:"), content_));
    std::string error;
    if (std::optional<Assignments> a = splitAssignments(expr->text(), &error)) {
        table("expr", *a);
        return;
    }
    // Not `a = b; ...`: edit it as one line until it splits.
    auto* raw = new CheckedLineEdit([this](const QString& text) {
        return checkText(text, [](const QString& s) {
            std::string e;
            std::optional<Assignments> a = splitAssignments(s.toStdString(), &e);
            if (!a) return FieldCheck{QString::fromStdString(e), {}};
            for (const auto& [target, value] : *a) {
                FieldCheck c = checkVariableName(qs(target));
                if (c.ok()) c = checkExpression(qs(value), false);
                if (!c.ok()) return FieldCheck{qs(target) + QStringLiteral(": ") + c.error, {}};
            }
            return FieldCheck{};
        });
    });
    raw->setObjectName(QStringLiteral("field:expr.raw"));
    raw->setCommittedText(qs(expr->text()));
    connect(raw, &CheckedLineEdit::committed, this, [this, node, raw](const QString& text) {
        QString why;
        if (!setOrRemove(node, "expr", text, &why)) raw->refuse(why);
    });
    page->addWidget(withMessage(raw, content_));
}

void InspectorPanel::buildArguments(QVBoxLayout* page, const NodeDecl& decl) {
    const TemplateDecl* t = session_->build()->library.templates.find(decl.templateName());
    page->addWidget(heading(tr("Arguments of %1").arg(qs(decl.type())), content_));
    if (t) {
        const std::string sig = signatureText(templateArguments(*t));
        page->addWidget(hint(sig.empty() ? tr("The template takes no arguments.")
                                         : tr("Signature: %1   (* required, [] a list)").arg(qs(sig)),
                             content_));
    } else {
        page->addWidget(hint(
            tr("The template %1 is not known: its fields are shown as written.").arg(qs(decl.templateName())),
            content_, "#c62828"));
    }
    QStringList names;
    for (const NodeDecl& n : session_->document()->nodes) names << qs(n.name);
    auto* form = new ArgumentForm(decl, t, names, content_);
    form->setObjectName(QStringLiteral("inspectorArguments"));
    const std::string node = decl.name;
    connect(form, &ArgumentForm::valueSet, this,
            [this, node, form](const QString& arg, const QString& value) {
                QString why;
                if (!setOrRemove(node, arg.toStdString(), value, &why)) form->refuse(arg, why);
            });
    connect(form, &ArgumentForm::removed, this, [this, node, form](const QString& arg) {
        QString why;
        if (!setOrRemove(node, arg.toStdString(), QString(), &why)) form->refuse(arg, why);
    });
    connect(form, &ArgumentForm::listSet, this,
            [this, node, form](const QString& arg, const QStringList& items) {
                Value list = Value::list();
                for (const QString& i : items) list.push(Value::scalar(i.toStdString()));
                const std::string key = arg.toStdString();
                const NodeDecl* now = session_->document()->findNode(node);
                if (const Value* v = now ? now->body.find(key) : nullptr; v && *v == list) return; // as it is
                QString why;
                if (!apply(
                        tr("Set %1 of %2").arg(arg, qs(node)),
                        [&](Document& d, std::string& e) { return setListArgument(d, node, key, list, e); },
                        &why))
                    form->refuse(arg, why);
            });
    page->addWidget(form);
}

bool InspectorPanel::setOrRemove(const std::string& node, const std::string& key, const QString& text,
                                 QString* why) {
    const NodeDecl* decl = session_->document() ? session_->document()->findNode(node) : nullptr;
    if (!decl) return false;
    const std::string value = text.trimmed().toStdString();
    const Value* now = decl->body.find(key);
    if (value.empty()) {
        if (!now) return true; // nothing to remove
        if (decl->type() == "condition") {
            const Value& b = decl->body;
            int rules = 0;
            for (const char* k : {"S", "F", "R", "expr"}) rules += b.find(k) && k != key ? 1 : 0;
            if (rules == 0) {
                if (why) *why = tr("a condition needs at least one of S, F, R (or expr): write `default`");
                return false;
            }
        }
        return apply(
            tr("Remove %1 of %2").arg(qs(key), qs(node)),
            [&](Document& d, std::string& e) { return removeField(d.nodes, node, key, &e); }, why);
    }
    if (now && now->isScalar() && now->text() == value) return true; // the same value: nothing to do
    return apply(
        tr("Set %1 of %2").arg(qs(key), qs(node)),
        [&](Document& d, std::string& e) { return setField(d.nodes, node, key, Value::scalar(value), &e); },
        why);
}

bool InspectorPanel::apply(const QString& name, const DocumentSession::EditFn& fn, QString* why,
                           const std::string& select, bool wholeDocument) {
    if (applying_ || rebuilding_) return true; // a field of the old form leaving: already handled
    applying_ = true;
    const FocusMemo memo = FocusMemo::capture(this);
    QString error;
    bool ok = false;
    if (!inTemplate()) {
        ok = session_->edit(name, fn, &error, select);
    } else {
        // The change goes to the template in the document; the tab draws it again from there.
        const std::string t = templateName_().toStdString();
        ok = document_->edit(
            tr("%1 in template %2").arg(name, qs(t)),
            [&](Document& doc, std::string& e) {
                if (wholeDocument) return fn(doc, e);
                auto it = std::find_if(doc.templates.begin(), doc.templates.end(),
                                       [&](const TemplateDecl& d) { return d.name == t; });
                if (it == doc.templates.end()) {
                    e = "template " + t + " is not this document's: copy it into the document to change it";
                    return false;
                }
                Document scratch;
                scratch.nodes = templateNodes(*it);
                if (!fn(scratch, e)) return false;
                setTemplateNodes(*it, std::move(scratch.nodes));
                return true;
            },
            &error);
    }
    if (ok && !select.empty()) session_->selectByName(select);
    applying_ = false;
    if (!ok) {
        if (why) *why = error;
        emit message(tr("%1: %2").arg(name, error));
        return false;
    }
    rebuild(memo);
    emit message(name);
    return true;
}

} // namespace tp::ui
