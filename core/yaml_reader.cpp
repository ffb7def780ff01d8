#include "yaml_reader.h"

#include "build_progress.h"
#include "input_limits.h"
#include "name_index.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <istream>
#include <sstream>
#include <streambuf>
#include <string_view>

namespace tp {
namespace {

SourceLoc locOf(const YAML::Mark& m, const std::string* file) {
    if (m.line < 0) return {file, 0, 0};
    return {file, m.line + 1, m.column + 1};
}

// The text as a read-only stream buffer: yaml-cpp reads it in place, without a copy.
class TextBuf : public std::streambuf {
  public:
    explicit TextBuf(const std::string& s) {
        char* b = const_cast<char*>(s.data()); // never written: the get area only
        setg(b, b, b + s.size());
    }
};

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// ---- Where the characters of a scalar were written

// The characters of a tag after its `!` and of an anchor's name, as yaml-cpp scans them.
bool isTagChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           (c != '\0' && std::strchr("-!#;/?:@&=+$_.~*'()%", c) != nullptr);
}
bool isAnchorChar(std::string_view s, std::size_t i) {
    const char c = s[i];
    if (c == '\r') return i + 1 >= s.size() || s[i + 1] != '\n'; // `\r\n` is a break, a lone `\r` is not
    return c != '\0' && c != ' ' && c != '\t' && c != '\n' && std::strchr(",[]{}", c) == nullptr;
}

enum class Style { Plain, SingleQuoted, DoubleQuoted, Block };

// One character of a scalar as written: a raw one, or what an escape (`\t`, `''`) stands for.
struct SourceChar {
    std::int32_t line = 0; // 0-based, as yaml-cpp's marks
    std::int32_t column = 0;
    char c = 0;
    bool rawSpace = false; // a space, tab or line break as written: folding may drop or turn it
};

// Walks the source characters of one scalar in order, from its first character. It stops at the closing
// quote; for plain and block scalars the caller stops when the value is complete.
class SourceCursor {
  public:
    SourceCursor(std::string_view s, std::size_t pos, int line, int column, Style style)
        : s_(s), i_(pos), line_(line), col_(column), style_(style) {
        if (style_ == Style::SingleQuoted || style_ == Style::DoubleQuoted) {
            advance(); // the opening quote
        } else if (style_ == Style::Block) {
            while (i_ < s_.size() && s_[i_] != '\n') advance(); // indicator, chomping, comment
            if (i_ < s_.size()) advance();
        }
    }

    bool next(SourceChar& out) {
        if (pendingAt_ < pendingCount_) {
            out = {pendingLine_, pendingCol_, pending_[pendingAt_++], false};
            return true;
        }
        while (i_ < s_.size() && !done_) {
            const char c = s_[i_];
            if (style_ == Style::SingleQuoted && c == '\'') {
                if (i_ + 1 < s_.size() && s_[i_ + 1] == '\'') {
                    out = {line_, col_, '\'', false};
                    advance();
                    advance();
                    return true;
                }
                done_ = true;
                return false;
            }
            if (style_ == Style::DoubleQuoted && c == '"') {
                done_ = true;
                return false;
            }
            if (style_ == Style::DoubleQuoted && c == '\\') {
                if (i_ + 1 < s_.size() && (s_[i_ + 1] == '\n' || s_[i_ + 1] == '\r')) {
                    advance(); // an escaped line break stands for nothing
                    if (s_[i_] == '\r') advance();
                    if (i_ < s_.size() && s_[i_] == '\n') advance();
                    continue;
                }
                const int line = line_, col = col_;
                if (!escape()) {
                    done_ = true;
                    return false;
                }
                pendingLine_ = line;
                pendingCol_ = col;
                pendingAt_ = 1;
                out = {line, col, pending_[0], false};
                return true;
            }
            out = {line_, col_, c, isSpace(c)};
            advance();
            return true;
        }
        return false;
    }

  private:
    void advance() {
        // As yaml-cpp counts: only `\n` starts a line.
        if (s_[i_] == '\n') {
            ++line_;
            col_ = 0;
        } else {
            ++col_;
        }
        ++i_;
    }

    void putByte(char c) {
        pending_[0] = c;
        pendingCount_ = 1;
    }
    void put(std::uint32_t cp) { // UTF-8, as yaml-cpp writes an escaped code point
        pendingCount_ = 0;
        if (cp < 0x80) {
            pending_[pendingCount_++] = static_cast<char>(cp);
        } else if (cp < 0x800) {
            pending_[pendingCount_++] = static_cast<char>(0xC0 | (cp >> 6));
            pending_[pendingCount_++] = static_cast<char>(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            pending_[pendingCount_++] = static_cast<char>(0xE0 | (cp >> 12));
            pending_[pendingCount_++] = static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            pending_[pendingCount_++] = static_cast<char>(0x80 | (cp & 0x3F));
        } else {
            pending_[pendingCount_++] = static_cast<char>(0xF0 | (cp >> 18));
            pending_[pendingCount_++] = static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            pending_[pendingCount_++] = static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            pending_[pendingCount_++] = static_cast<char>(0x80 | (cp & 0x3F));
        }
    }

    // Decodes the escape at the backslash into pending_ and moves past it.
    bool escape() {
        advance(); // the backslash
        if (i_ >= s_.size()) return false;
        const char e = s_[i_];
        advance();
        int digits = 0;
        switch (e) {
        case '0':
            put(0);
            return true;
        case 'a':
            put(7);
            return true;
        case 'b':
            put(8);
            return true;
        case 't':
        case '\t':
            put(9);
            return true;
        case 'n':
            put(10);
            return true;
        case 'v':
            put(11);
            return true;
        case 'f':
            put(12);
            return true;
        case 'r':
            put(13);
            return true;
        case 'e':
            put(27);
            return true;
        case ' ':
        case '"':
        case '\'':
        case '/':
        case '\\':
            put(static_cast<unsigned char>(e));
            return true;
        case 'N': // yaml-cpp writes these two as single bytes, not as UTF-8
            putByte('\x85');
            return true;
        case '_':
            putByte('\xA0');
            return true;
        case 'L':
            put(0x2028);
            return true;
        case 'P':
            put(0x2029);
            return true;
        case 'x':
            digits = 2;
            break;
        case 'u':
            digits = 4;
            break;
        case 'U':
            digits = 8;
            break;
        default:
            return false;
        }
        std::uint32_t cp = 0;
        for (int k = 0; k < digits; ++k) {
            if (i_ >= s_.size()) return false;
            const char h = s_[i_];
            int d = h >= '0' && h <= '9'   ? h - '0'
                    : h >= 'a' && h <= 'f' ? h - 'a' + 10
                    : h >= 'A' && h <= 'F' ? h - 'A' + 10
                                           : -1;
            if (d < 0) return false;
            cp = cp * 16 + static_cast<std::uint32_t>(d);
            advance();
        }
        put(cp);
        return true;
    }

    std::string_view s_; // a view, so that a cursor can be copied to look ahead
    std::size_t i_;
    int line_, col_;
    Style style_;
    bool done_ = false;
    char pending_[4] = {};
    int pendingCount_ = 0, pendingAt_ = 0;
    int pendingLine_ = 0, pendingCol_ = 0;
};

// Adds "value character `i` is at (line, column)" (1-based) to `m`, merging it into the last span.
void putPosition(std::vector<TextSpan>& m, std::uint32_t i, int line, int column) {
    if (!m.empty()) {
        TextSpan& s = m.back();
        const std::uint32_t n = i - s.offset;
        if (line == s.line) {
            if (!s.fixed && column == s.column + static_cast<int>(n)) return;
            if (column == s.column && (s.fixed || n == 1)) {
                s.fixed = true;
                return;
            }
        }
    }
    m.push_back({i, line, column, false});
}

// Lines the value up with the characters written: each non-space character of the value is the next one
// written, with only spaces and line breaks (folded, indentation) skipped in between. A run of spaces in the
// value takes the escaped spaces (`\t`, `\n`, `\ `) written before the next non-space character, one each,
// and otherwise the spaces and line breaks written there, or stays where folding made it. Returns no map if
// the value and the text do not line up.
TextMap alignValue(const std::string& value, SourceCursor& cur) {
    std::vector<TextSpan> m;
    SourceChar t;
    bool have = cur.next(t);
    int lastLine = 0, lastCol = 0;
    std::vector<SourceChar> run; // the spaces written up to the next non-space character
    for (std::size_t k = 0; k < value.size();) {
        if (!isSpace(value[k])) {
            while (have && t.c != value[k]) {
                if (!t.rawSpace) return {};
                have = cur.next(t);
            }
            if (!have) return {};
            lastLine = t.line + 1;
            lastCol = t.column + 1;
            putPosition(m, static_cast<std::uint32_t>(k), lastLine, lastCol);
            have = cur.next(t);
            ++k;
            continue;
        }
        std::size_t end = k;
        while (end < value.size() && isSpace(value[end])) ++end;
        run.clear();
        while (have && isSpace(t.c)) {
            run.push_back(t);
            have = cur.next(t);
        }
        std::size_t escaped = 0;
        for (const SourceChar& r : run) escaped += r.rawSpace ? 0 : 1;
        if (escaped > end - k) return {};
        std::size_t r = 0; // the next of `run`; `escaped` of them from r on are escaped ones
        for (; k < end; ++k) {
            const SourceChar* at = nullptr;
            if (end - k <= escaped) { // as many spaces left as escaped ones: this one is the next of them
                while (run[r].rawSpace) ++r;
                at = &run[r++];
                --escaped;
            } else if (r < run.size() && run[r].rawSpace) {
                at = &run[r++];
            } else if (r < run.size()) { // made by folding, before an escaped space that comes later
                at = &run[r];
            } else if (have) { // made by folding where nothing is written
                at = &t;
            }
            if (at) {
                lastLine = at->line + 1;
                lastCol = at->column + 1;
            } else {
                ++lastCol;
            }
            putPosition(m, static_cast<std::uint32_t>(k), lastLine, lastCol);
        }
    }
    return TextMap(m);
}

// ---- Building the Value tree from yaml-cpp's events

// The keys of one map being read, for the duplicate check: a linear scan while the map is small, then an
// index of entry positions (the keys themselves stay in the entries).
class KeyIndex {
    struct KeyAt {
        const std::vector<Value::Entry>& entries;
        const std::string& operator()(std::size_t k) const { return entries[k].key; }
    };

  public:
    static constexpr std::size_t kLinearLimit = 16;

    // The index of the entry whose key is `key`, or -1.
    long find(const std::vector<Value::Entry>& entries, std::string_view key) {
        if (index_.size() == 0) {
            if (entries.size() < kLinearLimit) {
                for (std::size_t k = 0; k < entries.size(); ++k)
                    if (entries[k].key == key) return static_cast<long>(k);
                return -1;
            }
            for (std::size_t k = 0; k < entries.size(); ++k)
                index_.add(static_cast<std::uint32_t>(k), KeyAt{entries});
        }
        return index_.find(key, KeyAt{entries});
    }

    // The last entry was just added.
    void added(const std::vector<Value::Entry>& entries) {
        if (index_.size() > 0) index_.add(static_cast<std::uint32_t>(entries.size() - 1), KeyAt{entries});
    }

  private:
    NameIndex index_;
};

class Builder : public YAML::EventHandler {
  public:
    Builder(const std::string& text, const std::string* file) : text_(text), file_(file) {
        if (text_.rfind("\xEF\xBB\xBF", 0) == 0) bom_ = 3; // yaml-cpp's positions start after a BOM
        stack_.reserve(32);
    }

    Value& root() { return root_; }
    Diagnostics& diags() { return diags_; }

    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}

    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        deliver(Value::null(locOf(mark, file_)), anchor);
    }

    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        if (anchor >= anchors_.size() || !anchors_[anchor].done) {
            // yaml-cpp itself rejects an unknown anchor; this one is still being read: `&a [*a]`.
            error(locOf(mark, file_), "an alias cannot refer to a node that contains it");
            deliver(Value::null(locOf(mark, file_)), 0);
            return;
        }
        if (keyPosition()) {
            const Value& a = anchors_[anchor].value;
            if (a.isScalar())
                key(a.text(), a.loc);
            else
                badKey(a.loc);
            return;
        }
        // Every alias is a copy of its anchor's value: nested aliases (`&b [*a, *a, ...]`) grow the copies
        // exponentially (billion laughs), so what aliases copy in is counted against a limit.
        const std::size_t size = anchors_[anchor].size;
        const std::size_t limit = inputLimits().maxAliasNodes;
        if (aliasBudgetHit_ || size > limit - aliasNodes_) {
            if (!aliasBudgetHit_) diags_.error(locOf(mark, file_), aliasLimitMessage());
            aliasBudgetHit_ = true;
            deliver(Value::null(locOf(mark, file_)), 0);
            return;
        }
        aliasNodes_ += size;
        deliver(Value(anchors_[anchor].value), 0, size);
    }

    void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  const std::string& text) override {
        if ((++events_ & 4095) == 0) reportProgress(mark);
        const SourceLoc loc = locOf(mark, file_);
        if (keyPosition() && anchor == 0) {
            key(text, loc);
            return;
        }
        Value v = Value::scalar(text, loc);
        v.quoted = tag == "!";
        if (TextMap m = positions(mark, text); !m.empty()) v.setText(text, std::move(m));
        deliver(std::move(v), anchor);
    }

    void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        open(Value::list(locOf(mark, file_)), anchor);
    }
    void OnSequenceEnd() override { close(); }

    void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        open(Value::map(locOf(mark, file_)), anchor);
    }
    void OnMapEnd() override { close(); }

  private:
    // Every few thousand scalars: how far the reader is, and a stop when the build was cancelled.
    void reportProgress(const YAML::Mark& mark) {
        BuildProgress* p = currentProgress();
        if (!p) return;
        if (mark.pos >= 0)
            p->bytesRead.store(static_cast<std::uint64_t>(mark.pos), std::memory_order_relaxed);
        if (p->cancelled()) throw Cancelled{locOf(mark, file_)};
    }

  public:
    struct Cancelled {
        SourceLoc loc;
    };

  private:
    std::uint64_t events_ = 0;
    struct Frame {
        Value value;
        YAML::anchor_t anchor = 0;
        bool quiet = false;     // not kept (a key that is a list or map, a dropped value): no diagnostics
        bool haveKey = false;   // map: a key was read, its value comes next
        bool dropValue = false; // map: the pending key was a duplicate or not a text
        KeyIndex keys;
        std::size_t size = 1; // values in it, itself included (what an alias to it copies)
    };
    struct Anchor {
        Value value;
        std::size_t size = 0;
        bool done = false;
    };

    bool keyPosition() const {
        return !stack_.empty() && stack_.back().value.isMap() && !stack_.back().haveKey;
    }
    bool quiet() const {
        if (stack_.empty()) return false;
        const Frame& f = stack_.back();
        return f.quiet || (f.value.isMap() && (!f.haveKey || f.dropValue));
    }
    void error(const SourceLoc& loc, std::string message) {
        if (!quiet()) diags_.error(loc, std::move(message));
    }

    void open(Value v, YAML::anchor_t anchor) {
        const bool q = quiet();
        if (anchor != 0) anchorSlot(anchor).done = false;
        stack_.push_back({std::move(v), anchor, q, false, false, {}});
    }

    void close() {
        Frame f = std::move(stack_.back());
        stack_.pop_back();
        f.value.forgetReferences(); // complete: its copies (anchors, the expanded tree's) share its items
        if (keyPosition()) {
            remember(f.anchor, f.value, f.size);
            badKey(f.value.loc);
            return;
        }
        deliver(std::move(f.value), f.anchor, f.size);
    }

    Anchor& anchorSlot(YAML::anchor_t anchor) {
        if (anchor >= anchors_.size()) anchors_.resize(anchor + 1);
        return anchors_[anchor];
    }
    void remember(YAML::anchor_t anchor, const Value& v, std::size_t size) {
        if (anchor == 0) return;
        Anchor& a = anchorSlot(anchor);
        a.value = v;
        a.size = size;
        a.done = true;
    }

    // A key that is a text: checked for duplicates, added with a null value that its value replaces.
    void key(const std::string& text, const SourceLoc& loc) {
        Frame& f = stack_.back();
        auto& entries = f.value.entries();
        f.haveKey = true;
        f.dropValue = false;
        const long first = f.keys.find(entries, text);
        if (first >= 0) {
            error(loc, "duplicate key `" + text + "` (first written at line " +
                           std::to_string(entries[static_cast<std::size_t>(first)].keyLoc.line) +
                           "); the second is ignored");
            f.dropValue = true;
            return;
        }
        entries.push_back({text, loc, Value()});
        f.keys.added(entries);
    }

    void badKey(const SourceLoc& loc) {
        Frame& f = stack_.back();
        f.haveKey = true; // the error is about this map's key: reported unless the map itself is quiet
        f.dropValue = false;
        error(loc, "a map key must be a plain text, not a list or a map");
        f.dropValue = true;
    }

    void deliver(Value v, YAML::anchor_t anchor, std::size_t size = 1) {
        remember(anchor, v, size);
        if (stack_.empty()) {
            root_ = std::move(v);
            return;
        }
        Frame& f = stack_.back();
        f.size += size;
        if (f.value.isList()) {
            f.value.push(std::move(v));
            return;
        }
        if (!f.haveKey) { // a key that is null, or an anchored scalar
            if (v.isScalar())
                key(v.text(), v.loc);
            else
                badKey(v.loc);
            return;
        }
        if (!f.dropValue) f.value.entries().back().value = std::move(v);
        f.haveKey = false;
        f.dropValue = false;
    }

    // The position map of a scalar whose characters do not simply follow its first one; null otherwise.
    TextMap positions(const YAML::Mark& mark, const std::string& value) const {
        if (mark.pos < 0) return {};
        std::size_t p = static_cast<std::size_t>(mark.pos) + bom_;
        int line = mark.line, col = mark.column;
        bool moved = false;
        // Properties before the content (`!tag`, `&anchor`): the mark is theirs.
        auto step = [&] {
            if (text_[p] == '\n') {
                ++line;
                col = 0;
            } else {
                ++col;
            }
            ++p;
        };
        while (p < text_.size() && (text_[p] == '!' || text_[p] == '&')) {
            const bool tag = text_[p] == '!';
            step();
            if (tag && p < text_.size() && text_[p] == '<') { // verbatim: `!<tag:yaml.org,2002:str>`
                while (p < text_.size() && text_[p] != '>' && text_[p] != '\n') step();
                if (p < text_.size() && text_[p] == '>') step();
            }
            while (p < text_.size() && (tag ? isTagChar(text_[p]) : isAnchorChar(text_, p))) step();
            // Blanks, line breaks (a lone `\r` is not one for yaml-cpp: it starts the content), comments.
            while (p < text_.size()) {
                const char c = text_[p];
                if (c == ' ' || c == '\t' || c == '\n' ||
                    (c == '\r' && p + 1 < text_.size() && text_[p + 1] == '\n'))
                    step();
                else if (c == '#')
                    while (p < text_.size() && text_[p] != '\n') step();
                else
                    break;
            }
            moved = true;
        }
        if (p >= text_.size()) return {};
        const char c0 = text_[p];
        const bool oneLine = value.find('\n') == std::string::npos;
        Style style = Style::Plain;
        std::size_t from = p;
        if (c0 == '"' || c0 == '\'') {
            style = c0 == '"' ? Style::DoubleQuoted : Style::SingleQuoted;
            from = p + 1;
        } else if (c0 == '|' || c0 == '>') {
            style = Style::Block;
        }
        if (!moved && style != Style::Block && oneLine && text_.compare(from, value.size(), value) == 0 &&
            (style == Style::Plain ||
             (from + value.size() < text_.size() && text_[from + value.size()] == c0)))
            return {}; // written as it reads
        SourceCursor cur(text_, p, line, col, style);
        TextMap m = alignValue(value, cur);
        if (m.empty() && moved) { // at least from where the content starts, not from its tag
            const TextSpan start{0, line + 1, col + 1 + (from > p ? 1 : 0), false};
            m = TextMap(std::span<const TextSpan>(&start, 1));
        }
        return m;
    }

    const std::string& text_;
    const std::string* file_;
    std::size_t bom_ = 0;
    Diagnostics diags_; // kept only if the whole document parses (a syntax error is the only message)
    std::vector<Frame> stack_;
    std::vector<Anchor> anchors_;
    std::size_t aliasNodes_ = 0; // values copied in by aliases so far
    bool aliasBudgetHit_ = false;
    Value root_;
};

} // namespace

std::optional<Value> readYaml(const std::string& text, const std::string& fileName, Diagnostics& diags) {
    const std::string* file = internPath(fileName);
    try {
        TextBuf buf(text);
        std::istream in(&buf);
        YAML::Parser parser(in);
        Builder b(text, file);
        if (!parser.HandleNextDocument(b)) return Value::null({file, 0, 0});
        diags.append(b.diags());
        return std::move(b.root());
    } catch (const YAML::Exception& e) {
        diags.error(locOf(e.mark, file), "YAML syntax error: " + e.msg);
    } catch (const Builder::Cancelled& c) {
        diags.error(c.loc, kBuildCancelled);
    }
    return std::nullopt;
}

std::optional<std::string> readTextFile(const std::string& path, Diagnostics& diags) {
    const SourceLoc where{internPath(path), 0, 0};
    std::error_code ec;
    const std::filesystem::file_status st = std::filesystem::status(path, ec);
    if (std::filesystem::is_directory(st)) {
        diags.error(where, "is a directory, not a file");
        return std::nullopt;
    }
    // A device (/dev/zero), FIFO or socket could be read without end, or block: refused before opening.
    if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
        diags.error(where, "is not a regular file (a device, FIFO or socket): not read");
        return std::nullopt;
    }
    const std::uint64_t limit = inputLimits().maxFileBytes;
    auto tooLarge = [&](std::uint64_t size) {
        diags.error(where, "is " + describeBytes(size) + ", more than the limit of " + describeBytes(limit) +
                               " for one file (raise it with --max-file-size)");
    };
    if (const std::uintmax_t size = std::filesystem::file_size(path, ec); !ec && size > limit) {
        tooLarge(size);
        return std::nullopt;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        diags.error(where, "cannot open the file");
        return std::nullopt;
    }
    // Read in chunks up to the limit: the file may grow after it was measured.
    std::string text;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<std::size_t>(in.gcount()));
        if (text.size() > limit) {
            tooLarge(text.size());
            return std::nullopt;
        }
    }
    return text;
}

} // namespace tp
