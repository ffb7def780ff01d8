#include "text_patch.h"

#include "document_io.h"
#include "line_diff.h"
#include "text_lines.h"
#include "yaml_emitter.h"
#include "yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>
#include <vector>

namespace tp {

namespace {

// How long a line written anew in flow style may get.
constexpr std::size_t kLineWidth = 100;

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
    // `file`: the path the places of `text` name. `pasted`: the text pasted nodes were read from.
    Patcher(const std::string& text, const std::string* file, const std::string* pasted = nullptr)
        : t_(text), file_(file), pasted_(pasted) {}

    bool map(const Value& a, const Value& b, bool flow);
    std::optional<std::string> result();

  private:
    bool value(const Value& a, const Value& b, const Place& p);
    // `parentCol`: the column of the key or dash the scalar is the value of (-1: none).
    bool scalar(const SourceLoc& at, bool quoted, const std::string& was, const std::string& now,
                int parentCol = -1);
    bool multiLine(std::size_t o, int parentCol, const std::string& was, const std::string& now);
    bool list(const Value& a, const Value& b, bool flow);
    bool element(Element x, Element y, bool flow);
    // A run of elements [from, to) of `a` replaced by `added` (what `b` has there instead); `carried`:
    // for each added element, its own text where it moved from elsewhere in `a` ("" to write it anew).
    bool hunk(const Value& a, int from, int to, const std::vector<Element>& added,
              const std::vector<std::string>& carried, bool flow);
    bool flowHunk(const Value& a, int from, int to, const std::vector<std::string>& texts);
    bool replace(const Value& a, const Value& b, const Place& p);
    // The texts of `added`: each carried one as it was written, the others anew. `gone`: what the hunks
    // take out of the collection, where an element that moves is found.
    std::vector<std::string> carriedTexts(const std::vector<Element>& added, const std::vector<Element>& gone,
                                          std::vector<bool>& used, bool flow) const;
    std::string ownText(const Element& x, bool flow) const;
    // A pasted entry as the pasted text writes it (its comments included), renamed as it was, at column
    // `col` with the file's line ends; "" when it cannot be.
    std::string pastedText(const Element& y, int col) const;

    // yaml-cpp reads a block scalar as a quoted one (a non-plain tag): its place is its header.
    bool isBlockHeader(std::size_t o) const {
        return o < t_.text().size() && (t_.text()[o] == '|' || t_.text()[o] == '>');
    }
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
    // A flow element on a line of its own: only spaces before it, a `,` and a comment after it.
    bool aloneOnLine(const Element& x) const;
    bool endsLine(std::size_t o) const;
    // New elements as text: one flow element each, or block lines at `col`, each ending with eol.
    std::string flowText(const Element& x) const;
    std::string blockText(const std::vector<Element>& xs, const std::vector<std::string>& carried, int col,
                          bool flowValues, bool blankBetween, bool blankFirst) const;
    std::string lined(std::string s) const; // "\n" as the file's line ends
    int step() const;                       // the file's indentation width

    void add(std::size_t begin, std::size_t end, std::string with) {
        out_.push_back({begin, end, std::move(with)});
    }

    TextLines t_;
    const std::string* file_;
    const std::string* pasted_;
    mutable std::optional<Value> pastedTop_; // the pasted text as read, once for all its entries
    std::vector<Replacement> out_;
    mutable int step_ = 0;
};

bool Patcher::scalar(const SourceLoc& at, bool quoted, const std::string& was, const std::string& now,
                     int parentCol) {
    if (was == now) return true;
    std::optional<std::size_t> o = t_.offset(at);
    if (!o) return false;
    if ((!quoted || isBlockHeader(*o)) && t_.scalarLines(*o, parentCol, was))
        return multiLine(*o, parentCol, was, now);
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

// Where the lines of `was` were cut, `now` is cut too, where the text around the cut did not change: the
// lines of a plain or folded scalar stay as they were apart from what changed in them. `cuts`: the
// offsets of the spaces of `was` that joined its lines.
std::vector<std::string> refolded(const std::string& was, const std::vector<std::size_t>& cuts,
                                  const std::string& now) {
    const int na = static_cast<int>(was.size()), nb = static_cast<int>(now.size());
    const std::optional<std::vector<LineHunk>> hunks = diffLines(
        na, nb,
        [&](int i, int j) { return was[static_cast<std::size_t>(i)] == now[static_cast<std::size_t>(j)]; },
        na + nb);
    std::vector<int> to(was.size(), -1); // where each unchanged character of `was` is in `now`
    int ia = 0, ib = 0;
    auto same = [&](int until) {
        for (; ia < until; ++ia, ++ib) to[static_cast<std::size_t>(ia)] = ib;
    };
    for (const LineHunk& h : hunks ? *hunks : std::vector<LineHunk>{}) {
        same(h.aBegin);
        ia = h.aEnd;
        ib = h.bEnd;
    }
    if (hunks) same(na);
    std::vector<std::string> out(1);
    std::size_t at = 0;
    for (std::size_t c : cuts) {
        const int q = to[c];
        if (q <= 0 || q + 1 >= nb || now[static_cast<std::size_t>(q - 1)] == ' ' ||
            now[static_cast<std::size_t>(q + 1)] == ' ')
            continue; // a space at a line's end or start would be read otherwise
        out.back() = now.substr(at, static_cast<std::size_t>(q) - at);
        out.emplace_back();
        at = static_cast<std::size_t>(q) + 1;
    }
    out.back() = now.substr(at);
    return out;
}

bool Patcher::multiLine(std::size_t o, int parentCol, const std::string& was, const std::string& now) {
    const std::optional<ScalarLines> s = t_.scalarLines(o, parentCol, was);
    if (!s) return false;
    std::string body = now, old = was;
    if (s->style && s->chomp != '-') {
        if (body.empty() || body.back() != '\n') return false;
        body.pop_back();
        old.pop_back();
    }
    std::vector<std::string> pieces;
    if (s->style == '|') {
        for (std::size_t at = 0;;) {
            const std::size_t e = body.find('\n', at);
            pieces.push_back(body.substr(at, e == std::string::npos ? e : e - at));
            if (e == std::string::npos) break;
            at = e + 1;
        }
    } else {
        if (body.find('\n') != std::string::npos) return false;
        std::vector<std::size_t> cuts;
        std::size_t at = 0;
        for (std::size_t i = 0; i + 1 < s->lines.size(); ++i) {
            at += s->lines[i].second - s->lines[i].first;
            cuts.push_back(at++);
        }
        pieces = refolded(old, cuts, body);
    }
    std::string w, check = s->style ? std::string("k: ") + s->style + (s->chomp ? "-" : "") + "\n" : "k: ";
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const std::string indent = pieces[i].empty() ? std::string() : s->indent;
        if (i > 0) w += t_.eol() + indent;
        w += pieces[i];
        check += (i > 0 || s->style ? indent : std::string()) + pieces[i] + "\n";
    }
    // The lines must read as the new text, as the old ones did.
    try {
        const YAML::Node n = YAML::Load(check);
        if (s->indent.empty() || !n.IsMap() || !n["k"].IsScalar() || n["k"].Scalar() != now) return false;
    } catch (const YAML::Exception&) {
        return false;
    }
    add(s->lines.front().first, s->lines.back().second, std::move(w));
    return true;
}

int parentColOf(const Place& p) {
    return p.in == Place::In::Block || p.in == Place::In::Item ? p.col : -1;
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
        // A scalar over lines: a block one up to its last line, a plain one up to its last word.
        if (!v.quoted || isBlockHeader(*o)) {
            if (const auto h = t_.blockScalarSpan(*o, parentColOf(p))) {
                if (t_.skipSpaces(h->first) < t_.lineEnd(t_.lineOf(*o))) return std::nullopt; // see replace
                return std::make_pair(*o, h->second);
            }
            if (std::optional<ScalarLines> l = t_.scalarLines(*o, parentColOf(p), v.text()))
                return std::make_pair(*o, l->lines.back().second);
        }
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

std::string Patcher::flowText(const Element& x) const {
    if (!x.entry) return emitFlow(*x.item);
    Value one = Value::map();
    one.entries().push_back({x.entry->key, {}, x.entry->value});
    const std::string f = emitFlow(one);
    return f.substr(1, f.size() - 2); // without the braces
}

std::string Patcher::blockText(const std::vector<Element>& xs, const std::vector<std::string>& carried,
                               int col, bool flowValues, bool blankBetween, bool blankFirst) const {
    EmitOptions opt;
    opt.indent = step();
    std::string out;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        const Element& x = xs[i];
        if (blankBetween && (i > 0 || blankFirst)) out += t_.eol();
        if (!carried[i].empty()) {
            out += carried[i];
            continue;
        }
        if (std::string p = pastedText(x, col); !p.empty()) {
            out += p;
            continue;
        }
        const Value& v = x.value();
        std::string s(static_cast<std::size_t>(col), ' ');
        std::string lead = "- "; // what comes before a flow value on its line
        if (x.entry) {
            Value one = Value::map();
            one.entries().push_back({x.entry->key, {}, Value()});
            lead = emitBlock(one, 0);
            lead.resize(lead.size() - 2); // "key: ~\n" without "~\n"
        }
        const std::string flowed = (v.isMap() || v.isList()) ? emitFlow(v) : std::string();
        // Among flow values a flow value, unless its line would be too long to read.
        if (flowValues && !flowed.empty() && s.size() + lead.size() + flowed.size() <= kLineWidth) {
            s += lead + flowed + '\n';
        } else if (!x.entry && (v.isScalar() || v.isNull())) {
            s += "- " + (v.isNull() ? std::string("~") : emitScalar(v.text())) + '\n';
        } else {
            Value one;
            if (x.entry) {
                one = Value::map();
                one.entries().push_back({x.entry->key, {}, v});
            } else {
                one = Value::list();
                one.push(v);
            }
            s = emitBlock(one, col, opt);
        }
        out += lined(std::move(s));
    }
    if (blankBetween && !blankFirst) out += t_.eol();
    return out;
}

bool Patcher::value(const Value& a, const Value& b, const Place& p) {
    if (a == b) return true;
    const std::size_t mark = out_.size();
    bool ok = false;
    if (a.isScalar() && b.isScalar())
        ok = scalar(a.loc, a.quoted, a.text(), b.text(), parentColOf(p));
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
    // A block scalar with a comment after its header: a scalar takes the header's place, before the
    // comment; the scalar's lines go.
    if (const std::optional<std::size_t> o = t_.offset(a.loc); o && !span && a.isScalar() && b.isScalar())
        if (const auto h = t_.blockScalarSpan(*o, parentColOf(p))) {
            add(*o, h->first, emitScalar(b.text()));
            add(t_.lineEnd(t_.lineOf(*o)), h->second, "");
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
        if (static_cast<std::size_t>(p.col) + f.size() + 16 <= kLineWidth) one = std::move(f);
    }
    std::size_t last = 0;
    if (block) last = lines(p, a).second;
    if (one) {
        const std::optional<std::size_t> o = t_.offset(a.loc);
        if (span) {
            add(span->first, span->second, *one);
        } else if (empty) {
            add(p.after, p.after, " " + *one);
        } else if (o && t_.lineOf(*o) > t_.lineOf(p.at)) {
            // The block's lines go; the key's line keeps its comment.
            add(p.after, p.after, " " + *one);
            add(t_.lineEnd(t_.lineOf(p.at)), t_.lineEnd(last), "");
        } else {
            add(p.after, t_.lineEnd(last), " " + *one);
        }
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

std::string Patcher::ownText(const Element& x, bool flow) const {
    if (flow) {
        const std::optional<std::size_t> b = flowBegin(x), e = flowEnd(x);
        return b && e ? t_.text().substr(*b, *e - *b) : std::string();
    }
    const std::optional<Place> p = placeOf(x, false);
    if (!p || t_.indent(t_.lineOf(p->at)) != p->col) return {};
    const std::size_t s = t_.attachedStart(t_.lineOf(p->at), p->col);
    const std::size_t e = lines(*p, x.value()).second;
    std::string out = t_.text().substr(t_.lineBegin(s), t_.nextLine(e) - t_.lineBegin(s));
    if (out.empty() || out.back() != '\n') out += t_.eol();
    return out;
}

// The entry of `top` (or of its `nodes:`) whose key is at `at`.
const Value::Entry* entryAt(const Value& top, const SourceLoc& at) {
    for (const Value* m : {&top, top.find("nodes")})
        if (m && m->isMap())
            for (const Value::Entry& e : m->entries())
                if (e.keyLoc.line == at.line && e.keyLoc.column == at.column) return &e;
    return nullptr;
}

std::string Patcher::pastedText(const Element& y, int col) const {
    if (!pasted_ || !y.entry || !y.entry->keyLoc.known() || y.entry->keyLoc.file == file_) return {};
    if (!pastedTop_) {
        Diagnostics diags;
        pastedTop_ = readYaml(*pasted_, y.entry->keyLoc.fileName(), diags).value_or(Value());
    }
    const Value::Entry* x = entryAt(*pastedTop_, y.entry->keyLoc);
    if (!x) return {};
    // The pasted lines patched to what was pasted (new names), then moved to the column.
    Patcher sub(*pasted_, y.entry->keyLoc.file);
    const std::optional<Place> p = sub.blockPlace(*x);
    if (!p || sub.t_.indent(sub.t_.lineOf(p->at)) != p->col) return {};
    // A pasted text's first comment lines are its first node's.
    const std::size_t b = sub.t_.lineBegin(sub.t_.attachedStart(sub.t_.lineOf(p->at), p->col, false));
    const std::size_t e = sub.t_.nextLine(sub.lines(*p, x->value).second);
    if (!sub.scalar(x->keyLoc, false, x->key, y.entry->key) || !sub.element({x, nullptr}, y, false))
        return {};
    const std::optional<std::string> patched = sub.result();
    if (!patched) return {};
    const std::string lines = patched->substr(b, e - b + patched->size() - pasted_->size());
    std::string out;
    for (std::size_t at = 0; at < lines.size();) {
        std::size_t n = lines.find('\n', at);
        n = n == std::string::npos ? lines.size() : n + 1;
        std::string line = lines.substr(at, n - at);
        at = n;
        while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
        const std::size_t lead = line.find_first_not_of(' ');
        if (lead != std::string::npos) {
            if (p->col > col && lead < static_cast<std::size_t>(p->col - col)) return {};
            line = p->col > col ? line.substr(static_cast<std::size_t>(p->col - col))
                                : std::string(static_cast<std::size_t>(col - p->col), ' ') + line;
        }
        out += line + '\n';
    }
    // It must read as the pasted entry.
    Diagnostics check;
    const std::optional<Value> read = readYaml(out, "<pasted>", check);
    if (!read || !read->isMap() || read->entries().size() != 1 || read->entries()[0].key != y.entry->key ||
        !(read->entries()[0].value == y.entry->value))
        return {};
    return lined(std::move(out));
}

std::vector<std::string> Patcher::carriedTexts(const std::vector<Element>& added,
                                               const std::vector<Element>& gone, std::vector<bool>& used,
                                               bool flow) const {
    std::vector<std::string> out;
    for (const Element& y : added) {
        std::string text;
        for (std::size_t k = 0; k < gone.size() && text.empty(); ++k) {
            const Element& x = gone[k];
            const bool same = x.entry ? y.entry && x.entry->key == y.entry->key && x.value() == y.value()
                                      : y.item && *x.item == *y.item;
            if (same && !used[k] && !(text = ownText(x, flow)).empty()) used[k] = true;
        }
        out.push_back(std::move(text));
    }
    return out;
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
    // A hunk of as many entries in as out renames them (a node with its comments keeps its place), unless
    // one of its keys moves (is taken out or put in by another hunk) or a value changes kind (`S: x`
    // becoming `children: [..]` is another field).
    std::set<std::string> out, in;
    for (const LineHunk& h : *hunks) {
        for (int k = h.aBegin; k < h.aEnd; ++k) out.insert(ae[static_cast<std::size_t>(k)].key);
        for (int k = h.bBegin; k < h.bEnd; ++k) in.insert(be[static_cast<std::size_t>(k)].key);
    }
    auto renames = [&](const LineHunk& h) {
        if (h.aEnd - h.aBegin != h.bEnd - h.bBegin) return false;
        for (int k = h.aBegin; k < h.aEnd; ++k)
            if (in.count(ae[static_cast<std::size_t>(k)].key) ||
                ae[static_cast<std::size_t>(k)].value.kind() !=
                    be[static_cast<std::size_t>(h.bBegin + k - h.aBegin)].value.kind())
                return false;
        for (int k = h.bBegin; k < h.bEnd; ++k)
            if (out.count(be[static_cast<std::size_t>(k)].key)) return false;
        return true;
    };
    // An entry taken out in one hunk and put back in another has moved: it takes its text along.
    std::vector<Element> gone;
    for (const LineHunk& h : *hunks)
        if (!renames(h))
            for (int k = h.aBegin; k < h.aEnd; ++k)
                gone.push_back({&ae[static_cast<std::size_t>(k)], nullptr});
    std::vector<bool> used(gone.size(), false);
    int i = 0, j = 0;
    auto same = [&](int x, int y) {
        return element({&ae[static_cast<std::size_t>(x)], nullptr},
                       {&be[static_cast<std::size_t>(y)], nullptr}, flow);
    };
    for (const LineHunk& h : *hunks) {
        for (; i < h.aBegin; ++i, ++j)
            if (!same(i, j)) return false;
        if (renames(h)) {
            for (; i < h.aEnd; ++i, ++j) {
                const Value::Entry &x = ae[static_cast<std::size_t>(i)], &y = be[static_cast<std::size_t>(j)];
                if (!scalar(x.keyLoc, false, x.key, y.key) || !same(i, j)) return false;
            }
            continue;
        }
        std::vector<Element> added;
        for (int k = h.bBegin; k < h.bEnd; ++k) added.push_back({&be[static_cast<std::size_t>(k)], nullptr});
        if (!hunk(a, h.aBegin, h.aEnd, added, carriedTexts(added, gone, used, flow), flow)) return false;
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
    std::vector<Element> gone; // as in map: an item that moves takes its text along
    for (const LineHunk& h : *hunks)
        if (h.aEnd - h.aBegin != h.bEnd - h.bBegin)
            for (int k = h.aBegin; k < h.aEnd; ++k)
                gone.push_back({nullptr, &ai[static_cast<std::size_t>(k)]});
    std::vector<bool> used(gone.size(), false);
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
        if (!hunk(a, h.aBegin, h.aEnd, added, carriedTexts(added, gone, used, flow), flow)) return false;
    }
    return true;
}

bool Patcher::endsLine(std::size_t o) const {
    std::size_t i = t_.skipSpaces(o);
    if (i < t_.text().size() && t_.text()[i] == ',') i = t_.skipSpaces(i + 1);
    return i >= t_.lineEnd(t_.lineOf(o)) || t_.text()[i] == '#';
}

bool Patcher::aloneOnLine(const Element& x) const {
    const std::optional<std::size_t> b = flowBegin(x), e = flowEnd(x);
    return b && e && t_.startsLine(*b) && endsLine(*e);
}

bool Patcher::flowHunk(const Value& a, int from, int to, const std::vector<std::string>& texts) {
    const int n = static_cast<int>(a.isMap() ? a.entries().size() : a.items().size());
    auto at = [&](int k) {
        return a.isMap() ? Element{&a.entries()[static_cast<std::size_t>(k)], nullptr}
                         : Element{nullptr, &a.items()[static_cast<std::size_t>(k)]};
    };
    const std::string& s = t_.text();
    // One element a line (`{\n  a: 1,\n  b: 2\n}`): whole lines go and come, at the elements' indentation.
    const Element near = at(from < n ? from : from - 1);
    const bool own = aloneOnLine(near) && (from == 0 || from >= n || aloneOnLine(at(from - 1)));
    const std::optional<std::size_t> nearBegin = flowBegin(near);
    if (!nearBegin) return false;
    const std::size_t nearLine = t_.lineOf(*nearBegin);
    const std::string indent = s.substr(t_.lineBegin(nearLine), *nearBegin - t_.lineBegin(nearLine));
    std::string text;
    for (const std::string& x : texts) text += (text.empty() ? "" : own ? "," + t_.eol() + indent : ", ") + x;
    auto commaAfter = [&](std::size_t e) {
        const std::size_t c = t_.skipSpaces(e);
        return c < s.size() && s[c] == ',' ? std::optional<std::size_t>(c) : std::nullopt;
    };
    if (from < to) {
        const std::optional<std::size_t> b = flowBegin(at(from)), e = flowEnd(at(to - 1));
        if (!b || !e) return false;
        if (!texts.empty()) {
            add(*b, *e, text);
        } else if (own && aloneOnLine(at(to - 1))) {
            const std::size_t line = t_.lineOf(*b);
            add(t_.lineBegin(t_.attachedStart(line, t_.indent(line))), t_.nextLine(t_.lineOf(*e)), "");
            if (to == n && from > 0 && !commaAfter(*e)) {
                // The new last element loses its comma.
                const std::optional<std::size_t> pe = flowEnd(at(from - 1));
                if (!pe) return false;
                if (const std::optional<std::size_t> c = commaAfter(*pe)) add(*c, *c + 1, "");
            }
        } else if (to < n) {
            const std::optional<std::size_t> next = flowBegin(at(to));
            if (!next) return false;
            add(*b, *next, "");
        } else {
            const std::optional<std::size_t> pe = from > 0 ? flowEnd(at(from - 1)) : std::nullopt;
            if (!pe) return false;
            add(*pe, *e, "");
        }
        return true;
    }
    if (own) {
        if (from > 0) {
            // After the line of the element before, which gets a comma if it was the last.
            const std::optional<std::size_t> pe = flowEnd(at(from - 1));
            if (!pe) return false;
            const bool comma = commaAfter(*pe).has_value();
            if (!comma) add(*pe, *pe, ",");
            const std::size_t o = t_.nextLine(t_.lineOf(*pe));
            add(o, o, indent + text + (comma ? "," : "") + t_.eol());
        } else {
            const std::size_t line = t_.attachedStart(nearLine, t_.indent(nearLine));
            add(t_.lineBegin(line), t_.lineBegin(line), indent + text + "," + t_.eol());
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

bool Patcher::hunk(const Value& a, int from, int to, const std::vector<Element>& added,
                   const std::vector<std::string>& carried, bool flow) {
    const int n = static_cast<int>(a.isMap() ? a.entries().size() : a.items().size());
    auto at = [&](int k) {
        return a.isMap() ? Element{&a.entries()[static_cast<std::size_t>(k)], nullptr}
                         : Element{nullptr, &a.items()[static_cast<std::size_t>(k)]};
    };
    if (flow) {
        std::vector<std::string> texts;
        for (std::size_t k = 0; k < added.size(); ++k)
            texts.push_back(carried[k].empty() ? flowText(added[k]) : carried[k]);
        return flowHunk(a, from, to, texts);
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
        std::string text = blockText(added, carried, col, flowValues, blank, true);
        if (o == t_.text().size() && (o == 0 || t_.text()[o - 1] != '\n')) text = t_.eol() + text;
        add(o, o, std::move(text));
    } else {
        if (!ownLine(*first)) return false; // the first key after a dash: nothing goes before it
        const std::size_t s = t_.attachedStart(t_.lineOf(first->at), col);
        add(t_.lineBegin(s), t_.lineBegin(s), blockText(added, carried, col, flowValues, blank, false));
    }
    return true;
}

std::optional<std::string> Patcher::result() {
    std::stable_sort(out_.begin(), out_.end(), [](const Replacement& x, const Replacement& y) {
        return x.begin != y.begin ? x.begin < y.begin : x.end < y.end;
    });
    // Insertions at one place keep the order they were made in, which is the document's (a child's item
    // and then its declaration, when the parent is the last thing in the file).
    for (std::size_t i = 1; i < out_.size(); ++i)
        if (out_[i].begin < out_[i - 1].end) return std::nullopt; // two changes in one place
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
                                         const Document& after, const std::string* pasted) {
    if (text.empty()) return std::nullopt;
    // An input-samples file (a plain list at the top) has no section places: it is written canonically.
    if (before.sectionPlaces.empty()) return std::nullopt;
    Patcher p(text, before.sectionPlaces.front().keyLoc.file, pasted);
    if (!p.map(documentToValue(before), documentToValue(after), false)) return std::nullopt;
    return p.result();
}

bool readsAsDocument(const std::string& text, const Document& doc) {
    Diagnostics diags;
    const std::optional<Document> read = parseDocument(text, doc.path, diags);
    return read && *read == doc;
}

std::string editedText(const std::string& text, const Document& before, const Document& after,
                       bool* patched) {
    std::optional<std::string> p = patchDocument(text, before, after);
    const bool ok = p && readsAsDocument(*p, after);
    if (patched) *patched = ok;
    return ok ? std::move(*p) : saveDocument(after);
}

} // namespace tp
