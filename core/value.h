// A YAML value as the document model keeps it: null, scalar (text), list or ordered map, each with the
// place it was written. Scalars stay text: the loader decides what a field means; order is kept.
#pragma once

#include "source_loc.h"

#include <cstdint>
#include <memory>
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
using TextMap = std::vector<TextSpan>; // offsets nondecreasing; an empty map is never stored

class Value;
// Adds `s` to `m`, merged into the last span when it only continues it.
void appendSpan(TextMap& m, TextSpan s);
// Adds where the `length` characters of `src`'s text from offset `from` were written, as the characters
// from offset `at` of the text `m` describes.
void appendSpans(TextMap& m, std::uint32_t at, const Value& src, std::uint32_t from, std::uint32_t length);

class Value {
  public:
    enum class Kind { Null, Scalar, List, Map };
    struct Entry;

    Value() = default;
    static Value null(SourceLoc loc = {}) {
        Value v;
        v.loc = loc;
        return v;
    }
    static Value scalar(std::string text, SourceLoc loc = {}) {
        Value v;
        v.kind_ = Kind::Scalar;
        v.text_ = std::move(text);
        v.loc = loc;
        return v;
    }
    static Value list(SourceLoc loc = {}) {
        Value v;
        v.kind_ = Kind::List;
        v.loc = loc;
        return v;
    }
    static Value map(SourceLoc loc = {}) {
        Value v;
        v.kind_ = Kind::Map;
        v.loc = loc;
        return v;
    }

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
        textMap_.reset();
    }
    // Replaces the text and says where its characters were written (null: the plain rule, see locate).
    void setText(std::string t, std::shared_ptr<const TextMap> map) {
        text_ = std::move(t);
        textMap_ = std::move(map);
    }
    const TextMap* textMap() const { return textMap_.get(); }
    const std::shared_ptr<const TextMap>& sharedTextMap() const { return textMap_; }
    // Where the character at `offset` of the text was written (offset == size: just after the last one).
    // Without a map: `offset` columns after the scalar's first character (after the quote if quoted).
    SourceLoc locate(int offset) const;

    // List items.
    const std::vector<Value>& items() const { return items_; }
    std::vector<Value>& items() { return items_; }
    void push(Value v) { items_.push_back(std::move(v)); }

    // Map entries in document order.
    const std::vector<Entry>& entries() const { return entries_; }
    std::vector<Entry>& entries() { return entries_; }
    const Value* find(std::string_view key) const;
    Value* find(std::string_view key);
    const Entry* findEntry(std::string_view key) const;
    // Replaces the value of `key`, or appends it.
    void set(std::string key, Value v, SourceLoc keyLoc = {});
    bool remove(std::string_view key);

    // Structural equality; locations (and position maps) are ignored.
    bool operator==(const Value& other) const;

    SourceLoc loc;
    bool quoted = false; // written quoted ('…' or "…"): a quoted ~ is text, not null

  private:
    Kind kind_ = Kind::Null;
    std::string text_;
    std::vector<Value> items_;
    std::vector<Entry> entries_;
    std::shared_ptr<const TextMap> textMap_;
};

struct Value::Entry {
    std::string key;
    SourceLoc keyLoc;
    Value value;
    bool operator==(const Entry& o) const { return key == o.key && value == o.value; }
};

} // namespace tp
