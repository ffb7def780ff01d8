// A line edit that checks its text as the user types. A refused text gets a red frame and its reason, and
// is never handed on; an accepted one is handed on (committed) when editing finishes, by Enter or by the
// focus leaving, once per change. Escape goes back to the value the document has.
#pragma once

#include "field_checks.h"

#include <QLineEdit>

#include <functional>

class QLabel;

namespace tp::ui {

class CheckedLineEdit : public QLineEdit {
    Q_OBJECT
  public:
    using Check = std::function<FieldCheck(const QString& text)>;

    explicit CheckedLineEdit(Check check, QWidget* parent = nullptr);

    // The value the document has: shown, and not committed again until the user changes it.
    void setCommittedText(const QString& text);
    QString committedText() const { return committed_; }
    // The user changed the text and has not committed it yet.
    bool hasPendingEdit() const { return text() != committed_; }

    bool isValid() const { return check_.ok() && extra_.isEmpty(); }
    // The reason the text is refused, else the warning, else "".
    QString message() const;
    // The committed text was not applied (the edit was refused): the text stays as typed, marked with the
    // reason until it changes, and the document's value is the committed one again.
    void refuse(const QString& reason);

    // Hands the text on now if it is changed and right (what Enter does; a combo box's choice calls it).
    void commit();

    // A label under the field that shows message() (red for errors, amber for warnings), hidden when empty.
    QLabel* createMessageLabel(QWidget* parent);

  signals:
    void committed(const QString& text);
    void messageChanged(const QString& message, bool error);

  protected:
    void keyPressEvent(QKeyEvent* e) override;

  private:
    void recheck();
    void showState();

    Check checker_;
    FieldCheck check_;
    QString extra_; // refuse()'s reason
    QString committed_;
    QString previous_; // the committed text before the last commit
};

} // namespace tp::ui
