// A YAML value as the document model keeps it: null, scalar (text), list or ordered map, each with the
// place it was written. Scalars stay text: the loader decides what a field means; order is kept.
#pragma once

#include "source_loc.h"

#include <string>
#include <utility>
#include <vector>

namespace tp {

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
    void setText(std::string t) { text_ = std::move(t); }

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

    // Structural equality; locations are ignored.
    bool operator==(const Value& other) const;

    SourceLoc loc;
    bool quoted = false; // written quoted ('…' or "…"): a quoted ~ is text, not null

  private:
    Kind kind_ = Kind::Null;
    std::string text_;
    std::vector<Value> items_;
    std::vector<Entry> entries_;
};

struct Value::Entry {
    std::string key;
    SourceLoc keyLoc;
    Value value;
    bool operator==(const Entry& o) const { return key == o.key && value == o.value; }
};

} // namespace tp
