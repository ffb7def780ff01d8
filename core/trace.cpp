#include "trace.h"

#include "state.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tp {
namespace {

// A change is a varint key, slot << 3 | code, then the value for codes that need one. Codes 0-3 are the
// values 0-3 themselves (node states: most changes), kInteger is an integral value as a zigzag varint
// (counters), kRaw the double's 8 bytes (anything else, bit for bit: -0.0 and NaN payloads survive).
constexpr std::uint32_t kSlotMask = (1u << 28) - 1;
constexpr std::uint64_t kRaw = 4;
constexpr std::uint64_t kInteger = 5;
constexpr double kMaxExactInteger = 9007199254740992.0; // 2^53: every integer up to it is a double
// Key: slot < 2^28 so slot << 3 fits 5 varint bytes; value: 8 raw bytes, or up to 8 varint bytes for a
// zigzag of |i| <= 2^53.
constexpr std::size_t kMaxChangeBytes = 13;

// Ticked sets: TickEntry::ticked is the set's first unit in its low bits and, above them, its form: the
// length of an index list, kBitset, or kSparse | the number of non-zero units of a sparse bitset. A sparse
// bitset is only used up to 65,536 nodes (its mask is then at most 4,096 bits, which bounds wasTicked's
// rank count), where a list is under 4,096 long, so kSparse does not collide with a list's length.
constexpr unsigned kPosBits = 40;
constexpr std::uint64_t kPosMask = (std::uint64_t(1) << kPosBits) - 1;
constexpr std::uint64_t kBitset = (std::uint64_t(1) << 24) - 1;
constexpr std::uint64_t kSparse = std::uint64_t(1) << 23;

std::uint8_t* putVarint(std::uint8_t* p, std::uint64_t v) {
    if (v < 0x4000) { // a key of a slot under 2,048, or a small integer: no loop
        if (v < 0x80) {
            *p = static_cast<std::uint8_t>(v);
            return p + 1;
        }
        p[0] = static_cast<std::uint8_t>(v | 0x80);
        p[1] = static_cast<std::uint8_t>(v >> 7);
        return p + 2;
    }
    while (v >= 0x80) {
        *p++ = static_cast<std::uint8_t>(v | 0x80);
        v >>= 7;
    }
    *p++ = static_cast<std::uint8_t>(v);
    return p;
}

const std::uint8_t* getVarint(const std::uint8_t* p, std::uint64_t& v) {
    std::uint64_t r = 0;
    unsigned shift = 0;
    while (*p & 0x80) {
        r |= static_cast<std::uint64_t>(*p++ & 0x7f) << shift;
        shift += 7;
    }
    v = r | static_cast<std::uint64_t>(*p++) << shift;
    return p;
}

std::uint8_t* encodeChange(std::uint8_t* p, std::uint32_t slot, double v) {
    const std::uint64_t key = static_cast<std::uint64_t>(slot & kSlotMask) << 3;
    // States first: they are most changes. -0.0 equals 0.0 but only the raw form keeps its sign; NaN and
    // the infinities fail the integer test.
    std::uint64_t code;
    if (v == 0.0)
        code = std::signbit(v) ? kRaw : 0;
    else if (v == 1.0)
        code = 1;
    else if (v == 2.0)
        code = 2;
    else if (v == 3.0)
        code = 3;
    else if (std::fabs(v) <= kMaxExactInteger && static_cast<double>(static_cast<std::int64_t>(v)) == v)
        code = kInteger;
    else
        code = kRaw;
    p = putVarint(p, key | code);
    if (code == kInteger) {
        const auto i = static_cast<std::int64_t>(v);
        return putVarint(p, (static_cast<std::uint64_t>(i) << 1) ^ static_cast<std::uint64_t>(i >> 63));
    }
    if (code != kRaw) return p;
    // Little-endian bytes, so that a record reads back the same on any machine.
    if constexpr (std::endian::native == std::endian::little) {
        std::memcpy(p, &v, sizeof v);
    } else {
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        for (unsigned b = 0; b < 8; ++b) p[b] = static_cast<std::uint8_t>(bits >> (8 * b));
    }
    return p + 8;
}

// Inline: step back runs this once per change replayed.
inline const std::uint8_t* decodeChange(const std::uint8_t* p, std::int32_t& slot, double& v) {
    std::uint64_t key = p[0];
    if (key < 0x80) {
        ++p;
    } else if (p[1] < 0x80) { // a slot under 2,048: the usual key
        key = (key & 0x7f) | static_cast<std::uint64_t>(p[1]) << 7;
        p += 2;
    } else {
        p = getVarint(p, key);
    }
    slot = static_cast<std::int32_t>(key >> 3);
    const std::uint64_t code = key & 7;
    if (code < 4) {
        v = static_cast<double>(code);
    } else if (code == kRaw) {
        if constexpr (std::endian::native == std::endian::little) {
            std::memcpy(&v, p, sizeof v);
        } else {
            std::uint64_t bits = 0;
            for (unsigned b = 0; b < 8; ++b) bits |= static_cast<std::uint64_t>(p[b]) << (8 * b);
            std::memcpy(&v, &bits, sizeof v);
        }
        p += 8;
    } else {
        std::uint64_t z;
        p = getVarint(p, z);
        v = static_cast<double>(static_cast<std::int64_t>((z >> 1) ^ (0 - (z & 1))));
    }
    return p;
}

// Writes the nodes set in `bits` into list[0, limit) in ascending order. Over 65,536 nodes (Wide) the
// list is in groups sharing the high 16 bits of their indices, [high, length, low...]; a tree has few
// groups, so an index costs about one unit either way. Returns the list's length, or `limit` when it would
// not be shorter than that.
template <bool Wide>
std::size_t listTicked(std::span<const std::uint64_t> bits, std::uint16_t* list, std::size_t limit) {
    std::size_t length = 0, group = 0;
    auto put = [&](std::size_t n) {
        if constexpr (Wide) {
            if (length == 0 || list[group] != n >> 16 || list[group + 1] == 0xffff) {
                if (length + 3 >= limit) return false;
                group = length;
                list[length++] = static_cast<std::uint16_t>(n >> 16);
                list[length++] = 0;
            }
            ++list[group + 1];
        }
        if (length + 1 >= limit) return false;
        list[length++] = static_cast<std::uint16_t>(n);
        return true;
    };
    // A sparse tick leaves most words zero: skip them eight at a time.
    std::size_t w = 0;
    for (; w + 8 <= bits.size(); w += 8) {
        std::uint64_t any = 0;
        for (std::size_t i = 0; i < 8; ++i) any |= bits[w + i];
        if (any == 0) continue;
        for (std::size_t i = w; i < w + 8; ++i)
            for (std::uint64_t b = bits[i]; b != 0; b &= b - 1)
                if (!put(i * 64 + static_cast<unsigned>(std::countr_zero(b)))) return limit;
    }
    for (; w < bits.size(); ++w)
        for (std::uint64_t b = bits[w]; b != 0; b &= b - 1)
            if (!put(w * 64 + static_cast<unsigned>(std::countr_zero(b)))) return limit;
    return length;
}

// Set bits of x. std::popcount is a library call unless the build targets a CPU with popcnt.
inline unsigned bitCount(std::uint64_t x) {
    x -= (x >> 1) & 0x5555555555555555;
    x = (x & 0x3333333333333333) + ((x >> 2) & 0x3333333333333333);
    x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0f;
    return static_cast<unsigned>((x * 0x0101010101010101) >> 56);
}

// One pass over a tick's bits: how many are set, and how many of their 16-bit units are not zero.
struct BitsCount {
    std::size_t bits = 0, units = 0;
};
BitsCount countTicked(std::span<const std::uint64_t> bits) {
    constexpr std::uint64_t kLow15 = 0x7fff7fff7fff7fff, kHigh = 0x8000800080008000;
    BitsCount n;
    for (std::uint64_t x : bits)
        if (x != 0) {
            n.bits += bitCount(x);
            // One bit per non-zero unit, at bits 0, 16, 32 and 48; the multiply adds them up at bit 48.
            const std::uint64_t high = ((((x & kLow15) + kLow15) | x) & kHigh) >> 15;
            n.units += static_cast<std::size_t>((high * 0x0001000100010001) >> 48);
        }
    return n;
}

} // namespace

std::vector<char> TickWalk::ticked(const std::vector<double>& memory) const {
    std::vector<char> out(nodes.size(), 0);
    if (root < 0 || static_cast<std::size_t>(root) >= nodes.size()) return out;
    // Which children a node goes on to depends only on their states, so a node's children are marked as
    // soon as it is reached: a worklist, in no particular order, with no recursion on deep trees.
    std::vector<std::uint32_t> reached{static_cast<std::uint32_t>(root)};
    out[static_cast<std::size_t>(root)] = 1;
    while (!reached.empty()) {
        const Node& n = nodes[reached.back()];
        reached.pop_back();
        for (std::uint32_t k = 0; k < n.count; ++k) {
            const std::uint32_t c = children[n.first + k];
            out[c] = 1;
            if (nodes[c].count > 0) reached.push_back(c);
            const State s = nodes[c].stateSlot < memory.size() ? stateFromValue(memory[nodes[c].stateSlot])
                                                               : State::Undefined;
            if (!((n.goOn >> static_cast<unsigned>(s)) & 1u)) break;
        }
    }
    return out;
}

void Trace::begin(const std::vector<double>& initial, std::size_t nodeCount,
                  std::shared_ptr<const TickWalk> walk) {
    walk_ = walk && walk->nodes.size() == nodeCount ? std::move(walk) : nullptr;
    implied_.forget();
    nodeCount_ = nodeCount;
    bitsetUnits_ = (nodeCount + 15) / 16;
    wideIndices_ = nodeCount > 65536;
    maskUnits_ = (bitsetUnits_ + 15) / 16;
    changes_.clear();
    units_.clear();
    ticks_.clear();
    checkpoints_.assign(1, initial);
    checkpointTick_.assign(1, 0);
    set_.assign(bitsetUnits_ + maskUnits_, 0); // room for any form: a sparse bitset at most this
    lastSet_.clear();
    haveLastSet_ = false;
}

void Trace::record(const std::vector<Change>& changes, std::span<const std::uint64_t> tickedBits,
                   const std::vector<double>& memoryAfter) {
    if (encoded_.size() < changes.size() * kMaxChangeBytes) encoded_.resize(changes.size() * kMaxChangeBytes);
    std::uint8_t* p = encoded_.data();
    for (const auto& [slot, value] : changes) p = encodeChange(p, static_cast<std::uint32_t>(slot), value);
    changes_.append(encoded_.data(), static_cast<std::size_t>(p - encoded_.data()));
    if (walk_) { // the set is read off the memory
        ticks_.push_back({changes_.size(), 0});
        checkpoint(memoryAfter);
        return;
    }

    // The smallest of three forms: a sorted index list (binary-searched by wasTicked), a sparse bitset (a
    // mask of the non-zero 16-bit units, then those units: for ticks that run whole branches, whose nodes
    // have neighbouring indices), and a bitset. Over 65,536 nodes the list is read off the bits and given
    // up once it would not be the smallest; below, one unit a node, its length is counted first.
    const std::size_t bitsOnly = std::min(tickedBits.size(), (bitsetUnits_ + 3) / 4);
    const BitsCount counted = wideIndices_ ? BitsCount{} : countTicked(tickedBits.first(bitsOnly));
    const std::size_t sparseLength = wideIndices_ ? bitsetUnits_ : maskUnits_ + counted.units;
    const std::size_t limit = std::min({bitsetUnits_, sparseLength, static_cast<std::size_t>(kBitset)});
    std::size_t length = limit;
    if (wideIndices_)
        length = listTicked<true>(tickedBits, set_.data(), limit);
    else if (counted.bits < limit)
        length = listTicked<false>(tickedBits, set_.data(), limit);
    std::uint64_t count = length;
    if (length >= limit && sparseLength < bitsetUnits_) {
        std::fill_n(set_.begin(), maskUnits_, 0);
        length = maskUnits_;
        for (std::size_t w = 0; w < bitsOnly; ++w) {
            std::size_t u = w * 4;
            for (std::uint64_t x = tickedBits[w]; x != 0; x >>= 16, ++u)
                if (const auto unit = static_cast<std::uint16_t>(x); unit != 0) {
                    set_[u / 16] = static_cast<std::uint16_t>(set_[u / 16] | 1u << (u % 16));
                    set_[length++] = unit;
                }
        }
        count = kSparse | (length - maskUnits_);
    } else if (length >= limit) {
        length = bitsetUnits_;
        for (std::size_t u = 0; u < bitsetUnits_; ++u)
            set_[u] = u / 4 < tickedBits.size()
                          ? static_cast<std::uint16_t>(tickedBits[u / 4] >> (16 * (u % 4)))
                          : 0;
        count = kBitset;
    }
    // A settled tree ticks the same nodes tick after tick: point at the previous tick's set instead. Only
    // the previous tick's is compared, so the last tick always refers to the last set stored. (Equal units
    // are the same set in whatever form `count` reads them.)
    std::uint64_t pos;
    if (haveLastSet_ && length == lastSet_.size() &&
        std::equal(lastSet_.begin(), lastSet_.end(), set_.data())) {
        pos = ticks_[ticks_.size() - 1].ticked & kPosMask;
    } else {
        pos = units_.size();
        units_.append(set_.data(), length);
        lastSet_.assign(set_.data(), set_.data() + length);
        haveLastSet_ = true;
    }
    ticks_.push_back({changes_.size(), pos | count << kPosBits});
    checkpoint(memoryAfter);
}

void Trace::checkpoint(const std::vector<double>& memoryAfter) {
    if (tickCount() % kCheckpointEvery == 0 &&
        (changes_.size() - changeBegin(checkpointTick_.back() + 1)) * 2 >=
            memoryAfter.size() * sizeof(double)) {
        checkpoints_.push_back(memoryAfter);
        checkpointTick_.push_back(tickCount());
    }
}

void Trace::truncate(std::size_t tick) {
    if (tick >= tickCount()) return;
    implied_.forget();
    ticks_.truncate(tick);
    changes_.truncate(changeBegin(tick + 1));
    const auto kept = std::upper_bound(checkpointTick_.begin(), checkpointTick_.end(), tick);
    checkpoints_.resize(static_cast<std::size_t>(kept - checkpointTick_.begin()));
    checkpointTick_.erase(kept, checkpointTick_.end());
    haveLastSet_ = tick > 0;
    if (tick == 0) {
        units_.clear();
        return;
    }
    // The kept ticks' sets end with the last kept tick's (see record), which the next tick compares to.
    const std::uint64_t e = ticks_[tick - 1].ticked;
    const std::uint64_t pos = e & kPosMask;
    const std::size_t n = tickedUnits(e >> kPosBits);
    units_.truncate(pos + n);
    lastSet_.resize(n);
    for (std::size_t i = 0; i < n; ++i) lastSet_[i] = units_[pos + i];
}

std::size_t Trace::tickedUnits(std::uint64_t count) const {
    if (count == kBitset) return bitsetUnits_;
    if (!wideIndices_ && (count & kSparse)) return maskUnits_ + static_cast<std::size_t>(count & ~kSparse);
    return static_cast<std::size_t>(count);
}

std::size_t Trace::unitPopcount(std::uint64_t from, std::size_t count) const {
    std::size_t total = 0;
    while (count > 0) {
        std::size_t run;
        const std::uint16_t* p = units_.run(from, run);
        run = std::min(run, count);
        std::size_t i = 0;
        for (; i + 4 <= run; i += 4) {
            std::uint64_t x;
            std::memcpy(&x, p + i, sizeof x);
            total += static_cast<std::size_t>(std::popcount(x));
        }
        for (; i < run; ++i) total += static_cast<std::size_t>(std::popcount(static_cast<unsigned>(p[i])));
        from += run;
        count -= run;
    }
    return total;
}

bool Trace::listHas(std::uint64_t from, std::size_t length, std::uint16_t low) const {
    std::size_t lo = 0, hi = length;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (units_[from + mid] < low)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo < length && units_[from + lo] == low;
}

// Calls f(slot, value) for each change stored in changes_[from, to), which holds whole changes.
template <class F> void Trace::forEachChange(std::uint64_t from, std::uint64_t to, F&& f) const {
    std::int32_t slot;
    double v;
    while (from < to) {
        std::size_t run;
        const std::uint8_t* p = changes_.run(from, run);
        if (run > to - from) run = static_cast<std::size_t>(to - from);
        if (run >= kMaxChangeBytes) {
            // While a change cannot reach past the run, decode straight from the block.
            const std::uint8_t* const start = p;
            const std::uint8_t* const last = p + (run - kMaxChangeBytes);
            while (p <= last) {
                p = decodeChange(p, slot, v);
                f(slot, v);
            }
            from += static_cast<std::uint64_t>(p - start);
        } else {
            // Near the end of a block (the change may go on in the next one) or of the range: copy it out.
            std::uint8_t buf[kMaxChangeBytes];
            const std::size_t n =
                static_cast<std::size_t>(std::min<std::uint64_t>(kMaxChangeBytes, to - from));
            for (std::size_t i = 0; i < n; ++i) buf[i] = changes_[from + i];
            from += static_cast<std::uint64_t>(decodeChange(buf, slot, v) - buf);
            f(slot, v);
        }
    }
}

std::vector<Trace::Change> Trace::changesAt(std::size_t tick) const {
    std::vector<Change> out;
    if (tick == 0 || tick > tickCount()) return out;
    forEachChange(changeBegin(tick), ticks_[tick - 1].changeEnd,
                  [&](std::int32_t slot, double v) { out.emplace_back(slot, v); });
    return out;
}

std::vector<double> Trace::memoryAt(std::size_t tick) const {
    if (checkpoints_.empty()) return {};
    if (tick > tickCount()) tick = tickCount();
    const auto cp = static_cast<std::size_t>(
        std::upper_bound(checkpointTick_.begin(), checkpointTick_.end(), tick) - checkpointTick_.begin() - 1);
    std::vector<double> memory = checkpoints_[cp];
    // The ticks since the checkpoint are one contiguous stretch of changes: replay it in one pass.
    if (tick > checkpointTick_[cp])
        forEachChange(changeBegin(checkpointTick_[cp] + 1), ticks_[tick - 1].changeEnd,
                      [&](std::int32_t slot, double v) {
                          const auto s = static_cast<std::size_t>(slot);
                          if (s >= memory.size()) memory.resize(s + 1, 0.0);
                          memory[s] = v;
                      });
    return memory;
}

bool Trace::wasTicked(std::size_t tick, std::size_t node) const {
    if (tick == 0 || tick > tickCount() || node >= nodeCount_) return false;
    if (walk_) {
        std::lock_guard<std::mutex> held(implied_.lock);
        if (implied_.tick != tick) {
            implied_.flags = walk_->ticked(memoryAt(tick));
            implied_.tick = tick;
        }
        return implied_.flags[node] != 0;
    }
    const std::uint64_t e = ticks_[tick - 1].ticked, pos = e & kPosMask, count = e >> kPosBits;
    if (count == kBitset) return (units_[pos + node / 16] >> (node % 16)) & 1u;
    if (!wideIndices_ && (count & kSparse)) {
        // The unit holding the node is stored if its mask bit is set, after as many units as there are
        // mask bits before it.
        const std::size_t u = node / 16;
        const unsigned mask = units_[pos + u / 16];
        if (!((mask >> (u % 16)) & 1u)) return false;
        const std::size_t rank = unitPopcount(pos, u / 16) +
                                 static_cast<std::size_t>(std::popcount(mask & ((1u << (u % 16)) - 1)));
        return (units_[pos + maskUnits_ + rank] >> (node % 16)) & 1u;
    }
    const auto low = static_cast<std::uint16_t>(node);
    if (!wideIndices_) return listHas(pos, static_cast<std::size_t>(count), low);
    const auto high = static_cast<std::uint16_t>(node >> 16);
    for (std::uint64_t g = pos; g < pos + count; g += 2 + units_[g + 1]) {
        if (units_[g] > high) break;
        if (units_[g] == high && listHas(g + 2, units_[g + 1], low)) return true;
    }
    return false;
}

// Calls f(node) for each node ticked in tick `tick`, in ascending order.
template <class F> void Trace::forEachTicked(std::size_t tick, F&& f) const {
    if (tick == 0 || tick > tickCount()) return;
    if (walk_) {
        const std::vector<char> flags = walk_->ticked(memoryAt(tick));
        for (std::size_t n = 0; n < flags.size(); ++n)
            if (flags[n]) f(static_cast<std::uint32_t>(n));
        return;
    }
    const std::uint64_t e = ticks_[tick - 1].ticked, pos = e & kPosMask, count = e >> kPosBits;
    if (count == kBitset) {
        for (std::size_t u = 0; u < bitsetUnits_; ++u)
            for (unsigned bits = units_[pos + u]; bits != 0; bits &= bits - 1)
                f(static_cast<std::uint32_t>(u * 16 + static_cast<unsigned>(std::countr_zero(bits))));
    } else if (!wideIndices_ && (count & kSparse)) {
        std::uint64_t stored = pos + maskUnits_;
        for (std::size_t m = 0; m < maskUnits_; ++m)
            for (unsigned mask = units_[pos + m]; mask != 0; mask &= mask - 1) {
                const std::size_t u = m * 16 + static_cast<unsigned>(std::countr_zero(mask));
                for (unsigned bits = units_[stored++]; bits != 0; bits &= bits - 1)
                    f(static_cast<std::uint32_t>(u * 16 + static_cast<unsigned>(std::countr_zero(bits))));
            }
    } else if (!wideIndices_) {
        for (std::uint64_t i = pos; i < pos + count; ++i) f(static_cast<std::uint32_t>(units_[i]));
    } else {
        for (std::uint64_t g = pos; g < pos + count; g += 2 + units_[g + 1]) {
            const std::uint32_t high = static_cast<std::uint32_t>(units_[g]) << 16;
            for (std::uint64_t i = g + 2; i < g + 2 + units_[g + 1]; ++i) f(high | units_[i]);
        }
    }
}

std::vector<int> Trace::tickedNodesAt(std::size_t tick) const {
    std::vector<int> out;
    forEachTicked(tick, [&](std::uint32_t n) { out.push_back(static_cast<int>(n)); });
    return out;
}

std::vector<char> Trace::tickedAt(std::size_t tick) const {
    if (walk_ && tick > 0 && tick <= tickCount()) return walk_->ticked(memoryAt(tick));
    std::vector<char> out(nodeCount_, 0);
    forEachTicked(tick, [&](std::uint32_t n) { out[n] = 1; });
    return out;
}

void* Trace::newChunk(std::size_t bytes) {
    void* p = std::aligned_alloc(bytes, bytes);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, bytes, MADV_HUGEPAGE); // advice only: without huge pages it is 4 KiB pages as before
#endif
    return p;
}

std::size_t Trace::memoryBytes() const {
    std::size_t bytes = changes_.bytes() + units_.bytes() + ticks_.bytes() +
                        checkpoints_.capacity() * sizeof(checkpoints_[0]) +
                        checkpointTick_.capacity() * sizeof(std::size_t) + encoded_.capacity() +
                        (set_.capacity() + lastSet_.capacity()) * sizeof(std::uint16_t);
    for (const auto& c : checkpoints_) bytes += c.capacity() * sizeof(double);
    std::lock_guard<std::mutex> held(implied_.lock);
    return bytes + implied_.flags.capacity(); // the walk is the program's, shared
}

} // namespace tp
