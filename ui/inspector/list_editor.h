// An editable list of texts (a template's list argument, e.g. Sequence*'s `children`): items edited in
// place, added, removed and reordered with the buttons beside it. Every change that leaves the list
// different is handed on as the whole list; an item edited to nothing is removed.
#pragma once

#include <QStringList>
#include <QWidget>

class QListWidget;
class QListWidgetItem;
class QToolButton;

namespace tp::ui {

class ListEditor : public QWidget {
    Q_OBJECT
  public:
    // The inner widgets are named `<name>.list`, `<name>.add`, `.remove`, `.up`, `.down`.
    ListEditor(const QString& name, QWidget* parent = nullptr);

    void setItems(const QStringList& items); // the document's value: no signal
    QStringList items() const;
    QListWidget* list() const { return list_; }

    // Adds an empty item at the end and opens it for typing (it joins the list once it has text).
    void addItem();
    void removeCurrent();
    void moveCurrent(int delta);

  signals:
    void changed(const QStringList& items);

  private:
    void itemEdited(QListWidgetItem* item);
    void emitIfChanged();
    void updateButtons();
    void fitHeight();

    QListWidget* list_;
    QToolButton *add_, *remove_, *up_, *down_;
    QStringList shown_; // the last list handed on (or set)
    bool filling_ = false;
};

} // namespace tp::ui
