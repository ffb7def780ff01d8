#include "value.h"

#include <algorithm>
#include <iterator>

namespace tp {

// A million-node file holds about five million of them while it is read (see the class comment).
static_assert(sizeof(Value) <= 64);

const Value::Entry* Value::findEntry(std::string_view key) const {
    for (const auto& e : entries())
        if (e.key == key) return &e;
    return nullptr;
}

const Value* Value::find(std::string_view key) const {
    const Entry* e = findEntry(key);
    return e ? &e->value : nullptr;
}

Value* Value::find(std::string_view key) {
    if (!findEntry(key)) return nullptr; // a miss changes nothing: the items stay shared
    for (auto& e : entries())
        if (e.key == key) return &e.value;
    return nullptr;
}

void Value::set(std::string key, Value v, SourceLoc keyLoc) {
    kind_ = Kind::Map;
    if (Value* existing = find(key)) {
        *existing = std::move(v);
        return;
    }
    entries().push_back({std::move(key), keyLoc, std::move(v)});
}

bool Value::remove(std::string_view key) {
    if (!findEntry(key)) return false;
    auto& es = entries();
    es.erase(std::find_if(es.begin(), es.end(), [&](const Entry& e) { return e.key == key; }));
    return true;
}

TextMap::TextMap(std::span<const TextSpan> spans) {
    if (spans.empty()) return;
    auto data = std::make_shared_for_overwrite<TextSpan[]>(spans.size() + 1);
    data[0] = {static_cast<std::uint32_t>(spans.size()), 0, 0, false};
    std::copy(spans.begin(), spans.end(), data.get() + 1);
    data_ = std::move(data);
}

void TextMapBuilder::popBack() {
    if (more_.empty())
        --size_;
    else
        more_.pop_back();
}

void TextMapBuilder::add(TextSpan s) {
    if (hasAny()) {
        TextSpan& last = back();
        if (last.offset == s.offset) { // the last one covers nothing
            popBack();
            add(s);
            return;
        }
        if (last.line == s.line && last.fixed == s.fixed &&
            s.column == last.column + (s.fixed ? 0 : static_cast<int>(s.offset - last.offset)))
            return;
    }
    if (more_.empty() && size_ < small_.size()) {
        small_[size_++] = s;
        return;
    }
    if (more_.empty()) {
        more_.assign(small_.begin(), small_.begin() + static_cast<std::ptrdiff_t>(size_));
        size_ = 0;
    }
    more_.push_back(s);
}

void TextMapBuilder::addFrom(std::uint32_t at, const Value& src, std::uint32_t from, std::uint32_t length) {
    if (length == 0) return;
    const std::span<const TextSpan> sm = src.textMap().spans();
    if (sm.empty()) {
        SourceLoc l = src.locate(static_cast<int>(from));
        add({at, l.line, l.column, false});
        return;
    }
    const std::uint32_t to = from + length;
    for (std::size_t k = 0; k < sm.size(); ++k) {
        const TextSpan& s = sm[k];
        const std::uint32_t a = k == 0 ? 0 : s.offset;
        const std::uint32_t b = k + 1 < sm.size() ? sm[k + 1].offset : to;
        const std::uint32_t lo = std::max(a, from), hi = std::min(b, to);
        if (lo >= hi) {
            if (a >= to) break;
            continue;
        }
        const int column = s.fixed || lo < s.offset ? s.column : s.column + static_cast<int>(lo - s.offset);
        add({at + (lo - from), s.line, column, s.fixed});
    }
}

SourceLoc Value::locate(int offset) const {
    if (offset < 0) offset = 0;
    const std::span<const TextSpan> m = textMap().spans();
    if (m.empty()) return loc.shifted(offset + (quoted ? 1 : 0));
    // The last span that starts at or before `offset` (of spans at the same offset, the last one).
    auto it = std::upper_bound(m.begin(), m.end(), static_cast<std::uint32_t>(offset),
                               [](std::uint32_t o, const TextSpan& s) { return o < s.offset; });
    const TextSpan& s = it == m.begin() ? m.front() : *std::prev(it);
    SourceLoc l = loc;
    l.line = s.line;
    l.column = s.fixed || offset < static_cast<int>(s.offset)
                   ? s.column
                   : s.column + (offset - static_cast<int>(s.offset));
    return l;
}

bool Value::operator==(const Value& o) const {
    if (kind_ != o.kind_) return false;
    switch (kind_) {
    case Kind::Null:
        return true;
    case Kind::Scalar:
        return text_ == o.text_;
    case Kind::List:
        return (blockPtr_ && blockPtr_ == o.blockPtr_) || items() == o.items();
    case Kind::Map:
        return (blockPtr_ && blockPtr_ == o.blockPtr_) || entries() == o.entries();
    }
    return false;
}

} // namespace tp
