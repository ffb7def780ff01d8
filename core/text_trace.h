// The record of the values that are not plain numbers: on the JavaScript memory, every variable's value
// text (see js_heap.h) per tick. Kept beside the numeric Trace, which records node states; together they
// rebuild any past tick exactly (step back, the timeline). Checkpoints every kCheckpointEvery ticks bound
// the replay.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tp {

class TextTrace {
  public:
    static constexpr std::size_t kCheckpointEvery = 256;
    using Change = std::pair<std::int32_t, std::string>;

    // Starts a new record from the values before tick 1 (indexed by slot; "" for slots it does not keep).
    void begin(std::vector<std::string> initial);
    // Appends one tick's changes (slot, new value text).
    void record(std::vector<Change> changes);
    // Forgets every tick after `tick`.
    void truncate(std::size_t tick);

    std::size_t tickCount() const { return ticks_.size(); }
    bool empty() const { return initial_.empty(); }
    // The values after `tick` (0 = the initial values).
    std::vector<std::string> textsAt(std::size_t tick) const;
    // The changes of tick `tick` (>= 1); empty past the end.
    const std::vector<Change>& changesAt(std::size_t tick) const;
    std::size_t memoryBytes() const;

  private:
    std::vector<std::string> initial_, current_;
    std::vector<std::vector<Change>> ticks_;
    std::vector<std::vector<std::string>> checkpoints_; // after tick (i + 1) * kCheckpointEvery
};

} // namespace tp
