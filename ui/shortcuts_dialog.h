// Help ▸ Keyboard Shortcuts: every command of a window that has a key, with the menu it is in and its keys,
// read from the window's QActions each time it is shown (so the list is never out of date). Commands in
// no menu (the canvas's own keys) are listed under "Canvas".
#pragma once

#include <QDialog>

class QMainWindow;
class QTableWidget;

namespace tp::ui {

class ShortcutsDialog : public QDialog {
    Q_OBJECT
  public:
    explicit ShortcutsDialog(QMainWindow* window);

    // Reads the actions again (showEvent does).
    void refresh();
    int rowCount() const;
    // "Debug\tStep\tF10": the menu, the command and its keys (", " between two keys).
    QString rowText(int row) const;

  protected:
    void showEvent(QShowEvent* e) override;

  private:
    QMainWindow* window_;
    QTableWidget* table_;
};

} // namespace tp::ui
