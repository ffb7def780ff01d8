// The arguments of a templated node as a form generated from its template (core/template_signature.h):
// one row per argument, required ones in bold with "*", optional ones showing their default as
// placeholder text; a list argument as an editable list, one that names a node as a combo box of the
// file's nodes, any other as a line edit. Arguments the node gives but the template does not know are
// listed after them, marked as such. The form only reports what the user set; the inspector applies it.
#pragma once

#include "document.h"
#include "template_signature.h"

#include <QStringList>
#include <QWidget>

#include <map>

class QFormLayout;
class QLabel;

namespace tp::ui {

class CheckedLineEdit;
class ListEditor;

class ArgumentForm : public QWidget {
    Q_OBJECT
  public:
    // `node` is the templated node as the file declares it, `t` its template (nullptr: unknown, then every
    // field is listed as written), `nodeNames` the nodes of the file. Fields are named `arg:<argument>`.
    ArgumentForm(const NodeDecl& node, const TemplateDecl* t, const QStringList& nodeNames,
                 QWidget* parent = nullptr);

    // An edit of `argument` was refused: the field shows why.
    void refuse(const QString& argument, const QString& reason);
    QStringList argumentNames() const; // the rows, in order

  signals:
    void valueSet(const QString& argument, const QString& value);
    void listSet(const QString& argument, const QStringList& items);
    void removed(const QString& argument); // an optional (or unknown) argument cleared

  private:
    struct Row {
        TemplateArgument arg;
        bool known = true;
    };
    void addRow(const Row& row, const Value* value, const QStringList& nodeNames);
    QWidget* lineField(const Row& row, const Value* value, const QStringList* nodes);
    QWidget* listField(const Row& row, const Value* value, const QStringList& nodeNames);

    QString templateType_;
    QFormLayout* form_;
    std::map<QString, CheckedLineEdit*> lines_;
    std::map<QString, QLabel*> listMessages_;
    QStringList names_;
};

} // namespace tp::ui
