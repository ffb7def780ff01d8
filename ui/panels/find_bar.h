// The Find bar (Ctrl+F; the main window calls activate()). Finds nodes by name, type (`condition`),
// template (`latch`, `t/latch`: the templated node), or by a variable their expressions or assignments
// mention (`x` finds `c: S: x = 1`) — a case-insensitive substring of any of them. Matches are in tree
// order (depth first from the root). Typing jumps to the first match; Enter walks forward, Shift+Enter
// backward, wrapping; Esc hides the bar.
//
// Every match selects its node (DocumentSession::select) and emits matchActivated(node) with the primary
// node's index, even when that node is a member of a hidden templated node or lies under a collapsed
// one: whoever shows the node (the main window / canvas) expands what hides it before centring on it
// (DocumentSession::reveal). The bar itself never changes the view.
#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

class QLabel;
class QLineEdit;
class QToolButton;

namespace tp {
struct TreeNode;
}

namespace tp::ui {

class DocumentSession;

class FindBar : public QWidget {
    Q_OBJECT
  public:
    explicit FindBar(DocumentSession* session, QWidget* parent = nullptr);

    int matchCount() const { return static_cast<int>(matches_.size()); }
    // 0-based index into the matches of the one shown last, -1 before Enter/typing reached one.
    int currentMatch() const { return current_; }
    std::vector<int> matches() const;
    QLineEdit* lineEdit() const { return edit_; }
    // "3 of 7", "3 of 7 · uses x" when the name is not what matched, "5 matches", "No matches", or "".
    QString statusText() const;

    // The variables a node's expressions and assignments mention, in order of first mention.
    static QStringList variablesOf(const TreeNode& node);

  public slots:
    // Shows the bar and focuses the text, all of it selected, so that typing replaces the last search.
    void activate();
    void findNext();
    void findPrevious();

  signals:
    void matchActivated(int node);
    void closed(); // hidden by Esc or the close button: give the focus back

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    struct Match {
        int node;
        QString why;
        bool byName;
    };
    void rebuildIndex();
    void search(bool jump);
    void go(int index);
    void updateStatus();

    DocumentSession* session_;
    QLineEdit* edit_;
    QToolButton* prev_;
    QToolButton* next_;
    QLabel* status_;
    // Per node, in tree order: what a search may match, already lower-cased.
    struct Entry {
        int node;
        QString name, type, templ;
        QStringList vars, varsLower;
    };
    std::vector<Entry> index_;
    bool indexDirty_ = true; // the document changed since the index was made
    std::vector<Match> matches_;
    int current_ = -1;
};

} // namespace tp::ui
