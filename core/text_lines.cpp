#include "text_lines.h"

#include <algorithm>

namespace tp {

namespace {

bool isPlainEnd(char c) {
    return c == '\n' || c == '\r' || c == ',' || c == ']' || c == '}' || c == ':' || c == ' ' || c == '\t' ||
           c == '#';
}

} // namespace

TextLines::TextLines(const std::string& text) : text_(text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') {
            if (i > 0 && text[i - 1] == '\r' && starts_.size() == 1) eol_ = "\r\n";
            if (i + 1 < text.size()) starts_.push_back(i + 1);
        }
}

std::size_t TextLines::lineEnd(std::size_t line) const {
    std::size_t e = nextLine(line);
    if (e > starts_[line] && text_[e - 1] == '\n') --e;
    if (e > starts_[line] && text_[e - 1] == '\r') --e;
    return e;
}

std::size_t TextLines::nextLine(std::size_t line) const {
    return line + 1 < starts_.size() ? starts_[line + 1] : text_.size();
}

std::size_t TextLines::lineOf(std::size_t offset) const {
    return static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), offset) -
                                    starts_.begin()) -
           1;
}

int TextLines::indent(std::size_t line) const {
    std::size_t o = starts_[line];
    const std::size_t end = lineEnd(line);
    while (o < end && text_[o] == ' ') ++o;
    return static_cast<int>(o - starts_[line]);
}

bool TextLines::isBlank(std::size_t line) const {
    const std::size_t end = lineEnd(line);
    for (std::size_t o = starts_[line]; o < end; ++o)
        if (text_[o] != ' ' && text_[o] != '\t') return false;
    return true;
}

bool TextLines::isComment(std::size_t line) const {
    const std::size_t o = skipSpaces(starts_[line]);
    return o < lineEnd(line) && text_[o] == '#';
}

bool TextLines::startsWithDash(std::size_t line) const {
    const std::size_t o = skipSpaces(starts_[line]);
    const std::size_t end = lineEnd(line);
    return o < end && text_[o] == '-' && (o + 1 == end || text_[o + 1] == ' ' || text_[o + 1] == '\t');
}

std::optional<std::size_t> TextLines::offset(const SourceLoc& l) const {
    if (!l.known() || l.column < 1 || static_cast<std::size_t>(l.line) > starts_.size()) return std::nullopt;
    const std::size_t o =
        starts_[static_cast<std::size_t>(l.line) - 1] + static_cast<std::size_t>(l.column - 1);
    return o <= text_.size() ? std::optional<std::size_t>(o) : std::nullopt;
}

std::size_t TextLines::skipSpaces(std::size_t o) const {
    while (o < text_.size() && (text_[o] == ' ' || text_[o] == '\t')) ++o;
    return o;
}

std::optional<std::pair<std::size_t, Quote>> TextLines::scalarSpan(std::size_t o,
                                                                   const std::string& was) const {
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

std::optional<std::size_t> TextLines::flowEnd(std::size_t o) const {
    if (o >= text_.size() || (text_[o] != '[' && text_[o] != '{')) return std::nullopt;
    int depth = 0;
    for (std::size_t i = o; i < text_.size(); ++i) {
        const char c = text_[i];
        if (c == '[' || c == '{') {
            ++depth;
        } else if (c == ']' || c == '}') {
            if (--depth == 0) return i + 1;
        } else if (c == '"' || c == '\'') {
            // A quote only starts a scalar where a scalar may start (`a'b` is plain).
            const char before = text_[text_.find_last_not_of(" \t\r\n", i - 1)];
            if (before != '[' && before != '{' && before != ',' && before != ':') continue;
            for (++i; i < text_.size(); ++i) {
                if (c == '"' && text_[i] == '\\') {
                    ++i;
                } else if (text_[i] == c) {
                    if (c == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'')
                        ++i;
                    else
                        break;
                }
            }
        } else if (c == '#' && (text_[i - 1] == ' ' || text_[i - 1] == '\t' || text_[i - 1] == '\n')) {
            while (i < text_.size() && text_[i] != '\n') ++i; // a comment inside a flow over lines
        }
    }
    return std::nullopt;
}

std::optional<std::size_t> TextLines::nullWordEnd(std::size_t o) const {
    for (const char* w : {"~", "null", "Null", "NULL"}) {
        const std::string word(w);
        if (text_.compare(o, word.size(), word) == 0) {
            const std::size_t end = o + word.size();
            if (end >= text_.size() || isPlainEnd(text_[end])) return end;
        }
    }
    return std::nullopt;
}

std::size_t TextLines::regionEnd(std::size_t from, int col, bool dashContinues) const {
    std::size_t last = from;
    for (std::size_t l = from + 1; l < starts_.size(); ++l) {
        if (isBlank(l)) continue;
        const int in = indent(l);
        if (isComment(l)) {
            if (in > col) last = l; // deeper comments at its end are its own
            continue;
        }
        if (in < col || (in == col && !(dashContinues && startsWithDash(l)))) break;
        last = l;
    }
    return last;
}

std::size_t TextLines::attachedStart(std::size_t line, int col, bool fileHeader) const {
    std::size_t first = line;
    while (first > 0 && isComment(first - 1) && indent(first - 1) >= col) --first;
    if (fileHeader && first == 0 && col == 0) return line;
    // Deeper comments after the body of what is above are its own (regionEnd), not this line's.
    std::size_t above = first;
    while (above > 0 && isBlank(above - 1)) --above;
    if (above > 0 && isContent(above - 1) && indent(above - 1) > col)
        while (first < line && indent(first) > col) ++first;
    return first;
}

bool TextLines::startsLine(std::size_t o) const {
    for (std::size_t i = starts_[lineOf(o)]; i < o; ++i)
        if (text_[i] != ' ' && text_[i] != '\t') return false;
    return true;
}

std::optional<TextLines::BlockHeader> TextLines::blockHeader(std::size_t o) const {
    if (o >= text_.size() || (text_[o] != '|' && text_[o] != '>')) return std::nullopt;
    BlockHeader h;
    h.style = text_[o];
    std::size_t i = o + 1;
    if (i < text_.size() && (text_[i] == '-' || text_[i] == '+')) h.chomp = text_[i++];
    if (h.chomp == '+' || (i < text_.size() && text_[i] >= '1' && text_[i] <= '9')) return std::nullopt;
    const std::size_t rest = skipSpaces(i);
    if (rest < lineEnd(lineOf(o)) && (text_[rest] != '#' || rest == i)) return std::nullopt;
    h.end = i;
    return h;
}

std::pair<std::size_t, std::size_t> TextLines::blockLines(std::size_t headerLine, int parentCol) const {
    std::size_t first = headerLine + 1;
    while (first < starts_.size() && isBlank(first)) ++first;
    if (first >= starts_.size() || indent(first) <= parentCol) return {headerLine + 1, headerLine};
    const int in = indent(first);
    std::size_t last = first;
    for (std::size_t l = first + 1; l < starts_.size(); ++l) {
        if (isBlank(l)) continue;
        if (indent(l) < in) break;
        last = l;
    }
    return {first, last};
}

std::optional<std::pair<std::size_t, std::size_t>> TextLines::blockScalarSpan(std::size_t o,
                                                                              int parentCol) const {
    const std::optional<BlockHeader> h = blockHeader(o);
    if (!h) return std::nullopt;
    const std::size_t line = lineOf(o);
    const auto [first, last] = blockLines(line, parentCol);
    return std::make_pair(h->end, lineEnd(first > last ? line : last));
}

std::size_t TextLines::plainLineEnd(std::size_t o) const {
    std::size_t e = lineEnd(lineOf(o));
    for (std::size_t i = o; i < e; ++i)
        if (text_[i] == '#' && i > o && (text_[i - 1] == ' ' || text_[i - 1] == '\t')) e = i;
    while (e > o && (text_[e - 1] == ' ' || text_[e - 1] == '\t')) --e;
    return e;
}

std::optional<ScalarLines> TextLines::scalarLines(std::size_t o, int parentCol,
                                                  const std::string& was) const {
    if (o >= text_.size()) return std::nullopt;
    ScalarLines s;
    std::string read;
    if (const std::optional<BlockHeader> h = blockHeader(o)) {
        s.style = h->style;
        s.chomp = h->chomp;
        const auto [first, last] = blockLines(lineOf(o), parentCol);
        if (first > last) return std::nullopt;
        const int in = indent(first);
        s.indent.assign(static_cast<std::size_t>(in), ' ');
        for (std::size_t l = first; l <= last; ++l) {
            const std::size_t b = std::min(starts_[l] + static_cast<std::size_t>(in), lineEnd(l));
            if (s.style == '>' && (isBlank(l) || indent(l) != in)) return std::nullopt; // folding rules
            s.lines.emplace_back(b, lineEnd(l));
            if (l > first) read += s.style == '|' ? '\n' : ' ';
            read.append(text_, b, lineEnd(l) - b);
        }
        if (s.chomp != '-') read += '\n';
    } else {
        if (text_[o] == '"' || text_[o] == '\'' || text_[o] == '[' || text_[o] == '{') return std::nullopt;
        // Plain: line after line until the text is read.
        std::size_t at = o;
        for (std::size_t l = lineOf(o);;) {
            const std::size_t e = plainLineEnd(at);
            if (e == at) return std::nullopt;
            if (!s.lines.empty()) read += ' ';
            read.append(text_, at, e - at);
            s.lines.emplace_back(at, e);
            if (read.size() >= was.size() || ++l >= starts_.size() || !isContent(l)) break;
            at = skipSpaces(starts_[l]);
            if (s.lines.size() == 1) s.indent = text_.substr(starts_[l], at - starts_[l]);
        }
        if (s.lines.size() < 2) return std::nullopt;
    }
    if (read != was) return std::nullopt;
    return s;
}

} // namespace tp
