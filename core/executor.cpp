#include "executor.h"

#include "build.h" // formatNumber

#include <algorithm>
#include <cstring>

namespace tp {

Executor::Executor(const Program& program, bool storeTickedSets)
    : program_(program), storeTickedSets_(storeTickedSets) {
    code_.reserve(program_.exprs.size());
    for (const CompiledExpr& e : program_.exprs)
        code_.push_back(e.lowered().empty() ? nullptr : e.lowered().data());
    buildRunNodes();
    reset();
}

void Executor::buildRunNodes() {
    std::vector<std::uint8_t> assignedByCode(program_.initial.size(), 0);
    const auto mark = [&](std::int32_t slot) {
        if (slot >= 0 && static_cast<std::size_t>(slot) < assignedByCode.size())
            assignedByCode[static_cast<std::size_t>(slot)] = 1;
    };
    for (const Assignment& a : program_.assigns) mark(a.slot);
    for (const auto& f : program_.js.functions)
        for (std::int32_t slot : f.stateSlots) mark(slot);
    const bool numeric = program_.memory != MemoryKind::JavaScript;
    run_.resize(program_.nodes.size());
    for (std::size_t i = 0; i < run_.size(); ++i) {
        const ExecNode& e = program_.nodes[i];
        RunNode& r = run_[i];
        r.count = e.count;
        r.stateSlot = e.stateSlot;
        r.fallback = e.fallback;
        r.everyWrite = e.stateSlot >= 0 && static_cast<std::size_t>(e.stateSlot) < assignedByCode.size() &&
                       assignedByCode[static_cast<std::size_t>(e.stateSlot)] != 0;
        switch (e.type) {
        case NodeType::Sequence:
        case NodeType::Selector:
        case NodeType::Skipper:
        case NodeType::Parallel:
            static_assert(static_cast<int>(Kind::Sequence) == static_cast<int>(NodeType::Sequence) &&
                              static_cast<int>(Kind::Selector) == static_cast<int>(NodeType::Selector) &&
                              static_cast<int>(Kind::Skipper) == static_cast<int>(NodeType::Skipper) &&
                              static_cast<int>(Kind::Parallel) == static_cast<int>(NodeType::Parallel),
                          "a control node's Kind is its NodeType");
            r.kind = static_cast<Kind>(e.type);
            r.children = program_.childIndex.data() + e.first;
            break;
        case NodeType::Action:
            r.kind = Kind::Action;
            r.assigns = program_.assigns.data() + e.first;
            break;
        case NodeType::Condition: {
            r.kind = numeric ? Kind::Rules : Kind::Condition;
            r.rules = program_.rules.data() + e.first;
            if (numeric && e.count == 1) {
                const ConditionRule& rule = r.rules[0];
                if (const FastInstr* code = code_[static_cast<std::size_t>(rule.expr)]) {
                    r.kind = Kind::Test;
                    r.code = code;
                    r.onTrue = rule.state;
                }
            }
            break;
        }
        }
    }
    walk_ = impliedWalk(assignedByCode);
}

std::shared_ptr<const TickWalk> Executor::impliedWalk(const std::vector<std::uint8_t>& assignedByCode) const {
    if (storeTickedSets_ || program_.memory == MemoryKind::JavaScript || program_.root < 0) return nullptr;
    const std::size_t n = program_.nodes.size();
    auto walk = std::make_shared<TickWalk>();
    walk->nodes.resize(n);
    walk->children = program_.childIndex;
    walk->root = program_.root;
    std::vector<std::uint8_t> parents(n, 0), slotUsed(program_.initial.size(), 0);
    parents[static_cast<std::size_t>(program_.root)] = 1;
    constexpr auto bit = [](State s) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(s)); };
    for (std::size_t i = 0; i < n; ++i) {
        const ExecNode& e = program_.nodes[i];
        const auto slot = static_cast<std::size_t>(e.stateSlot);
        if (e.stateSlot < 0 || slot >= slotUsed.size() || slotUsed[slot] || assignedByCode[slot])
            return nullptr;
        slotUsed[slot] = 1;
        TickWalk::Node& w = walk->nodes[i];
        w.stateSlot = static_cast<std::uint32_t>(slot);
        switch (e.type) {
        case NodeType::Sequence:
            w.goOn = bit(State::Success);
            break;
        case NodeType::Selector:
            w.goOn = bit(State::Failure);
            break;
        case NodeType::Skipper:
            w.goOn = bit(State::Running) | bit(State::Undefined);
            break;
        case NodeType::Parallel:
            w.goOn = 0xf;
            break;
        case NodeType::Action:
        case NodeType::Condition:
            continue; // a leaf
        }
        w.first = e.first;
        w.count = e.count;
        for (std::uint32_t k = 0; k < e.count; ++k)
            if (parents[program_.childIndex[e.first + k]]++) return nullptr; // ticked twice
    }
    return walk;
}

void Executor::reset() {
    memory_ = program_.initial;
    walkedValid_ = false;
    errors_.clear();
    errorTotal_ = 0;
    queuedTexts_.clear();
    if (program_.memory == MemoryKind::JavaScript) {
        // A fresh heap: scripts and initial values run again, so a reset is exact.
        js_.reset();
        js_ = std::make_unique<JsMemory>(program_, nullptr);
        jsStates_.assign(memory_.begin(), memory_.begin() + program_.js.firstVariable);
        texts_ = js_->texts();
        textTrace_.begin(texts_);
    }
    before_.assign(memory_.size(), 0.0);
    stamp_.assign(memory_.size(), 0);
    ticked_.assign((program_.nodes.size() + 63) / 64 + 1, 0);
    dirty_.clear();
    queued_.clear();
    changes_.clear();
    textChanges_.clear();
    tickCount_ = 0;
    trace_.begin(memory_, program_.nodes.size(), walk_);
}

void Executor::queueWrite(std::int32_t slot, double value) {
    if (slot >= 0 && static_cast<std::size_t>(slot) < memory_.size()) queued_.emplace_back(slot, value);
}

void Executor::queueText(std::int32_t slot, std::string valueText) {
    if (js_ && slot >= program_.js.firstVariable && static_cast<std::size_t>(slot) < texts_.size())
        queuedTexts_.emplace_back(slot, std::move(valueText));
}

std::string Executor::valueText(std::int32_t slot) const {
    if (js_ && slot >= program_.js.firstVariable) return texts_[static_cast<std::size_t>(slot)];
    return js_ ? numberText(memory_[slot]) : formatNumber(memory_[slot]);
}

void Executor::rewindTo(std::size_t tick) {
    if (tick > trace_.tickCount()) return;
    memory_ = trace_.memoryAt(tick);
    trace_.truncate(tick);
    if (js_) {
        // The heap takes every value of that tick back (objects are rebuilt from their JSON).
        const std::vector<std::string> texts = textTrace_.textsAt(tick);
        textTrace_.truncate(tick);
        JsError e;
        for (std::size_t s = static_cast<std::size_t>(program_.js.firstVariable); s < texts.size(); ++s) {
            // Every variable is set again: what the heap holds may differ from the last text read.
            js_->setText(static_cast<std::int32_t>(s), texts[s], e);
            js_->refresh(static_cast<std::int32_t>(s));
        }
        texts_ = js_->texts();
        for (std::int32_t s = 0; s < program_.js.firstVariable; ++s) {
            jsStates_[s] = memory_[s];
            js_->setState(s, memory_[s]);
        }
        queuedTexts_.clear();
        const std::size_t before = errors_.size();
        std::erase_if(errors_, [&](const EvalError& er) { return er.tick > tick; });
        errorTotal_ -= before - errors_.size();
    }
    tickCount_ = tick;
    // Stamps of the forgotten ticks would make the next tick's first writes look like second ones (and
    // their changes go unrecorded) for slots last written in tick + 1 of the old history.
    std::fill(stamp_.begin(), stamp_.end(), 0);
    queued_.clear();
    changes_ = trace_.changesAt(tick);
    textChanges_ = js_ ? textTrace_.changesAt(tick) : std::vector<TextTrace::Change>();
    std::fill(ticked_.begin(), ticked_.end(), 0);
    walkedValid_ = false;
    if (tick > 0 && !walk_) {
        const std::vector<char> ticked = trace_.tickedAt(tick);
        for (std::size_t n = 0; n < ticked.size(); ++n)
            if (ticked[n]) ticked_[n / 64] |= std::uint64_t(1) << (n % 64);
    }
}

void Executor::write(std::int32_t slot, double value) {
    const std::uint64_t now = tickCount_ + 1;
    if (stamp_[slot] != now) {
        stamp_[slot] = now;
        before_[slot] = memory_[slot];
        dirty_.push_back(slot);
    }
    memory_[slot] = value;
}

double Executor::eval(std::int32_t expr) const {
    const FastInstr* code = code_[static_cast<std::size_t>(expr)];
    return code ? runLowered(code, memory_.data()) : 0.0;
}

bool Executor::tickedInLastTick(int node) const {
    if (node < 0 || static_cast<std::size_t>(node) >= program_.nodes.size()) return false;
    if (!walk_) return (ticked_[static_cast<std::size_t>(node) / 64] >> (node % 64)) & 1u;
    if (tickCount_ == 0) return false;
    if (!walkedValid_) {
        walked_ = walk_->ticked(memory_);
        walkedValid_ = true;
    }
    return walked_[static_cast<std::size_t>(node)] != 0;
}

template <bool Mark> State Executor::tickNode(std::uint32_t i) {
    const RunNode& n = run_[i];
    mark<Mark>(i);
    switch (n.kind) {
    case Kind::Sequence:
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (State s = tickChild<Mark>(n.children[k]); s != State::Success) return finish(n, s);
        return finish(n, State::Success);
    case Kind::Selector:
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (State s = tickChild<Mark>(n.children[k]); s != State::Failure) return finish(n, s);
        return finish(n, State::Failure);
    case Kind::Skipper:
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (State s = tickChild<Mark>(n.children[k]); s == State::Success || s == State::Failure)
                return finish(n, s);
        return finish(n, State::Running);
    case Kind::Parallel: {
        bool anyFailure = false, anyRunning = false;
        for (std::uint32_t k = 0; k < n.count; ++k) {
            State s = tickChild<Mark>(n.children[k]);
            anyFailure |= s == State::Failure;
            anyRunning |= s == State::Running;
        }
        return finish(n, anyFailure ? State::Failure : anyRunning ? State::Running : State::Success);
    }
    case Kind::Action: {
        if (js_) {
            for (std::uint32_t k = 0; k < n.count; ++k)
                if (!callJs(i, n.assigns[k].expr, nullptr)) return finish(n, State::Failure);
            return finish(n, State::Success);
        }
        for (std::uint32_t k = 0; k < n.count; ++k) write(n.assigns[k].slot, eval(n.assigns[k].expr));
        return finish(n, State::Success);
    }
    case Kind::Condition: // on the JavaScript memory
        for (std::uint32_t k = 0; k < n.count; ++k) {
            bool truth = false;
            if (!callJs(i, n.rules[k].expr, &truth)) return finish(n, n.fallback); // its false state
            if (truth) return finish(n, n.rules[k].state);
        }
        return finish(n, n.fallback);
    case Kind::Rules:
        return tickRules<Mark>(i);
    case Kind::Test:
        return finish(n, runLowered(n.code, memory_.data()) != 0.0 ? n.onTrue : n.fallback);
    }
    return State::Undefined;
}

template <bool Mark> State Executor::tickRules(std::uint32_t i) {
    const RunNode& n = run_[i];
    mark<Mark>(i);
    for (std::uint32_t k = 0; k < n.count; ++k)
        if (eval(n.rules[k].expr) != 0.0) return finish(n, n.rules[k].state);
    return finish(n, n.fallback);
}

bool Executor::callJs(std::uint32_t node, std::int32_t fn, bool* truthy) {
    JsError e;
    const bool ok = js_->call(fn, e, truthy);
    // A state the code assigned (`__STATE__x = UNDEFINED`) is that node's state from now on.
    for (std::int32_t slot : program_.js.functions[static_cast<std::size_t>(fn)].stateSlots)
        if (std::optional<double> v = js_->state(slot); v && *v != memory_[slot]) {
            write(slot, *v);
            jsStates_[slot] = *v;
        }
    if (!ok) {
        if (errors_.size() >= kMaxErrors) errors_.erase(errors_.begin(), errors_.begin() + kMaxErrors / 2);
        // Thrown inside a script's function: its line is the script's, not the expression's.
        const bool inScript = !e.file.empty() && e.file.front() != '<' && e.file.rfind("node ", 0) != 0;
        const SourceLoc at = inScript ? SourceLoc{internPath(e.file), std::max(e.line, 1), 1}
                                      : program_.js.locate(static_cast<std::size_t>(fn), e.line);
        errors_.push_back({tickCount_ + 1, static_cast<int>(node), e.message, at});
        ++errorTotal_;
    }
    return ok;
}

// Variables whose value text changed in this tick (JSON.stringify compared, as ABTM-2 does).
void Executor::recordJsChanges() {
    textChanges_.clear();
    for (std::size_t s = static_cast<std::size_t>(program_.js.firstVariable); s < texts_.size(); ++s)
        if (js_->refresh(static_cast<std::int32_t>(s))) {
            texts_[s] = js_->texts()[s];
            textChanges_.emplace_back(static_cast<std::int32_t>(s), texts_[s]);
        }
    if (recording_) textTrace_.record(textChanges_);
}

State Executor::tick() {
    if (!walk_) std::fill(ticked_.begin(), ticked_.end(), 0);
    walkedValid_ = false;
    dirty_.clear();
    if (tickCount_ < program_.samples.size())
        for (const auto& [slot, v] : program_.samples[tickCount_]) write(slot, v);
    for (const auto& [slot, v] : queued_) write(slot, v);
    queued_.clear();
    if (js_) {
        js_->beginTick();
        JsError e;
        if (tickCount_ < program_.js.samples.size())
            for (const auto& [slot, text] : program_.js.samples[tickCount_]) {
                sampleText_.assign(text);
                js_->setText(slot, sampleText_, e);
            }
        for (const auto& [slot, text] : queuedTexts_) js_->setText(slot, text, e);
        queuedTexts_.clear();
        for (std::int32_t slot : dirty_) // samples and writes of node states
            if (slot < program_.js.firstVariable) mirrorState(slot);
    }
    State s = State::Undefined;
    if (program_.root >= 0)
        s = walk_ ? tickNode<false>(static_cast<std::uint32_t>(program_.root))
                  : tickNode<true>(static_cast<std::uint32_t>(program_.root));
    if (js_) {
        recordJsChanges();
        js_->endTick();
    }
    ++tickCount_;
    changes_.clear();
    for (std::int32_t slot : dirty_) {
        double now = memory_[slot], was = before_[slot];
        if (std::memcmp(&now, &was, sizeof now) != 0) changes_.emplace_back(slot, now);
    }
    if (recording_) trace_.record(changes_, ticked_, memory_);
    return s;
}

} // namespace tp
