// A YAML value as the document model keeps it: null, scalar (text), list or ordered map, each with the
// place it was written. Scalars stay text: the loader decides what a field means; order is kept.
#pragma once

#include "source_loc.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace tp {

// Where the characters of a scalar's text were written, when they do not simply follow one another from
// the scalar's first character: escapes (`\t`, `''`), block (`|`, `>`) and multi-line scalars, and the text
// a template substitution made. A span covers the text from `offset` up to the next span's offset.
struct TextSpan {
    std::uint32_t offset = 0;
    std::int32_t line = 0;   // 1-based, in the file of the scalar's `loc`
    std::int32_t column = 0; // of the character at `offset`; the next ones follow it on the line
    bool fixed = false;      // every character of the span is at (line, column) (a `$arg` it replaced)
};

// The spans of one scalar (offsets nondecreasing), immutable and shared by its copies: one allocation.
class TextMap {
  public:
    TextMap() = default;
    explicit TextMap(std::span<const TextSpan> spans);
    std::span<const TextSpan> spans() const {
        if (!data_) return {};
        return {data_.get() + 1, data_[0].offset};
    }
    bool empty() const { return !data_; }

  private:
    std::shared_ptr<const TextSpan[]> data_; // [0].offset: how many spans follow it
};

class Value;

// Collects the spans of a map in order, merging a span into the last one when it only continues it.
class TextMapBuilder {
  public:
    void add(TextSpan s);
    // Where the `length` characters of `src`'s text from offset `from` were written, as the characters
    // from offset `at` of the text being described.
    void addFrom(std::uint32_t at, const Value& src, std::uint32_t from, std::uint32_t length);
    std::span<const TextSpan> spans() const {
        return more_.empty() ? std::span<const TextSpan>(small_.data(), size_)
                             : std::span<const TextSpan>(more_);
    }

  private:
    TextSpan& back() { return more_.empty() ? small_[size_ - 1] : more_.back(); }
    bool hasAny() const { return size_ > 0 || !more_.empty(); }
    void popBack();
    std::array<TextSpan, 6> small_; // most maps have a few spans: no allocation until then
    std::size_t size_ = 0;          // used in small_ (while more_ is empty)
    std::vector<TextSpan> more_;    // all spans, once there are more than small_ holds
};

// Lists and maps share their items between copies until one of them is changed (copy on write), so a
// copy costs a pointer: the expanded tree's nodes keep the document's fields this way, and a million-node
// file is not held twice. A Value that handed out a non-const reference into its items (items(),
// entries(), find(), as std::vector would) copies them when it is copied itself, so that such a reference
// never writes into another Value; forgetReferences() ends that.
// A Value is 64 bytes: its items (list, map) or its text's position map (scalar) are one counted block
// behind one pointer, as a file of a million nodes holds about five million Values while it is read.
class Value {
  public:
    enum class Kind : std::uint8_t { Null, Scalar, List, Map };
    struct Entry;

    Value() = default;
    Value(const Value& o);
    Value(Value&& o) noexcept;
    Value& operator=(const Value& o);
    Value& operator=(Value&& o) noexcept;
    ~Value() { release(); }
    // These and push are defined below Entry: making, moving or destroying a Value instantiates the
    // members of std::vector<Entry>, which need Entry complete (clang instantiates them at once).
    static Value null(SourceLoc loc = {});
    static Value scalar(std::string text, SourceLoc loc = {});
    static Value list(SourceLoc loc = {});
    static Value map(SourceLoc loc = {});

    Kind kind() const { return kind_; }
    bool isNull() const { return kind_ == Kind::Null; }
    bool isScalar() const { return kind_ == Kind::Scalar; }
    bool isList() const { return kind_ == Kind::List; }
    bool isMap() const { return kind_ == Kind::Map; }

    // Scalar text ("" for other kinds).
    const std::string& text() const { return text_; }
    // Replaces the text; the old text's position map no longer applies and is dropped.
    void setText(std::string t) {
        text_ = std::move(t);
        if (block_ == Block::Spans) release();
    }
    // Replaces the text and says where its characters were written (empty: the plain rule, see locate).
    void setText(std::string t, TextMap map);
    // Replaces the text and takes the position map of `like`, a scalar: its block is shared, not copied
    // (a substitution's cache of maps hands out the same block to every scalar with the same spans).
    void setText(std::string t, const Value& like);
    const TextMap& textMap() const;
    // Where the character at `offset` of the text was written (offset == size: just after the last one).
    // Without a map: `offset` columns after the scalar's first character (after the quote if quoted).
    SourceLoc locate(int offset) const;

    // List items.
    const std::vector<Value>& items() const;
    std::vector<Value>& items();
    void push(Value v);

    // Map entries in document order.
    const std::vector<Entry>& entries() const;
    std::vector<Entry>& entries();
    const Value* find(std::string_view key) const;
    Value* find(std::string_view key);
    const Entry* findEntry(std::string_view key) const;
    // Replaces the value of `key`, or appends it.
    void set(std::string key, Value v, SourceLoc keyLoc = {});
    bool remove(std::string_view key);

    // The caller holds no reference into the items any more (a reader that finished a list or map):
    // copies of this Value may share them again.
    void forgetReferences() { lent_ = false; }

    // Structural equality; locations (and position maps) are ignored.
    bool operator==(const Value& other) const;
    // Both share one block of items (one is a copy of the other and neither changed since, as items are
    // copied before they change): equal items, locations and all, in constant time.
    bool sharesItemsWith(const Value& o) const { return block_ == Block::Items && blockPtr_ == o.blockPtr_; }

    SourceLoc loc;
    bool quoted = false; // written quoted ('…' or "…"): a quoted ~ is text, not null

  private:
    struct Items;
    struct Spans;
    enum class Block : std::uint8_t { None, Items, Spans }; // what block_ points to
    // The items, this Value's alone (copied first if another Value shares them), for changing them.
    Items& own();
    const Items* itemsBlock() const;
    // Another reference to the block, or a copy of it when `copy`.
    void* share(bool copy) const;
    void release() noexcept;

    Kind kind_ = Kind::Null;
    Block block_ = Block::None;
    bool lent_ = false; // a non-const reference into the items was handed out: copies copy the items
    std::string text_;
    void* blockPtr_ = nullptr; // Items or Spans, each with its count of the Values that share it
};

struct Value::Entry {
    std::string key;
    SourceLoc keyLoc;
    Value value;
    bool operator==(const Entry& o) const { return key == o.key && value == o.value; }
};

struct Value::Items {
    std::atomic<std::uint32_t> refs{1};
    std::vector<Value> items;
    std::vector<Entry> entries;
    Items() = default;
    Items(const Items& o) : items(o.items), entries(o.entries) {}
};

struct Value::Spans {
    std::atomic<std::uint32_t> refs{1};
    TextMap map;
};

inline const Value::Items* Value::itemsBlock() const {
    return block_ == Block::Items ? static_cast<const Items*>(blockPtr_) : nullptr;
}

inline void* Value::share(bool copy) const {
    if (!blockPtr_) return nullptr;
    if (block_ == Block::Items) {
        auto* b = static_cast<Items*>(blockPtr_);
        if (copy) return new Items(*b);
        b->refs.fetch_add(1, std::memory_order_relaxed);
        return b;
    }
    static_cast<Spans*>(blockPtr_)->refs.fetch_add(1, std::memory_order_relaxed);
    return blockPtr_;
}

inline void Value::release() noexcept {
    if (!blockPtr_) return;
    if (block_ == Block::Items) {
        auto* b = static_cast<Items*>(blockPtr_);
        if (b->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) delete b;
    } else {
        auto* b = static_cast<Spans*>(blockPtr_);
        if (b->refs.fetch_sub(1, std::memory_order_acq_rel) == 1) delete b;
    }
    blockPtr_ = nullptr;
    block_ = Block::None;
}

inline Value::Value(const Value& o)
    : loc(o.loc), quoted(o.quoted), kind_(o.kind_), block_(o.block_), text_(o.text_),
      blockPtr_(o.share(o.lent_ && o.block_ == Block::Items)) {}

inline Value::Value(Value&& o) noexcept
    : loc(o.loc), quoted(o.quoted), kind_(o.kind_), block_(o.block_), lent_(o.lent_),
      text_(std::move(o.text_)), blockPtr_(o.blockPtr_) {
    o.blockPtr_ = nullptr;
    o.block_ = Block::None;
    o.lent_ = false;
}

inline Value& Value::operator=(const Value& o) {
    if (this != &o) *this = Value(o);
    return *this;
}

inline Value& Value::operator=(Value&& o) noexcept {
    if (this == &o) return *this;
    release();
    loc = o.loc;
    quoted = o.quoted;
    kind_ = o.kind_;
    block_ = o.block_;
    lent_ = o.lent_;
    text_ = std::move(o.text_);
    blockPtr_ = o.blockPtr_;
    o.blockPtr_ = nullptr;
    o.block_ = Block::None;
    o.lent_ = false;
    return *this;
}

inline Value::Items& Value::own() {
    if (block_ != Block::Items) {
        release(); // a scalar's position map does not outlive its becoming a list or map
        blockPtr_ = new Items();
        block_ = Block::Items;
    } else if (static_cast<Items*>(blockPtr_)->refs.load(std::memory_order_acquire) > 1) {
        void* copy = share(true);
        release();
        blockPtr_ = copy;
        block_ = Block::Items;
    }
    lent_ = true;
    return *static_cast<Items*>(blockPtr_);
}

inline void Value::setText(std::string t, TextMap map) {
    text_ = std::move(t);
    if (block_ == Block::Spans) release();
    if (map.empty() || kind_ == Kind::List || kind_ == Kind::Map) return; // a list or map keeps its items
    release();
    auto* b = new Spans();
    b->map = std::move(map);
    blockPtr_ = b;
    block_ = Block::Spans;
}

inline void Value::setText(std::string t, const Value& like) {
    text_ = std::move(t);
    if (&like == this || kind_ == Kind::List || kind_ == Kind::Map) return;
    release();
    if (like.block_ != Block::Spans) return;
    blockPtr_ = like.share(false);
    block_ = Block::Spans;
}

inline const TextMap& Value::textMap() const {
    static const TextMap none;
    return block_ == Block::Spans ? static_cast<const Spans*>(blockPtr_)->map : none;
}

inline std::vector<Value>& Value::items() {
    return own().items;
}
inline std::vector<Value::Entry>& Value::entries() {
    return own().entries;
}
inline const std::vector<Value>& Value::items() const {
    static const std::vector<Value> none;
    const Items* b = itemsBlock();
    return b ? b->items : none;
}
inline const std::vector<Value::Entry>& Value::entries() const {
    static const std::vector<Entry> none;
    const Items* b = itemsBlock();
    return b ? b->entries : none;
}

inline Value Value::null(SourceLoc loc) {
    Value v;
    v.loc = loc;
    return v;
}
inline Value Value::scalar(std::string text, SourceLoc loc) {
    Value v;
    v.kind_ = Kind::Scalar;
    v.text_ = std::move(text);
    v.loc = loc;
    return v;
}
inline Value Value::list(SourceLoc loc) {
    Value v;
    v.kind_ = Kind::List;
    v.loc = loc;
    return v;
}
inline Value Value::map(SourceLoc loc) {
    Value v;
    v.kind_ = Kind::Map;
    v.loc = loc;
    return v;
}
inline void Value::push(Value v) {
    items().push_back(std::move(v));
}

} // namespace tp
