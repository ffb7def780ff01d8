#include "value.h"

#include <algorithm>

namespace tp {

const Value::Entry* Value::findEntry(std::string_view key) const {
    for (const auto& e : entries_)
        if (e.key == key) return &e;
    return nullptr;
}

const Value* Value::find(std::string_view key) const {
    const Entry* e = findEntry(key);
    return e ? &e->value : nullptr;
}

Value* Value::find(std::string_view key) {
    for (auto& e : entries_)
        if (e.key == key) return &e.value;
    return nullptr;
}

void Value::set(std::string key, Value v, SourceLoc keyLoc) {
    kind_ = Kind::Map;
    if (Value* existing = find(key)) {
        *existing = std::move(v);
        return;
    }
    entries_.push_back({std::move(key), keyLoc, std::move(v)});
}

bool Value::remove(std::string_view key) {
    auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
    if (it == entries_.end()) return false;
    entries_.erase(it);
    return true;
}

bool Value::operator==(const Value& o) const {
    if (kind_ != o.kind_) return false;
    switch (kind_) {
    case Kind::Null:
        return true;
    case Kind::Scalar:
        return text_ == o.text_;
    case Kind::List:
        return items_ == o.items_;
    case Kind::Map:
        return entries_ == o.entries_;
    }
    return false;
}

} // namespace tp
