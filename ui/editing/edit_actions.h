// The structured editing commands of the tree canvas (issue 4), as QActions on the selected node: add a
// child, insert a parent, delete (with or without the subtree), cut/copy/paste as YAML, reorder, rename,
// change a control node's type, inline a templated node. Each is one DocumentSession::edit, so one undo
// step; a refused edit leaves everything as it was and reports why through message().
//
// Only nodes the file declares can be edited here: a member of a templated node belongs to its template
// (edit the template instead), and the whole templated node is edited through its `$name` node.
//
// The same commands edit a template (a TemplateTab): in template scope the selection and the drawn nodes
// are a display session's (whose node names are the template's: `$name`, `~mask`), the operations apply
// to the template's node collection, and every edit is still one command on the document's undo stack.
// Only the document's own templates can be edited; its argument slots (`$child`) are not nodes.
#pragma once

#include "document.h"

#include <QObject>
#include <QString>

#include <functional>
#include <string>
#include <vector>

class QAction;
class QMenu;
class QWidget;

namespace tp::ui {

class DocumentSession;
class TreeCanvas;

class EditActions : public QObject {
    Q_OBJECT
  public:
    // The actions are added to `window` (so their shortcuts work there) with object names: addChild,
    // insertParent, deleteSubtree, deleteNode, cut, copy, paste, moveUp, moveDown, rename, inlineInstance.
    EditActions(DocumentSession* session, QWidget* window);
    // Template scope: edits template `templateName` of `session`'s document; `display` holds the nodes
    // shown and selected. Adds the action renameTemplate.
    EditActions(DocumentSession* session, DocumentSession* display, const QString& templateName,
                QWidget* window);

    // The template edited ("" for the document's nodes); follows a rename (renameTemplate, TemplateTab).
    const QString& templateScope() const { return scope_; }
    void setTemplateScope(const QString& templateName);
    // Template scope: the template is not the document's own (built in or imported), only copy works.
    bool isReadOnly() const;

    QAction* action(const QString& name) const;
    // The node's declaration name in the file ("" when the file does not declare it: a template member).
    std::string declarationOf(int treeNode) const;
    std::string selectedDeclaration() const;

    // The operations, also for drag and drop and tests. Each returns false (and says why) when refused.
    bool addChild(const QString& type);       // a primary type or t/NAME, under the selected node
    bool insertParent(const QString& type);   // a control type above the selected node
    bool deleteSelected(bool keepChildren);   // the subtree, or only the node (children move up)
    bool copySelected();                      // the subtree as YAML on the clipboard
    bool cutSelected();                       // copy, then delete the subtree
    bool paste();                             // the clipboard's YAML under the selected node
    bool moveSelected(int delta);             // among its siblings
    bool renameSelected(const QString& name); // every reference follows
    bool changeSelectedType(const QString& type);
    bool moveNode(const QString& name, int targetTreeNode); // drag and drop: the last child of the target
    bool inlineSelected();                                  // a templated node becomes its expansion
    // Drag and drop beside a node: `name` goes just before (or after) `targetTreeNode` in its parent.
    bool moveNodeBeside(const QString& name, int targetTreeNode, bool after);
    // Renames a template of the document; every `t/old` follows. A template scope on it follows too.
    bool renameTemplate(const QString& oldName, const QString& newName);
    void renameTemplateDialog(const QString& templateName); // asks (the name question) then renames

    // The editing entries of the canvas's context menu for `treeNode` (-1: the background).
    void populateMenu(QMenu* menu, int treeNode);
    // Gives `canvas` (drawing the display session) these commands: its context menu and drag and drop.
    void attach(TreeCanvas* canvas);
    // While another tab is in front, the commands are off (they would edit what is not shown).
    void setSuspended(bool suspended);

    // Answers the rename questions (node and template) without a dialog (tests).
    using NameQuestion = std::function<QString(const QString& current)>;
    void setNameQuestion(NameQuestion ask) { askName_ = std::move(ask); }

  signals:
    void message(const QString& text); // a refusal or what was done, for the status bar

  private:
    // What an operation edits: the document's nodes, or (template scope) a copy of the template's
    // collection that run() writes back. Operations that also fix document-level references (the root
    // designators, renaming) use `doc` when `templ` is -1.
    struct Target {
        Document& doc;
        std::vector<NodeDecl>& nodes;
        int templ = -1; // index into doc.templates
    };
    using Op = std::function<bool(Target& t, const std::string& node, std::string& error)>;
    static bool removeSubtree(Target& t, const std::string& node, std::string& error); // Delete and Cut
    // Runs `op` on node `target` as the command `name`; selects `select` afterwards (empty: keeps the
    // selection).
    bool run(const QString& name, const std::string& target, const Op& op, const std::string& select = {});
    // The collection edited, as the document has it now (empty when there is none). A template's is a
    // copy, valid until the next call.
    const std::vector<NodeDecl>& scopeNodes() const;
    // A new node's name: free in the document, or `~base` free in the template.
    std::string newName(const std::string& base) const;
    // The selected node to edit; in template scope says why there is none (an argument slot, a member).
    std::string editTarget();
    QString readOnlyReason() const;
    void createActions();
    void updateEnabled();
    // Cut/Copy/Paste/Delete of a focused text field instead (true when there was one).
    bool forwardToText(const char* what);
    void renameDialog();

    DocumentSession* session_; // the document: every edit goes to its undo stack
    DocumentSession* display_; // what is drawn and selected (session_ for the document's nodes)
    QString scope_;            // the template edited, "" for the document's nodes
    QWidget* window_;
    NameQuestion askName_;
    bool suspended_ = false;
    mutable std::vector<NodeDecl> templateNodes_; // scopeNodes() of a template
    const std::string* pasted_ = nullptr;         // while paste() runs: the text its nodes come from
};

} // namespace tp::ui
