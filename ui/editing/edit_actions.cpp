#include "edit_actions.h"

#include "declaration_text.h"

#include "build.h"
#include "document_edit.h"
#include "document_session.h"
#include "tree_canvas.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QWidget>

#include <algorithm>

namespace tp::ui {

namespace {

const char* kNodesMime = "application/x-treeplate-nodes";

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

// A new node's name: what it is (its type, or its template's name).
std::string baseName(const std::string& type) {
    if (type.rfind("t/", 0) == 0) return type.substr(2);
    if (type.rfind("template/", 0) == 0) return type.substr(9);
    return type;
}

const NodeDecl* findIn(const std::vector<NodeDecl>& nodes, const std::string& name) {
    for (const NodeDecl& n : nodes)
        if (n.name == name) return &n;
    return nullptr;
}

int templateIndex(const Document& doc, const std::string& name) {
    for (std::size_t i = 0; i < doc.templates.size(); ++i)
        if (doc.templates[i].name == name) return static_cast<int>(i);
    return -1;
}

} // namespace

EditActions::EditActions(DocumentSession* session, QWidget* window)
    : QObject(window), session_(session), display_(session), window_(window) {
    createActions();
}

EditActions::EditActions(DocumentSession* session, DocumentSession* display, const QString& templateName,
                         QWidget* window)
    : QObject(window), session_(session), display_(display), scope_(templateName), window_(window) {
    createActions();
    auto* a = new QAction(tr("Rename &Template…"), window_);
    a->setObjectName(QStringLiteral("renameTemplate"));
    connect(a, &QAction::triggered, this, [this] { renameTemplateDialog(scope_); });
    window_->addAction(a);
    // The template's own state (read-only, gone) is the document's.
    connect(session_, &DocumentSession::documentChanged, this, &EditActions::updateEnabled);
    connect(session_, &DocumentSession::textChanged, this, &EditActions::updateEnabled);
    updateEnabled();
}

void EditActions::createActions() {
    auto make = [this](const char* name, const QString& text, const QList<QKeySequence>& keys, auto slot) {
        auto* a = new QAction(text, window_);
        a->setObjectName(QString::fromLatin1(name));
        a->setShortcuts(keys);
        // Only while the canvas (or another non-text widget of the window) has the focus: in the text pane
        // Delete and Ctrl+C are the text's.
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        connect(a, &QAction::triggered, this, slot);
        window_->addAction(a);
        return a;
    };
    make("addChild", tr("Add &Child Action"), {QKeySequence(Qt::Key_Insert)}, [this] { addChild("action"); });
    make("insertParent", tr("Insert &Parent Sequence"), {QKeySequence(Qt::CTRL | Qt::Key_Insert)},
         [this] { insertParent("sequence"); });
    make("deleteSubtree", tr("&Delete Subtree"), {QKeySequence::Delete}, [this] {
        if (!forwardToText("delete")) deleteSelected(false);
    });
    make("deleteNode", tr("Delete Node, &Keep Children"), {QKeySequence(Qt::SHIFT | Qt::Key_Delete)},
         [this] { deleteSelected(true); });
    make("cut", tr("Cu&t"), {QKeySequence::Cut}, [this] {
        if (!forwardToText("cut")) cutSelected();
    });
    make("copy", tr("&Copy"), {QKeySequence::Copy}, [this] {
        if (!forwardToText("copy")) copySelected();
    });
    make("paste", tr("&Paste"), {QKeySequence::Paste}, [this] {
        if (!forwardToText("paste")) paste();
    });
    make("moveUp", tr("Move &Up"), {QKeySequence(Qt::ALT | Qt::Key_Up)}, [this] { moveSelected(-1); });
    make("moveDown", tr("Move Dow&n"), {QKeySequence(Qt::ALT | Qt::Key_Down)}, [this] { moveSelected(+1); });
    make("rename", tr("&Rename…"), {QKeySequence(Qt::Key_F2)}, [this] { renameDialog(); });
    make("inlineInstance", tr("&Inline Templated Node"), {}, [this] { inlineSelected(); });
    connect(display_, &DocumentSession::selectionChanged, this, &EditActions::updateEnabled);
    connect(display_, &DocumentSession::documentChanged, this, &EditActions::updateEnabled);
    connect(display_, &DocumentSession::textChanged, this, &EditActions::updateEnabled);
    updateEnabled();
}

void EditActions::setTemplateScope(const QString& templateName) {
    if (scope_.isEmpty() || templateName == scope_) return; // the document's scope stays the document's
    scope_ = templateName;
    updateEnabled();
}

bool EditActions::isReadOnly() const {
    if (scope_.isEmpty()) return false;
    const Document* doc = session_->document();
    return !doc || !doc->findTemplate(scope_.toStdString());
}

QString EditActions::readOnlyReason() const {
    const std::string name = scope_.toStdString();
    const Build* b = session_->build();
    if (const TemplateDecl* t = b ? b->library.templates.find(name) : nullptr) {
        if (t->builtin) return tr("built-in templates are read-only: copy it into the document first");
        return tr("template %1 comes from %2: edit it there, or copy it into the document first")
            .arg(scope_, qs(b->library.templates.originOf(name)));
    }
    return tr("the document has no template %1").arg(scope_);
}

const std::vector<NodeDecl>& EditActions::scopeNodes() const {
    static const std::vector<NodeDecl> none;
    const Document* doc = session_->document();
    if (!doc) return none;
    if (scope_.isEmpty()) return doc->nodes;
    const std::string name = scope_.toStdString();
    const TemplateDecl* t = doc->findTemplate(name);
    const Build* b = session_->build();
    // Built in or imported: shown (and copied) as the library has it.
    if (!t && b) t = b->library.templates.find(name);
    templateNodes_ = t ? templateNodes(*t) : std::vector<NodeDecl>();
    return templateNodes_;
}

std::string EditActions::newName(const std::string& base) const {
    // The session's tree is the document's expansion: uniqueName need not expand it again.
    if (scope_.isEmpty()) return uniqueName(*session_->document(), session_->tree(), base);
    // A template's own node: each instance makes its own `_<instance>_base`.
    return uniqueName(scopeNodes(), "~" + base);
}

QAction* EditActions::action(const QString& name) const {
    return window_->findChild<QAction*>(name);
}

std::string EditActions::declarationOf(int treeNode) const {
    const Tree& t = display_->tree();
    if (treeNode < 0 || treeNode >= static_cast<int>(t.nodes.size())) return {};
    const TreeNode& n = t.nodes[treeNode];
    std::string name;
    if (n.instance < 0) {
        name = n.name;
    } else {
        // The `$name` node of a templated node the file declares is that templated node.
        for (int i : t.instancesRootedAt(treeNode))
            if (t.instances[i].parentInstance < 0) name = t.instances[i].name;
    }
    // In a template, the drawn argument slots (`$child`) are not its nodes.
    if (!scope_.isEmpty() && !name.empty() && !findIn(scopeNodes(), name)) return {};
    return name;
}

std::string EditActions::editTarget() {
    std::string target = selectedDeclaration();
    if (!target.empty() || scope_.isEmpty()) return target;
    const Tree& t = display_->tree();
    const int node = display_->selectedNode();
    if (scopeNodes().empty())
        emit message(readOnlyReason()); // the template is gone
    else if (node < 0 || node >= static_cast<int>(t.nodes.size()))
        emit message(tr("Select a node of template %1.").arg(scope_));
    else if (t.nodes[node].instance >= 0)
        emit message(tr("%1 is made by a templated node of template %2: edit that node, or its template.")
                         .arg(qs(t.nodes[node].name), scope_));
    else
        emit message(tr("%1 is an argument of template %2, not one of its nodes: each instance passes its "
                        "own.")
                         .arg(qs(t.nodes[node].name), scope_));
    return {};
}

std::string EditActions::selectedDeclaration() const {
    return declarationOf(display_->selectedNode());
}

bool EditActions::forwardToText(const char* what) {
    // From the Edit menu while a text field has the focus (the YAML pane, a form field), Cut, Copy, Paste
    // and Delete are the text's, as in any editor.
    QWidget* w = QApplication::focusWidget();
    const QString op = QString::fromLatin1(what);
    const auto act = [&op](auto* t, const auto& erase) {
        if (op == "cut")
            t->cut();
        else if (op == "copy")
            t->copy();
        else if (op == "paste")
            t->paste();
        else
            erase();
        return true;
    };
    if (auto* t = qobject_cast<QPlainTextEdit*>(w)) return act(t, [t] { t->textCursor().deleteChar(); });
    if (auto* t = qobject_cast<QLineEdit*>(w)) return act(t, [t] { t->del(); });
    return false;
}

void EditActions::setSuspended(bool suspended) {
    suspended_ = suspended;
    updateEnabled();
}

void EditActions::updateEnabled() {
    const bool editable = !suspended_ && session_->document() && !session_->textHasErrors() && !isReadOnly();
    const std::string target = selectedDeclaration();
    const bool hasTarget = editable && !target.empty();
    const NodeDecl* decl = hasTarget ? session_->document()->findNode(target) : nullptr;
    const bool templated = scope_.isEmpty() && decl && decl->isTemplated();
    for (const char* n :
         {"insertParent", "deleteSubtree", "deleteNode", "cut", "moveUp", "moveDown", "rename"})
        action(n)->setEnabled(hasTarget);
    // A read-only template's nodes can still be copied.
    action("copy")->setEnabled(!suspended_ && (hasTarget || (isReadOnly() && !target.empty())));
    const bool empty = editable && scope_.isEmpty() && session_->document()->nodes.empty();
    action("addChild")->setEnabled(hasTarget || empty);
    action("paste")->setEnabled(hasTarget || empty);
    action("inlineInstance")->setEnabled(templated);
    if (QAction* a = scope_.isEmpty() ? nullptr : action("renameTemplate")) a->setEnabled(editable);
}

bool EditActions::run(const QString& name, const std::string& target, const Op& op,
                      const std::string& select) {
    if (isReadOnly()) {
        emit message(tr("%1: %2").arg(name, readOnlyReason()));
        return false;
    }
    const QString command = scope_.isEmpty() ? name : tr("%1 in template %2").arg(name, scope_);
    const std::string templ = scope_.toStdString();
    QString why;
    const bool ok = session_->edit(
        command,
        [&](Document& doc, std::string& error) {
            if (templ.empty()) {
                Target t{doc, doc.nodes};
                return op(t, target, error);
            }
            const int i = templateIndex(doc, templ);
            if (i < 0) {
                error = "the document has no template " + templ;
                return false;
            }
            std::vector<NodeDecl> nodes = templateNodes(doc.templates[i]);
            Target t{doc, nodes, i};
            if (!op(t, target, error)) return false;
            setTemplateNodes(doc.templates[i], std::move(nodes));
            return true;
        },
        &why, display_ == session_ ? select : std::string(), DocumentSession::Rewrite::Patch, pasted_);
    if (!ok) {
        emit message(tr("%1: %2").arg(command, why));
        return false;
    }
    if (!select.empty()) display_->selectByName(select);
    emit message(command);
    return true;
}

bool EditActions::addChild(const QString& type) {
    const Document* doc = session_->document();
    if (!doc) return false;
    std::string parent = scope_.isEmpty() ? selectedDeclaration() : editTarget();
    if (parent.empty() && (!scope_.isEmpty() || !doc->nodes.empty())) {
        if (scope_.isEmpty())
            emit message(tr("Select the node to add a child to (a node of the file, not of a template)."));
        return false;
    }
    const std::string t = type.toStdString();
    const std::string name = newName(baseName(t));
    return run(
        tr("Add %1").arg(qs(name)), parent,
        [&](Target& d, const std::string& p, std::string& error) {
            return addNode(d.nodes, newNode(name, t), p, -1, &error);
        },
        name);
}

bool EditActions::insertParent(const QString& type) {
    const Document* doc = session_->document();
    const std::string target = editTarget();
    if (!doc || target.empty()) return false;
    const std::string t = type.toStdString();
    const std::string name = newName(baseName(t));
    return run(
        tr("Insert %1 above %2").arg(qs(name), qs(target)), target,
        [&](Target& d, const std::string& n, std::string& error) {
            return d.templ < 0 ? tp::insertParent(d.doc, n, newNode(name, t), &error)
                               : tp::insertParent(d.nodes, n, newNode(name, t), &error);
        },
        name);
}

bool EditActions::deleteSelected(bool keepChildren) {
    const std::string target = editTarget();
    if (target.empty()) return false;
    const std::string parent = parentOf(scopeNodes(), target);
    if (keepChildren)
        return run(
            tr("Delete %1 (keep children)").arg(qs(target)), target,
            [](Target& d, const std::string& n, std::string& error) {
                return d.templ < 0 ? deleteKeepChildren(d.doc, n, &error)
                                   : deleteKeepChildren(d.nodes, n, &error);
            },
            parent);
    return run(tr("Delete %1").arg(qs(target)), target, removeSubtree, parent);
}

bool EditActions::removeSubtree(Target& t, const std::string& node, std::string& error) {
    return t.templ < 0 ? deleteSubtree(t.doc, node, &error) : deleteSubtree(t.nodes, node, &error);
}

bool EditActions::copySelected() {
    // The declarations as the file writes them, comments included: from the places of the text as it is.
    session_->settle();
    session_->waitForPlaces();
    const std::string target = editTarget();
    const Document* doc = session_->document();
    if (target.empty() || !doc) return false;
    const NodeList& nodes = scopeNodes();
    const std::optional<std::string> written =
        declarationsText(session_->text().toStdString(), nodes, subtree(nodes, target));
    const QString yaml = qs(written ? *written : subtreeToYaml(nodes, target));
    auto* mime = new QMimeData;
    mime->setText(yaml); // pastes into any text editor too
    mime->setData(kNodesMime, yaml.toUtf8());
    QApplication::clipboard()->setMimeData(mime);
    emit message(tr("Copied %1 and its subtree").arg(qs(target)));
    return true;
}

bool EditActions::cutSelected() {
    const std::string target = editTarget();
    if (target.empty()) return false;
    if (isReadOnly()) {
        emit message(tr("Cut %1: %2").arg(qs(target), readOnlyReason()));
        return false;
    }
    if (!copySelected()) return false;
    const std::string parent = parentOf(scopeNodes(), target);
    return run(tr("Cut %1").arg(qs(target)), target, removeSubtree, parent);
}

bool EditActions::paste() {
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    if (!mime) return false;
    const std::string yaml =
        mime->hasFormat(kNodesMime) ? mime->data(kNodesMime).toStdString() : mime->text().toStdString();
    if (yaml.empty()) {
        emit message(tr("Paste: the clipboard holds no nodes."));
        return false;
    }
    const Document* doc = session_->document();
    const std::string parent = scope_.isEmpty() ? selectedDeclaration() : editTarget();
    if (!doc || (parent.empty() && (!scope_.isEmpty() || !doc->nodes.empty()))) {
        if (scope_.isEmpty()) emit message(tr("Paste: select the node to paste under."));
        return false;
    }
    std::string root;
    const int errorsBefore = session_->diagnostics().errorCount();
    pasted_ = &yaml; // the pasted lines are written as the clipboard has them, comments included
    const bool ok = run(tr("Paste"), parent, [&](Target& d, const std::string& p, std::string& error) {
        if (!pasteSubtree(d.nodes, d.doc, yaml, p, -1, &root, &error)) return false;
        if (d.templ >= 0) return true; // a template is checked when an instance uses it
        // Pasted nodes may name nodes of the tree (a templated node's argument) and make a cycle or a second
        // parent: refused, with the first new error.
        Document check = d.doc;
        check.nodes = d.nodes;
        auto b = buildFromDocument(std::move(check));
        if (b->diags.errorCount() <= errorsBefore) return true;
        for (const Diagnostic& e : b->diags.all())
            if (e.severity == Severity::Error) error = "the pasted nodes would break the tree: " + e.message;
        return false;
    });
    pasted_ = nullptr;
    if (ok) display_->selectByName(root);
    return ok;
}

bool EditActions::moveSelected(int delta) {
    const std::string target = editTarget();
    if (target.empty()) return false;
    return run(
        delta < 0 ? tr("Move %1 up").arg(qs(target)) : tr("Move %1 down").arg(qs(target)), target,
        [delta](Target& d, const std::string& n, std::string& error) {
            return moveAmongSiblings(d.nodes, n, delta, &error);
        },
        target);
}

bool EditActions::renameSelected(const QString& newName) {
    const std::string target = editTarget();
    const std::string to = newName.trimmed().toStdString();
    if (target.empty() || to.empty() || to == target) return false;
    const std::string templ = scope_.toStdString();
    return run(
        tr("Rename %1 to %2").arg(qs(target), qs(to)), target,
        [&](Target& d, const std::string& n, std::string& error) {
            if (d.templ < 0) return renameNode(d.doc, session_->tree(), n, to, &error);
            // The document's references to what the instances make of the name follow too.
            if (!renameInTemplate(d.doc, templ, n, to, &error)) return false;
            d.nodes = templateNodes(d.doc.templates[d.templ]);
            return true;
        },
        to);
}

void EditActions::renameDialog() {
    const std::string target = editTarget();
    if (target.empty()) return;
    QString name;
    if (askName_) {
        name = askName_(qs(target));
    } else {
        bool ok = false;
        name = QInputDialog::getText(window_, tr("Rename node"),
                                     tr("New name of %1 (every reference follows):").arg(qs(target)),
                                     QLineEdit::Normal, qs(target), &ok);
        if (!ok) return;
    }
    renameSelected(name);
}

bool EditActions::changeSelectedType(const QString& type) {
    const std::string target = editTarget();
    if (target.empty()) return false;
    const std::string t = type.toStdString();
    return run(
        tr("Make %1 a %2").arg(qs(target), type), target,
        [&](Target& d, const std::string& n, std::string& error) {
            return changeType(d.nodes, n, t, &error);
        },
        target);
}

bool EditActions::moveNode(const QString& name, int targetTreeNode) {
    const std::string node = name.toStdString();
    const std::string target = declarationOf(targetTreeNode);
    if (node.empty() || target.empty()) {
        emit message(scope_.isEmpty() ? tr("Move: drop it on a node of the file.")
                                      : tr("Move: drop it on a node of template %1.").arg(scope_));
        return false;
    }
    return run(
        tr("Move %1 under %2").arg(name, qs(target)), node,
        [&](Target& d, const std::string& n, std::string& error) {
            return d.templ < 0 ? tp::moveNode(d.doc, n, target, -1, &error)
                               : tp::moveNode(d.nodes, n, target, -1, &error);
        },
        node);
}

bool EditActions::moveNodeBeside(const QString& name, int targetTreeNode, bool after) {
    const std::string node = name.toStdString();
    const std::string target = declarationOf(targetTreeNode);
    if (node.empty() || target.empty() || node == target) return false;
    const std::vector<NodeDecl>& nodes = scopeNodes();
    const std::string parent = parentOf(nodes, target);
    if (parent.empty()) {
        emit message(tr("Move: the root has no siblings; drop on the middle of a node to move under it."));
        return false;
    }
    // The index it will have among the parent's children once it has left its place.
    std::vector<std::string> siblings = childrenOf(nodes, parent);
    std::erase(siblings, node);
    const auto at = std::find(siblings.begin(), siblings.end(), target) - siblings.begin();
    const int index = static_cast<int>(at) + (after ? 1 : 0);
    return run(
        tr("Move %1 %2 %3").arg(name, after ? tr("after") : tr("before"), qs(target)), node,
        [&](Target& d, const std::string& n, std::string& error) {
            return d.templ < 0 ? tp::moveNode(d.doc, n, parent, index, &error)
                               : tp::moveNode(d.nodes, n, parent, index, &error);
        },
        node);
}

bool EditActions::inlineSelected() {
    const std::string target = editTarget();
    if (target.empty()) return false;
    if (!scope_.isEmpty()) {
        emit message(tr("Inline works on the document's templated nodes, not inside a template."));
        return false;
    }
    return run(
        tr("Inline %1").arg(qs(target)), target,
        [](Target& d, const std::string& n, std::string& error) { return inlineInstance(d.doc, n, &error); },
        target);
}

bool EditActions::renameTemplate(const QString& oldName, const QString& newName) {
    const std::string from = oldName.toStdString();
    const std::string to = newName.trimmed().toStdString();
    if (from.empty() || to.empty() || to == from) return false;
    const QString command = tr("Rename template %1 to %2").arg(oldName, qs(to));
    // Set before the edit: views rebuilt by it (a TemplateTab) already see the new scope.
    const bool follow = scope_ == oldName;
    if (follow) scope_ = qs(to);
    QString why;
    const bool ok = session_->edit(
        command, [&](Document& d, std::string& error) { return tp::renameTemplate(d, from, to, &error); },
        &why);
    if (!ok && follow) scope_ = oldName;
    updateEnabled();
    emit message(ok ? command : tr("%1: %2").arg(command, why));
    return ok;
}

void EditActions::renameTemplateDialog(const QString& templateName) {
    if (templateName.isEmpty()) return;
    QString name;
    if (askName_) {
        name = askName_(templateName);
    } else {
        bool ok = false;
        name = QInputDialog::getText(
            window_, tr("Rename template"),
            tr("New name of template %1 (every templated node follows):").arg(templateName),
            QLineEdit::Normal, templateName, &ok);
        if (!ok) return;
    }
    renameTemplate(templateName, name);
}

void EditActions::attach(TreeCanvas* canvas) {
    connect(canvas, &TreeCanvas::contextMenuAboutToShow, this, [this](QMenu* menu, int node) {
        menu->addSeparator();
        populateMenu(menu, node);
    });
    connect(canvas, &TreeCanvas::nodeDropped, this, &EditActions::moveNode);
    connect(canvas, &TreeCanvas::nodeDroppedBeside, this, &EditActions::moveNodeBeside);
    connect(canvas, &TreeCanvas::typeDropped, this, [this](const QString& type, int node) {
        if (node >= 0) display_->select(node);
        addChild(type);
    });
}

void EditActions::populateMenu(QMenu* menu, int treeNode) {
    if (treeNode >= 0 && declarationOf(treeNode).empty()) {
        const Tree& t = display_->tree();
        const bool slot = !scope_.isEmpty() && treeNode < static_cast<int>(t.nodes.size()) &&
                          t.nodes[treeNode].instance < 0;
        QAction* a = menu->addAction(slot ? tr("An argument of the template: each instance passes its own")
                                          : tr("Part of a templated node: edit its template to change it"));
        a->setEnabled(false);
        return;
    }
    QMenu* add = menu->addMenu(tr("Add Child"));
    add->setObjectName("addChildMenu");
    for (const char* t : {"sequence", "selector", "skipper", "parallel", "action", "condition"})
        add->addAction(QString::fromLatin1(t), this, [this, t] { addChild(QString::fromLatin1(t)); });
    QMenu* above = menu->addMenu(tr("Insert Parent"));
    above->setObjectName("insertParentMenu");
    for (const char* t : {"sequence", "selector", "skipper", "parallel"})
        above->addAction(QString::fromLatin1(t), this, [this, t] { insertParent(QString::fromLatin1(t)); });
    add->setEnabled(!isReadOnly());
    above->setEnabled(!isReadOnly());
    const std::string name = declarationOf(treeNode);
    const NodeDecl* decl = findIn(scopeNodes(), name);
    if (decl && !decl->isTemplated()) {
        const auto type = parseNodeType(decl->type());
        if (type && isControl(*type)) {
            QMenu* change = menu->addMenu(tr("Change Type"));
            change->setObjectName("changeTypeMenu");
            for (const char* t : {"sequence", "selector", "skipper", "parallel"}) {
                QAction* a = change->addAction(QString::fromLatin1(t), this,
                                               [this, t] { changeSelectedType(QString::fromLatin1(t)); });
                a->setEnabled(nodeTypeName(*type) != t && !isReadOnly());
            }
        }
    }
    menu->addSeparator();
    for (const char* n : {"cut", "copy", "paste", "deleteSubtree", "deleteNode", "moveUp", "moveDown",
                          "rename", "inlineInstance"})
        menu->addAction(action(n));
    if (!scope_.isEmpty()) {
        menu->addSeparator();
        menu->addAction(action("renameTemplate"));
    }
}

} // namespace tp::ui
