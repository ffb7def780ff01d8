// The Treeplate window: the tree canvas in the middle, the debugger toolbar
// (step, run, step back, reset, timeline), and docks for errors, memory,
// samples, breakpoints and node details.
#pragma once

#include <QMainWindow>
#include <QStringList>

class QAction;
class QLabel;
class QSlider;
class QDoubleSpinBox;
class QMenu;

namespace tp::ui {

class DocumentSession;
class TreeCanvas;
class ErrorsPanel;
class MemoryPanel;
class SamplesPanel;
class BreakpointsPanel;
class DetailsPanel;
class FindBar;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    bool openFile(const QString& path);
    DocumentSession* session() const { return session_; }
    TreeCanvas* canvas() const { return canvas_; }
    ErrorsPanel* errorsPanel() const { return errors_; }
    MemoryPanel* memoryPanel() const { return memory_; }
    SamplesPanel* samplesPanel() const { return samples_; }
    BreakpointsPanel* breakpointsPanel() const { return breakpoints_; }
    DetailsPanel* detailsPanel() const { return details_; }
    FindBar* findBar() const { return find_; }
    QSlider* timeline() const { return timeline_; }
    QLabel* tickLabel() const { return tickLabel_; }
    QAction* action(const QString& name) const; // "step", "run", "stepBack", "reset", "open", ...
    QStringList recentFiles() const;

  protected:
    void dragEnterEvent(QDragEnterEvent* e) override;
    void dropEvent(QDropEvent* e) override;
    void closeEvent(QCloseEvent* e) override;

  private:
    void createActions();
    void createMenus();
    void createToolBar();
    void createDocks();
    void openDialog();
    void openSamplesDialog();
    void updateTitle();
    void updateDebugControls();
    void updateRecentMenu();
    void addRecent(const QString& path);
    void onBreakpointHit(int node, qulonglong tick);
    void onMatch(int node);

    DocumentSession* session_;
    TreeCanvas* canvas_ = nullptr;
    ErrorsPanel* errors_ = nullptr;
    MemoryPanel* memory_ = nullptr;
    SamplesPanel* samples_ = nullptr;
    BreakpointsPanel* breakpoints_ = nullptr;
    DetailsPanel* details_ = nullptr;
    FindBar* find_ = nullptr;
    QSlider* timeline_ = nullptr;
    QLabel* tickLabel_ = nullptr;
    QDoubleSpinBox* rate_ = nullptr;
    QMenu* recentMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
};

} // namespace tp::ui
