#include "trace.h"

#include <cmath>
#include <cstring>

namespace tp {
namespace {

// A change is one word: slot in the low 28 bits, a code in the high 4. Codes 0-3 are the values 0-3
// (node states), code 4 means the double value follows in two words.
constexpr std::uint32_t kSlotMask = (1u << 28) - 1;
constexpr std::uint32_t kDoubleFollows = 4;

} // namespace

void Trace::begin(const std::vector<double>& initial, std::size_t nodeCount) {
    nodeCount_ = nodeCount;
    wordsPerTick_ = (nodeCount + 63) / 64;
    words_.clear();
    changeOffset_.assign(1, 0);
    ticked_.clear();
    checkpoints_.assign(1, initial);
}

void Trace::record(const std::vector<Change>& changes, const std::vector<std::uint64_t>& tickedBits,
                   const std::vector<double>& memoryAfter) {
    for (const auto& [slot, value] : changes) {
        std::uint32_t s = static_cast<std::uint32_t>(slot) & kSlotMask;
        if (value == 0.0 || value == 1.0 || value == 2.0 || value == 3.0) {
            if (!(value == 0.0 && std::signbit(value))) {
                words_.push_back(s | (static_cast<std::uint32_t>(value) << 28));
                continue;
            }
        }
        words_.push_back(s | (kDoubleFollows << 28));
        std::uint64_t bits;
        std::memcpy(&bits, &value, sizeof bits);
        words_.push_back(static_cast<std::uint32_t>(bits));
        words_.push_back(static_cast<std::uint32_t>(bits >> 32));
    }
    changeOffset_.push_back(words_.size());
    ticked_.insert(ticked_.end(), tickedBits.begin(),
                   tickedBits.begin() + static_cast<std::ptrdiff_t>(wordsPerTick_));
    if (tickCount() % kCheckpointEvery == 0) checkpoints_.push_back(memoryAfter);
}

void Trace::truncate(std::size_t tick) {
    if (tick >= tickCount()) return;
    words_.resize(changeOffset_[tick]);
    changeOffset_.resize(tick + 1);
    ticked_.resize(tick * wordsPerTick_);
    checkpoints_.resize(tick / kCheckpointEvery + 1);
}

std::vector<Trace::Change> Trace::changesAt(std::size_t tick) const {
    std::vector<Change> out;
    if (tick == 0 || tick > tickCount()) return out;
    for (std::uint64_t i = changeOffset_[tick - 1]; i < changeOffset_[tick]; ++i) {
        std::uint32_t w = words_[i];
        std::uint32_t code = w >> 28;
        double v;
        if (code == kDoubleFollows) {
            std::uint64_t bits = words_[i + 1] | (static_cast<std::uint64_t>(words_[i + 2]) << 32);
            std::memcpy(&v, &bits, sizeof v);
            i += 2;
        } else {
            v = static_cast<double>(code);
        }
        out.emplace_back(static_cast<std::int32_t>(w & kSlotMask), v);
    }
    return out;
}

void Trace::applyTick(std::size_t tick, std::vector<double>& memory) const {
    for (const auto& [slot, v] : changesAt(tick)) {
        if (static_cast<std::size_t>(slot) >= memory.size()) memory.resize(slot + 1, 0.0);
        memory[slot] = v;
    }
}

std::vector<double> Trace::memoryAt(std::size_t tick) const {
    if (tick > tickCount()) tick = tickCount();
    std::size_t cp = tick / kCheckpointEvery;
    std::vector<double> memory = checkpoints_[cp];
    for (std::size_t t = cp * kCheckpointEvery + 1; t <= tick; ++t) applyTick(t, memory);
    return memory;
}

bool Trace::wasTicked(std::size_t tick, std::size_t node) const {
    if (tick == 0 || tick > tickCount() || node >= nodeCount_) return false;
    return (ticked_[(tick - 1) * wordsPerTick_ + node / 64] >> (node % 64)) & 1u;
}

std::size_t Trace::memoryBytes() const {
    std::size_t bytes = words_.capacity() * sizeof(std::uint32_t) +
                        changeOffset_.capacity() * sizeof(std::uint64_t) +
                        ticked_.capacity() * sizeof(std::uint64_t);
    for (const auto& c : checkpoints_) bytes += c.capacity() * sizeof(double);
    return bytes;
}

} // namespace tp
