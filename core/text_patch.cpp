#include "text_patch.h"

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

enum class Quote { Plain, Single, Double };

class Patcher {
  public:
    explicit Patcher(const std::string& text) : text_(text) {
        lineStart_.push_back(0);
        for (std::size_t i = 0; i < text.size(); ++i)
            if (text[i] == '\n') lineStart_.push_back(i + 1);
    }

    bool value(const Value& a, const Value& b);
    bool scalar(const SourceLoc& at, bool quoted, const std::string& was, const std::string& now);
    std::optional<std::string> result();

  private:
    std::optional<std::size_t> offsetOf(const SourceLoc& l) const {
        if (!l.known() || l.column < 1 || static_cast<std::size_t>(l.line) > lineStart_.size())
            return std::nullopt;
        const std::size_t o =
            lineStart_[static_cast<std::size_t>(l.line) - 1] + static_cast<std::size_t>(l.column - 1);
        return o <= text_.size() ? std::optional<std::size_t>(o) : std::nullopt;
    }
    // Where the scalar read as `was` is written at `o`, and how it is quoted; nullopt when the text there
    // is not simply that scalar (escapes, folding, a block scalar).
    std::optional<std::pair<std::size_t, Quote>> span(std::size_t o, const std::string& was) const;

    const std::string& text_;
    std::vector<std::size_t> lineStart_;
    std::vector<Replacement> out_;
};

bool isPlainEnd(char c) {
    return c == '\n' || c == '\r' || c == ',' || c == ']' || c == '}' || c == ':' || c == ' ' || c == '\t' ||
           c == '#';
}

std::optional<std::pair<std::size_t, Quote>> Patcher::span(std::size_t o, const std::string& was) const {
    if (o >= text_.size()) return std::nullopt;
    const char c = text_[o];
    if (c == '\'' || c == '"') {
        std::string decoded;
        std::size_t j = o + 1;
        for (; j < text_.size(); ++j) {
            const char d = text_[j];
            if (d == '\n' || d == '\r' || (c == '"' && d == '\\')) return std::nullopt; // folding, escapes
            if (d == c) {
                if (c == '\'' && j + 1 < text_.size() && text_[j + 1] == '\'') {
                    decoded += '\'';
                    ++j;
                    continue;
                }
                break;
            }
            decoded += d;
        }
        if (j >= text_.size() || decoded != was) return std::nullopt;
        return std::make_pair(j + 1, c == '\'' ? Quote::Single : Quote::Double);
    }
    if (c == '|' || c == '>' || was.empty() || was.find_first_of("\r\n") != std::string::npos)
        return std::nullopt;
    if (text_.compare(o, was.size(), was) != 0) return std::nullopt;
    const std::size_t end = o + was.size();
    if (end < text_.size() && !isPlainEnd(text_[end])) return std::nullopt;
    return std::make_pair(end, Quote::Plain);
}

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

bool Patcher::scalar(const SourceLoc& at, bool quoted, const std::string& was, const std::string& now) {
    if (was == now) return true;
    std::optional<std::size_t> o = offsetOf(at);
    if (!o) return false;
    std::optional<std::pair<std::size_t, Quote>> s = span(*o, was);
    // A quoted scalar's place may be given after its quote.
    if (!s && quoted && *o > 0) {
        --*o;
        s = span(*o, was);
    }
    if (!s) return false;
    std::optional<std::string> w = written(now, s->second);
    if (!w) return false;
    out_.push_back({*o, s->first, *w});
    return true;
}

bool Patcher::value(const Value& a, const Value& b) {
    if (a.kind() != b.kind()) return false;
    switch (a.kind()) {
    case Value::Kind::Null:
        return true;
    case Value::Kind::Scalar:
        return scalar(a.loc, a.quoted, a.text(), b.text());
    case Value::Kind::List:
        if (a.items().size() != b.items().size()) return false;
        for (std::size_t i = 0; i < a.items().size(); ++i)
            if (!value(a.items()[i], b.items()[i])) return false;
        return true;
    case Value::Kind::Map:
        if (a.entries().size() != b.entries().size()) return false;
        for (std::size_t i = 0; i < a.entries().size(); ++i) {
            const Value::Entry &x = a.entries()[i], &y = b.entries()[i];
            if (!scalar(x.keyLoc, false, x.key, y.key) || !value(x.value, y.value)) return false;
        }
        return true;
    }
    return false;
}

std::optional<std::string> Patcher::result() {
    std::sort(out_.begin(), out_.end(),
              [](const Replacement& x, const Replacement& y) { return x.begin < y.begin; });
    for (std::size_t i = 1; i < out_.size(); ++i)
        if (out_[i].begin < out_[i - 1].end) return std::nullopt; // two changes in one place
    std::string s;
    s.reserve(text_.size() + 64);
    std::size_t at = 0;
    for (const Replacement& r : out_) {
        s.append(text_, at, r.begin - at);
        s += r.with;
        at = r.end;
    }
    s.append(text_, at, std::string::npos);
    return s;
}

} // namespace

std::optional<std::string> patchScalars(const std::string& text, const Document& before,
                                        const Document& after) {
    if (before.sectionOrder != after.sectionOrder || before.hasNodes != after.hasNodes ||
        before.nodes.size() != after.nodes.size() || before.templates.size() != after.templates.size() ||
        before.extra.size() != after.extra.size())
        return std::nullopt;
    Patcher p(text);
    for (const Value Document::*section :
         {&Document::imports, &Document::common, &Document::root, &Document::variables, &Document::set,
          &Document::vars, &Document::samples, &Document::ros, &Document::memory})
        if (!p.value(before.*section, after.*section)) return std::nullopt;
    for (std::size_t i = 0; i < before.extra.size(); ++i)
        if (before.extra[i].key != after.extra[i].key ||
            !p.value(before.extra[i].value, after.extra[i].value))
            return std::nullopt;
    for (std::size_t i = 0; i < before.templates.size(); ++i) {
        const TemplateDecl &x = before.templates[i], &y = after.templates[i];
        if (x.comment != y.comment || x.builtin != y.builtin || !p.scalar(x.loc, false, x.name, y.name) ||
            !p.value(x.body, y.body))
            return std::nullopt;
    }
    for (std::size_t i = 0; i < before.nodes.size(); ++i) {
        const NodeDecl &x = before.nodes[i], &y = after.nodes[i];
        if (!p.scalar(x.loc, false, x.name, y.name) || !p.value(x.body, y.body)) return std::nullopt;
    }
    return p.result();
}

} // namespace tp
