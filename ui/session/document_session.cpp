#include "document_session.h"

#include "atomic_file.h"
#include "document_io.h"
#include "renamed_nodes.h"
#include "text_command.h"
#include "text_patch.h"
#include "yaml_reader.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QUndoStack>

#include <algorithm>
#include <unordered_map>

namespace tp::ui {

QString breakpointKindName(Breakpoint::Kind k) {
    switch (k) {
    case Breakpoint::Kind::BecomesSuccess:
        return QStringLiteral("becomes S");
    case Breakpoint::Kind::BecomesFailure:
        return QStringLiteral("becomes F");
    case Breakpoint::Kind::BecomesRunning:
        return QStringLiteral("becomes R");
    case Breakpoint::Kind::Changes:
        break;
    }
    return QStringLiteral("changes");
}

namespace {

const char* kNewDocument = R"(nodes:
  root: {type: sequence, children: [first_step]}
  first_step: {type: action, assign: {done: 1}}
)";

// The last line any value of `v` was written on.
int lastLine(const Value& v) {
    int last = v.loc.line;
    for (const Value& i : v.items()) last = std::max(last, lastLine(i));
    for (const Value::Entry& e : v.entries()) last = std::max({last, e.keyLoc.line, lastLine(e.value)});
    return last;
}

} // namespace

DocumentSession::DocumentSession(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {
    connect(&timer_, &QTimer::timeout, this, &DocumentSession::runBatch);
    connect(undo_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

DocumentSession::~DocumentSession() {
    joinWorkers(true);
}

const Tree& DocumentSession::tree() const {
    static const Tree empty;
    return build_ ? build_->tree : empty;
}

const Diagnostics& DocumentSession::diagnostics() const {
    static const Diagnostics none;
    if (failed_) return failed_->diags;
    return build_ ? build_->diags : none;
}

QString DocumentSession::notRunnableReason() const {
    if (!build_) return tr("No file is open.");
    if (failed_)
        return tr("It cannot run: the YAML text does not read; the canvas shows the last good tree.");
    if (build_->runnable()) return {};
    int errors = build_->diags.errorCount();
    if (errors > 0)
        return tr("It cannot run: the file has %n error(s); the tree is shown as far as it could be read.",
                  "", errors);
    if (build_->tree.root < 0) return tr("It cannot run: the tree has no root.");
    return tr("It cannot run.");
}

bool DocumentSession::open(const QString& path) {
    Diagnostics diags;
    std::optional<std::string> text = readTextFile(path.toStdString(), diags);
    if (!text) return openUnreadable(path, diags);
    return startDocument(QString::fromStdString(*text), path, false);
}

bool DocumentSession::openBuilt(const QString& path, const QString& text, std::unique_ptr<Build> b) {
    return startDocument(text, path, false, std::move(b));
}

bool DocumentSession::openUnreadable(const QString& path, const Diagnostics& diags) {
    // Nothing to read: the session shows why (diagnostics) and has no tree.
    auto b = std::make_unique<Build>();
    b->diags = diags;
    text_.clear();
    failed_.reset();
    untitled_ = false;
    undo_->clear();
    adopt(std::move(b), path);
    emit textChanged();
    return false;
}

bool DocumentSession::loadText(const QString& yaml, const QString& path) {
    return startDocument(yaml, path, false);
}

void DocumentSession::newDocument() {
    startDocument(QString::fromUtf8(kNewDocument), tr("untitled.yaml"), true);
}

bool DocumentSession::reload() {
    if (path_.isEmpty() || untitled_) return false;
    Diagnostics diags;
    std::optional<std::string> text = readTextFile(path_.toStdString(), diags);
    if (!text) return openUnreadable(path_, diags);
    // The same file again: breakpoints, expanded and collapsed nodes and the selection stay on their nodes.
    const Attached a = attached();
    const QString path = path_;
    return startDocument(QString::fromStdString(*text), path, false, nullptr,
                         [this, &a](const Tree* before) { reattach(a, before); });
}

bool DocumentSession::startDocument(const QString& text, const QString& path, bool untitled,
                                    std::unique_ptr<Build> built, const Restore& restore) {
    samplesOverride_.reset();
    failed_.reset();
    prepared_.reset();
    spare_.reset();
    ++generation_;
    buildPending_ = false;
    locationsStale_ = false;
    builtText_ = text;
    untitled_ = untitled;
    text_ = text;
    undo_->clear();
    auto b = built ? std::move(built) : buildFromText(text.toStdString(), path.toStdString(), cached());
    const bool readable = b->document.has_value();
    adopt(std::move(b), path, restore);
    emit textChanged();
    emit pathChanged(path_);
    return readable;
}

bool DocumentSession::isModified() const {
    return !undo_->isClean();
}

const Document* DocumentSession::document() const {
    return build_ && build_->document ? &*build_->document : nullptr;
}

void DocumentSession::setText(const QString& text) {
    if (text == text_) return;
    undo_->push(new TextCommand(this, tr("Edit YAML text"), text_, text, TextCommand::Typing));
}

bool DocumentSession::edit(const QString& name, const EditFn& fn, QString* error, const std::string& select,
                           Rewrite rewrite, const std::string* pasted) {
    auto fail = [&](const QString& why) {
        if (error) *error = why;
        return false;
    };
    settle(); // typing still being read: the edit starts from its document
    if (failed_)
        return fail(tr("The YAML text has errors: fix them first (nothing you typed is overwritten)."));
    waitForPlaces();
    const Document* current = document();
    if (!current) return fail(tr("No document is open."));
    Document copy = *current;
    std::string why;
    if (!fn(copy, why)) return fail(QString::fromStdString(why));
    // Only the changed spans of the text are rewritten, from the places the text's document carries.
    std::optional<std::string> patch;
    if (rewrite == Rewrite::Patch && !locationsStale_)
        patch = patchDocument(text_.toStdString(), *current, copy, pasted);
    const QString after = QString::fromStdString(patch ? *patch : saveDocument(copy));
    if (after == text_) return fail(tr("Nothing changed."));
    prepared_ = buildFromDocument(std::move(copy), cached());
    preparedText_ = after;
    preparedPatched_ = patch.has_value();
    selectAfterEdit_ = select;
    undo_->push(new TextCommand(this, name, text_, after, TextCommand::Structured));
    selectAfterEdit_.clear();
    return true;
}

void DocumentSession::applyText(const QString& text) {
    applyText(text, false);
}

void DocumentSession::applyText(const QString& text, bool background) {
    text_ = text;
    ++generation_;
    std::unique_ptr<Build> b;
    bool stale = false;
    bool patched = false;
    if (prepared_ && preparedText_ == text) {
        b = std::move(prepared_); // the edited document itself: nothing to parse
        stale = true;
        patched = preparedPatched_;
    } else if (spare_ && spareText_ == text) {
        b = std::move(spare_); // undo/redo right after a change: the build it replaced
        stale = spareStale_;
        patched = sparePatched_; // a patch whose check had not come yet: checked again
    } else if (background) {
        startBuild(text, generation_, false);
        emit textChanged();
        return;
    } else {
        b = buildFromText(text.toStdString(), path_.toStdString(), cached());
    }
    prepared_.reset();
    take(std::move(b), text, stale, patched);
    emit textChanged();
}

void DocumentSession::take(std::unique_ptr<Build> b, const QString& text, bool stale, bool patched) {
    buildPending_ = false;
    if (!b->document) {
        // It does not read as YAML: keep showing the last good tree.
        failed_ = std::move(b);
        emit diagnosticsChanged();
        return;
    }
    failed_.reset();
    const QString oldText = builtText_;
    const bool oldStale = locationsStale_, oldPatched = patched_;
    discard(std::exchange(spare_, adoptEdited(std::move(b))));
    spareText_ = oldText;
    spareStale_ = oldStale;
    sparePatched_ = oldPatched;
    builtText_ = text;
    locationsStale_ = stale;
    patched_ = stale && patched;
    // A document built from memory carries the old text's places: read the new text off the UI thread and
    // take its places (for the error marks and the text pane) when it is done.
    if (stale) startBuild(text, generation_, true);
}

void DocumentSession::startBuild(const QString& text, quint64 generation, bool placesOnly) {
    joinWorkers(false);
    buildPending_ = !placesOnly;
    auto done = std::make_shared<std::atomic<bool>>(false);
    std::thread t([this, done, generation, placesOnly, text = text.toStdString(), path = path_.toStdString(),
                   // The places build too: the next edit starts from its document (after waitForPlaces).
                   opt = cached()] {
        std::shared_ptr<Build> b = buildFromText(text, path, opt);
        // Delivered on the session's thread; dropped with the session if it is gone by then.
        QMetaObject::invokeMethod(
            this, [this, generation, placesOnly, b] { finishBuild(generation, placesOnly, b); },
            Qt::QueuedConnection);
        *done = true;
    });
    workers_.push_back({std::move(t), done});
}

BuildOptions DocumentSession::cached() {
    BuildOptions o;
    o.expand.cache = &expansionCache_;
    o.expressionCache = &expressionCache_;
    return o;
}

void DocumentSession::discard(std::unique_ptr<Build> b) {
    if (!b) return;
    // Freeing a large tree's build takes milliseconds: a worker does it (a Build is plain data).
    joinWorkers(false);
    auto done = std::make_shared<std::atomic<bool>>(false);
    std::thread t([b = std::move(b), done]() mutable {
        b.reset();
        *done = true;
    });
    workers_.push_back({std::move(t), done});
}

void DocumentSession::joinWorkers(bool all) {
    // Finished threads are joined as new ones start; the destructor waits for the rest (a build is short).
    std::erase_if(workers_, [all](Worker& w) {
        if (!all && !*w.done) return false;
        w.thread.join();
        return true;
    });
}

void DocumentSession::finishBuild(quint64 generation, bool placesOnly, const std::shared_ptr<Build>& b) {
    if (generation != generation_) return; // the text changed again since: a newer build is coming
    if (!placesOnly) {
        take(std::make_unique<Build>(std::move(*b)), text_, false);
        return;
    }
    if (!build_ || !locationsStale_) return;
    if (patched_ && (!b->document || !(*b->document == *build_->document))) {
        // The patch does not read as the edit (a case core/text_patch gets wrong, such as an alias `*a` of
        // a value the edit changed): the edit is written in the canonical style instead, in its undo step.
        auto* top = undo_->index() > 0 ? dynamic_cast<const TextCommand*>(undo_->command(undo_->index() - 1))
                                       : nullptr;
        if (top && top->after() == text_) {
            qWarning("treeplate: the patched text does not read as the edit; it is written in the canonical "
                     "style");
            const QString canonical = QString::fromStdString(saveDocument(*build_->document));
            const_cast<TextCommand*>(top)->setAfter(canonical);
            patched_ = false;
            applyText(canonical);
            return;
        }
    }
    patched_ = false;
    Tree& t = build_->tree;
    const Tree& fresh = b->tree;
    if (!b->document || t.nodes.size() != fresh.nodes.size() ||
        t.instances.size() != fresh.instances.size()) {
        // Not the tree that was built from memory: the text's own build is the document.
        take(std::make_unique<Build>(std::move(*b)), text_, false);
        return;
    }
    // The same text built again: the same tree, now with the places where the text writes it.
    for (std::size_t i = 0; i < t.nodes.size(); ++i) {
        t.nodes[i].loc = fresh.nodes[i].loc;
        t.nodes[i].fields = fresh.nodes[i].fields;
    }
    for (std::size_t i = 0; i < t.instances.size(); ++i) t.instances[i].loc = fresh.instances[i].loc;
    if (t.variables.size() == fresh.variables.size()) t.variables = fresh.variables;
    build_->document = std::move(b->document);
    build_->diags = b->diags;
    locationsStale_ = false;
    discard(std::make_unique<Build>(std::move(*b)));
    emit diagnosticsChanged();
    emit placesChanged();
}

void DocumentSession::waitForPlaces() {
    if (!locationsStale_ || buildPending_) return;
    joinWorkers(true);
    // The worker's result is queued to this object: take it now.
    QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);
}

void DocumentSession::settle() {
    prepareChange();
    if (buildPending_) applyText(text_);
}

bool DocumentSession::isBuilding() const {
    return buildPending_ || locationsStale_;
}

std::unique_ptr<Build> DocumentSession::adoptEdited(std::unique_ptr<Build> b) {
    // The view, the selection and the breakpoints follow the nodes by name into the rebuilt tree.
    Attached a = attached();
    a.select = std::exchange(selectAfterEdit_, std::string());
    if (samplesOverride_) {
        b->tree.samples = *samplesOverride_;
        Diagnostics d;
        b->program.samples = compileSamples(*samplesOverride_, b->program, d);
    }
    editing_ = true;
    std::unique_ptr<Build> replaced =
        adopt(std::move(b), path_, [this, &a](const Tree* before) { reattach(a, before); });
    editing_ = false;
    emit selectionChanged(selected_);
    return replaced;
}

DocumentSession::Attached DocumentSession::attached() const {
    return {view_, breakpoints_, selected_, {}};
}

void DocumentSession::reattach(const Attached& a, const Tree* before) {
    const Tree& now = tree();
    if (!before) {
        selected_ = now.find(a.select);
        return;
    }
    // A node renamed by the change (F2, its undo, the text typed anew) is the same node.
    const std::unordered_map<std::string, std::string> renamed = renamedNodes(*before, now);
    std::unordered_map<std::string, std::string> back;
    for (const auto& [was, is] : renamed) back.emplace(is, was);
    auto oldName = [&](const std::string& name) -> const std::string& {
        auto it = back.find(name);
        return it == back.end() ? name : it->second;
    };
    auto newIndex = [&](int oldNode) {
        if (oldNode < 0 || oldNode >= static_cast<int>(before->nodes.size())) return -1;
        const std::string& name = before->nodes[oldNode].name;
        auto it = renamed.find(name);
        return now.find(it == renamed.end() ? name : it->second);
    };
    // Nodes that were there keep their state; new ones start as the file says (`hide:`).
    view_.expandAll = a.view.expandAll;
    view_.expanded.resize(now.instances.size(), 0);
    for (std::size_t i = 0; i < now.instances.size(); ++i) {
        auto it = before->instanceByName.find(oldName(now.instances[i].name));
        if (it == before->instanceByName.end()) continue;
        const auto o = static_cast<std::size_t>(it->second);
        view_.expanded[i] = o < a.view.expanded.size() && a.view.expanded[o];
    }
    view_.collapsed.resize(now.nodes.size(), 0);
    for (std::size_t i = 0; i < now.nodes.size(); ++i)
        if (const int o = before->find(oldName(now.nodes[i].name)); o >= 0)
            view_.collapsed[i] = a.view.isCollapsed(o);
    for (Breakpoint bp : a.breakpoints) {
        bp.node = newIndex(bp.node);
        bp.hitTick = 0; // the run starts again
        if (bp.node >= 0 && std::find(breakpoints_.begin(), breakpoints_.end(), bp) == breakpoints_.end())
            breakpoints_.push_back(bp);
    }
    selected_ = !a.select.empty() ? now.find(a.select) : newIndex(a.selected);
}

void DocumentSession::selectByName(const std::string& name) {
    select(tree().find(name));
}

std::pair<int, int> DocumentSession::declarationLines(int node) const {
    const Tree& t = tree();
    if (node < 0 || node >= static_cast<int>(t.nodes.size()) || !document()) return {0, 0};
    // A generated node: the outermost templated node of the file that wrote it.
    std::string name = t.nodes[node].name;
    for (int i = t.nodes[node].instance; i >= 0; i = t.instances[i].parentInstance)
        if (t.instances[i].parentInstance < 0) name = t.instances[i].name;
    const NodeDecl* d = document()->findNode(name);
    if (!d || d->loc.line <= 0 || d->loc.fileName() != path_.toStdString()) return {0, 0};
    return {d->loc.line, std::max(d->loc.line, lastLine(d->body))};
}

int DocumentSession::nodeAtLine(int line) const {
    const Document* doc = document();
    if (!doc || line <= 0) return -1;
    for (const NodeDecl& d : doc->nodes) {
        if (d.loc.line > line || line > std::max(d.loc.line, lastLine(d.body))) continue;
        const Tree& t = tree();
        if (auto it = t.instanceByName.find(d.name); it != t.instanceByName.end())
            return t.instances[it->second].rootNode;
        return t.find(d.name);
    }
    return -1;
}

bool DocumentSession::save(QString* error) {
    if (untitled_) {
        if (error) *error = tr("The document has no file yet: use Save As.");
        return false;
    }
    return saveAs(path_, error);
}

bool DocumentSession::saveAs(const QString& path, QString* error) {
    prepareChange();
    if (QString reason; !writeFileAtomically(path, text_.toUtf8(), &reason)) {
        if (error) *error = tr("Could not save %1: %2").arg(path, reason);
        return false;
    }
    const bool moved = path != path_;
    untitled_ = false;
    path_ = path;
    undo_->setClean();
    if (moved) {
        // Imports and error places are relative to the file: read it again from its new place.
        prepared_.reset();
        spare_.reset();
        applyText(text_);
        emit pathChanged(path_);
    }
    return true;
}

std::unique_ptr<Build> DocumentSession::adopt(std::unique_ptr<Build> b, const QString& path,
                                              const Restore& restore) {
    setRunning(false);
    executor_.reset();
    std::unique_ptr<Build> replaced = std::move(build_);
    build_ = std::move(b);
    path_ = path;
    if (build_->runnable()) executor_ = std::make_unique<Executor>(build_->program);
    view_ = ViewOptions::initial(build_->tree);
    view_.showBroken = true;
    shownTick_ = 0;
    shownMemoryCacheTick_ = static_cast<std::size_t>(-1);
    shownTextsCacheTick_ = static_cast<std::size_t>(-1);
    pending_.clear();
    pendingTexts_.clear();
    breakpoints_.clear();
    selected_ = -1;
    if (restore) restore(replaced ? &replaced->tree : nullptr);
    rebuildView();
    emit documentChanged();
    emit diagnosticsChanged();
    emit breakpointsChanged();
    emit samplesChanged();
    emit tickChanged();
    return replaced;
}

void DocumentSession::rebuildView() {
    const std::vector<double>* memory = runnable() ? &shownMemory() : nullptr;
    viewTree_ = buildViewTree(tree(), view_, memory);
}

void DocumentSession::setInstanceExpanded(int instance, bool expanded) {
    if (instance < 0 || instance >= static_cast<int>(tree().instances.size())) return;
    if (view_.isExpanded(instance) == expanded) return;
    view_.expandAll = false;
    view_.expanded.resize(tree().instances.size(), 0);
    view_.expanded[instance] = expanded;
    rebuildView();
    emit viewChanged();
}

void DocumentSession::toggleInstance(int instance) {
    setInstanceExpanded(instance, !isInstanceExpanded(instance));
}

void DocumentSession::setCollapsed(int node, bool collapsed) {
    if (node < 0 || node >= static_cast<int>(tree().nodes.size())) return;
    if (view_.isCollapsed(node) == collapsed) return;
    view_.collapsed.resize(tree().nodes.size(), 0);
    view_.collapsed[node] = collapsed;
    rebuildView();
    emit viewChanged();
}

void DocumentSession::expandAll() {
    view_.expanded.assign(tree().instances.size(), 1);
    rebuildView();
    emit viewChanged();
}

void DocumentSession::collapseAll() {
    view_.expandAll = false;
    view_.expanded.assign(tree().instances.size(), 0);
    rebuildView();
    emit viewChanged();
}

int DocumentSession::reveal(int node) {
    const Tree& t = tree();
    if (node < 0 || node >= static_cast<int>(t.nodes.size())) return -1;
    bool changed = false;
    // A member that is not its instance's $name node is only drawn when the instance is expanded.
    for (int i = t.nodes[node].instance; i >= 0; i = t.instances[i].parentInstance) {
        if (t.instances[i].rootNode == node || view_.isExpanded(i)) continue;
        view_.expanded.resize(t.instances.size(), 0);
        view_.expanded[i] = 1;
        changed = true;
    }
    for (int p = t.nodes[node].parent; p >= 0; p = t.nodes[p].parent) {
        if (!view_.isCollapsed(p)) continue;
        view_.collapsed[p] = 0;
        changed = true;
    }
    if (changed) {
        rebuildView();
        emit viewChanged();
    }
    return node;
}

std::size_t DocumentSession::recordedTicks() const {
    return executor_ ? executor_->trace().tickCount() : 0;
}

const std::vector<double>& DocumentSession::shownMemory() const {
    static const std::vector<double> none;
    if (!executor_) return build_ ? build_->program.initial : none;
    if (shownTick_ == executor_->tickCount()) return executor_->memory();
    if (shownMemoryCacheTick_ != shownTick_) {
        shownMemoryCache_ = executor_->trace().memoryAt(shownTick_);
        shownMemoryCacheTick_ = shownTick_;
    }
    return shownMemoryCache_;
}

State DocumentSession::shownState(int node) const {
    const auto& m = shownMemory();
    if (node < 0 || static_cast<std::size_t>(node) >= m.size()) return State::Undefined;
    return stateFromValue(m[node]); // slot i is __STATE__ of node i
}

bool DocumentSession::tickedInShownTick(int node) const {
    if (!executor_ || shownTick_ == 0 || node < 0) return false;
    // The newest tick (while stepping or running) is the executor's own: no step back to read it.
    if (shownTick_ == executor_->tickCount()) return executor_->tickedInLastTick(node);
    return executor_->trace().wasTicked(shownTick_, static_cast<std::size_t>(node));
}

std::vector<Trace::Change> DocumentSession::shownChanges() const {
    if (!executor_) return {};
    return executor_->trace().changesAt(shownTick_);
}

const std::vector<std::string>& DocumentSession::shownTexts() const {
    static const std::vector<std::string> none;
    if (!executor_ || !isJavaScript()) return none;
    if (shownTick_ == executor_->tickCount()) return executor_->texts();
    if (shownTextsCacheTick_ != shownTick_) {
        shownTextsCache_ = executor_->textTrace().textsAt(shownTick_);
        shownTextsCacheTick_ = shownTick_;
    }
    return shownTextsCache_;
}

std::vector<std::string> DocumentSession::textsAt(std::size_t tick) const {
    if (!executor_ || !isJavaScript()) return {};
    if (tick == shownTick_) return shownTexts();
    return executor_->textTrace().textsAt(std::min(tick, executor_->tickCount()));
}

std::vector<TextTrace::Change> DocumentSession::shownTextChanges() const {
    if (!executor_ || !isJavaScript() || shownTick_ == 0) return {};
    return executor_->textTrace().changesAt(shownTick_);
}

const std::vector<EvalError>& DocumentSession::runErrors() const {
    static const std::vector<EvalError> none;
    return executor_ ? executor_->errors() : none;
}

std::vector<EvalError> DocumentSession::shownErrors() const {
    const std::vector<EvalError>& all = runErrors();
    // In tick order: the shown tick's are one run of them.
    auto first = std::lower_bound(all.begin(), all.end(), shownTick_,
                                  [](const EvalError& e, std::size_t t) { return e.tick < t; });
    std::vector<EvalError> out;
    for (auto it = first; it != all.end() && it->tick == shownTick_; ++it) out.push_back(*it);
    return out;
}

std::vector<EvalError> DocumentSession::nodeErrors(int node) const {
    std::vector<EvalError> out;
    for (const EvalError& e : runErrors())
        if (e.node == node && e.tick <= shownTick_) out.push_back(e);
    return out;
}

std::vector<State> DocumentSession::stateHistory(int node, int count) const {
    std::vector<State> out;
    if (!executor_ || node < 0) return out;
    std::size_t from = shownTick_ > static_cast<std::size_t>(count) ? shownTick_ - count + 1 : 1;
    // Walk forward from the memory before `from`, applying each tick's changes of this node's slot.
    double v = executor_->trace().memoryAt(from - 1)[node];
    for (std::size_t t = from; t <= shownTick_; ++t) {
        for (const auto& [slot, value] : executor_->trace().changesAt(t))
            if (slot == node) v = value;
        out.push_back(stateFromValue(v));
    }
    return out;
}

int DocumentSession::shownSampleIndex() const {
    if (!build_ || shownTick_ == 0) return -1;
    std::size_t i = shownTick_ - 1;
    return i < build_->program.samples.size() ? static_cast<int>(i) : -1;
}

void DocumentSession::showTick(std::size_t t) {
    shownTick_ = t;
    if (view_.collapsed.size() &&
        std::any_of(view_.collapsed.begin(), view_.collapsed.end(), [](char c) { return c; }))
        rebuildView(); // collapsed nodes count the states of what they hide
    emit tickChanged();
}

namespace {

// Whether breakpoint `b` fires when its node goes from `before` to `now`.
bool fires(const Breakpoint& b, State before, State now) {
    switch (b.kind) {
    case Breakpoint::Kind::BecomesSuccess:
        return now == State::Success && before != State::Success;
    case Breakpoint::Kind::BecomesFailure:
        return now == State::Failure && before != State::Failure;
    case Breakpoint::Kind::BecomesRunning:
        return now == State::Running && before != State::Running;
    case Breakpoint::Kind::Changes:
        break;
    }
    return now != before;
}

} // namespace

bool DocumentSession::tickOnce() {
    // Remember the breakpoint nodes' states before the tick to see which fire.
    std::vector<State> before;
    before.reserve(breakpoints_.size());
    for (const auto& b : breakpoints_) before.push_back(executor_->state(b.node));
    for (const auto& [slot, v] : pending_) executor_->queueWrite(slot, v);
    pending_.clear();
    for (const auto& [slot, text] : pendingTexts_) executor_->queueText(slot, text);
    pendingTexts_.clear();
    executor_->tick();
    std::vector<char> fired(breakpoints_.size(), 0);
    for (std::size_t i = 0; i < breakpoints_.size(); ++i)
        fired[i] = fires(breakpoints_[i], before[i], executor_->state(breakpoints_[i].node));
    return stopAtBreakpoints(executor_->tickCount(), fired);
}

bool DocumentSession::replayBreakpoints(std::size_t tick) {
    if (breakpoints_.empty()) return false;
    // A recorded tick: a node's state slot (slot i is node i's) is in its changes when the state changed.
    const std::vector<Trace::Change> changes = executor_->trace().changesAt(tick);
    std::vector<char> fired(breakpoints_.size(), 0);
    for (std::size_t i = 0; i < breakpoints_.size(); ++i)
        for (const auto& [slot, value] : changes)
            if (slot == breakpoints_[i].node)
                fired[i] = fires(breakpoints_[i], State::Undefined, stateFromValue(value)) ||
                           breakpoints_[i].kind == Breakpoint::Kind::Changes;
    return stopAtBreakpoints(tick, fired);
}

bool DocumentSession::stopAtBreakpoints(std::size_t tick, const std::vector<char>& fired) {
    const auto first = std::find(fired.begin(), fired.end(), 1);
    if (first == fired.end()) return false;
    // Every breakpoint that fired in this tick is marked (only this stop's); the first one's node selected.
    for (std::size_t i = 0; i < breakpoints_.size(); ++i) breakpoints_[i].hitTick = fired[i] ? tick : 0;
    shownTick_ = tick;
    setRunning(false);
    const int node = breakpoints_[static_cast<std::size_t>(first - fired.begin())].node;
    select(node);
    emit breakpointsChanged();
    emit breakpointHit(node, static_cast<qulonglong>(shownTick_));
    return true;
}

void DocumentSession::step() {
    if (!executor_) return;
    if (shownTick_ < executor_->tickCount()) {
        const std::size_t next = shownTick_ + 1;
        replayBreakpoints(next);
        showTick(next);
        return;
    }
    tickOnce();
    showTick(executor_->tickCount());
}

void DocumentSession::stepBack() {
    if (shownTick_ > 0) showTick(shownTick_ - 1);
}

void DocumentSession::jumpTo(std::size_t tick) {
    if (!executor_) return;
    showTick(std::min(tick, executor_->tickCount()));
}

void DocumentSession::reset() {
    setRunning(false);
    if (executor_) executor_->reset();
    pending_.clear();
    pendingTexts_.clear();
    shownMemoryCacheTick_ = static_cast<std::size_t>(-1);
    shownTextsCacheTick_ = static_cast<std::size_t>(-1);
    if (std::any_of(breakpoints_.begin(), breakpoints_.end(),
                    [](const Breakpoint& b) { return b.hitTick; })) {
        for (Breakpoint& b : breakpoints_) b.hitTick = 0;
        emit breakpointsChanged();
    }
    showTick(0);
}

void DocumentSession::setRunning(bool running) {
    if (running == timer_.isActive()) return;
    if (running && !executor_) return;
    if (running && atSamplesEnd()) {
        emit samplesEnded(static_cast<qulonglong>(sampleCount()));
        return;
    }
    if (running) {
        timer_.start(rate_ > 0 ? std::max(1, static_cast<int>(1000.0 / rate_)) : 0);
    } else {
        timer_.stop();
    }
    emit runningChanged(running);
}

void DocumentSession::setRate(double ticksPerSecond) {
    rate_ = std::max(0.0, ticksPerSecond);
    if (timer_.isActive()) timer_.setInterval(rate_ > 0 ? std::max(1, static_cast<int>(1000.0 / rate_)) : 0);
}

void DocumentSession::runBatch() {
    if (!executor_) return;
    // Replay recorded history first, then tick. At full speed, tick for ~15 ms per timer event so the
    // window keeps repainting and answering.
    QElapsedTimer clock;
    clock.start();
    do {
        if (atSamplesEnd()) {
            setRunning(false);
            emit samplesEnded(static_cast<qulonglong>(sampleCount()));
            break;
        }
        if (shownTick_ < executor_->tickCount()) {
            if (replayBreakpoints(++shownTick_)) break; // Run stops at a recorded tick as at a new one
        } else if (tickOnce()) {
            break;
        } else {
            shownTick_ = executor_->tickCount();
        }
    } while (rate_ == 0 && clock.elapsed() < 15);
    showTick(shownTick_);
}

std::size_t DocumentSession::sampleCount() const {
    return build_ ? build_->program.samples.size() : 0;
}

bool DocumentSession::atSamplesEnd() const {
    const std::size_t n = sampleCount();
    return !runPastSamples_ && n > 0 && shownTick_ >= n;
}

void DocumentSession::dropFuture() {
    if (!executor_) return;
    if (shownTick_ < executor_->tickCount()) executor_->rewindTo(shownTick_);
    shownMemoryCacheTick_ = static_cast<std::size_t>(-1);
    shownTextsCacheTick_ = static_cast<std::size_t>(-1);
    // A stop in the ticks dropped is no longer true.
    bool unmarked = false;
    for (Breakpoint& b : breakpoints_)
        if (b.hitTick > shownTick_) {
            b.hitTick = 0;
            unmarked = true;
        }
    if (unmarked) emit breakpointsChanged();
}

void DocumentSession::writeText(int slot, const std::string& valueText) {
    if (!executor_ || !isTextSlot(slot) || static_cast<std::size_t>(slot) >= executor_->texts().size())
        return;
    dropFuture();
    std::erase_if(pendingTexts_, [&](const auto& p) { return p.first == slot; });
    pendingTexts_.emplace_back(slot, valueText);
    emit tickChanged();
}

void DocumentSession::writeVariable(int slot, double value) {
    if (isTextSlot(slot)) {
        // Its value lives in the JavaScript heap, not in the numeric memory.
        writeText(slot, numberText(value));
        return;
    }
    if (!executor_ || slot < 0 || static_cast<std::size_t>(slot) >= executor_->memory().size()) return;
    dropFuture();
    pending_.erase(
        std::remove_if(pending_.begin(), pending_.end(), [&](const auto& p) { return p.first == slot; }),
        pending_.end());
    pending_.emplace_back(slot, value);
    emit tickChanged();
}

const Value& DocumentSession::samples() const {
    static const Value none;
    return build_ ? build_->tree.samples : none;
}

void DocumentSession::setSamples(const Value& samples) {
    if (!build_) return;
    samplesOverride_ = samples;
    build_->tree.samples = samples;
    Diagnostics d;
    build_->program.samples = compileSamples(samples, build_->program, d);
    if (executor_ && executor_->memory().size() < build_->program.slotNames.size()) {
        // A sample named a new variable: the memory grew, so the run starts again.
        executor_ = std::make_unique<Executor>(build_->program);
        shownTick_ = 0;
    }
    dropFuture();
    emit samplesChanged();
    emit tickChanged();
}

bool DocumentSession::loadSamplesFile(const QString& path) {
    Diagnostics d;
    std::optional<Value> s = tp::loadSamplesFile(path.toStdString(), d);
    if (!s) return false;
    setSamples(*s);
    return true;
}

void DocumentSession::addBreakpoint(const Breakpoint& b) {
    if (b.node < 0 || b.node >= static_cast<int>(tree().nodes.size())) return;
    if (std::find(breakpoints_.begin(), breakpoints_.end(), b) != breakpoints_.end()) return;
    breakpoints_.push_back(b);
    emit breakpointsChanged();
}

void DocumentSession::removeBreakpoint(int index) {
    if (index < 0 || index >= static_cast<int>(breakpoints_.size())) return;
    breakpoints_.erase(breakpoints_.begin() + index);
    emit breakpointsChanged();
}

void DocumentSession::select(int node) {
    if (node >= static_cast<int>(tree().nodes.size())) node = -1;
    if (node == selected_) return;
    selected_ = node;
    emit selectionChanged(node);
}

} // namespace tp::ui
