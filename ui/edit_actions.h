// The structured editing commands of the tree canvas (issue 4), as QActions on the selected node: add a
// child, insert a parent, delete (with or without the subtree), cut/copy/paste as YAML, reorder, rename,
// change a control node's type, inline a templated node. Each is one DocumentSession::edit, so one undo
// step; a refused edit leaves everything as it was and reports why through message().
//
// Only nodes the file declares can be edited here: a member of a templated node belongs to its template
// (edit the template instead), and the whole templated node is edited through its `$name` node.
#pragma once

#include <QObject>
#include <QString>

#include <functional>
#include <string>

class QAction;
class QMenu;
class QWidget;

namespace tp {
struct Document;
}

namespace tp::ui {

class DocumentSession;

class EditActions : public QObject {
    Q_OBJECT
  public:
    // The actions are added to `window` (so their shortcuts work there) with object names: addChild,
    // insertParent, deleteSubtree, deleteNode, cut, copy, paste, moveUp, moveDown, rename, inlineInstance.
    EditActions(DocumentSession* session, QWidget* window);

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

    // The editing entries of the canvas's context menu for `treeNode` (-1: the background).
    void populateMenu(QMenu* menu, int treeNode);

    // Answers the rename question without a dialog (tests).
    using NameQuestion = std::function<QString(const QString& current)>;
    void setNameQuestion(NameQuestion ask) { askName_ = std::move(ask); }

  signals:
    void message(const QString& text); // a refusal or what was done, for the status bar

  private:
    using Op = std::function<bool(Document& doc, const std::string& target, std::string& error)>;
    // Runs `op` on the selected node's declaration as the command `name`; selects `select` afterwards
    // (empty: keeps the selection).
    bool run(const QString& name, const std::string& target, const Op& op, const std::string& select = {});
    void updateEnabled();
    void renameDialog();

    DocumentSession* session_;
    QWidget* window_;
    NameQuestion askName_;
};

} // namespace tp::ui
