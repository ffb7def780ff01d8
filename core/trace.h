// The record of a run: per tick, which nodes were ticked and which memory slots changed (node states are
// slots too). Full memory checkpoints make any past tick's memory quick to rebuild (the debugger's step
// back): one every kCheckpointEvery ticks, except that one is skipped while the changes since the last
// are under half the memory's size; a large tree that changes little would otherwise be mostly checkpoints,
// and replaying that little costs about what copying the memory does.
//
// Storage is sized by what a tick did, not by the tree: a tick's ticked set is kept as a sorted list of
// node indices, a sparse bitset (only its non-zero parts) or a bitset over all nodes, whichever is
// smallest (most ticks of a large tree visit a few branches), and is not kept again when it equals the
// previous tick's (a settled tree). Changes are byte-packed: a state change takes two bytes with under
// 2,048 memory slots, three under 262,144; an integer a few more, any other double nine to thirteen.
// Everything lives in fixed 64 KiB blocks, so a long record never copies itself to grow, and step back
// decodes it in place. wasTicked is O(1) for a bitset, O(log k) for a list of k, and counts at most 4,096
// mask bits for a sparse bitset.
//
// A record begun with a TickWalk stores no ticked sets at all: which nodes a tick ticked follows from the
// node states after it (a sequence ticks its children up to the first one that did not succeed, and so
// on), so it is read off memoryAt(tick). The executor gives one where that holds exactly (see
// Executor::impliedWalk); it is most of the record of a typical tick (issue 13).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace tp {

// How a tick walks the tree: from the root, each node ticks its children in order while the state the last
// one ended in is one of its `goOn` states (bit s for the state of value s, 0-3).
struct TickWalk {
    struct Node {
        std::uint32_t first = 0, count = 0; // children[first, first + count)
        std::uint32_t stateSlot = 0;        // the memory slot of its state
        std::uint8_t goOn = 0;              // a leaf has no children
    };
    std::vector<Node> nodes; // per node
    std::vector<std::uint32_t> children;
    std::int64_t root = -1; // none: nothing is ticked

    // Every node `memory` (after a tick) says the tick ticked, as flags per node.
    std::vector<char> ticked(const std::vector<double>& memory) const;
};

class Trace {
  public:
    static constexpr std::size_t kCheckpointEvery = 512;
    using Change = std::pair<std::int32_t, double>;

    // Starts a new record from the memory before tick 1. With a walk, record() keeps no ticked sets and
    // every tick's are read off its memory by that walk: only for ticks whose bits the walk gives exactly.
    void begin(const std::vector<double>& initial, std::size_t nodeCount,
               std::shared_ptr<const TickWalk> walk = nullptr);
    // Appends one tick: its changes (slot, new value), the nodes it ticked (node n is bit n % 64 of word
    // n / 64; at least (nodeCount + 63) / 64 words, any beyond them zero; not read with a walk), and memory
    // after it.
    void record(const std::vector<Change>& changes, std::span<const std::uint64_t> tickedBits,
                const std::vector<double>& memoryAfter);
    // Forgets every tick after `tick` (a new history starts from there).
    void truncate(std::size_t tick);

    std::size_t tickCount() const { return ticks_.size(); }
    // Memory after `tick` (0 = the initial memory).
    std::vector<double> memoryAt(std::size_t tick) const;
    // The slots that tick `tick` (>= 1) changed, with their new values, in slot order of recording.
    std::vector<Change> changesAt(std::size_t tick) const;
    // Whether `node` was ticked in tick `tick` (>= 1).
    bool wasTicked(std::size_t tick, std::size_t node) const;
    // One flag per node: whether it was ticked in tick `tick` (all 0 for tick 0 or past the end).
    std::vector<char> tickedAt(std::size_t tick) const;
    // The nodes ticked in tick `tick`, in ascending order.
    std::vector<int> tickedNodesAt(std::size_t tick) const;
    std::size_t nodeCount() const { return nodeCount_; }
    // The record was begun with a walk: its ticked sets are read off its memory.
    bool readsTickedOffStates() const { return walk_ != nullptr; }
    // Bytes held by the record (the budget: 100,000 ticks of a 1,000-node tree in under 100 MB).
    std::size_t memoryBytes() const;

  private:
    // An append-only array in 64 KiB blocks: growing never moves what is stored, and blocks are only
    // touched (page-faulted) as they fill. Past its first 2 MiB, a record takes its blocks from 2 MiB
    // chunks that the kernel may back with one huge page each (Linux: MADV_HUGEPAGE): a long run's record
    // grows by a page fault per 2 MiB instead of one per 4 KiB, and on this VM those faults were a fifth
    // of a typical tick (BM_TickTypical). Small records stay in 64 KiB blocks.
    template <class T> class Blocks {
      public:
        static constexpr std::size_t kPerBlock = (std::size_t(64) << 10) / sizeof(T);
        static_assert((kPerBlock & (kPerBlock - 1)) == 0, "block index math uses shifts");

        std::size_t size() const { return size_; }
        const T& operator[](std::size_t i) const { return blocks_[i / kPerBlock][i % kPerBlock]; }
        // The element at `i` and how many follow it contiguously in its block (itself included).
        const T* run(std::size_t i, std::size_t& count) const {
            count = kPerBlock - i % kPerBlock;
            return &blocks_[i / kPerBlock][i % kPerBlock];
        }
        void push_back(const T& v) {
            if (size_ == blocks_.size() * kPerBlock) addBlock();
            blocks_[size_ / kPerBlock][size_ % kPerBlock] = v;
            ++size_;
        }
        void append(const T* p, std::size_t n) {
            while (n > 0) {
                if (size_ == blocks_.size() * kPerBlock) addBlock();
                const std::size_t room = kPerBlock - size_ % kPerBlock, m = n < room ? n : room;
                std::copy(p, p + m, &blocks_[size_ / kPerBlock][size_ % kPerBlock]);
                size_ += m;
                p += m;
                n -= m;
            }
        }
        // Shrinks to `n` elements, freeing the blocks (and chunks) no longer used.
        void truncate(std::size_t n) {
            if (n >= size_) return;
            size_ = n;
            const std::size_t keep = (n + kPerBlock - 1) / kPerBlock;
            blocks_.resize(keep);
            own_.resize(std::min(keep, kOwnBlocks));
            chunks_.resize(keep > kOwnBlocks ? (keep - kOwnBlocks + kPerChunk - 1) / kPerChunk : 0);
        }
        void clear() { truncate(0); }
        // What it holds: its own blocks and its whole chunks (with huge pages a chunk's first touch makes
        // all of it resident).
        std::size_t bytes() const {
            return own_.size() * kPerBlock * sizeof(T) + chunks_.size() * kChunkBytes +
                   blocks_.capacity() * sizeof(blocks_[0]);
        }

      private:
        static constexpr std::size_t kChunkBytes = std::size_t(2) << 20;
        static constexpr std::size_t kPerChunk = kChunkBytes / (kPerBlock * sizeof(T)); // blocks
        static constexpr std::size_t kOwnBlocks = kPerChunk; // the first 2 MiB: blocks of their own
        struct Free {
            void operator()(void* p) const { std::free(p); }
        };
        static_assert(std::is_trivially_copyable_v<T>, "a chunk's memory is used without constructing it");
        // Default-initialised (not zeroed): a block's pages are first touched when they are written.
        // Room for one more element, doubling (a reserve of size + 1 would copy them all every time).
        template <class V> static void roomForOne(V& v) {
            if (v.size() == v.capacity()) v.reserve(std::max<std::size_t>(8, 2 * v.capacity()));
        }
        // What may throw comes first, so that a failed allocation leaves the three vectors in step.
        void addBlock() {
            const std::size_t b = blocks_.size();
            roomForOne(blocks_);
            if (b < kOwnBlocks) {
                roomForOne(own_);
                std::unique_ptr<T[]> block(new T[kPerBlock]);
                blocks_.push_back(block.get());
                own_.push_back(std::move(block));
                return;
            }
            const std::size_t inChunk = (b - kOwnBlocks) % kPerChunk;
            if (inChunk == 0) {
                roomForOne(chunks_);
                chunks_.emplace_back(newChunk(kChunkBytes));
            }
            blocks_.push_back(static_cast<T*>(chunks_.back().get()) + inChunk * kPerBlock);
        }

        std::vector<T*> blocks_;                          // every block, in order
        std::vector<std::unique_ptr<T[]>> own_;           // blocks_[0, kOwnBlocks)
        std::vector<std::unique_ptr<void, Free>> chunks_; // the rest, kPerChunk blocks each
        std::size_t size_ = 0;
    };
    // `bytes` aligned to `bytes` (a power of two), advised for huge pages where the system has them.
    static void* newChunk(std::size_t bytes);

    // Where tick t's data is (ticks_[t - 1]). A trivial type so that a new block is not written to.
    struct TickEntry {
        std::uint64_t changeEnd; // its changes are changes_[previous tick's changeEnd, changeEnd)
        std::uint64_t ticked;    // low 40 bits: first unit in units_; high 24: its form (see trace.cpp)
    };

    void checkpoint(const std::vector<double>& memoryAfter); // every kCheckpointEvery ticks (see above)
    std::uint64_t changeBegin(std::size_t tick) const { return tick <= 1 ? 0 : ticks_[tick - 2].changeEnd; }
    bool listHas(std::uint64_t from, std::size_t length, std::uint16_t low) const;
    std::size_t tickedUnits(std::uint64_t count) const;
    std::size_t unitPopcount(std::uint64_t from, std::size_t count) const;
    template <class F> void forEachChange(std::uint64_t from, std::uint64_t to, F&& f) const;
    template <class F> void forEachTicked(std::size_t tick, F&& f) const;

    std::size_t nodeCount_ = 0;
    std::size_t bitsetUnits_ = 0; // 16-bit units of a bitset over all nodes
    bool wideIndices_ = false;    // over 65,536 nodes listed indices are grouped by their high bits
    std::size_t maskUnits_ = 0;   // 16-bit units of a sparse bitset's mask (one bit per bitset unit)
    Blocks<std::uint8_t> changes_;
    Blocks<std::uint16_t> units_; // ticked sets: sorted index lists or bitsets
    Blocks<TickEntry> ticks_;
    std::vector<std::vector<double>> checkpoints_; // memory after tick checkpointTick_[i]
    std::vector<std::size_t> checkpointTick_;      // ascending, [0] = 0 (the initial memory)
    // Scratch reused by record(): the encoded changes, this tick's ticked set (room for a bitset), and the
    // previous tick's as stored.
    std::vector<std::uint8_t> encoded_;
    std::vector<std::uint16_t> set_, lastSet_;
    bool haveLastSet_ = false;

    // A record with a walk: the last tick whose set was read off its memory, for wasTicked asked node by
    // node (the canvas asks it for each of its nodes). Guarded, as a const read may come from any thread.
    struct Implied {
        std::mutex lock;
        std::size_t tick = 0; // 0: none
        std::vector<char> flags;
        Implied() = default;
        Implied(const Implied&) {} // a copy starts with nothing read
        Implied& operator=(const Implied&) {
            forget();
            return *this;
        }
        void forget() {
            std::lock_guard<std::mutex> held(lock);
            tick = 0;
            flags.clear();
        }
    };
    std::shared_ptr<const TickWalk> walk_;
    mutable Implied implied_;
};

} // namespace tp
