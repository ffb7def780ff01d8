#include "text_patch.h"

#include "document_io.h"
#include "line_diff.h"
#include "text_lines.h"
#include "yaml_emitter.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <vector>

namespace tp {

namespace {

struct Replacement {
    std::size_t begin = 0, end = 0; // the bytes [begin, end) of the text
    std::string with;
};

// Where a value is written: what rewriting it has to respect.
struct Place {
    enum class In { Top, Block, Item, Flow };
    In in = In::Top;
    std::size_t at = 0;    // Block: the key's first byte; Item: the dash
    int col = 0;           // Block: the key's column; Item: the dash's
    std::size_t after = 0; // Block: past the `:`; Item: past the `-`
};

// Whether `written` reads back as `text` wherever a scalar may stand: a block value, a key, a flow item.
bool readsAs(const std::string& written, const std::string& text) {
    try {
        const YAML::Node flow = YAML::Load("[" + written + "]");
        const YAML::Node block = YAML::Load("a: " + written);
        const YAML::Node key = YAML::Load(written + ": 1");
        return flow.IsSequence() && flow.size() == 1 && flow[0].IsScalar() && flow[0].Scalar() == text &&
               block.IsMap() && block["a"].IsScalar() && block["a"].Scalar() == text && key.IsMap() &&
               key.size() == 1 && key.begin()->first.IsScalar() && key.begin()->first.Scalar() == text;
    } catch (const YAML::Exception&) {
        return false;
    }
}

// The new text in the old one's quoting where it still reads as itself.
std::optional<std::string> written(const std::string& now, Quote q) {
    if (now.find_first_of("\r\n") != std::string::npos) return std::nullopt;
    std::string w;
    if (q == Quote::Single) {
        w = "'";
        for (char c : now) w += c == '\'' ? std::string("''") : std::string(1, c);
        w += "'";
    } else if (q == Quote::Double) {
        w = "\"";
        for (char c : now) {
            if (c == '"' || c == '\\') w += '\\';
            w += c;
        }
        w += "\"";
    } else {
        w = now.find_first_of(",[]{}") == std::string::npos ? emitScalar(now) : "\"" + now + "\"";
    }
    if (!readsAs(w, now)) {
        w = emitScalar(now);
        if (w == now) w = "'" + now + "'"; // plain in block context, not in flow: quote it
        if (!readsAs(w, now)) return std::nullopt;
    }
    return w;
}

// An element of a collection being patched: a map entry or a list item.
struct Element {
    const Value::Entry* entry = nullptr;
    const Value* item = nullptr;
    const Value& value() const { return entry ? entry->value : *item; }
};

class Patcher {
  public:
    explicit Patcher(const std::string& text) : t_(text) {}

    bool map(const Value& a, const Value& b, bool flow);
    std::optional<std::string> result();

  private:
    bool value(const Value& a, const Value& b, const Place& p);
    bool scalar(const SourceLoc& at, bool quoted, const std::string& was, const std::string& now);
    bool list(const Value& a, const Value& b, bool flow);
    bool element(Element x, Element y, bool flow);
    // A run of elements [from, to) of `a` replaced by `added` (what `b` has there instead).
    bool hunk(const Value& a, int from, int to, const std::vector<Element>& added, bool flow);
    bool replace(const Value& a, const Value& b, const Place& p);

    bool isFlow(const Value& v) const {
        const std::optional<std::size_t> o = t_.offset(v.loc);
        return o && *o < t_.text().size() && (t_.text()[*o] == '{' || t_.text()[*o] == '[');
    }
    // An empty collection read from nothing (`nodes:` alone is an empty map in the document).
    bool isEmptyNothing(const Value& v) const {
        return v.isNull() ||
               ((v.isMap() || v.isList()) && v.entries().empty() && v.items().empty() && !isFlow(v));
    }
    // The bytes of a value written on its own: a scalar, a flow collection, a null word.
    std::optional<std::pair<std::size_t, std::size_t>> inlineSpan(const Value& v, const Place& p) const;
    std::optional<Place> blockPlace(const Value::Entry& e) const;
    std::optional<Place> itemPlace(const Value& item) const;
    std::optional<Place> placeOf(const Element& x, bool flow) const {
        if (flow) return Place{Place::In::Flow, 0, 0, 0};
        return x.entry ? blockPlace(*x.entry) : itemPlace(*x.item);
    }
    // The first and last line of a block element (its own comment lines above not included).
    std::pair<std::size_t, std::size_t> lines(const Place& p, const Value& v) const;
    std::optional<std::size_t> flowBegin(const Element& x) const;
    std::optional<std::size_t> flowEnd(const Element& x) const;
    // New elements as text: flow items joined by ", ", or block lines at `col`, each ending with eol.
    std::string flowText(const std::vector<Element>& xs) const;
    std::string blockText(const std::vector<Element>& xs, int col, bool flowValues, bool blankBetween,
                          bool blankFirst) const;
    std::string lined(std::string s) const; // "\n" as the file's line ends
    int step() const;                       // the file's indentation width

    void add(std::size_t begin, std::size_t end, std::string with) {
        out_.push_back({begin, end, std::move(with)});
    }

    TextLines t_;
    std::vector<Replacement> out_;
    mutable int step_ = 0;
};

bool Patcher::scalar(const SourceLoc& at, bool quoted, const std::string& was, const std::string& now) {
    if (was == now) return true;
    std::optional<std::size_t> o = t_.offset(at);
    if (!o) return false;
    std::optional<std::pair<std::size_t, Quote>> s = t_.scalarSpan(*o, was);
    // A quoted scalar's place may be given after its quote.
    if (!s && quoted && *o > 0) {
        --*o;
        s = t_.scalarSpan(*o, was);
    }
    if (!s) return false;
    std::optional<std::string> w = written(now, s->second);
    if (!w) return false;
    add(*o, s->first, *w);
    return true;
}

std::optional<std::pair<std::size_t, std::size_t>> Patcher::inlineSpan(const Value& v, const Place& p) const {
    if (v.isNull()) {
        // An empty null has no place of its own; after a key or dash, a null word is looked for there.
        std::optional<std::size_t> o = p.in == Place::In::Block || p.in == Place::In::Item
                                           ? std::optional<std::size_t>(t_.skipSpaces(p.after))
                                           : t_.offset(v.loc);
        if (!o) return std::nullopt;
        if (std::optional<std::size_t> e = t_.nullWordEnd(*o)) return std::make_pair(*o, *e);
        return std::nullopt;
    }
    std::optional<std::size_t> o = t_.offset(v.loc);
    if (!o) return std::nullopt;
    if (v.isScalar()) {
        std::optional<std::pair<std::size_t, Quote>> s = t_.scalarSpan(*o, v.text());
        if (!s && v.quoted && *o > 0) {
            --*o;
            s = t_.scalarSpan(*o, v.text());
        }
        if (!s) return std::nullopt;
        return std::make_pair(*o, s->first);
    }
    if (std::optional<std::size_t> e = t_.flowEnd(*o)) return std::make_pair(*o, *e);
    return std::nullopt;
}

std::optional<Place> Patcher::blockPlace(const Value::Entry& e) const {
    const std::optional<std::size_t> k = t_.offset(e.keyLoc);
    if (!k) return std::nullopt;
    const std::optional<std::pair<std::size_t, Quote>> s = t_.scalarSpan(*k, e.key);
    if (!s) return std::nullopt;
    const std::size_t colon = t_.skipSpaces(s->first);
    if (colon >= t_.text().size() || t_.text()[colon] != ':') return std::nullopt;
    return Place{Place::In::Block, *k, static_cast<int>(t_.columnOf(*k)), colon + 1};
}

std::optional<Place> Patcher::itemPlace(const Value& item) const {
    if (item.isNull()) return std::nullopt; // `-` alone: no place of its own
    std::optional<std::size_t> o = t_.offset(item.loc);
    if (!o) return std::nullopt;
    const std::size_t lineBegin = t_.lineBegin(t_.lineOf(*o));
    std::size_t d = *o;
    if (item.isScalar() && item.quoted && d > lineBegin &&
        (t_.text()[d - 1] == '"' || t_.text()[d - 1] == '\''))
        --d;
    while (d > lineBegin && t_.text()[d - 1] == ' ') --d;
    if (d == lineBegin || t_.text()[d - 1] != '-') return std::nullopt;
    --d;
    return Place{Place::In::Item, d, static_cast<int>(t_.columnOf(d)), d + 1};
}

std::pair<std::size_t, std::size_t> Patcher::lines(const Place& p, const Value& v) const {
    const std::size_t first = t_.lineOf(p.at);
    std::size_t from = first;
    if (std::optional<std::pair<std::size_t, std::size_t>> s = inlineSpan(v, p); s && s->second > s->first)
        from = t_.lineOf(s->second - 1); // a flow value over several lines
    return {first, t_.regionEnd(from, p.col, p.in == Place::In::Block)};
}

std::optional<std::size_t> Patcher::flowBegin(const Element& x) const {
    if (x.entry) return t_.offset(x.entry->keyLoc);
    if (std::optional<std::pair<std::size_t, std::size_t>> s = inlineSpan(*x.item, {})) return s->first;
    return std::nullopt;
}

std::optional<std::size_t> Patcher::flowEnd(const Element& x) const {
    if (x.entry && x.entry->value.isNull()) {
        // `{a}` or `{a: ~}`
        const std::optional<std::size_t> k = t_.offset(x.entry->keyLoc);
        if (!k) return std::nullopt;
        const std::optional<std::pair<std::size_t, Quote>> s = t_.scalarSpan(*k, x.entry->key);
        if (!s) return std::nullopt;
        std::size_t e = t_.skipSpaces(s->first);
        if (e < t_.text().size() && t_.text()[e] == ':') {
            const std::size_t w = t_.skipSpaces(e + 1);
            if (std::optional<std::size_t> n = t_.nullWordEnd(w)) return *n;
            return e + 1;
        }
        return s->first;
    }
    if (std::optional<std::pair<std::size_t, std::size_t>> s = inlineSpan(x.value(), {})) return s->second;
    return std::nullopt;
}

std::string Patcher::lined(std::string s) const {
    if (t_.eol() == "\n") return s;
    std::string out;
    out.reserve(s.size() + s.size() / 16);
    for (char c : s) {
        if (c == '\n') out += '\r';
        out += c;
    }
    return out;
}

int Patcher::step() const {
    if (step_ > 0) return step_;
    step_ = 2;
    // The first key whose value is on the lines below it says how deep the file indents.
    for (std::size_t l = 0; l + 1 < t_.lineCount(); ++l) {
        if (!t_.isContent(l)) continue;
        const std::string& s = t_.text();
        std::size_t e = t_.lineEnd(l);
        while (e > t_.lineBegin(l) && (s[e - 1] == ' ' || s[e - 1] == '\t')) --e;
        if (e == t_.lineBegin(l) || s[e - 1] != ':') continue;
        std::size_t n = l + 1;
        while (n < t_.lineCount() && !t_.isContent(n)) ++n;
        if (n < t_.lineCount() && t_.indent(n) > t_.indent(l) && !t_.startsWithDash(n)) {
            step_ = std::clamp(t_.indent(n) - t_.indent(l), 1, 8);
            break;
        }
    }
    return step_;
}

std::string Patcher::flowText(const std::vector<Element>& xs) const {
    std::string out;
    for (const Element& x : xs) {
        if (!out.empty()) out += ", ";
        if (x.entry) {
            Value one = Value::map();
            one.entries().push_back({x.entry->key, {}, x.entry->value});
            const std::string f = emitFlow(one);
            out += f.substr(1, f.size() - 2); // without the braces
        } else {
            out += emitFlow(*x.item);
        }
    }
    return out;
}

std::string Patcher::blockText(const std::vector<Element>& xs, int col, bool flowValues, bool blankBetween,
                               bool blankFirst) const {
    EmitOptions opt;
    opt.indent = step();
    std::string out;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        const Element& x = xs[i];
        if (blankBetween && (i > 0 || blankFirst)) out += '\n';
        const Value& v = x.value();
        if (flowValues && (v.isMap() || v.isList())) {
            out.append(static_cast<std::size_t>(col), ' ');
            if (x.entry) {
                Value one = Value::map();
                one.entries().push_back({x.entry->key, {}, Value()});
                std::string k = emitBlock(one, 0);
                k.resize(k.size() - 2); // "key: ~\n" without "~\n"
                out += k + ' ' + emitFlow(v) + '\n';
            } else {
                out += "- " + emitFlow(v) + '\n';
            }
            continue;
        }
        if (!x.entry && (v.isScalar() || v.isNull())) {
            out.append(static_cast<std::size_t>(col), ' ');
            out += "- " + (v.isNull() ? std::string("~") : emitScalar(v.text())) + '\n';
            continue;
        }
        Value one;
        if (x.entry) {
            one = Value::map();
            one.entries().push_back({x.entry->key, {}, v});
        } else {
            one = Value::list();
            one.push(v);
        }
        out += emitBlock(one, col, opt);
    }
    if (blankBetween && !blankFirst) out += '\n';
    return lined(std::move(out));
}

bool Patcher::value(const Value& a, const Value& b, const Place& p) {
    if (a == b) return true;
    const std::size_t mark = out_.size();
    bool ok = false;
    if (a.isScalar() && b.isScalar())
        ok = scalar(a.loc, a.quoted, a.text(), b.text());
    else if (a.isMap() && b.isMap() && !a.entries().empty() && !b.entries().empty())
        ok = map(a, b, isFlow(a));
    else if (a.isList() && b.isList() && !a.items().empty() && !b.items().empty())
        ok = list(a, b, isFlow(a));
    if (ok) return true;
    out_.resize(mark);
    return replace(a, b, p);
}

bool Patcher::replace(const Value& a, const Value& b, const Place& p) {
    if (p.in == Place::In::Top) return false;
    const std::optional<std::pair<std::size_t, std::size_t>> span = inlineSpan(a, p);
    if (p.in == Place::In::Flow) {
        if (!span) return false;
        add(span->first, span->second, emitFlow(b));
        return true;
    }
    const bool empty = isEmptyNothing(a) && !span;
    const bool block = !empty && !span; // a block collection (or a scalar that cannot be placed)
    if (block && !(a.isMap() || a.isList())) return false;
    // b on one line where it has a one-line form here.
    std::optional<std::string> one;
    if (b.isNull())
        one = "~";
    else if (b.isScalar())
        one = emitScalar(b.text());
    else if (b.entries().empty() && b.items().empty())
        one = b.isMap() ? "{}" : "[]";
    else if (span && (a.isMap() || a.isList()))
        one = emitFlow(b); // a flow collection stays one
    else if (b.isList() && std::all_of(b.items().begin(), b.items().end(),
                                       [](const Value& i) { return i.isScalar() || i.isNull(); })) {
        std::string f = emitFlow(b);
        if (p.col + static_cast<int>(f.size()) + 16 <= 100) one = std::move(f);
    }
    std::size_t last = 0;
    if (block) last = lines(p, a).second;
    if (one) {
        if (span)
            add(span->first, span->second, *one);
        else if (empty)
            add(p.after, p.after, " " + *one);
        else
            add(p.after, t_.lineEnd(last), " " + *one);
        return true;
    }
    EmitOptions opt;
    opt.indent = step();
    int col = p.in == Place::In::Item ? p.col + 2 : p.col + step();
    if (block) {
        if (const std::optional<std::size_t> o = t_.offset(a.loc)) col = static_cast<int>(t_.columnOf(*o));
    }
    std::string text = emitBlock(b, col, opt);
    text.pop_back(); // the last line's end is the text's own
    if (p.in == Place::In::Item) {
        text = " " + text.substr(static_cast<std::size_t>(col)); // the first line goes after the dash
        add(p.after, span ? span->second : block ? t_.lineEnd(last) : p.after, lined(text));
        return true;
    }
    if (block) {
        const std::size_t first = t_.lineOf(*t_.offset(a.loc));
        add(t_.lineBegin(first), t_.lineEnd(last), lined(text));
    } else if (span) {
        add(p.after, span->second, lined("\n" + text));
    } else {
        // After the key's line, so that a comment there stays on it.
        add(t_.lineEnd(t_.lineOf(p.at)), t_.lineEnd(t_.lineOf(p.at)), lined("\n" + text));
    }
    return true;
}

bool Patcher::element(Element x, Element y, bool flow) {
    if (x.value() == y.value()) return true;
    const std::optional<Place> p = placeOf(x, flow);
    return p && value(x.value(), y.value(), *p);
}

bool Patcher::map(const Value& a, const Value& b, bool flow) {
    const auto& ae = a.entries();
    const auto& be = b.entries();
    const int na = static_cast<int>(ae.size()), nb = static_cast<int>(be.size());
    const std::optional<std::vector<LineHunk>> hunks = diffLines(
        na, nb,
        [&](int i, int j) {
            return ae[static_cast<std::size_t>(i)].key == be[static_cast<std::size_t>(j)].key;
        },
        na + nb);
    if (!hunks) return false;
    int i = 0, j = 0;
    auto same = [&](int x, int y) {
        return element({&ae[static_cast<std::size_t>(x)], nullptr},
                       {&be[static_cast<std::size_t>(y)], nullptr}, flow);
    };
    for (const LineHunk& h : *hunks) {
        for (; i < h.aBegin; ++i, ++j)
            if (!same(i, j)) return false;
        if (h.aEnd - h.aBegin == h.bEnd - h.bBegin) {
            // As many entries in as out: the same entries renamed (a node with its comments keeps its place).
            for (; i < h.aEnd; ++i, ++j) {
                const Value::Entry &x = ae[static_cast<std::size_t>(i)], &y = be[static_cast<std::size_t>(j)];
                if (!scalar(x.keyLoc, false, x.key, y.key) || !same(i, j)) return false;
            }
            continue;
        }
        std::vector<Element> added;
        for (int k = h.bBegin; k < h.bEnd; ++k) added.push_back({&be[static_cast<std::size_t>(k)], nullptr});
        if (!hunk(a, h.aBegin, h.aEnd, added, flow)) return false;
        i = h.aEnd;
        j = h.bEnd;
    }
    for (; i < na; ++i, ++j)
        if (!same(i, j)) return false;
    return true;
}

bool Patcher::list(const Value& a, const Value& b, bool flow) {
    const auto& ai = a.items();
    const auto& bi = b.items();
    const int na = static_cast<int>(ai.size()), nb = static_cast<int>(bi.size());
    const std::optional<std::vector<LineHunk>> hunks = diffLines(
        na, nb,
        [&](int i, int j) { return ai[static_cast<std::size_t>(i)] == bi[static_cast<std::size_t>(j)]; },
        na + nb);
    if (!hunks) return false;
    for (const LineHunk& h : *hunks) {
        if (h.aEnd - h.aBegin == h.bEnd - h.bBegin) {
            for (int k = 0; k < h.aEnd - h.aBegin; ++k)
                if (!element({nullptr, &ai[static_cast<std::size_t>(h.aBegin + k)]},
                             {nullptr, &bi[static_cast<std::size_t>(h.bBegin + k)]}, flow))
                    return false;
            continue;
        }
        std::vector<Element> added;
        for (int k = h.bBegin; k < h.bEnd; ++k) added.push_back({nullptr, &bi[static_cast<std::size_t>(k)]});
        if (!hunk(a, h.aBegin, h.aEnd, added, flow)) return false;
    }
    return true;
}

bool Patcher::hunk(const Value& a, int from, int to, const std::vector<Element>& added, bool flow) {
    const int n = static_cast<int>(a.isMap() ? a.entries().size() : a.items().size());
    auto at = [&](int k) {
        return a.isMap() ? Element{&a.entries()[static_cast<std::size_t>(k)], nullptr}
                         : Element{nullptr, &a.items()[static_cast<std::size_t>(k)]};
    };
    if (flow) {
        const std::string text = flowText(added);
        if (from < to) {
            const std::optional<std::size_t> b = flowBegin(at(from));
            if (!b) return false;
            if (!added.empty()) {
                const std::optional<std::size_t> e = flowEnd(at(to - 1));
                if (!e) return false;
                add(*b, *e, text);
            } else if (to < n) {
                const std::optional<std::size_t> e = flowBegin(at(to));
                if (!e) return false;
                add(*b, *e, "");
            } else {
                const std::optional<std::size_t> s = flowEnd(at(from - 1)), e = flowEnd(at(to - 1));
                if (from == 0 || !s || !e) return false;
                add(*s, *e, "");
            }
            return true;
        }
        if (from > 0) {
            const std::optional<std::size_t> e = flowEnd(at(from - 1));
            if (!e) return false;
            add(*e, *e, ", " + text);
        } else {
            const std::optional<std::size_t> b = flowBegin(at(0));
            if (!b) return false;
            add(*b, *b, text + ", ");
        }
        return true;
    }
    // Block: whole lines out, whole lines in.
    const std::optional<Place> first = placeOf(at(0), false);
    if (!first) return false;
    const int col = first->col;
    auto ownLine = [&](const Place& p) { return t_.indent(t_.lineOf(p.at)) == p.col; };
    if (from < to) {
        const std::optional<Place> p = placeOf(at(from), false), q = placeOf(at(to - 1), false);
        if (!p || !q || !ownLine(*p)) return false;
        std::size_t s = t_.attachedStart(t_.lineOf(p->at), col);
        std::size_t e = lines(*q, at(to - 1).value()).second;
        // One blank line stays between what was around it.
        if (s > 0 && t_.isBlank(s - 1)) {
            if (e + 1 < t_.lineCount() && t_.isBlank(e + 1))
                ++e;
            else if (e + 1 >= t_.lineCount())
                --s;
        }
        add(t_.lineBegin(s), t_.nextLine(e), "");
    }
    if (added.empty()) return true;
    // In the style of the neighbours: flow values among flow ones, blank lines between where there are.
    const Element near = at(from > 0 ? from - 1 : 0);
    const bool flowValues = isFlow(near.value());
    bool blank = false;
    if (n >= 2) {
        if (const std::optional<Place> p1 = placeOf(at(1), false)) {
            const std::size_t end0 = lines(*first, at(0).value()).second;
            const std::size_t start1 = t_.attachedStart(t_.lineOf(p1->at), col);
            for (std::size_t l = end0 + 1; l < start1; ++l) blank = blank || t_.isBlank(l);
        }
    }
    if (from > 0) {
        const std::optional<Place> p = placeOf(at(from - 1), false);
        if (!p) return false;
        const std::size_t e = lines(*p, at(from - 1).value()).second;
        std::size_t o = t_.nextLine(e);
        std::string text = blockText(added, col, flowValues, blank, true);
        if (o == t_.text().size() && (o == 0 || t_.text()[o - 1] != '\n')) text = t_.eol() + text;
        add(o, o, std::move(text));
    } else {
        if (!ownLine(*first)) return false; // the first key after a dash: nothing goes before it
        const std::size_t s = t_.attachedStart(t_.lineOf(first->at), col);
        add(t_.lineBegin(s), t_.lineBegin(s), blockText(added, col, flowValues, blank, false));
    }
    return true;
}

std::optional<std::string> Patcher::result() {
    std::stable_sort(out_.begin(), out_.end(), [](const Replacement& x, const Replacement& y) {
        return x.begin != y.begin ? x.begin < y.begin : x.end < y.end;
    });
    for (std::size_t i = 1; i < out_.size(); ++i)
        if (out_[i].begin < out_[i - 1].end ||
            (out_[i].begin == out_[i - 1].begin && out_[i].end == out_[i].begin &&
             out_[i - 1].end == out_[i - 1].begin))
            return std::nullopt; // two changes in one place
    const std::string& text = t_.text();
    std::string s;
    s.reserve(text.size() + 256);
    std::size_t at = 0;
    for (const Replacement& r : out_) {
        s.append(text, at, r.begin - at);
        s += r.with;
        at = r.end;
    }
    s.append(text, at, std::string::npos);
    return s;
}

} // namespace

std::optional<std::string> patchDocument(const std::string& text, const Document& before,
                                         const Document& after) {
    if (text.empty()) return std::nullopt;
    // An input-samples file (a plain list at the top) has no section places: it is written canonically.
    if (before.sectionPlaces.empty()) return std::nullopt;
    Patcher p(text);
    if (!p.map(documentToValue(before), documentToValue(after), false)) return std::nullopt;
    return p.result();
}

bool readsAsDocument(const std::string& text, const Document& doc) {
    Diagnostics diags;
    const std::optional<Document> read = parseDocument(text, doc.path, diags);
    return read && *read == doc;
}

std::string editedText(const std::string& text, const Document& before, const Document& after) {
    if (std::optional<std::string> patched = patchDocument(text, before, after);
        patched && readsAsDocument(*patched, after))
        return *patched;
    return saveDocument(after);
}

} // namespace tp
