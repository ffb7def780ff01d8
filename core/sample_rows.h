// Compiled input samples, one row per tick, packed: every tick's (slot, value) pairs one after another in
// one byte array, and per tick where its row ends. A pair is a varint key (the slot, and whether the value
// follows raw) and a zigzag varint for an integral value or its 8 bytes otherwise: `{x: 1}` takes 2 bytes
// and its tick 4 more. A vector of pairs per tick took over 70 bytes, and a samples file of a million
// lines was most of a run's memory.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

namespace tp {

// The rows as bytes: what both kinds of sample rows below share.
class PackedRows {
  public:
    std::size_t size() const { return ends_.size(); }
    bool empty() const { return ends_.empty(); }
    // Starts the next tick's row; the pairs added next belong to it.
    void addRow() { ends_.push_back(static_cast<std::uint32_t>(bytes_.size())); }
    void shrinkToFit() {
        bytes_.shrink_to_fit();
        ends_.shrink_to_fit();
    }
    std::size_t memoryBytes() const { return bytes_.capacity() + ends_.capacity() * sizeof(std::uint32_t); }

  protected:
    const std::uint8_t* rowBegin(std::size_t row) const {
        return bytes_.data() + (row == 0 ? 0 : ends_[row - 1]);
    }
    const std::uint8_t* rowEnd(std::size_t row) const { return bytes_.data() + ends_[row]; }

    void putVarint(std::uint64_t v) {
        for (; v >= 0x80; v >>= 7) bytes_.push_back(static_cast<std::uint8_t>(v | 0x80));
        bytes_.push_back(static_cast<std::uint8_t>(v));
    }
    void putBytes(const void* p, std::size_t n) {
        const auto* b = static_cast<const std::uint8_t*>(p);
        bytes_.insert(bytes_.end(), b, b + n);
    }
    // Ends the pair just written: the row grows by it.
    void closePair() {
        if (bytes_.size() > UINT32_MAX) throw std::length_error("compiled samples over 4 GB");
        ends_.back() = static_cast<std::uint32_t>(bytes_.size());
    }
    static const std::uint8_t* getVarint(const std::uint8_t* p, std::uint64_t& v) {
        v = 0;
        for (unsigned shift = 0;; shift += 7) {
            const std::uint8_t b = *p++;
            v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
            if (b < 0x80) return p;
        }
    }

  public:
    // A row as a range of decoded pairs (Decode: p -> (pair, p after it)).
    template <class Pair, class Decode> class Range {
      public:
        class Iterator {
          public:
            Iterator(const std::uint8_t* p, const std::uint8_t* end) : p_(p), end_(end) { load(); }
            const Pair& operator*() const { return pair_; }
            Iterator& operator++() {
                p_ = next_;
                load();
                return *this;
            }
            bool operator==(const Iterator& o) const { return p_ == o.p_; }

          private:
            void load() {
                if (p_ != end_) next_ = Decode{}(p_, pair_);
            }
            const std::uint8_t* p_;
            const std::uint8_t* end_;
            const std::uint8_t* next_ = nullptr;
            Pair pair_{};
        };
        Range(const std::uint8_t* b, const std::uint8_t* e) : begin_(b), end_(e) {}
        Iterator begin() const { return {begin_, end_}; }
        Iterator end() const { return {end_, end_}; }
        bool empty() const { return begin_ == end_; }

      private:
        const std::uint8_t* begin_;
        const std::uint8_t* end_;
    };

  private:
    std::vector<std::uint8_t> bytes_;
    std::vector<std::uint32_t> ends_; // per row: where it ends in bytes_
};

// Numbers: node states, and every variable of the numeric memory.
class SampleRows : public PackedRows {
  public:
    using Pair = std::pair<std::int32_t, double>;

    void add(std::int32_t slot, double value) {
        // Integral values up to 2^53 as zigzag varints; -0.0, fractions, NaN and infinities bit for bit.
        const bool integral = value >= -9007199254740992.0 && value <= 9007199254740992.0 &&
                              static_cast<double>(static_cast<std::int64_t>(value)) == value &&
                              !(value == 0.0 && std::signbit(value));
        putVarint(static_cast<std::uint64_t>(slot) << 1 | (integral ? 0 : 1));
        if (integral) {
            const auto i = static_cast<std::int64_t>(value);
            putVarint((static_cast<std::uint64_t>(i) << 1) ^ static_cast<std::uint64_t>(i >> 63));
        } else {
            putBytes(&value, sizeof value);
        }
        closePair();
    }

    struct Decode {
        const std::uint8_t* operator()(const std::uint8_t* p, Pair& out) const {
            std::uint64_t key = 0, z = 0;
            p = getVarint(p, key);
            out.first = static_cast<std::int32_t>(key >> 1);
            if (key & 1) {
                std::memcpy(&out.second, p, sizeof out.second);
                return p + sizeof out.second;
            }
            p = getVarint(p, z);
            out.second = static_cast<double>(static_cast<std::int64_t>((z >> 1) ^ (0 - (z & 1))));
            return p;
        }
    };
    // Tick `row + 1`'s pairs, in the order written.
    Range<Pair, Decode> operator[](std::size_t row) const { return {rowBegin(row), rowEnd(row)}; }
};

// Value texts (JSON) of the JavaScript memory's variables.
class SampleTextRows : public PackedRows {
  public:
    using Pair = std::pair<std::int32_t, std::string_view>;

    void add(std::int32_t slot, std::string_view text) {
        putVarint(static_cast<std::uint64_t>(slot));
        putVarint(text.size());
        putBytes(text.data(), text.size());
        closePair();
    }

    struct Decode {
        const std::uint8_t* operator()(const std::uint8_t* p, Pair& out) const {
            std::uint64_t slot = 0, length = 0;
            p = getVarint(getVarint(p, slot), length);
            out = {static_cast<std::int32_t>(slot), {reinterpret_cast<const char*>(p), length}};
            return p + length;
        }
    };
    Range<Pair, Decode> operator[](std::size_t row) const { return {rowBegin(row), rowEnd(row)}; }
};

} // namespace tp
