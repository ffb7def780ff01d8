// An index of names that are kept elsewhere (node names in the tree's vector, keys in a map's entries):
// open addressing over their positions. The names are not stored twice and adding one allocates nothing
// but the slot array, which matters at a million nodes (a std::unordered_map<std::string, int> costs a
// node of 56 bytes and a copy of the name for each).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

namespace tp {

class NameIndex {
  public:
    // The position whose name is `name`, or -1. `nameAt(k)` gives the name at position k.
    template <class NameAt> long find(std::string_view name, NameAt&& nameAt) const {
        if (slots_.empty()) return -1;
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t s = hash(name) & mask;; s = (s + 1) & mask) {
            if (slots_[s] == 0) return -1;
            const std::uint32_t k = slots_[s] - 1;
            if (nameAt(k) == name) return static_cast<long>(k);
        }
    }

    // Position `k` (the next one: positions are added in order 0, 1, 2, ...) now has a name.
    template <class NameAt> void add(std::uint32_t k, NameAt&& nameAt) {
        count_ = static_cast<std::size_t>(k) + 1;
        if (count_ * 2 > slots_.size()) {
            rebuild(nameAt, std::max<std::size_t>(64, slots_.size() * 2));
            return;
        }
        insert(k, nameAt(k));
    }

    // Room for `n` names without growing (before the first is added).
    void reserve(std::size_t n) {
        std::size_t size = 64;
        while (size < n * 2) size *= 2;
        if (count_ == 0 && size > slots_.size()) slots_.assign(size, 0);
    }

    std::size_t size() const { return count_; }

  private:
    static std::size_t hash(std::string_view name) { return std::hash<std::string_view>{}(name); }
    void insert(std::uint32_t k, std::string_view name) {
        const std::size_t mask = slots_.size() - 1;
        std::size_t s = hash(name) & mask;
        while (slots_[s] != 0) s = (s + 1) & mask;
        slots_[s] = k + 1;
    }
    template <class NameAt> void rebuild(NameAt& nameAt, std::size_t size) {
        while (size < count_ * 2) size *= 2;
        slots_.assign(size, 0);
        for (std::size_t k = 0; k < count_; ++k) insert(static_cast<std::uint32_t>(k), nameAt(k));
    }

    std::vector<std::uint32_t> slots_; // position + 1; 0 = free
    std::size_t count_ = 0;
};

} // namespace tp
