// Runs a Program tick by tick (SPEC §2): apply the next input sample and any queued writes, tick the root
// once top-down, record the tick in the trace.
#pragma once

#include "program.h"
#include "trace.h"

#include <cstdint>
#include <vector>

namespace tp {

class Executor {
  public:
    explicit Executor(const Program& program);

    // Back to the initial memory, before tick 1; the trace is cleared.
    void reset();
    // One tick. Returns the root's state.
    State tick();
    // Queues a write applied at the start of the next tick (recorded as part of it).
    void queueWrite(std::int32_t slot, double value);
    // Goes back to the state after `tick`, forgetting the ticks after it (the next tick() is tick + 1).
    void rewindTo(std::size_t tick);
    // Whether ticking records into the trace (on by default).
    void setRecording(bool on) { recording_ = on; }

    std::size_t tickCount() const { return tickCount_; }
    const std::vector<double>& memory() const { return memory_; }
    State state(int node) const { return stateFromValue(memory_[program_.nodes[node].stateSlot]); }
    bool tickedInLastTick(int node) const { return (ticked_[node / 64] >> (node % 64)) & 1u; }
    const Trace& trace() const { return trace_; }
    const Program& program() const { return program_; }
    std::size_t samplesLeft() const {
        return tickCount_ < program_.samples.size() ? program_.samples.size() - tickCount_ : 0;
    }

  private:
    State tickNode(std::uint32_t node);
    void write(std::int32_t slot, double value);
    State finish(std::uint32_t node, State s) {
        write(program_.nodes[node].stateSlot, static_cast<double>(s));
        return s;
    }

    const Program& program_;
    std::vector<double> memory_;
    std::vector<double> before_;       // value of a slot at its first write in this tick
    std::vector<std::uint64_t> stamp_; // tick of a slot's first write
    std::vector<std::int32_t> dirty_;  // slots written in this tick
    std::vector<std::uint64_t> ticked_;
    std::vector<Trace::Change> changes_;
    std::vector<std::pair<std::int32_t, double>> queued_;
    std::size_t tickCount_ = 0;
    bool recording_ = true;
    Trace trace_;
};

} // namespace tp
