// The Details dock: everything about the selected node at the shown tick: type, state and whether this
// tick reached it, the last 20 states as a row of coloured letters, its fields, children, the variables
// it uses with their values, where it was written, and its templates. The `$name` node of a templated
// node (what the canvas selects for a hidden templated node) also shows the templated node: template,
// arguments as written, member count, view children; a member shows which templated node generated it.
// On the JavaScript memory it lists the ticks in which the node's condition or action threw, and why.
#pragma once

#include <QString>
#include <QWidget>

class QTextBrowser;

namespace tp::ui {

class DocumentSession;

class DetailsPanel : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kHistoryLength = 20;
    static constexpr std::size_t kMaxErrorsShown = 10; // the latest evaluation errors of the node

    explicit DetailsPanel(DocumentSession* session, QWidget* parent = nullptr);

    // The details as plain text (what the panel shows, without colours), for tests and copying.
    QString text() const;
    QString html() const {
        ensureFresh();
        return html_;
    }
    QTextBrowser* browser() const { return browser_; }
    // Brings a panel that was hidden (behind another dock tab) up to date, when it comes to the front.
    void catchUp();

  protected:
    void showEvent(QShowEvent* event) override;

  private:
    // Hidden (another dock tab is in front), the panel only notes that it is out of date: an edit of a big
    // tree does not wait for it. Showing it, or reading it, brings it up to date.
    void refresh();
    void rebuild();
    void ensureFresh() const;
    mutable bool dirty_ = true;

    DocumentSession* session_;
    QTextBrowser* browser_;
    QString html_;
    int shownNode_ = -1;
};

} // namespace tp::ui
