// The Inspector dock: the selected node's declaration as a form, each change one undo step. Name (renaming
// follows every reference), type (a control node's among sequence/selector/skipper/parallel), a
// condition's S/F/R or expr/true_state/false_state, an action's assignments, a templated node's arguments
// (a form generated from its template). Every field is checked as the user types: a wrong value is shown
// in red with the reason and never applied. A member of a templated node is made by the template and
// only named here, with its templated node.
//
// The form is rebuilt whenever the selection or the document changes; the field being typed in keeps the
// focus, its cursor and any text not yet committed.
//
// On a template's tab (setTemplateScope) the same form edits the template's nodes: the panel shows the tab's
// drawing of the template and applies each change to the template in the document, checking `$arg` and
// `~x` texts as they read in an instance. Argument slots and a read-only template are only described.
#pragma once

#include "document_session.h"
#include "field_checks.h"
#include "inspector_target.h"

#include <QString>
#include <QWidget>

#include <functional>

class QFormLayout;
class QScrollArea;
class QVBoxLayout;

namespace tp::ui {

class FocusMemo;

class InspectorPanel : public QWidget {
    Q_OBJECT
  public:
    explicit InspectorPanel(DocumentSession* session, QWidget* parent = nullptr);
    ~InspectorPanel() override;

    // `session` (the constructor's) is a template tab's drawing; changes go to template `templateName()`
    // (it follows renames) of `document`.
    void setTemplateScope(DocumentSession* document, std::function<QString()> templateName);
    // Applies what is typed in the focused field and not yet committed (before the panel goes away).
    void commitTyping();

    // What the panel shows now.
    const InspectorTarget& target() const { return target_; }
    // The form (rebuilt on every change: look fields up by object name, see the .cpp's list).
    QWidget* content() const { return content_; }

  signals:
    // What was applied or why it was refused, for the status bar.
    void message(const QString& text);

  private:
    void refresh();
    void rebuild(const FocusMemo& memo);
    void buildNode(QVBoxLayout* page, const NodeDecl& decl);
    void buildCondition(QFormLayout* form, const NodeDecl& decl);
    void buildAction(QVBoxLayout* page, const NodeDecl& decl);
    void buildArguments(QVBoxLayout* page, const NodeDecl& decl);
    void buildMember(QVBoxLayout* page);

    // Runs one edit (one undo step) called `name`; selects `select` afterwards when given. False with the
    // reason when it was refused or nothing was applied. In a template's scope `fn` gets a document whose
    // `nodes` are the template's, unless `wholeDocument` (then the document itself).
    bool apply(const QString& name, const DocumentSession::EditFn& fn, QString* why,
               const std::string& select = {}, bool wholeDocument = false);
    bool inTemplate() const { return document_ != nullptr; }
    // The template's own declaration in the document (nullptr: built-in or imported, read-only here).
    const TemplateDecl* scopeTemplate() const;
    // `check` of a field's text; in a template, after checkTemplateText and on the text as an instance reads
    // it.
    using Check = std::function<FieldCheck(const QString&)>;
    FieldCheck checkText(const QString& text, const Check& check) const;
    QStringList scopeArguments() const; // the names of the scope's template's arguments
    // The first error of the text, where it is ("line 4, column 4: YAML syntax error: ..."), for the notes
    // that say why nothing can be edited.
    QString firstError() const;
    // setField, or removeField for an empty value (refused when it is the condition's last rule).
    bool setOrRemove(const std::string& node, const std::string& key, const QString& text, QString* why);

    DocumentSession* session_;
    DocumentSession* document_ = nullptr; // in a template's scope: where changes go
    std::function<QString()> templateName_;
    QScrollArea* scroll_;
    QWidget* content_ = nullptr;
    InspectorTarget target_;
    QString shownText_; // the document text the form was built from
    bool shownErrors_ = false;
    bool shownReadable_ = false; // the text read (an opened file may never have)
    bool applying_ = false, rebuilding_ = false;
};

} // namespace tp::ui
