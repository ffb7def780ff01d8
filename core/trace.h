// The record of a run: per tick, which nodes were ticked and which memory slots changed (node states are
// slots too). Changes are packed (a state change costs 4 bytes); a full memory checkpoint every
// kCheckpointEvery ticks makes any past tick's memory quick to rebuild (the debugger's step back).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace tp {

class Trace {
  public:
    static constexpr std::size_t kCheckpointEvery = 512;
    using Change = std::pair<std::int32_t, double>;

    // Starts a new record from the memory before tick 1.
    void begin(const std::vector<double>& initial, std::size_t nodeCount);
    // Appends one tick: its changes (slot, new value), its ticked-node bitset, and memory after it.
    void record(const std::vector<Change>& changes, const std::vector<std::uint64_t>& tickedBits,
                const std::vector<double>& memoryAfter);
    // Forgets every tick after `tick` (a new history starts from there).
    void truncate(std::size_t tick);

    std::size_t tickCount() const { return changeOffset_.size() - 1; }
    // Memory after `tick` (0 = the initial memory).
    std::vector<double> memoryAt(std::size_t tick) const;
    // The slots that tick `tick` (>= 1) changed, with their new values, in slot order of recording.
    std::vector<Change> changesAt(std::size_t tick) const;
    // Whether `node` was ticked in tick `tick` (>= 1).
    bool wasTicked(std::size_t tick, std::size_t node) const;
    std::size_t nodeCount() const { return nodeCount_; }
    // Bytes held by the record (the budget: 100,000 ticks of a 1,000-node tree in under 100 MB).
    std::size_t memoryBytes() const;

  private:
    void applyTick(std::size_t tick, std::vector<double>& memory) const;

    std::size_t nodeCount_ = 0;
    std::size_t wordsPerTick_ = 0;
    std::vector<std::uint32_t> words_;             // packed changes of all ticks
    std::vector<std::uint64_t> changeOffset_{0};   // tick t's changes are words_[off[t-1], off[t])
    std::vector<std::uint64_t> ticked_;            // wordsPerTick_ bits per tick
    std::vector<std::vector<double>> checkpoints_; // memory after tick k * kCheckpointEvery
};

} // namespace tp
