#include "substitution.h"

#include <algorithm>
#include <cctype>
#include <memory>
#include <string_view>

namespace tp {

namespace {
bool isIdentChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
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
    args_.emplace_back(name, std::move(value));
    std::stable_sort(args_.begin(), args_.end(),
                     [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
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
                         const Value* src, TextMap* map) const {
    if (s.find_first_of("~$") == std::string::npos) return false;
    bool changed = false;
    out.clear();
    out.reserve(s.size() + 16);
    std::size_t copyFrom = 0; // start of the run of `s` copied since the last substitution
    // Before output offset `out.size()`: the copied run, then `replaced` (from `s[at]`), its own place.
    auto replace = [&](std::size_t at, std::string_view replaced) {
        if (map) {
            const auto outAt = static_cast<std::uint32_t>(out.size() - (at - copyFrom));
            appendSpans(*map, outAt, *src, static_cast<std::uint32_t>(copyFrom),
                        static_cast<std::uint32_t>(at - copyFrom));
            SourceLoc l = src->locate(static_cast<int>(at));
            appendSpan(*map, {static_cast<std::uint32_t>(out.size()), l.line, l.column, true});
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
        appendSpans(*map, static_cast<std::uint32_t>(out.size() - (s.size() - copyFrom)), *src,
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
        TextMap map;
        map.reserve(4);
        if (!apply(v.text(), v.loc, diags, t, &v, &map)) return v;
        Value out = v;
        out.setText(std::move(t), std::make_shared<const TextMap>(std::move(map)));
        return out;
    }
    case Value::Kind::List: {
        Value out = Value::list(v.loc);
        for (const auto& item : v.items()) {
            if (const Value* list = wholeList(item)) {
                for (const auto& li : list->items()) out.push(li); // splice: [a, $children, b]
                continue;
            }
            out.push(value(item, diags));
        }
        return out;
    }
    case Value::Kind::Map: {
        Value out = Value::map(v.loc);
        for (const auto& e : v.entries())
            out.entries().push_back({text(e.key, e.keyLoc, diags), e.keyLoc, value(e.value, diags)});
        return out;
    }
    }
    return v;
}

} // namespace tp
