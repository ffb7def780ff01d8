#include "edit_actions.h"

#include "document_edit.h"
#include "document_session.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QInputDialog>
#include <QMenu>
#include <QMimeData>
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

} // namespace

EditActions::EditActions(DocumentSession* session, QWidget* window)
    : QObject(window), session_(session), window_(window) {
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
    make("deleteSubtree", tr("&Delete Subtree"), {QKeySequence::Delete}, [this] { deleteSelected(false); });
    make("deleteNode", tr("Delete Node, &Keep Children"), {QKeySequence(Qt::SHIFT | Qt::Key_Delete)},
         [this] { deleteSelected(true); });
    make("cut", tr("Cu&t"), {QKeySequence::Cut}, [this] { cutSelected(); });
    make("copy", tr("&Copy"), {QKeySequence::Copy}, [this] { copySelected(); });
    make("paste", tr("&Paste"), {QKeySequence::Paste}, [this] { paste(); });
    make("moveUp", tr("Move &Up"), {QKeySequence(Qt::ALT | Qt::Key_Up)}, [this] { moveSelected(-1); });
    make("moveDown", tr("Move Dow&n"), {QKeySequence(Qt::ALT | Qt::Key_Down)}, [this] { moveSelected(+1); });
    make("rename", tr("&Rename…"), {QKeySequence(Qt::Key_F2)}, [this] { renameDialog(); });
    make("inlineInstance", tr("&Inline Templated Node"), {}, [this] { inlineSelected(); });
    connect(session_, &DocumentSession::selectionChanged, this, &EditActions::updateEnabled);
    connect(session_, &DocumentSession::documentChanged, this, &EditActions::updateEnabled);
    connect(session_, &DocumentSession::textChanged, this, &EditActions::updateEnabled);
    updateEnabled();
}

QAction* EditActions::action(const QString& name) const {
    return window_->findChild<QAction*>(name);
}

std::string EditActions::declarationOf(int treeNode) const {
    const Tree& t = session_->tree();
    if (treeNode < 0 || treeNode >= static_cast<int>(t.nodes.size())) return {};
    const TreeNode& n = t.nodes[treeNode];
    if (n.instance < 0) return n.name;
    // The `$name` node of a templated node the file declares is that templated node.
    for (int i : t.instancesRootedAt(treeNode))
        if (t.instances[i].parentInstance < 0) return t.instances[i].name;
    return {};
}

std::string EditActions::selectedDeclaration() const {
    return declarationOf(session_->selectedNode());
}

void EditActions::updateEnabled() {
    const bool editable = session_->document() && !session_->textHasErrors();
    const std::string target = selectedDeclaration();
    const bool hasTarget = editable && !target.empty();
    const NodeDecl* decl = hasTarget ? session_->document()->findNode(target) : nullptr;
    const bool templated = decl && decl->isTemplated();
    for (const char* n :
         {"insertParent", "deleteSubtree", "deleteNode", "cut", "copy", "moveUp", "moveDown", "rename"})
        action(n)->setEnabled(hasTarget);
    const bool empty = editable && session_->document()->nodes.empty();
    action("addChild")->setEnabled(hasTarget || empty);
    action("paste")->setEnabled(hasTarget || empty);
    action("inlineInstance")->setEnabled(templated);
}

bool EditActions::run(const QString& name, const std::string& target, const Op& op,
                      const std::string& select) {
    QString why;
    const bool ok = session_->edit(
        name, [&](Document& doc, std::string& error) { return op(doc, target, error); }, &why);
    if (!ok) {
        emit message(tr("%1: %2").arg(name, why));
        return false;
    }
    if (!select.empty()) session_->selectByName(select);
    emit message(name);
    return true;
}

bool EditActions::addChild(const QString& type) {
    const Document* doc = session_->document();
    if (!doc) return false;
    std::string parent = selectedDeclaration();
    if (parent.empty() && !doc->nodes.empty()) {
        emit message(tr("Select the node to add a child to (a node of the file, not of a template)."));
        return false;
    }
    const std::string t = type.toStdString();
    const std::string name = uniqueName(*doc, baseName(t));
    return run(
        tr("Add %1").arg(qs(name)), parent,
        [&](Document& d, const std::string& p, std::string& error) {
            return addNode(d.nodes, newNode(name, t), p, -1, &error);
        },
        name);
}

bool EditActions::insertParent(const QString& type) {
    const Document* doc = session_->document();
    const std::string target = selectedDeclaration();
    if (!doc || target.empty()) return false;
    const std::string t = type.toStdString();
    const std::string name = uniqueName(*doc, baseName(t));
    return run(
        tr("Insert %1 above %2").arg(qs(name), qs(target)), target,
        [&](Document& d, const std::string& n, std::string& error) {
            return tp::insertParent(d, n, newNode(name, t), &error);
        },
        name);
}

bool EditActions::deleteSelected(bool keepChildren) {
    const std::string target = selectedDeclaration();
    if (target.empty()) return false;
    const Document* doc = session_->document();
    const std::string parent = doc ? parentOf(doc->nodes, target) : std::string();
    if (keepChildren)
        return run(
            tr("Delete %1 (keep children)").arg(qs(target)), target,
            [](Document& d, const std::string& n, std::string& error) {
                return deleteKeepChildren(d, n, &error);
            },
            parent);
    return run(
        tr("Delete %1").arg(qs(target)), target,
        [](Document& d, const std::string& n, std::string& error) { return deleteSubtree(d, n, &error); },
        parent);
}

bool EditActions::copySelected() {
    const std::string target = selectedDeclaration();
    const Document* doc = session_->document();
    if (target.empty() || !doc) return false;
    const QString yaml = qs(subtreeToYaml(doc->nodes, target));
    auto* mime = new QMimeData;
    mime->setText(yaml); // pastes into any text editor too
    mime->setData(kNodesMime, yaml.toUtf8());
    QApplication::clipboard()->setMimeData(mime);
    emit message(tr("Copied %1 and its subtree").arg(qs(target)));
    return true;
}

bool EditActions::cutSelected() {
    const std::string target = selectedDeclaration();
    if (target.empty() || !copySelected()) return false;
    const Document* doc = session_->document();
    const std::string parent = doc ? parentOf(doc->nodes, target) : std::string();
    return run(
        tr("Cut %1").arg(qs(target)), target,
        [](Document& d, const std::string& n, std::string& error) { return deleteSubtree(d, n, &error); },
        parent);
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
    const std::string parent = selectedDeclaration();
    if (!doc || (parent.empty() && !doc->nodes.empty())) {
        emit message(tr("Paste: select the node to paste under."));
        return false;
    }
    std::string root;
    const bool ok = run(tr("Paste"), parent, [&](Document& d, const std::string& p, std::string& error) {
        return pasteSubtree(d.nodes, d, yaml, p, -1, &root, &error);
    });
    if (ok) session_->selectByName(root);
    return ok;
}

bool EditActions::moveSelected(int delta) {
    const std::string target = selectedDeclaration();
    if (target.empty()) return false;
    return run(
        delta < 0 ? tr("Move %1 up").arg(qs(target)) : tr("Move %1 down").arg(qs(target)), target,
        [delta](Document& d, const std::string& n, std::string& error) {
            return moveAmongSiblings(d.nodes, n, delta, &error);
        },
        target);
}

bool EditActions::renameSelected(const QString& newName) {
    const std::string target = selectedDeclaration();
    const std::string to = newName.trimmed().toStdString();
    if (target.empty() || to.empty() || to == target) return false;
    return run(
        tr("Rename %1 to %2").arg(qs(target), qs(to)), target,
        [&](Document& d, const std::string& n, std::string& error) { return renameNode(d, n, to, &error); },
        to);
}

void EditActions::renameDialog() {
    const std::string target = selectedDeclaration();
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
    const std::string target = selectedDeclaration();
    if (target.empty()) return false;
    const std::string t = type.toStdString();
    return run(
        tr("Make %1 a %2").arg(qs(target), type), target,
        [&](Document& d, const std::string& n, std::string& error) {
            return changeType(d.nodes, n, t, &error);
        },
        target);
}

bool EditActions::moveNode(const QString& name, int targetTreeNode) {
    const std::string node = name.toStdString();
    const std::string target = declarationOf(targetTreeNode);
    if (node.empty() || target.empty()) {
        emit message(tr("Move: drop it on a node of the file."));
        return false;
    }
    return run(
        tr("Move %1 under %2").arg(name, qs(target)), node,
        [&](Document& d, const std::string& n, std::string& error) {
            return tp::moveNode(d, n, target, -1, &error);
        },
        node);
}

bool EditActions::moveNodeBeside(const QString& name, int targetTreeNode, bool after) {
    const std::string node = name.toStdString();
    const std::string target = declarationOf(targetTreeNode);
    const Document* doc = session_->document();
    if (!doc || node.empty() || target.empty() || node == target) return false;
    const std::string parent = parentOf(doc->nodes, target);
    if (parent.empty()) {
        emit message(tr("Move: the root has no siblings; drop on the middle of a node to move under it."));
        return false;
    }
    // The index it will have among the parent's children once it has left its place.
    std::vector<std::string> siblings = childrenOf(doc->nodes, parent);
    std::erase(siblings, node);
    const auto at = std::find(siblings.begin(), siblings.end(), target) - siblings.begin();
    const int index = static_cast<int>(at) + (after ? 1 : 0);
    return run(
        tr("Move %1 %2 %3").arg(name, after ? tr("after") : tr("before"), qs(target)), node,
        [&](Document& d, const std::string& n, std::string& error) {
            return tp::moveNode(d, n, parent, index, &error);
        },
        node);
}

bool EditActions::inlineSelected() {
    const std::string target = selectedDeclaration();
    if (target.empty()) return false;
    return run(
        tr("Inline %1").arg(qs(target)), target,
        [](Document& d, const std::string& n, std::string& error) { return inlineInstance(d, n, &error); },
        target);
}

void EditActions::populateMenu(QMenu* menu, int treeNode) {
    if (treeNode >= 0 && declarationOf(treeNode).empty()) {
        QAction* a = menu->addAction(tr("Part of a templated node: edit its template to change it"));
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
    const Document* doc = session_->document();
    const NodeDecl* decl = doc ? doc->findNode(declarationOf(treeNode)) : nullptr;
    if (decl && !decl->isTemplated()) {
        const auto type = parseNodeType(decl->type());
        if (type && isControl(*type)) {
            QMenu* change = menu->addMenu(tr("Change Type"));
            change->setObjectName("changeTypeMenu");
            for (const char* t : {"sequence", "selector", "skipper", "parallel"}) {
                QAction* a = change->addAction(QString::fromLatin1(t), this,
                                               [this, t] { changeSelectedType(QString::fromLatin1(t)); });
                a->setEnabled(nodeTypeName(*type) != t);
            }
        }
    }
    menu->addSeparator();
    for (const char* n : {"cut", "copy", "paste", "deleteSubtree", "deleteNode", "moveUp", "moveDown",
                          "rename", "inlineInstance"})
        menu->addAction(action(n));
}

} // namespace tp::ui
