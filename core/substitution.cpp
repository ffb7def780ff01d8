#include "substitution.h"

#include <algorithm>
#include <cctype>

namespace tp {

namespace {
bool isIdentChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
} // namespace

Substitution::Substitution(std::string instanceName) : instance_(std::move(instanceName)) {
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
    if (s.find_first_of("~$") == std::string::npos) return s;
    std::string out;
    out.reserve(s.size() + 16);
    for (std::size_t i = 0; i < s.size(); ++i) {
        char c = s[i];
        if (c == '~' && i + 1 < s.size() && isIdentChar(s[i + 1])) {
            out += '_';
            out += instance_;
            out += '_';
            continue;
        }
        if (c == '$') {
            bool matched = false;
            for (const auto& [name, val] : args_) {
                if (s.compare(i + 1, name.size(), name) != 0) continue;
                if (val.isList()) {
                    diags.error(loc, "list argument `$" + name + "` is used inside a text (`" + s +
                                         "`); a list can only stand alone, as in `children: $" + name + "`");
                } else {
                    out += val.text();
                }
                i += name.size();
                matched = true;
                break;
            }
            if (matched) continue;
        }
        out += c;
    }
    return out;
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
        Value out = v;
        out.setText(text(v.text(), v.loc, diags));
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
