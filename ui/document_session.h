// The GUI's model of one open tree file: the built document (core), the view state (which templated
// nodes are expanded, which nodes collapsed), and the debugger (executor, shown tick, breakpoints).
// Widgets read from it and change it only through its methods; its signals say what to redraw.
#pragma once

#include "build.h"
#include "executor.h"
#include "view_tree.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>
#include <vector>

namespace tp::ui {

struct Breakpoint {
    enum class Kind { BecomesSuccess, BecomesFailure, BecomesRunning, Changes };
    int node = -1;
    Kind kind = Kind::Changes;
    bool operator==(const Breakpoint& o) const { return node == o.node && kind == o.kind; }
};
QString breakpointKindName(Breakpoint::Kind k);

class DocumentSession : public QObject {
    Q_OBJECT
  public:
    explicit DocumentSession(QObject* parent = nullptr);
    ~DocumentSession() override;

    // Loading. A file with errors still opens as far as it can (tree() may be partial, runnable() false).
    // Returns false only when nothing could be read at all (missing file, YAML syntax error).
    bool open(const QString& path);
    bool loadText(const QString& yaml, const QString& path = QStringLiteral("untitled.yaml"));
    bool reload();
    QString path() const { return path_; }
    bool hasDocument() const { return build_ != nullptr; }
    const Build* build() const { return build_.get(); }
    const Tree& tree() const;
    const Diagnostics& diagnostics() const;
    bool runnable() const { return build_ && build_->runnable(); }
    // Why it cannot run, in one sentence ("" when it can).
    QString notRunnableReason() const;

    // The view (SPEC §7).
    const ViewOptions& viewOptions() const { return view_; }
    const ViewTree& viewTree() const { return viewTree_; }
    bool isInstanceExpanded(int instance) const { return view_.isExpanded(instance); }
    void setInstanceExpanded(int instance, bool expanded);
    void toggleInstance(int instance);
    bool isCollapsed(int node) const { return view_.isCollapsed(node); }
    void setCollapsed(int node, bool collapsed);
    void expandAll();
    void collapseAll(); // every templated node hidden again (collapsed subtrees stay as they are)
    // Makes `node` drawn: expands the templated nodes it is a hidden member of and uncollapses its
    // ancestors. Returns the node that now shows it (itself, or the hidden instance's $name node).
    int reveal(int node);

    // Debugging. Tick 0 is the initial memory; tick t is the memory after the t-th tick.
    std::size_t recordedTicks() const;
    std::size_t shownTick() const { return shownTick_; }
    const std::vector<double>& shownMemory() const;
    State shownState(int node) const;
    bool tickedInShownTick(int node) const;
    std::vector<Trace::Change> shownChanges() const; // what the shown tick changed
    // The state of `node` in each of the last `count` ticks up to the shown one (oldest first).
    std::vector<State> stateHistory(int node, int count) const;
    // Index into samples() of the sample the shown tick applied (-1: none).
    int shownSampleIndex() const;

    void step();                   // forward one tick: replays history, or ticks the tree
    void stepBack();               // back one tick (history is kept)
    void jumpTo(std::size_t tick); // any recorded tick
    void reset();                  // back to tick 0, history cleared
    void setRunning(bool running); // Run/Pause
    bool isRunning() const { return timer_.isActive(); }
    void setRate(double ticksPerSecond); // 0 = as fast as possible
    double rate() const { return rate_; }
    // Sets a variable; applied before the next tick and recorded as part of it. History after the shown
    // tick is dropped (it would no longer be true).
    void writeVariable(int slot, double value);
    std::vector<std::pair<int, double>> pendingWrites() const { return pending_; }

    // Samples (the input scenario): a list of {variable: value} maps.
    const Value& samples() const;
    void setSamples(const Value& samples); // recompiles them; history after the shown tick is dropped
    bool loadSamplesFile(const QString& path);

    // Breakpoints: Run stops at the tick where one fires and selects its node.
    const std::vector<Breakpoint>& breakpoints() const { return breakpoints_; }
    void addBreakpoint(const Breakpoint& b);
    void removeBreakpoint(int index);

    // Selection (a tree node index, -1 none).
    int selectedNode() const { return selected_; }
    void select(int node);

  signals:
    void documentChanged(); // a file was (re)loaded: rebuild everything
    void viewChanged();     // expanded/collapsed changed: relayout (the document is the same)
    void tickChanged();     // the shown tick changed: repaint states and memory
    void runningChanged(bool running);
    void breakpointHit(int node, qulonglong tick);
    void breakpointsChanged();
    void samplesChanged();
    void selectionChanged(int node);

  private:
    void adopt(std::unique_ptr<Build> b, const QString& path);
    void rebuildView();
    void runBatch();
    bool tickOnce(); // returns true when a breakpoint fired
    void dropFuture();
    void showTick(std::size_t t);

    std::unique_ptr<Build> build_;
    std::unique_ptr<Executor> executor_;
    QString path_;
    ViewOptions view_;
    ViewTree viewTree_;
    std::size_t shownTick_ = 0;
    mutable std::vector<double> shownMemoryCache_;
    mutable std::size_t shownMemoryCacheTick_ = static_cast<std::size_t>(-1);
    std::vector<std::pair<int, double>> pending_;
    std::vector<Breakpoint> breakpoints_;
    int selected_ = -1;
    QTimer timer_;
    double rate_ = 10;
};

} // namespace tp::ui
