#include "executor.h"

#include <cstring>

namespace tp {

Executor::Executor(const Program& program) : program_(program) {
    reset();
}

void Executor::reset() {
    memory_ = program_.initial;
    before_.assign(memory_.size(), 0.0);
    stamp_.assign(memory_.size(), 0);
    ticked_.assign((program_.nodes.size() + 63) / 64 + 1, 0);
    dirty_.clear();
    queued_.clear();
    tickCount_ = 0;
    trace_.begin(memory_, program_.nodes.size());
}

void Executor::queueWrite(std::int32_t slot, double value) {
    if (slot >= 0 && static_cast<std::size_t>(slot) < memory_.size()) queued_.emplace_back(slot, value);
}

void Executor::rewindTo(std::size_t tick) {
    if (tick > trace_.tickCount()) return;
    memory_ = trace_.memoryAt(tick);
    trace_.truncate(tick);
    tickCount_ = tick;
    queued_.clear();
    std::fill(ticked_.begin(), ticked_.end(), 0);
    if (tick > 0)
        for (std::size_t n = 0; n < program_.nodes.size(); ++n)
            if (trace_.wasTicked(tick, n)) ticked_[n / 64] |= std::uint64_t(1) << (n % 64);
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

State Executor::tickNode(std::uint32_t i) {
    const ExecNode& n = program_.nodes[i];
    ticked_[i / 64] |= std::uint64_t(1) << (i % 64);
    const std::uint32_t* child = program_.childIndex.data() + n.first;
    switch (n.type) {
    case NodeType::Sequence:
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (State s = tickNode(child[k]); s != State::Success) return finish(i, s);
        return finish(i, State::Success);
    case NodeType::Selector:
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (State s = tickNode(child[k]); s != State::Failure) return finish(i, s);
        return finish(i, State::Failure);
    case NodeType::Skipper:
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (State s = tickNode(child[k]); s == State::Success || s == State::Failure) return finish(i, s);
        return finish(i, State::Running);
    case NodeType::Parallel: {
        bool anyFailure = false, anyRunning = false;
        for (std::uint32_t k = 0; k < n.count; ++k) {
            State s = tickNode(child[k]);
            anyFailure |= s == State::Failure;
            anyRunning |= s == State::Running;
        }
        return finish(i, anyFailure ? State::Failure : anyRunning ? State::Running : State::Success);
    }
    case NodeType::Action: {
        const Assignment* a = program_.assigns.data() + n.first;
        for (std::uint32_t k = 0; k < n.count; ++k)
            write(a[k].slot, program_.exprs[a[k].expr].eval(memory_.data()));
        return finish(i, State::Success);
    }
    case NodeType::Condition: {
        const ConditionRule* r = program_.rules.data() + n.first;
        for (std::uint32_t k = 0; k < n.count; ++k)
            if (program_.exprs[r[k].expr].eval(memory_.data()) != 0.0) return finish(i, r[k].state);
        return finish(i, n.fallback);
    }
    }
    return State::Undefined;
}

State Executor::tick() {
    std::fill(ticked_.begin(), ticked_.end(), 0);
    dirty_.clear();
    if (tickCount_ < program_.samples.size())
        for (const auto& [slot, v] : program_.samples[tickCount_]) write(slot, v);
    for (const auto& [slot, v] : queued_) write(slot, v);
    queued_.clear();
    State s = program_.root >= 0 ? tickNode(static_cast<std::uint32_t>(program_.root)) : State::Undefined;
    ++tickCount_;
    if (recording_) {
        changes_.clear();
        for (std::int32_t slot : dirty_) {
            double now = memory_[slot], was = before_[slot];
            if (std::memcmp(&now, &was, sizeof now) != 0) changes_.emplace_back(slot, now);
        }
        trace_.record(changes_, ticked_, memory_);
    }
    return s;
}

} // namespace tp
