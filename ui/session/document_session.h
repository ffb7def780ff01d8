// The GUI's model of one open tree file: its text (the source of truth, what Save writes), the document
// built from it (core), the view state (which templated nodes are expanded, which nodes collapsed), and the
// debugger (executor, shown tick, breakpoints). Every change of the text is a TextCommand on undoStack().
// Widgets read from it and change it only through its methods; its signals say what to redraw.
#pragma once

#include "build.h"
#include "executor.h"
#include "expansion_cache.h"
#include "expression_cache.h"
#include "view_tree.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

class QUndoStack;

namespace tp::ui {

struct Breakpoint {
    enum class Kind { BecomesSuccess, BecomesFailure, BecomesRunning, Changes };
    int node = -1;
    Kind kind = Kind::Changes;
    // The tick of the last stop, when this breakpoint is one that fired there (0: it did not). Cleared by
    // the next stop, Reset and any change of the document.
    std::size_t hitTick = 0;
    bool operator==(const Breakpoint& o) const { return node == o.node && kind == o.kind; }
};
QString breakpointKindName(Breakpoint::Kind k);

class DocumentSession : public QObject {
    Q_OBJECT
  public:
    explicit DocumentSession(QObject* parent = nullptr);
    ~DocumentSession() override;

    // Loading. A file with errors still opens as far as it can (tree() may be partial, runnable() false).
    // Returns false only when nothing could be read at all (missing file, YAML syntax error). Each starts a
    // new history (the undo stack is cleared) and leaves the document unmodified.
    bool open(const QString& path);
    // Opens `path` whose `text` was read and built elsewhere (off the UI thread, ui/background_open), or
    // could not be read (`diags` says why): as open() does, without reading it again.
    bool openBuilt(const QString& path, const QString& text, std::unique_ptr<Build> b);
    bool openUnreadable(const QString& path, const Diagnostics& diags);
    bool loadText(const QString& yaml, const QString& path = QStringLiteral("untitled.yaml"));
    bool reload();
    // A new untitled tree (a root sequence with one action), to be saved with saveAs.
    void newDocument();
    QString path() const { return path_; }
    bool isUntitled() const { return untitled_; }

    // Editing. The text is the document's source: the text pane shows it, Save writes it byte for byte.
    const QString& text() const { return text_; }
    QUndoStack* undoStack() const { return undo_; }
    bool isModified() const;
    // The current text does not read as YAML: tree() and document() are the last good ones (the canvas says
    // so) and diagnostics() are the text's.
    bool textHasErrors() const { return failed_ != nullptr; }
    // The document of the last text that read (nullptr before any).
    const Document* document() const;
    // Text typed in the text pane, pushed as an "Edit YAML text" command (bursts of typing merge).
    void setText(const QString& text);
    // A structured edit: `fn` changes a copy of document(); on success the copy is written as YAML and
    // pushed as one command called `name`. Returns false with the reason when `fn` refuses, when the text
    // does not read (fix it first: nothing typed is overwritten) or when nothing changed.
    // `select`: the node selected in the edited tree (by name) when the views first hear of it, so that
    // they refresh once; otherwise the selection stays on the node it was on.
    // The new text is a patch of the old one (core/text_patch): only the lines that hold what changed are
    // rewritten, comments and style stay. Canonical: the whole text in the canonical style (Format).
    using EditFn = std::function<bool(Document& doc, std::string& error)>;
    enum class Rewrite { Patch, Canonical };
    // `pasted`: the text the edit's new nodes were read from (a paste): their lines are written as it has
    // them.
    bool edit(const QString& name, const EditFn& fn, QString* error = nullptr, const std::string& select = {},
              Rewrite rewrite = Rewrite::Patch, const std::string* pasted = nullptr);
    // Before anything replaces the text (an edit, undo, redo, save): views holding typing not yet handed
    // over (the text pane) hand it over now, on aboutToChangeText.
    void prepareChange() { emit aboutToChangeText(); }
    // Makes `text` the document's text (what TextCommand does; use setText or edit to make it undoable).
    // `background`: read it off the UI thread (typing); the tree follows when that is done.
    void applyText(const QString& text);
    void applyText(const QString& text, bool background);
    // A text is being read off the UI thread (typing), or the places of an edited document are (isBuilding
    // turns false and placesChanged() follows).
    bool isBuilding() const;
    // Hands typing over and reads it now if it is still being read: tree() is the text's afterwards.
    void settle();
    // The places of the text are being read after an edit: waits for them (a patch, or a copy of the
    // file's lines, is made from them).
    void waitForPlaces();
    // After an edit the tree is rebuilt and node indices change: select by name.
    void selectByName(const std::string& name);
    // The lines (1-based, inclusive) where the file declares `node` (a member of a templated node: the
    // templated node's declaration); {0, 0} when unknown. And the node declared at a line (-1 none).
    std::pair<int, int> declarationLines(int node) const;
    int nodeAtLine(int line) const;
    // True while documentChanged is emitted for an edit (or undo/redo) rather than for a newly opened file:
    // views keep their zoom and place.
    bool isEditing() const { return editing_; }

    // Saving, atomically (QSaveFile): a refused write leaves the file on disk as it was and says why.
    bool save(QString* error = nullptr);
    bool saveAs(const QString& path, QString* error = nullptr);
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
    std::vector<Trace::Change> shownChanges() const; // what the shown tick changed (numbers)
    // The JavaScript memory (SPEC §9): variables hold value texts (JSON, or undefined / NaN / Infinity /
    // -Infinity / function, see js_heap.h); slots below firstVariable() are node states (numbers).
    bool isJavaScript() const { return build_ && build_->program.memory == MemoryKind::JavaScript; }
    int firstVariable() const { return isJavaScript() ? build_->program.js.firstVariable : 0; }
    bool isTextSlot(int slot) const { return isJavaScript() && slot >= firstVariable(); }
    // Every slot's value text at the shown tick (empty on the numeric memory, or when it cannot run).
    const std::vector<std::string>& shownTexts() const;
    // Every slot's value text after any recorded tick (0: the initial values; empty as above).
    std::vector<std::string> textsAt(std::size_t tick) const;
    // The value texts the shown tick changed (empty on the numeric memory).
    std::vector<TextTrace::Change> shownTextChanges() const;
    // Conditions and actions that threw: in the whole run recorded so far (tick order), in the shown
    // tick, and those of one node up to the shown tick.
    const std::vector<EvalError>& runErrors() const;
    std::vector<EvalError> shownErrors() const;
    std::vector<EvalError> nodeErrors(int node) const;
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
    // How many input samples there are: tick t applies sample t (1-based); later ticks apply none, so
    // every variable keeps its value unless the tree (or the user) changes it.
    std::size_t sampleCount() const;
    // Run stops at the tick of the last sample (samplesEnded), unless it is told to keep running past it.
    // Without samples Run is not limited. Step always goes on.
    void setRunPastSamples(bool on) { runPastSamples_ = on; }
    bool runsPastSamples() const { return runPastSamples_; }
    // Sets a variable; applied before the next tick and recorded as part of it. History after the shown
    // tick is dropped (it would no longer be true).
    void writeVariable(int slot, double value);
    std::vector<std::pair<int, double>> pendingWrites() const { return pending_; }
    // The same for a variable of the JavaScript memory: a value text (evaluateJsLiteral makes one).
    // writeVariable on such a variable queues the number's text.
    void writeText(int slot, const std::string& valueText);
    const std::vector<std::pair<int, std::string>>& pendingTexts() const { return pendingTexts_; }
    std::size_t pendingCount() const { return pending_.size() + pendingTexts_.size(); }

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
    void documentChanged(); // a file was (re)loaded or edited: rebuild everything
    void textChanged();     // text() changed (load, edit, undo/redo)
    void aboutToChangeText();
    void diagnosticsChanged();
    void modifiedChanged(bool modified);
    void pathChanged(const QString& path);
    void placesChanged(); // the lines and columns of the nodes and diagnostics were brought up to date
    void viewChanged();   // expanded/collapsed changed: relayout (the document is the same)
    void tickChanged();   // the shown tick changed: repaint states and memory
    void runningChanged(bool running);
    void breakpointHit(int node, qulonglong tick); // the first that fired; each one's hitTick is set
    void samplesEnded(qulonglong lastSampleTick);  // Run stopped (or did not start) at the last sample
    void breakpointsChanged();
    void samplesChanged();
    void selectionChanged(int node);

  private:
    // Takes `b` as the document; `restore` (optional) sets the view state before the views hear of it,
    // given the tree it replaced (nullptr: none). Returns the build it replaced.
    using Restore = std::function<void(const Tree* before)>;
    std::unique_ptr<Build> adopt(std::unique_ptr<Build> b, const QString& path, const Restore& restore = {});
    // What the user attached to the nodes of the shown tree (view state, breakpoints, selection), to be put
    // back on the same nodes, found by name (renames followed: core/renamed_nodes), in a rebuilt tree.
    struct Attached {
        ViewOptions view;
        std::vector<Breakpoint> breakpoints;
        int selected = -1;
        std::string select; // a name in the rebuilt tree that is selected instead (see edit())
    };
    Attached attached() const;
    void reattach(const Attached& a, const Tree* before);
    bool atSamplesEnd() const;
    // The build of `text` becomes the document (or, when it does not read, the text's diagnostics).
    // `patched`: the text is a patch of the edit that made `b` (stale): the places build checks it.
    void take(std::unique_ptr<Build> b, const QString& text, bool stale, bool patched = false);
    void startBuild(const QString& text, quint64 generation, bool placesOnly);
    void finishBuild(quint64 generation, bool placesOnly, const std::shared_ptr<Build>& b);
    void joinWorkers(bool all);
    void discard(std::unique_ptr<Build> b); // deleted off the UI thread
    BuildOptions cached();                  // a build's options: it reuses the last one's expansions
    bool startDocument(const QString& text, const QString& path, bool untitled,
                       std::unique_ptr<Build> built = nullptr, const Restore& restore = {});
    std::unique_ptr<Build> adoptEdited(std::unique_ptr<Build> b);
    void rebuildView();
    void runBatch();
    bool tickOnce();                          // returns true when a breakpoint fired
    bool replayBreakpoints(std::size_t tick); // the same for a recorded tick shown again
    bool stopAtBreakpoints(std::size_t tick, const std::vector<char>& fired);
    void dropFuture();
    void showTick(std::size_t t);

    std::unique_ptr<Build> build_;
    std::unique_ptr<Build> failed_; // the current text's build when it does not read
    std::unique_ptr<Executor> executor_;
    QString path_;
    QString text_;
    bool untitled_ = false;
    bool editing_ = false;
    std::string selectAfterEdit_; // see edit()
    QUndoStack* undo_;
    std::optional<Value> samplesOverride_; // samples set in the GUI, kept across edits
    // Builds kept to skip reading a text again: the edited document of the command being pushed, and the
    // build the last change replaced (what undo, or redo after it, goes back to).
    std::unique_ptr<Build> prepared_, spare_;
    QString preparedText_, spareText_, builtText_;
    bool preparedPatched_ = false;
    bool spareStale_ = false;
    bool sparePatched_ = false;
    bool locationsStale_ = false; // build_ came from an edited document: its places are the old text's
    bool patched_ = false;        // ... and its text is a patch: the places build checks it reads as it
    bool buildPending_ = false;   // the text is being read off the UI thread
    quint64 generation_ = 0;      // of the text: a background build of an older one is dropped
    struct Worker {
        std::thread thread;
        std::shared_ptr<std::atomic<bool>> done;
    };
    std::vector<Worker> workers_;
    // What a build reuses of the last one; used by one build at a time (workers_ are joined before it goes).
    ExpansionCache expansionCache_;
    ExpressionCache expressionCache_;
    ViewOptions view_;
    ViewTree viewTree_;
    std::size_t shownTick_ = 0;
    mutable std::vector<double> shownMemoryCache_;
    mutable std::size_t shownMemoryCacheTick_ = static_cast<std::size_t>(-1);
    std::vector<std::pair<int, double>> pending_;
    mutable std::vector<std::string> shownTextsCache_;
    mutable std::size_t shownTextsCacheTick_ = static_cast<std::size_t>(-1);
    std::vector<std::pair<int, std::string>> pendingTexts_;
    std::vector<Breakpoint> breakpoints_;
    int selected_ = -1;
    QTimer timer_;
    double rate_ = 10;
    bool runPastSamples_ = false;
};

} // namespace tp::ui
