// A template on its own canvas tab (issue 4): the template's node collection drawn as a tree, its argument
// slots (`$child`) as placeholder nodes, edited with the canvas's commands (EditActions in template scope).
// What is drawn is a display-only DocumentSession (the preview, see template_preview.h) made again from the
// document whenever it changes; every edit goes to the document as one command on its undo stack, so the
// instances in the open tree follow at once. A built-in or imported template is shown read-only, with a
// button that copies it into the document.
//
// The window owns the tab: it closes it on templateRemoved and retitles it on titleChanged.
#pragma once

#include "document.h"

#include <QPointer>
#include <QString>
#include <QWidget>

#include <set>
#include <string>

class QLabel;
class QPushButton;

namespace tp::ui {

class DocumentSession;
class EditActions;
class InspectorPanel;
class TreeCanvas;

class TemplateTab : public QWidget {
    Q_OBJECT
  public:
    TemplateTab(DocumentSession* mainSession, const QString& templateName, QWidget* parent = nullptr);
    ~TemplateTab() override;

    // The template shown; follows a rename (through the actions, typing or undo).
    QString templateName() const { return name_; }
    QString title() const; // "latch", "latch (built-in)"
    // The document sees a template of that name (its own, an import's or a built-in).
    bool exists() const { return exists_; }
    // Not the document's own: only copying its nodes works (copyIntoDocument makes it editable).
    bool isReadOnly() const;

    DocumentSession* mainSession() const { return main_; }
    DocumentSession* preview() const { return preview_; }
    TreeCanvas* canvas() const { return canvas_; }
    EditActions* editActions() const { return edit_; }
    // The Inspector's form for the template's nodes: the window shows it in the Inspector dock while the
    // tab is in front. The tab owns it (it has no parent until the window places it).
    InspectorPanel* inspector() const;
    // The line above the canvas: where the template comes from, and what is not drawn.
    QLabel* noteLabel() const { return note_; }

  public slots:
    // Adds the built-in (or imported) template's declaration to the document's templates, as one edit.
    bool copyIntoDocument();
    void renameTemplate(); // asks for the new name (EditActions::setNameQuestion answers it in tests)

  signals:
    void templateRemoved(); // the document no longer sees the template: close the tab
    void titleChanged(const QString& title);

  private:
    void refresh(); // the document changed: follow a rename, then draw the template again
    QString followRename() const;
    void updateHeader(bool hasNameNode, bool hasUnpack);
    void showStatus(const QString& text);

    DocumentSession* main_;
    DocumentSession* preview_;
    TreeCanvas* canvas_;
    EditActions* edit_;
    QPointer<InspectorPanel> inspector_; // the window's Inspector dock may hold (and delete) it
    QLabel* note_;
    QLabel* status_; // the last command's message (or refusal)
    QPushButton* copy_;
    QString name_;
    QString title_;
    bool exists_ = false;
    // What the last refresh saw, to recognise the template under a new name.
    bool wasOwn_ = false;
    Value lastBody_;
    std::set<std::string> lastOwnNames_;
};

} // namespace tp::ui
