// The Treeplate window: the tree canvas in the middle, the debugger toolbar
// (step, run, step back, reset, timeline), and docks for errors, memory,
// samples, breakpoints and node details.
#pragma once

#include <QMainWindow>
#include <QMessageBox>
#include <QStringList>

#include <functional>
#include <memory>

class QAction;
class QLabel;
class QSlider;
class QDoubleSpinBox;
class QMenu;
class QSplitter;
class QStackedWidget;
class QTabWidget;

namespace tp::ui {

class DocumentSession;
class TreeCanvas;
class ErrorsPanel;
class MemoryPanel;
class SamplesPanel;
class BreakpointsPanel;
class DetailsPanel;
class FindBar;
class EditActions;
class LibraryPanel;
class OutlinePanel;
class InspectorPanel;
class TemplateTab;
class YamlEditor;
class TextSync;
class AutosaveStore;
struct AutosaveEntry;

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
    EditActions* editActions() const { return edit_; }
    LibraryPanel* libraryPanel() const { return library_; }
    OutlinePanel* outlinePanel() const { return outline_; }
    InspectorPanel* inspectorPanel() const { return inspector_; }
    QTabWidget* tabs() const { return tabs_; }
    // Opens (or shows) the tab editing template `name`.
    TemplateTab* openTemplate(const QString& name);
    void closeTemplateTabs();
    YamlEditor* textEditor() const { return text_; }
    TextSync* textSync() const { return textSync_; }
    QSlider* timeline() const { return timeline_; }
    QLabel* tickLabel() const { return tickLabel_; }
    // "step", "run", "stepBack", "reset", "new", "open", "save", "saveAs", "undo", "redo", "export…", ...
    QAction* action(const QString& name) const;
    QStringList recentFiles() const;

    // The questions the window asks, answered by a function instead of a dialog (tests, scripting).
    using SaveQuestion = std::function<QMessageBox::StandardButton(const QString& fileName)>;
    void setSaveQuestion(SaveQuestion ask) { askSave_ = std::move(ask); }
    using FileQuestion =
        std::function<QString(const QString& title, const QString& start, const QString& filter)>;
    void setFileQuestion(FileQuestion ask) { chooseFile_ = std::move(ask); }

    void newFile();
    // Save, or Save As for an untitled document; false when the user cancelled or the write failed.
    bool saveFile();
    bool saveFileAs();
    // With unsaved changes: asks to save them, discard them, or cancel. True when it is fine to go on.
    bool maybeSave();
    void exportExpanded();
    void exportDot();
    void exportImage(bool withStates);

    // Autosave: every minute a modified document is copied to the user's data folder (AutosaveStore);
    // the copy goes when the document is saved or closed clean. After a crash, the next start offers it.
    void autosaveNow();
    // Asks (through the restore question) about each copy an earlier run left (not those another running
    // Treeplate holds); returns how many were restored (the last one restored is the open document).
    int offerRestore();
    using RestoreQuestion = std::function<bool(const AutosaveEntry& entry)>;
    void setRestoreQuestion(RestoreQuestion ask) { askRestore_ = std::move(ask); }

  signals:
    void saved(const QString& path);
    void closingClean(); // the window closes with nothing unsaved (the autosave copy can go)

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
    QString chooseFile(const QString& title, const QString& start, const QString& filter, bool save);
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
    QMenu* editMenu_ = nullptr;
    SaveQuestion askSave_;
    RestoreQuestion askRestore_;
    EditActions* edit_ = nullptr;
    LibraryPanel* library_ = nullptr;
    OutlinePanel* outline_ = nullptr;
    InspectorPanel* inspector_ = nullptr;
    QStackedWidget* inspectorStack_ = nullptr; // the tree's inspector, and each template tab's
    QSplitter* splitter_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    YamlEditor* text_ = nullptr;
    TextSync* textSync_ = nullptr;
    std::unique_ptr<AutosaveStore> autosave_;
    QString autosavedPath_; // the original path of the copy this window keeps (to discard it)
    FileQuestion chooseFile_;
};

} // namespace tp::ui
