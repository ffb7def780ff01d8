#include "text_trace.h"

#include <algorithm>

namespace tp {

void TextTrace::begin(std::vector<std::string> initial) {
    initial_ = std::move(initial);
    current_ = initial_;
    ticks_.clear();
    checkpoints_.clear();
}

void TextTrace::record(std::vector<Change> changes) {
    for (const auto& [slot, text] : changes)
        if (static_cast<std::size_t>(slot) < current_.size()) current_[slot] = text;
    ticks_.push_back(std::move(changes));
    if (ticks_.size() % kCheckpointEvery == 0) checkpoints_.push_back(current_);
}

void TextTrace::truncate(std::size_t tick) {
    if (tick >= ticks_.size()) return;
    ticks_.resize(tick);
    checkpoints_.resize(tick / kCheckpointEvery);
    current_ = textsAt(tick);
}

std::vector<std::string> TextTrace::textsAt(std::size_t tick) const {
    if (tick > ticks_.size()) tick = ticks_.size();
    const std::size_t cp = std::min(tick / kCheckpointEvery, checkpoints_.size());
    std::vector<std::string> out = cp == 0 ? initial_ : checkpoints_[cp - 1];
    for (std::size_t t = cp * kCheckpointEvery; t < tick; ++t)
        for (const auto& [slot, text] : ticks_[t])
            if (static_cast<std::size_t>(slot) < out.size()) out[slot] = text;
    return out;
}

const std::vector<TextTrace::Change>& TextTrace::changesAt(std::size_t tick) const {
    static const std::vector<Change> none;
    return tick >= 1 && tick <= ticks_.size() ? ticks_[tick - 1] : none;
}

std::size_t TextTrace::memoryBytes() const {
    auto textBytes = [](const std::vector<std::string>& v) {
        std::size_t n = v.capacity() * sizeof(std::string);
        for (const auto& s : v) n += s.capacity();
        return n;
    };
    std::size_t n = textBytes(initial_) + textBytes(current_);
    for (const auto& c : checkpoints_) n += textBytes(c);
    for (const auto& t : ticks_) {
        n += sizeof t + t.capacity() * sizeof(Change);
        for (const auto& c : t) n += c.second.capacity();
    }
    return n;
}

} // namespace tp
