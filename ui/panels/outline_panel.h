// The Outline dock: the drawn tree as an indented list (OutlineModel) with a filter box. Its selection is the
// session's: picking a row selects the node (the canvas brings it into view, the text and the Inspector
// follow), and a node selected anywhere else is made current here and scrolled to.
#pragma once

#include <QWidget>

class QLineEdit;
class QSortFilterProxyModel;
class QTreeView;

namespace tp::ui {

class DocumentSession;
class OutlineModel;

class OutlinePanel : public QWidget {
    Q_OBJECT
  public:
    explicit OutlinePanel(DocumentSession* session, QWidget* parent = nullptr);

    QTreeView* view() const { return view_; }
    QLineEdit* filter() const { return filter_; }
    OutlineModel* model() const { return model_; }

  private:
    void showSelection(int treeNode); // the session's selection as the current row
    void setFilter(const QString& text);
    void expandFirstLevels();

    DocumentSession* session_;
    OutlineModel* model_;
    QSortFilterProxyModel* proxy_;
    QLineEdit* filter_;
    QTreeView* view_;
    bool syncing_ = false; // the current row is being set from the session: don't select it back
};

} // namespace tp::ui
