#include "substitution.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <unordered_map>

namespace tp {

namespace {
bool isIdentChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// The maps substitutions make repeat: the same template scalar gives the same map for arguments of the
// same length, in every instance (10,000 latches: a handful of maps). Equal maps are shared, and so is the
// Value's block that holds one, which saves two allocations and their memory for almost every substituted
// scalar. A map is immutable, so sharing is invisible; the cache only ever holds a bounded number of them.
class TextMapCache {
  public:
    // A scalar holding the map of `spans`: its block is what the scalars with these spans share.
    const Value& get(std::span<const TextSpan> spans) {
        const std::size_t h = hashOf(spans);
        auto [lo, hi] = maps_.equal_range(h);
        for (auto it = lo; it != hi; ++it)
            if (std::ranges::equal(it->second.textMap().spans(), spans, sameSpan)) return it->second;
        if (maps_.size() >= kLimit) maps_.clear();
        Value holder = Value::scalar({});
        holder.setText({}, TextMap(spans));
        return maps_.emplace(h, std::move(holder))->second;
    }

  private:
    static constexpr std::size_t kLimit = 4096;
    static bool sameSpan(const TextSpan& a, const TextSpan& b) {
        return a.offset == b.offset && a.line == b.line && a.column == b.column && a.fixed == b.fixed;
    }
    static std::size_t hashOf(std::span<const TextSpan> spans) {
        std::size_t h = 14695981039346656037ull;
        auto mix = [&h](std::uint64_t x) { h = (h ^ x) * 1099511628211ull; };
        for (const TextSpan& s : spans) {
            mix(s.offset);
            mix(static_cast<std::uint32_t>(s.line));
            mix((static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.column)) << 1) | (s.fixed ? 1 : 0));
        }
        return h;
    }
    std::unordered_multimap<std::size_t, Value> maps_;
};

const Value& sharedTextMap(std::span<const TextSpan> spans) {
    thread_local TextMapCache cache;
    return cache.get(spans);
}
} // namespace

Substitution::Substitution(std::string instanceName)
    : instance_(std::move(instanceName)), prefix_("_" + instance_ + "_") {
    set("name", Value::scalar(instance_));
}

void Substitution::set(const std::string& name, Value value) {
    for (auto& a : args_)
        if (a.first == name) {
            a.second = std::move(value);
            return;
        }
    // Longest names first (so that `$child` is never read as `$c` and "hild"), equal lengths in the order
    // set.
    const auto at =
        std::find_if(args_.begin(), args_.end(), [&](const auto& a) { return a.first.size() < name.size(); });
    args_.emplace(at, name, std::move(value));
}

const Value* Substitution::get(const std::string& name) const {
    for (const auto& a : args_)
        if (a.first == name) return &a.second;
    return nullptr;
}

std::string Substitution::text(const std::string& s, const SourceLoc& loc, Diagnostics& diags) const {
    std::string out;
    return apply(s, loc, diags, out, nullptr, nullptr) ? out : s;
}

bool Substitution::apply(const std::string& s, const SourceLoc& loc, Diagnostics& diags, std::string& out,
                         const Value* src, TextMapBuilder* map) const {
    if (s.find_first_of("~$") == std::string::npos) return false;
    bool changed = false;
    out.clear();
    // A short result stays in the string's own buffer (most names and conditions are short): reserving
    // room for it would put every one of a million of them on the heap.
    if (s.size() > 15) out.reserve(s.size() + 16);
    std::size_t copyFrom = 0; // start of the run of `s` copied since the last substitution
    // Before output offset `out.size()`: the copied run, then `replaced` (from `s[at]`), its own place.
    auto replace = [&](std::size_t at, std::string_view replaced) {
        if (map) {
            const auto outAt = static_cast<std::uint32_t>(out.size() - (at - copyFrom));
            map->addFrom(outAt, *src, static_cast<std::uint32_t>(copyFrom),
                         static_cast<std::uint32_t>(at - copyFrom));
            SourceLoc l = src->locate(static_cast<int>(at));
            map->add({static_cast<std::uint32_t>(out.size()), l.line, l.column, true});
        }
        out += replaced;
        changed = true;
    };
    for (std::size_t i = 0; i < s.size(); ++i) {
        char c = s[i];
        if (c == '~' && i + 1 < s.size() && isIdentChar(s[i + 1])) {
            replace(i, prefix_);
            copyFrom = i + 1;
            continue;
        }
        if (c == '$') {
            bool matched = false;
            for (const auto& [name, val] : args_) {
                if (s.compare(i + 1, name.size(), name) != 0) continue;
                if (val.isList()) {
                    diags.error(loc, "list argument `$" + name + "` is used inside a text (`" + s +
                                         "`); a list can only stand alone, as in `children: $" + name + "`");
                    replace(i, {});
                } else {
                    replace(i, val.text());
                }
                i += name.size();
                copyFrom = i + 1;
                matched = true;
                break;
            }
            if (matched) continue;
        }
        out += c;
    }
    if (map && changed)
        map->addFrom(static_cast<std::uint32_t>(out.size() - (s.size() - copyFrom)), *src,
                     static_cast<std::uint32_t>(copyFrom), static_cast<std::uint32_t>(s.size() - copyFrom));
    return changed;
}

const Value* Substitution::wholeList(const Value& v) const {
    if (!v.isScalar() || v.text().size() < 2 || v.text()[0] != '$') return nullptr;
    const Value* a = get(v.text().substr(1));
    return a && a->isList() ? a : nullptr;
}

Value Substitution::value(const Value& v, Diagnostics& diags) const {
    switch (v.kind()) {
    case Value::Kind::Null:
        return v;
    case Value::Kind::Scalar: {
        if (const Value* list = wholeList(v)) {
            Value copy = *list;
            copy.loc = v.loc;
            return copy;
        }
        std::string t;
        if (!v.loc.known()) {
            if (!apply(v.text(), v.loc, diags, t, nullptr, nullptr)) return v;
            Value out = v;
            out.setText(std::move(t));
            return out;
        }
        TextMapBuilder map;
        if (!apply(v.text(), v.loc, diags, t, &v, &map)) return v;
        Value out = v;
        out.setText(std::move(t), sharedTextMap(map.spans()));
        return out;
    }
    case Value::Kind::List: {
        Value out = Value::list(v.loc);
        if (!v.items().empty()) out.items().reserve(v.items().size()); // a spliced list may still grow
        for (const auto& item : v.items()) {
            if (const Value* list = wholeList(item)) {
                for (const auto& li : list->items()) out.push(li); // splice: [a, $children, b]
                continue;
            }
            out.push(value(item, diags));
        }
        out.forgetReferences(); // copies share the items again (the expander's tree and its cache)
        return out;
    }
    case Value::Kind::Map: {
        Value out = Value::map(v.loc);
        if (!v.entries().empty()) out.entries().reserve(v.entries().size()); // one allocation, not a doubling
        for (const auto& e : v.entries())
            out.entries().push_back({text(e.key, e.keyLoc, diags), e.keyLoc, value(e.value, diags)});
        out.forgetReferences();
        return out;
    }
    }
    return v;
}

} // namespace tp
