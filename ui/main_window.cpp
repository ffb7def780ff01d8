#include "main_window.h"

#include "breakpoints_panel.h"
#include "details_panel.h"
#include "document_session.h"
#include "errors_panel.h"
#include "find_bar.h"
#include "memory_panel.h"
#include "samples_panel.h"
#include "tree_canvas.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

namespace tp::ui {

namespace {
constexpr int kMaxRecent = 10;
const char* kRecentKey = "recentFiles";
} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), session_(new DocumentSession(this)) {
    setAcceptDrops(true);
    resize(1280, 820);
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    find_ = new FindBar(session_, central);
    canvas_ = new TreeCanvas(session_, central);
    layout->addWidget(find_);
    layout->addWidget(canvas_, 1);
    setCentralWidget(central);
    find_->hide();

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
    connect(session_, &DocumentSession::tickChanged, this, &MainWindow::updateDebugControls);
    connect(session_, &DocumentSession::runningChanged, this, &MainWindow::updateDebugControls);
    connect(session_, &DocumentSession::breakpointHit, this, &MainWindow::onBreakpointHit);
    connect(find_, &FindBar::matchActivated, this, &MainWindow::onMatch);
    updateTitle();
    updateDebugControls();
    updateRecentMenu();
    statusBar()->showMessage(tr("Open a tree file (Ctrl+O) or drop one here."));
}

MainWindow::~MainWindow() = default;

QAction* MainWindow::action(const QString& name) const {
    return findChild<QAction*>(name);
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
    make("open", tr("&Open…"), QKeySequence::Open, [this] { openDialog(); });
    make("reload", tr("&Reload"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R),
         [this] { session_->reload(); });
    make("openSamples", tr("Open &Input Samples…"), QKeySequence(), [this] { openSamplesDialog(); });
    make("quit", tr("&Quit"), QKeySequence::Quit, [this] { close(); });
    make("step", tr("&Step"), QKeySequence(Qt::Key_F10), [this] { session_->step(); });
    make("stepBack", tr("Step &Back"), QKeySequence(Qt::SHIFT | Qt::Key_F10),
         [this] { session_->stepBack(); });
    auto* run = make("run", tr("&Run"), QKeySequence(Qt::Key_F5),
                     [this] { session_->setRunning(!session_->isRunning()); });
    run->setCheckable(true);
    make("reset", tr("R&eset"), QKeySequence(Qt::CTRL | Qt::Key_R), [this] { session_->reset(); });
    make("zoomIn", tr("Zoom &In"), QKeySequence::ZoomIn, [this] { canvas_->zoomIn(); });
    make("zoomOut", tr("Zoom &Out"), QKeySequence::ZoomOut, [this] { canvas_->zoomOut(); });
    auto* fit = make("fit", tr("&Fit to Window"), QKeySequence(Qt::CTRL | Qt::Key_0),
                     [this] { canvas_->fitToWindow(); });
    fit->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_0), QKeySequence(Qt::Key_F)});
    make("expandAll", tr("&Expand All Templated Nodes"), QKeySequence(Qt::CTRL | Qt::Key_E),
         [this] { session_->expandAll(); });
    make("collapseAll", tr("&Hide All Templated Nodes"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
         [this] { session_->collapseAll(); });
    make("find", tr("&Find…"), QKeySequence::Find, [this] {
        find_->show();
        find_->activate();
    });
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(action("open"));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    file->addAction(action("reload"));
    file->addAction(action("openSamples"));
    file->addSeparator();
    file->addAction(action("quit"));
    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (const char* n : {"zoomIn", "zoomOut", "fit"}) viewMenu_->addAction(action(n));
    viewMenu_->addSeparator();
    viewMenu_->addAction(action("expandAll"));
    viewMenu_->addAction(action("collapseAll"));
    viewMenu_->addAction(action("find"));
    viewMenu_->addSeparator();
    for (QDockWidget* d : findChildren<QDockWidget*>()) viewMenu_->addAction(d->toggleViewAction());
    QMenu* debug = menuBar()->addMenu(tr("&Debug"));
    for (const char* n : {"step", "run", "stepBack", "reset"}) debug->addAction(action(n));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Treeplate"), this, [this] {
        QMessageBox::about(this, tr("About Treeplate"),
                           tr("<b>Treeplate</b> %1<br>Editor and step-by-step "
                              "debugger for behavior trees "
                              "with memory and node templates.")
                               .arg(QApplication::applicationVersion()));
    });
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
    timeline_ = new QSlider(Qt::Horizontal, bar);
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
    QDockWidget* mem = dock("memoryDock", tr("Memory"), memory_, Qt::RightDockWidgetArea);
    QDockWidget* det = dock("detailsDock", tr("Details"), details_, Qt::RightDockWidgetArea);
    QDockWidget* bp = dock("breakpointsDock", tr("Breakpoints"), breakpoints_, Qt::RightDockWidgetArea);
    tabifyDockWidget(det, bp);
    det->raise();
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
    resizeDocks({mem}, {340}, Qt::Horizontal);
    resizeDocks({err}, {170}, Qt::Vertical);
}

bool MainWindow::openFile(const QString& path) {
    if (!QFileInfo::exists(path)) {
        statusBar()->showMessage(tr("%1: no such file").arg(path));
        QMessageBox::warning(this, tr("Open"), tr("%1: no such file.").arg(path));
        return false;
    }
    bool ok = session_->open(path);
    addRecent(QFileInfo(path).absoluteFilePath());
    return ok;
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
    const QString name =
        session_->path().isEmpty() ? tr("Treeplate") : QFileInfo(session_->path()).fileName();
    setWindowTitle(session_->path().isEmpty() ? name : tr("%1 — Treeplate").arg(name));
    setWindowFilePath(session_->path());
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
    canvas_->centerOnNode(node);
    statusBar()->showMessage(tr("Breakpoint: %1 at tick %2")
                                 .arg(QString::fromStdString(session_->tree().nodes[node].name))
                                 .arg(tick));
}

void MainWindow::onMatch(int node) {
    session_->reveal(node);
    canvas_->centerOnNode(node);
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
    e->accept();
}

} // namespace tp::ui
