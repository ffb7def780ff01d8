// "Make Template from Selection": turns the subtree of a primary node of the file into a new template
// and one instance of it, in its place (core makeTemplate, one undo step). The user names the template,
// checks the nodes below the root that become node arguments (they and their subtrees stay in the tree;
// the instance passes them, `child: c`) and the fields of the moved nodes that become value arguments
// (`check.S = x > 0` -> `S: $limit`); the preview shows the template and the instance as they will be
// written, worked out live on a copy of the document, or why the choices are refused.
#pragma once

#include "document_edit.h"

#include <QDialog>

#include <string>

class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTreeWidget;
class QTreeWidgetItem;

namespace tp::ui {

class CheckedLineEdit;
class DocumentSession;

class MakeTemplateDialog : public QDialog {
    Q_OBJECT
  public:
    // Column of the argument name in both lists.
    static constexpr int kArgColumn = 2;
    static constexpr int NameRole = Qt::UserRole + 1; // the node (node list) or "node\nfield" (field list)

    MakeTemplateDialog(DocumentSession* session, const std::string& root, QWidget* parent = nullptr);

    // "" when a template can be made from `root`: a primary node the file declares, the text reading.
    static QString cannotMakeFrom(const DocumentSession* session, const std::string& root);
    // The non-dialog entry: makes the template as one undo step named "Make template NAME" and selects
    // the new templated node. False with the reason when refused (nothing changes then).
    static bool apply(DocumentSession* session, const MakeTemplateSpec& spec, QString* error = nullptr);

    // What the fields say now, and whether OK would apply it ("" = yes).
    MakeTemplateSpec spec() const;
    QString problem() const { return problem_; }
    QString previewText() const;

    CheckedLineEdit* nameEdit() const { return name_; }
    QTreeWidget* nodeArguments() const { return nodes_; }
    QTreeWidget* valueArguments() const { return fields_; }
    QPlainTextEdit* preview() const { return preview_; }
    QPushButton* okButton() const { return ok_; }

    // Checks (or unchecks) the node `node` as a node argument, or the field `node.field` as a value
    // argument, as a click on its box does; `arg` (when not empty) names the argument.
    bool checkNode(const std::string& node, bool on, const QString& arg = {});
    bool checkField(const std::string& node, const std::string& field, bool on, const QString& arg = {});

    void accept() override;

  private:
    void fillNodes(QTreeWidgetItem* parent, const std::string& node);
    void nodeItemChanged(QTreeWidgetItem* item, int column);
    void fillFields();
    void refreshPreview();
    QString freeArgName(const QString& base) const;
    std::vector<std::string> movedNodes() const;

    DocumentSession* session_;
    std::string root_;
    CheckedLineEdit* name_;
    QTreeWidget* nodes_;
    QTreeWidget* fields_;
    QPlainTextEdit* preview_;
    QLabel* message_;
    QPushButton* ok_;
    QString problem_;
    bool updating_ = false;
};

} // namespace tp::ui
