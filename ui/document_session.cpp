#include "document_session.h"

#include "document_io.h"

#include <QElapsedTimer>

#include <algorithm>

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

DocumentSession::DocumentSession(QObject* parent) : QObject(parent) {
    connect(&timer_, &QTimer::timeout, this, &DocumentSession::runBatch);
}

DocumentSession::~DocumentSession() = default;

const Tree& DocumentSession::tree() const {
    static const Tree empty;
    return build_ ? build_->tree : empty;
}

const Diagnostics& DocumentSession::diagnostics() const {
    static const Diagnostics none;
    return build_ ? build_->diags : none;
}

QString DocumentSession::notRunnableReason() const {
    if (!build_) return tr("No file is open.");
    if (build_->runnable()) return {};
    int errors = build_->diags.errorCount();
    if (errors > 0)
        return tr("It cannot run: the file has %n error(s); the tree is shown as far as it could be read.",
                  "", errors);
    if (build_->tree.root < 0) return tr("It cannot run: the tree has no root.");
    return tr("It cannot run.");
}

bool DocumentSession::open(const QString& path) {
    auto b = buildFromFile(path.toStdString());
    bool readable = b->document.has_value();
    adopt(std::move(b), path);
    return readable;
}

bool DocumentSession::loadText(const QString& yaml, const QString& path) {
    auto b = buildFromText(yaml.toStdString(), path.toStdString());
    bool readable = b->document.has_value();
    adopt(std::move(b), path);
    return readable;
}

bool DocumentSession::reload() {
    return path_.isEmpty() ? false : open(path_);
}

void DocumentSession::adopt(std::unique_ptr<Build> b, const QString& path) {
    setRunning(false);
    executor_.reset();
    build_ = std::move(b);
    path_ = path;
    if (build_->runnable()) executor_ = std::make_unique<Executor>(build_->program);
    view_ = ViewOptions::initial(build_->tree);
    shownTick_ = 0;
    shownMemoryCacheTick_ = static_cast<std::size_t>(-1);
    pending_.clear();
    breakpoints_.clear();
    selected_ = -1;
    rebuildView();
    emit documentChanged();
    emit breakpointsChanged();
    emit samplesChanged();
    emit tickChanged();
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
    return executor_->trace().wasTicked(shownTick_, static_cast<std::size_t>(node));
}

std::vector<Trace::Change> DocumentSession::shownChanges() const {
    if (!executor_) return {};
    return executor_->trace().changesAt(shownTick_);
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

bool DocumentSession::tickOnce() {
    // Remember the breakpoint nodes' states before the tick to see which fire.
    std::vector<State> before;
    before.reserve(breakpoints_.size());
    for (const auto& b : breakpoints_) before.push_back(executor_->state(b.node));
    for (const auto& [slot, v] : pending_) executor_->queueWrite(slot, v);
    pending_.clear();
    executor_->tick();
    for (std::size_t i = 0; i < breakpoints_.size(); ++i) {
        const Breakpoint& b = breakpoints_[i];
        State now = executor_->state(b.node);
        bool fired = false;
        switch (b.kind) {
        case Breakpoint::Kind::BecomesSuccess:
            fired = now == State::Success && before[i] != State::Success;
            break;
        case Breakpoint::Kind::BecomesFailure:
            fired = now == State::Failure && before[i] != State::Failure;
            break;
        case Breakpoint::Kind::BecomesRunning:
            fired = now == State::Running && before[i] != State::Running;
            break;
        case Breakpoint::Kind::Changes:
            fired = now != before[i];
            break;
        }
        if (fired) {
            shownTick_ = executor_->tickCount();
            setRunning(false);
            select(b.node);
            emit breakpointHit(b.node, static_cast<qulonglong>(shownTick_));
            return true;
        }
    }
    return false;
}

void DocumentSession::step() {
    if (!executor_) return;
    if (shownTick_ < executor_->tickCount()) {
        showTick(shownTick_ + 1);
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
    shownMemoryCacheTick_ = static_cast<std::size_t>(-1);
    showTick(0);
}

void DocumentSession::setRunning(bool running) {
    if (running == timer_.isActive()) return;
    if (running && !executor_) return;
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
        if (shownTick_ < executor_->tickCount()) {
            ++shownTick_;
        } else if (tickOnce()) {
            break;
        } else {
            shownTick_ = executor_->tickCount();
        }
    } while (rate_ == 0 && clock.elapsed() < 15);
    showTick(shownTick_);
}

void DocumentSession::dropFuture() {
    if (!executor_) return;
    if (shownTick_ < executor_->tickCount()) executor_->rewindTo(shownTick_);
    shownMemoryCacheTick_ = static_cast<std::size_t>(-1);
}

void DocumentSession::writeVariable(int slot, double value) {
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
