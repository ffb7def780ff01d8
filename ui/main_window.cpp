#include "main_window.h"

#include "about_dialog.h"
#include "app_icon.h"
#include "atomic_file.h"
#include "autosave_store.h"
#include "background_open.h"
#include "breakpoint_menu.h"
#include "breakpoints_panel.h"
#include "canvas_export.h"
#include "canvas_view_menu.h"
#include "details_panel.h"
#include "document_session.h"
#include "edit_actions.h"
#include "errors_panel.h"
#include "example_copy.h"
#include "example_files.h"
#include "find_bar.h"
#include "inspector_panel.h"
#include "library_panel.h"
#include "make_template_dialog.h"
#include "memory_menu.h"
#include "memory_panel.h"
#include "outline_panel.h"
#include "samples_panel.h"
#include "shortcuts_dialog.h"
#include "template_tab.h"
#include "text_sync.h"
#include "timeline_slider.h"
#include "tree_canvas.h"
#include "tree_scene.h"
#include "yaml_editor.h"

#include "build.h"
#include "document_io.h"
#include "dot_writer.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSlider>
#include <QSplitter>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

namespace tp::ui {

namespace {
constexpr int kMaxRecent = 10;
const char* kRecentKey = "recentFiles";
} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), session_(new DocumentSession(this)) {
    setAcceptDrops(true);
    setWindowIcon(appIcon());
    resize(1280, 820);
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    find_ = new FindBar(session_, central);
    // The canvas and the YAML text side by side: two synchronised ways to edit the same document.
    splitter_ = new QSplitter(Qt::Horizontal, central);
    splitter_->setObjectName("editSplitter");
    canvas_ = new TreeCanvas(session_, splitter_);
    text_ = new YamlEditor(splitter_);
    splitter_->addWidget(canvas_);
    splitter_->addWidget(text_);
    splitter_->setStretchFactor(0, 3);
    splitter_->setStretchFactor(1, 2);
    splitter_->setChildrenCollapsible(false);
    canvas_->setMinimumWidth(240);
    text_->setMinimumWidth(200);
    splitter_->setSizes({600, 400}); // the canvas first: the text's size hint would take it all
    textSync_ = new TextSync(session_, text_, this);
    // The tree, then one tab per template opened for editing.
    tabs_ = new QTabWidget(central);
    tabs_->setObjectName("canvasTabs");
    tabs_->setDocumentMode(true);
    tabs_->setTabsClosable(true);
    tabs_->addTab(splitter_, tr("Tree"));
    tabs_->tabBar()->setTabButton(0, QTabBar::RightSide, nullptr); // the tree's tab stays
    connect(tabs_, &QTabWidget::tabCloseRequested, this, [this](int i) {
        if (i == 0) return;
        // What is typed in its Inspector form goes into the template first.
        if (auto* tab = qobject_cast<TemplateTab*>(tabs_->widget(i))) tab->inspector()->commitTyping();
        delete tabs_->widget(i);
    });
    // The Edit menu's node commands are the tree's: off while a template tab is in front (its own canvas
    // has the same commands in its context menu and keys).
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int i) { edit_->setSuspended(i != 0); });
    layout->addWidget(find_);
    layout->addWidget(tabs_, 1);
    setCentralWidget(central);
    find_->hide();
    edit_ = new EditActions(session_, canvas_);
    autosave_ = std::make_unique<AutosaveStore>();

    createActions();
    createDocks();
    createMenus();
    createToolBar();

    connect(session_, &DocumentSession::documentChanged, this, [this] {
        updateTitle();
        updateDebugControls();
        const QString reason = session_->notRunnableReason();
        statusBar()->showMessage(reason.isEmpty() ? tr("Ready: F10 steps one tick, F5 runs.") : reason);
    });
    connect(session_, &DocumentSession::modifiedChanged, this, &MainWindow::updateTitle);
    connect(session_, &DocumentSession::pathChanged, this, &MainWindow::updateTitle);
    connect(session_, &DocumentSession::tickChanged, this, &MainWindow::updateDebugControls);
    connect(session_, &DocumentSession::runningChanged, this, &MainWindow::updateDebugControls);
    connect(session_, &DocumentSession::breakpointHit, this, &MainWindow::onBreakpointHit);
    connect(session_, &DocumentSession::samplesEnded, this, [this](qulonglong last) {
        statusBar()->showMessage(
            tr("Run stopped at tick %1, the last sample. Later ticks apply no sample: every input keeps its "
               "last value. Step (F10) goes on, or check Debug ▸ Keep Running Past the Samples.")
                .arg(last));
    });
    connect(find_, &FindBar::matchActivated, this, &MainWindow::onMatch);
    // A node selected anywhere but on the canvas (the Outline, the text, the Errors panel) is brought into
    // view; an edit keeps the view where it is (the canvas keeps the edited node in place).
    connect(session_, &DocumentSession::selectionChanged, this, [this](int node) {
        if (node >= 0 && !canvas_->isSelectingHere() && !session_->isEditing()) canvas_->bringIntoView(node);
    });
    // Right-click a node of the tree: Break When (template tabs' canvases show no states to break on).
    connect(canvas_, &TreeCanvas::contextMenuAboutToShow, this, [this](QMenu* menu, int node) {
        if (node < 0) return;
        menu->addSeparator();
        auto clicked = [node] { return node; };
        menu->addMenu(makeBreakpointMenu(session_, clicked, menu));
    });
    connect(errors_, &ErrorsPanel::locationActivated, this,
            [this](const QString& file, int line, int column) {
                if (line > 0 && file == session_->path()) text_->goTo(line, std::max(1, column));
            });
    connect(edit_, &EditActions::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 6000); });
    edit_->attach(canvas_);
    connect(this, &MainWindow::saved, this, [this] {
        if (!autosavedPath_.isNull()) autosave_->discard(autosavedPath_);
        autosavedPath_ = QString();
    });
    connect(this, &MainWindow::closingClean, this, [this] {
        if (!autosavedPath_.isNull()) autosave_->discard(autosavedPath_);
    });
    connect(session_, &DocumentSession::pathChanged, this, [this] {
        // Another document (or the same one under a new name): the old copy is no longer this window's.
        if (!autosavedPath_.isNull() && !session_->isModified()) {
            autosave_->discard(autosavedPath_);
            autosavedPath_ = QString();
        }
    });
    auto updateMakeTemplate = [this] {
        action("makeTemplate")
            ->setEnabled(
                MakeTemplateDialog::cannotMakeFrom(session_, edit_->selectedDeclaration()).isEmpty());
    };
    connect(session_, &DocumentSession::selectionChanged, this, updateMakeTemplate);
    connect(session_, &DocumentSession::documentChanged, this, updateMakeTemplate);
    connect(session_, &DocumentSession::textChanged, this, updateMakeTemplate);
    updateMakeTemplate();
    auto* autosaveTimer = new QTimer(this);
    autosaveTimer->setObjectName("autosaveTimer");
    autosaveTimer->setInterval(60 * 1000);
    connect(autosaveTimer, &QTimer::timeout, this, &MainWindow::autosaveNow);
    autosaveTimer->start();
    updateTitle();
    updateDebugControls();
    updateRecentMenu();
    statusBar()->showMessage(tr("Open a tree file (Ctrl+O) or drop one here."));
}

MainWindow::~MainWindow() = default;

QAction* MainWindow::action(const QString& name) const {
    // The window's own, then the tree canvas's commands (template tabs have commands of the same names).
    if (auto* a = findChild<QAction*>(name, Qt::FindDirectChildrenOnly)) return a;
    return canvas_->findChild<QAction*>(name);
}

void MainWindow::createActions() {
    auto make = [this](const QString& name, const QString& text, const QKeySequence& key, auto slot) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        if (!key.isEmpty()) a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        addAction(a);
        return a;
    };
    make("new", tr("&New"), QKeySequence::New, [this] { newFile(); });
    make("open", tr("&Open…"), QKeySequence::Open, [this] { openDialog(); });
    make("save", tr("&Save"), QKeySequence::Save, [this] { saveFile(); });
    make("saveAs", tr("Save &As…"), QKeySequence::SaveAs, [this] { saveFileAs(); });
    make("exportExpanded", tr("&Expanded YAML…"), QKeySequence(), [this] { exportExpanded(); });
    make("exportImage", tr("&Image with States (SVG or PNG)…"), QKeySequence(),
         [this] { exportImage(true); });
    make("exportImagePlain", tr("Image &without States (SVG or PNG)…"), QKeySequence(),
         [this] { exportImage(false); });
    make("exportDot", tr("Graphviz &DOT…"), QKeySequence(), [this] { exportDot(); });
    // Undo and Redo name the command they take back ("Undo Rename c to check"); typing not yet handed to
    // the document is handed over first, so it is what Undo takes back.
    QUndoStack* undo = session_->undoStack();
    QAction* undoAction = make("undo", tr("&Undo"), QKeySequence::Undo, [this] {
        session_->prepareChange();
        session_->undoStack()->undo();
    });
    QAction* redoAction = make("redo", tr("&Redo"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), [this] {
        session_->prepareChange();
        session_->undoStack()->redo();
    });
    // Ctrl+Shift+Z, and Ctrl+Y as on Windows; QKeySequence::Redo is one of the two on each platform (on
    // X11 Ctrl+Shift+Z itself), and a key bound twice is an ambiguous shortcut that does nothing.
    QList<QKeySequence> redoKeys{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z),
                                 QKeySequence(Qt::CTRL | Qt::Key_Y)};
    redoAction->setShortcuts(redoKeys);
    auto updateUndo = [undo, undoAction, redoAction] {
        undoAction->setEnabled(undo->canUndo());
        redoAction->setEnabled(undo->canRedo());
        undoAction->setText(undo->canUndo() ? tr("&Undo %1").arg(undo->undoText()) : tr("&Undo"));
        redoAction->setText(undo->canRedo() ? tr("&Redo %1").arg(undo->redoText()) : tr("&Redo"));
    };
    // Rewrites the whole file in the canonical style (treeplate-cli format writes the same), one undo step.
    make("formatDocument", tr("&Format Document"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I), [this] {
        QString why;
        if (!session_->edit(
                tr("Format Document"), [](Document&, std::string&) { return true; }, &why, {},
                DocumentSession::Rewrite::Canonical))
            statusBar()->showMessage(
                why == tr("Nothing changed.") ? tr("The document is already formatted.") : why, 6000);
    });
    connect(undo, &QUndoStack::indexChanged, this, updateUndo);
    connect(undo, &QUndoStack::cleanChanged, this, updateUndo);
    updateUndo();
    make("reload", tr("&Reload"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R), [this] {
        if (maybeSave()) session_->reload();
    });
    make("openSamples", tr("Open &Input Samples…"), QKeySequence(), [this] { openSamplesDialog(); });
    make("quit", tr("&Quit"), QKeySequence::Quit, [this] { close(); });
    make("step", tr("&Step"), QKeySequence(Qt::Key_F10), [this] { session_->step(); });
    make("stepBack", tr("Step &Back"), QKeySequence(Qt::SHIFT | Qt::Key_F10),
         [this] { session_->stepBack(); });
    auto* run = make("run", tr("&Run"), QKeySequence(Qt::Key_F5), [this] {
        session_->setRunning(!session_->isRunning());
        updateDebugControls(); // Run refused at the end of the samples: the button is not left checked
    });
    run->setCheckable(true);
    auto* pastSamples = make("runPastSamples", tr("&Keep Running Past the Samples"), QKeySequence(),
                             [this](bool on) { session_->setRunPastSamples(on); });
    pastSamples->setCheckable(true);
    pastSamples->setToolTip(tr("Run goes on after the last input sample (later ticks apply no sample)"));
    make("reset", tr("R&eset"), QKeySequence(Qt::CTRL | Qt::Key_R), [this] { session_->reset(); });
    make("zoomIn", tr("Zoom &In"), QKeySequence::ZoomIn, [this] { canvas_->zoomIn(); });
    make("zoomOut", tr("Zoom &Out"), QKeySequence::ZoomOut, [this] { canvas_->zoomOut(); });
    auto* fit = make("fit", tr("&Fit to Window"), QKeySequence(Qt::CTRL | Qt::Key_0),
                     [this] { canvas_->fitToWindow(); });
    fit->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_0), QKeySequence(Qt::Key_F)});
    make("fitWhole", tr("Fit &Whole Tree"), QKeySequence(Qt::SHIFT | Qt::Key_F),
         [this] { canvas_->fitWholeTree(); });
    make("expandAll", tr("&Expand All Templated Nodes"), QKeySequence(Qt::CTRL | Qt::Key_E),
         [this] { session_->expandAll(); });
    make("collapseAll", tr("&Hide All Templated Nodes"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
         [this] { session_->collapseAll(); });
    make("quickAdd", tr("&Quick Add Node…"), QKeySequence(Qt::CTRL | Qt::Key_K), [this] {
        if (QDockWidget* d = findChild<QDockWidget*>("libraryDock")) {
            d->show();
            d->raise();
        }
        library_->focusSearch();
    });
    auto* showText = make("showText", tr("YAML &Text"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Y),
                          [this](bool on) { text_->setVisible(on); });
    showText->setCheckable(true);
    showText->setChecked(true);
    make("makeTemplate", tr("&Make Template from Selection…"), QKeySequence(Qt::CTRL | Qt::Key_T), [this] {
        const std::string root = edit_->selectedDeclaration();
        if (const QString why = MakeTemplateDialog::cannotMakeFrom(session_, root); !why.isEmpty()) {
            statusBar()->showMessage(why, 6000);
            return;
        }
        MakeTemplateDialog d(session_, root, this);
        d.exec();
    });
    make("about", tr("&About Treeplate"), QKeySequence(), [this] {
        auto* d = findChild<AboutDialog*>();
        if (!d) d = new AboutDialog(this);
        d->open();
    });
    make("aboutQt", tr("About &Qt"), QKeySequence(), [this] { QMessageBox::aboutQt(this); });
    make("shortcuts", tr("&Keyboard Shortcuts"), QKeySequence(), [this] {
        auto* d = findChild<ShortcutsDialog*>();
        if (!d) d = new ShortcutsDialog(this);
        d->show();
        d->raise();
        d->activateWindow();
    });
    make("find", tr("&Find…"), QKeySequence::Find, [this] {
        find_->show();
        find_->activate();
    });
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(action("new"));
    file->addAction(action("open"));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    // The bundled examples, each by the title its first comment line gives; openFile asks about unsaved
    // changes first, as File > Open does.
    QMenu* examples = file->addMenu(tr("Open E&xample"));
    examples->setObjectName("examplesMenu");
    for (const ExampleFile& e : exampleFiles())
        examples
            ->addAction(QString(e.title).replace(QLatin1Char('&'), QLatin1String("&&")), this,
                        [this, path = e.path] {
                            if (openFile(path))
                                statusBar()->showMessage(
                                    tr("An example: Save (Ctrl+S) writes your copy where you choose, "
                                       "with the files it imports; the example stays as it is."));
                        })
            ->setToolTip(QDir::toNativeSeparators(e.path));
    examples->setEnabled(!examples->isEmpty());
    file->addAction(action("reload"));
    file->addAction(action("openSamples"));
    file->addSeparator();
    file->addAction(action("save"));
    file->addAction(action("saveAs"));
    QMenu* exportMenu = file->addMenu(tr("&Export"));
    exportMenu->setObjectName("exportMenu");
    for (const char* n : {"exportExpanded", "exportImage", "exportImagePlain", "exportDot"})
        exportMenu->addAction(action(n));
    file->addSeparator();
    file->addAction(action("quit"));
    editMenu_ = menuBar()->addMenu(tr("&Edit"));
    editMenu_->addAction(action("undo"));
    editMenu_->addAction(action("redo"));
    editMenu_->addSeparator();
    for (const char* n : {"cut", "copy", "paste", "deleteSubtree", "deleteNode"})
        editMenu_->addAction(action(n));
    editMenu_->addSeparator();
    for (const char* n :
         {"quickAdd", "addChild", "insertParent", "moveUp", "moveDown", "rename", "inlineInstance"})
        editMenu_->addAction(action(n));
    editMenu_->addAction(action("makeTemplate"));
    editMenu_->addSeparator();
    editMenu_->addAction(action("formatDocument"));
    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (const char* n : {"zoomIn", "zoomOut", "fit", "fitWhole"}) viewMenu_->addAction(action(n));
    viewMenu_->addSeparator();
    viewMenu_->addAction(action("expandAll"));
    viewMenu_->addAction(action("collapseAll"));
    viewMenu_->addAction(action("find"));
    viewMenu_->addAction(action("showText"));
    addCanvasViewActions(viewMenu_, canvas_);
    viewMenu_->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) viewMenu_->addAction(d->toggleViewAction());
    QMenu* debug = menuBar()->addMenu(tr("&Debug"));
    for (const char* n : {"step", "run", "stepBack", "reset"}) debug->addAction(action(n));
    debug->addSeparator();
    debug->addMenu(makeBreakpointMenu(
        session_, [this] { return session_->selectedNode(); }, debug));
    debug->addAction(action("runPastSamples"));
    debug->addSeparator();
    debug->addMenu(makeMemoryMenu(session_, this));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(action("shortcuts"));
    help->addSeparator();
    help->addAction(action("about"));
    help->addAction(action("aboutQt"));
}

void MainWindow::createToolBar() {
    QToolBar* bar = addToolBar(tr("Debug"));
    bar->setObjectName("debugToolBar");
    bar->setMovable(false);
    bar->addAction(action("open"));
    bar->addSeparator();
    bar->addAction(action("stepBack"));
    bar->addAction(action("step"));
    bar->addAction(action("run"));
    bar->addAction(action("reset"));
    rate_ = new QDoubleSpinBox(bar);
    rate_->setObjectName("rate");
    rate_->setRange(0, 1000);
    rate_->setDecimals(1);
    rate_->setValue(session_->rate());
    rate_->setSuffix(tr(" ticks/s"));
    rate_->setSpecialValueText(tr("as fast as possible"));
    rate_->setToolTip(tr("Run rate (0: as fast as possible)"));
    connect(rate_, &QDoubleSpinBox::valueChanged, session_, &DocumentSession::setRate);
    bar->addWidget(rate_);
    bar->addSeparator();
    timeline_ = new TimelineSlider(bar);
    timeline_->setObjectName("timeline");
    timeline_->setMinimumWidth(260);
    timeline_->setToolTip(tr("Jump to any recorded tick"));
    connect(timeline_, &QSlider::valueChanged, this, [this](int v) {
        if (static_cast<std::size_t>(v) != session_->shownTick())
            session_->jumpTo(static_cast<std::size_t>(v));
    });
    bar->addWidget(timeline_);
    tickLabel_ = new QLabel(bar);
    tickLabel_->setObjectName("tickLabel");
    tickLabel_->setMinimumWidth(120);
    tickLabel_->setAlignment(Qt::AlignCenter);
    bar->addWidget(tickLabel_);
}

void MainWindow::createDocks() {
    auto dock = [this](const QString& name, const QString& title, QWidget* w, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(w);
        addDockWidget(area, d);
        return d;
    };
    memory_ = new MemoryPanel(session_, this);
    details_ = new DetailsPanel(session_, this);
    breakpoints_ = new BreakpointsPanel(session_, this);
    errors_ = new ErrorsPanel(session_, this);
    samples_ = new SamplesPanel(session_, this);
    library_ = new LibraryPanel(session_, this);
    inspector_ = new InspectorPanel(session_, this);
    connect(inspector_, &InspectorPanel::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 6000); });
    connect(library_, &LibraryPanel::addRequested, this, [this](const QString& type) {
        // Into what is in front: the tree, or the template of the current tab.
        auto* tab = qobject_cast<TemplateTab*>(tabs_->currentWidget());
        (tab ? tab->editActions() : edit_)->addChild(type);
    });
    connect(library_, &LibraryPanel::openTemplateRequested, this, &MainWindow::openTemplate);
    connect(library_, &LibraryPanel::renameTemplateRequested, edit_, &EditActions::renameTemplateDialog);
    QDockWidget* lib = dock("libraryDock", tr("Library"), library_, Qt::LeftDockWidgetArea);
    outline_ = new OutlinePanel(session_, this);
    QDockWidget* out = dock("outlineDock", tr("Outline"), outline_, Qt::LeftDockWidgetArea);
    tabifyDockWidget(lib, out);
    lib->raise();
    QDockWidget* mem = dock("memoryDock", tr("Memory"), memory_, Qt::RightDockWidgetArea);
    QDockWidget* det = dock("detailsDock", tr("Details"), details_, Qt::RightDockWidgetArea);
    QDockWidget* bp = dock("breakpointsDock", tr("Breakpoints"), breakpoints_, Qt::RightDockWidgetArea);
    // The Inspector edits what is in front: the tree's nodes, or the template of the tab in front.
    inspectorStack_ = new QStackedWidget(this);
    inspectorStack_->addWidget(inspector_);
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int i) {
        auto* tab = qobject_cast<TemplateTab*>(tabs_->widget(i));
        QWidget* shown = tab ? static_cast<QWidget*>(tab->inspector()) : inspector_;
        if (inspectorStack_->indexOf(shown) < 0) inspectorStack_->addWidget(shown);
        inspectorStack_->setCurrentWidget(shown);
    });
    QDockWidget* ins = dock("inspectorDock", tr("Inspector"), inspectorStack_, Qt::RightDockWidgetArea);
    tabifyDockWidget(det, bp);
    tabifyDockWidget(det, ins);
    ins->raise();
    connect(det, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        if (visible) details_->catchUp();
    });
    QDockWidget* err = dock("errorsDock", tr("Errors"), errors_, Qt::BottomDockWidgetArea);
    QDockWidget* smp = dock("samplesDock", tr("Samples"), samples_, Qt::BottomDockWidgetArea);
    tabifyDockWidget(err, smp);
    (void)mem;
    connect(session_, &DocumentSession::documentChanged, this, [this, err, smp] {
        // Show the errors when there are any, else the input scenario.
        if (session_->diagnostics().empty())
            smp->raise();
        else
            err->raise();
    });
    resizeDocks({mem, lib}, {340, 260}, Qt::Horizontal);
    resizeDocks({err}, {170}, Qt::Vertical);
}

bool MainWindow::openFile(const QString& path) {
    if (!maybeSave()) return false;
    if (!QFileInfo::exists(path)) {
        statusBar()->showMessage(tr("%1: no such file").arg(path));
        QMessageBox::warning(this, tr("Open"), tr("%1: no such file.").arg(path));
        return false;
    }
    bool ok = false;
    if (QFileInfo(path).size() >= backgroundOpenBytes()) {
        std::optional<OpenedFile> opened = openInBackground(this, path);
        if (!opened) {
            statusBar()->showMessage(tr("Opening %1 was cancelled; nothing changed.").arg(path));
            return false;
        }
        closeTemplateTabs();
        ok = opened->build ? session_->openBuilt(path, opened->text, std::move(opened->build))
                           : session_->openUnreadable(path, opened->readErrors);
    } else {
        closeTemplateTabs();
        ok = session_->open(path);
    }
    addRecent(QFileInfo(path).absoluteFilePath());
    return ok;
}

void MainWindow::newFile() {
    if (!maybeSave()) return;
    closeTemplateTabs();
    session_->newDocument();
    statusBar()->showMessage(tr("A new tree: edit it, then save it with Ctrl+S."));
}

bool MainWindow::saveFile() {
    // A bundled example is the program's file: Save makes the user's copy (see saveFileAs).
    if (session_->isUntitled() || isBundledExample(session_->path())) return saveFileAs();
    QString error;
    if (!session_->save(&error)) {
        QMessageBox::warning(this, tr("Save"), error + tr("\nNothing was lost: the document is still open."));
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(session_->path()));
    emit saved(session_->path());
    return true;
}

bool MainWindow::saveFileAs() {
    const bool example = !session_->isUntitled() && isBundledExample(session_->path());
    QString start = session_->isUntitled() ? QString() : session_->path();
    if (example) { // offered in the user's documents, not in the program's folder
        QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
        if (docs.isEmpty() || !QFileInfo(docs).isDir()) docs = QDir::homePath();
        start = QDir(docs).filePath(QFileInfo(session_->path()).fileName());
    }
    const QString path = chooseFile(tr("Save Tree As"), start, tr("Behavior trees (*.yaml *.yml)"), true);
    if (path.isEmpty()) return false;
    if (example && isBundledExample(path)) {
        QMessageBox::warning(this, tr("Save As"),
                             tr("The examples folder is the program's: save your copy in another folder.\n"
                                "Nothing was lost: the document is still open."));
        return false;
    }
    CopiedCompanions companions;
    if (example) {
        session_->settle(); // what was typed last is what is imported
        companions = copyExampleCompanions(session_->path(), session_->build(), path);
    }
    QString error;
    if (!session_->saveAs(path, &error)) {
        QMessageBox::warning(this, tr("Save As"),
                             error + tr("\nNothing was lost: the document is still open."));
        return false;
    }
    addRecent(QFileInfo(path).absoluteFilePath());
    QString message = tr("Saved %1").arg(path);
    if (!companions.copied.isEmpty()) message += tr(", with %1 beside it").arg(companions.copied.join(", "));
    if (!companions.kept.isEmpty())
        message += tr("; kept the %1 already there").arg(companions.kept.join(", "));
    if (!companions.error.isEmpty()) message += tr("; %1").arg(companions.error);
    statusBar()->showMessage(message);
    emit saved(path);
    return true;
}

bool MainWindow::maybeSave() {
    session_->prepareChange(); // typing not yet handed over counts
    if (!session_->isModified()) return true;
    const QString name = QFileInfo(session_->path()).fileName();
    const QMessageBox::StandardButton answer =
        askSave_ ? askSave_(name)
                 : QMessageBox::warning(
                       this, tr("Unsaved changes"), tr("%1 has unsaved changes. Save them?").arg(name),
                       QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return saveFile();
    return answer == QMessageBox::Discard;
}

QString MainWindow::chooseFile(const QString& title, const QString& start, const QString& filter, bool save) {
    if (chooseFile_) return chooseFile_(title, start, filter);
    const QString dir = start.isEmpty() ? QFileInfo(session_->path()).path() : start;
    return save ? QFileDialog::getSaveFileName(this, title, dir, filter)
                : QFileDialog::getOpenFileName(this, title, dir, filter);
}

namespace {

bool writeAtomically(const QString& path, const QByteArray& bytes, QString* error) {
    if (QString reason; !writeFileAtomically(path, bytes, &reason)) {
        *error = QObject::tr("Could not write %1: %2").arg(path, reason);
        return false;
    }
    return true;
}

QString siblingName(const QString& path, const QString& suffix) {
    const QFileInfo fi(path);
    return fi.dir().filePath(fi.completeBaseName() + suffix);
}

} // namespace

void MainWindow::exportExpanded() {
    session_->settle();
    const Build* b = session_->build();
    if (!b || !b->document || b->diags.hasErrors() || session_->textHasErrors()) {
        QMessageBox::warning(this, tr("Export expanded YAML"),
                             tr("The tree has errors: fix them first (see the Errors panel)."));
        return;
    }
    const QString path =
        chooseFile(tr("Export Expanded YAML"), siblingName(session_->path(), "_expanded.yaml"),
                   tr("YAML (*.yaml *.yml)"), true);
    if (path.isEmpty()) return;
    b = session_->build(); // a build may have been delivered while the dialog was open
    if (!b || !b->document) return;
    // Streamed a node at a time, as `treeplate-cli expand` writes it: a big tree's expansion is never held
    // whole a second time.
    if (QString reason; !writeStreamAtomically(
            path, [b](std::ostream& out) { writeExpandedDocument(*b, out); }, &reason))
        QMessageBox::warning(this, tr("Export expanded YAML"),
                             tr("Could not write %1: %2").arg(path, reason));
    else
        statusBar()->showMessage(tr("Exported the template-free tree to %1").arg(path));
}

void MainWindow::exportDot() {
    session_->settle();
    if (!session_->hasDocument()) return;
    const QString path = chooseFile(tr("Export Graphviz DOT"), siblingName(session_->path(), ".dot"),
                                    tr("Graphviz (*.dot *.gv)"), true);
    if (path.isEmpty()) return;
    DotOptions opt;
    if (session_->runnable() && session_->shownTick() > 0) opt.memory = &session_->shownMemory();
    QString error;
    if (!writeAtomically(
            path, QByteArray::fromStdString(writeDot(session_->tree(), session_->viewTree(), opt)), &error))
        QMessageBox::warning(this, tr("Export DOT"), error);
    else
        statusBar()->showMessage(tr("Exported the tree as shown to %1").arg(path));
}

void MainWindow::exportImage(bool withStates) {
    session_->settle();
    if (!session_->hasDocument()) return;
    const QString path = chooseFile(tr("Export Image"), siblingName(session_->path(), ".svg"),
                                    tr("SVG image (*.svg);;PNG image (*.png)"), true);
    if (path.isEmpty()) return;
    // Without states: drawn as at tick 0, where nothing has run; then back to the shown tick.
    const std::size_t shown = session_->shownTick();
    if (!withStates && shown > 0) session_->jumpTo(0);
    QString error;
    const bool ok = exportSceneImage(*canvas_->treeScene(), path, &error);
    if (!withStates && shown > 0) session_->jumpTo(shown);
    if (!ok)
        QMessageBox::warning(this, tr("Export image"), error);
    else
        statusBar()->showMessage(tr("Exported the canvas as shown to %1").arg(path));
}

void MainWindow::closeTemplateTabs() {
    while (tabs_->count() > 1) delete tabs_->widget(1);
}

TemplateTab* MainWindow::openTemplate(const QString& name) {
    for (int i = 1; i < tabs_->count(); ++i)
        if (auto* t = qobject_cast<TemplateTab*>(tabs_->widget(i)); t && t->templateName() == name) {
            tabs_->setCurrentIndex(i);
            return t;
        }
    auto* tab = new TemplateTab(session_, name, tabs_);
    const int i = tabs_->addTab(tab, tab->title());
    tabs_->setTabToolTip(i, tr("Template %1: edits change every instance at once").arg(name));
    tabs_->setCurrentIndex(i);
    connect(tab, &TemplateTab::templateRemoved, tab, &QObject::deleteLater);
    connect(tab, &TemplateTab::titleChanged, this, [this, tab](const QString& title) {
        if (int at = tabs_->indexOf(tab); at >= 0) tabs_->setTabText(at, title);
    });
    connect(tab->editActions(), &EditActions::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 6000); });
    return tab;
}

void MainWindow::autosaveNow() {
    session_->prepareChange(); // typing not yet handed over is part of the copy
    if (!session_->isModified() || !session_->hasDocument()) return;
    const QString original =
        session_->isUntitled() ? QString() : QFileInfo(session_->path()).absoluteFilePath();
    if (!autosavedPath_.isNull() && autosavedPath_ != original) autosave_->discard(autosavedPath_);
    QString error;
    if (autosave_->save(original, session_->text(), &error).isEmpty())
        statusBar()->showMessage(tr("Autosave failed: %1").arg(error), 10000);
    else
        autosavedPath_ = original.isNull() ? QString("") : original;
}

int MainWindow::offerRestore() {
    int restored = 0;
    for (const AutosaveEntry& e : autosave_->pending()) {
        const QString name = e.originalPath.isEmpty() ? tr("an untitled tree") : e.originalPath;
        const bool yes =
            askRestore_
                ? askRestore_(e)
                : QMessageBox::question(
                      this, tr("Restore unsaved work"),
                      tr("Treeplate did not close normally. Restore the unsaved changes of %1 from %2?")
                          .arg(name, QLocale().toString(e.saved, QLocale::ShortFormat)),
                      QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
        if (!yes) {
            autosave_->discard(e);
            continue;
        }
        if (!maybeSave()) break;
        const QString text = autosave_->restoreText(e);
        if (!e.originalPath.isEmpty() && QFileInfo::exists(e.originalPath))
            session_->open(e.originalPath);
        else if (!e.originalPath.isEmpty())
            session_->loadText(QString(), e.originalPath);
        else
            session_->newDocument();
        // The restored text is a change of the file on disk: modified, and undoable.
        session_->setText(text);
        autosave_->discard(e);
        autosavedPath_ = QString();
        autosaveNow();
        ++restored;
        statusBar()->showMessage(tr("Restored the unsaved changes of %1: save them to keep them.").arg(name));
    }
    return restored;
}

void MainWindow::openDialog() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open Tree"), QFileInfo(session_->path()).path(),
                                     tr("Behavior trees (*.yaml *.yml);;All files (*)"));
    if (!path.isEmpty()) openFile(path);
}

void MainWindow::openSamplesDialog() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open Input Samples"), QFileInfo(session_->path()).path(),
                                     tr("Samples (*.yaml *.yml);;All files (*)"));
    if (!path.isEmpty() && !session_->loadSamplesFile(path))
        QMessageBox::warning(this, tr("Input samples"), tr("%1 is not a samples file.").arg(path));
}

void MainWindow::updateTitle() {
    // "[*]" is where Qt shows the modified marker (setWindowModified).
    const QString name =
        session_->path().isEmpty() ? tr("Treeplate") : QFileInfo(session_->path()).fileName() + "[*]";
    setWindowTitle(session_->path().isEmpty() ? name : tr("%1 — Treeplate").arg(name));
    setWindowFilePath(session_->isUntitled() ? QString() : session_->path());
    setWindowModified(session_->isModified());
}

void MainWindow::updateDebugControls() {
    const bool can = session_->runnable();
    for (const char* n : {"step", "run", "reset"}) action(n)->setEnabled(can);
    action("stepBack")->setEnabled(can && session_->shownTick() > 0);
    action("run")->setChecked(session_->isRunning());
    action("run")->setText(session_->isRunning() ? tr("&Pause") : tr("&Run"));
    const QSignalBlocker block(timeline_);
    timeline_->setEnabled(can);
    timeline_->setRange(0, static_cast<int>(session_->recordedTicks()));
    timeline_->setValue(static_cast<int>(session_->shownTick()));
    tickLabel_->setText(can ? tr("tick %1 / %2").arg(session_->shownTick()).arg(session_->recordedTicks())
                            : tr("cannot run"));
}

QStringList MainWindow::recentFiles() const {
    return QSettings().value(kRecentKey).toStringList();
}

void MainWindow::addRecent(const QString& path) {
    QStringList files = recentFiles();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > kMaxRecent) files.removeLast();
    QSettings().setValue(kRecentKey, files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    recentMenu_->clear();
    const QStringList files = recentFiles();
    for (const QString& f : files)
        recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] { openFile(f); })->setToolTip(f);
    recentMenu_->setEnabled(!files.isEmpty());
}

void MainWindow::onBreakpointHit(int node, qulonglong tick) {
    session_->reveal(node);
    canvas_->bringIntoView(node);
    statusBar()->showMessage(tr("Breakpoint: %1 at tick %2")
                                 .arg(QString::fromStdString(session_->tree().nodes[node].name))
                                 .arg(tick));
}

void MainWindow::onMatch(int node) {
    session_->reveal(node);
    canvas_->bringIntoView(node);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
    if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
    const auto urls = e->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile()) {
        openFile(urls.first().toLocalFile());
        e->acceptProposedAction();
    }
}

void MainWindow::closeEvent(QCloseEvent* e) {
    session_->setRunning(false);
    if (!maybeSave()) {
        e->ignore();
        return;
    }
    emit closingClean();
    e->accept();
}

} // namespace tp::ui
