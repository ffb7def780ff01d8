// The Library dock: what a node can be, to add it. The six primary types, then every template the document
// can use (its own, imported, built-in) with its arguments (required ones starred) and what it does. The
// search box on top is the quick add: type a few letters, Enter adds the first match under the selected
// node. Entries drag onto the canvas; a template's menu opens it on its own tab or renames it.
#pragma once

#include <QWidget>

#include <vector>

class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace tp::ui {

class DocumentSession;

class LibraryPanel : public QWidget {
    Q_OBJECT
  public:
    static constexpr int TypeRole = Qt::UserRole + 1;     // "sequence", "t/latch", ...
    static constexpr int TemplateRole = Qt::UserRole + 2; // the template's name ("" for primary types)
    static constexpr int OwnRole = Qt::UserRole + 3;      // a template of the document itself

    explicit LibraryPanel(DocumentSession* session, QWidget* parent = nullptr);

    QLineEdit* searchBox() const { return search_; }
    QTreeWidget* list() const { return list_; }
    // The type of the first entry the search shows ("" none).
    QString firstMatch() const;
    // Puts the cursor in the search box (the window's quick-add shortcut).
    void focusSearch();

  signals:
    void addRequested(const QString& type);
    void openTemplateRequested(const QString& name);
    void renameTemplateRequested(const QString& name);

  private:
    struct Row { // one template as listed
        QString name, signature, tip;
        bool own = false, builtin = false;
        bool operator==(const Row&) const = default;
    };
    std::vector<Row> templateRows() const;
    void rebuild();
    void applyFilter();
    void showMenu(const QPoint& pos);

    DocumentSession* session_;
    QLineEdit* search_;
    QTreeWidget* list_;
    std::vector<Row> shown_;
};

} // namespace tp::ui
