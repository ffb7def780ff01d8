#include "yaml_emitter.h"

#include <algorithm>
#include <optional>
#include <string_view>

namespace tp {
namespace {

enum class Context { Block, Flow };

// Decodes the UTF-8 sequence at s[i] into cp; returns its length, or 0 when the bytes are not valid UTF-8
// (overlong forms and surrogates included), so that callers can keep such bytes as they are.
size_t decodeUtf8(std::string_view s, size_t i, char32_t& cp) {
    const auto lead = static_cast<unsigned char>(s[i]);
    const size_t len = lead < 0x80           ? 1
                       : (lead >> 5) == 0x6  ? 2
                       : (lead >> 4) == 0xE  ? 3
                       : (lead >> 3) == 0x1E ? 4
                                             : 0;
    if (len == 0 || i + len > s.size()) return 0;
    cp = len == 1 ? lead : lead & (0x7F >> len);
    for (size_t k = 1; k < len; ++k) {
        const auto c = static_cast<unsigned char>(s[i + k]);
        if ((c & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (c & 0x3F);
    }
    static constexpr char32_t kMinForLength[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMinForLength[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
    return len;
}

// Characters that YAML cannot hold literally (non-printable), or that a parser may take for a line break
// (NEL, LS, PS) or a byte-order mark. Tab and newline are here too: they would change a plain scalar.
bool needsEscape(char32_t cp) {
    return cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp <= 0x9F) || cp == 0x2028 || cp == 0x2029 ||
           cp == 0xFEFF || cp == 0xFFFE || cp == 0xFFFF;
}

// Invalid UTF-8 counts as not printable: it is then at least visibly quoted, though kept byte for byte.
bool allPrintable(std::string_view s) {
    for (size_t i = 0; i < s.size();) {
        char32_t cp = 0;
        const size_t len = decodeUtf8(s, i, cp);
        if (len == 0 || needsEscape(cp)) return false;
        i += len;
    }
    return true;
}

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

bool isNullWord(std::string_view s) {
    return s == "~" || s == "null" || s == "Null" || s == "NULL";
}

// A leading indicator would make the text a sequence entry, key, tag, anchor, alias, block scalar,
// quoted scalar, directive or reserved character instead of a plain scalar.
bool startsWithIndicator(std::string_view s) {
    constexpr std::string_view kIndicators = "-?:,[]{}#&*!|>'\"%@`";
    if (kIndicators.find(s.front()) == std::string_view::npos) return false;
    // `-1`, `-.5`: negative numbers read better plain, and a dash not followed by a space is no entry.
    const bool negativeNumber = s.front() == '-' && s.size() > 1 && (isDigit(s[1]) || s[1] == '.');
    return !negativeNumber;
}

bool isPlainSafe(std::string_view s, Context ctx) {
    if (s.empty() || isNullWord(s) || startsWithIndicator(s)) return false;
    // At column 0 these are document markers; quoting them everywhere keeps the rule simple.
    if (s.starts_with("---") || s.starts_with("...")) return false;
    if (s.front() == ' ' || s.back() == ' ' || s.back() == ':') return false;
    // `: ` would start a mapping value, ` #` a comment.
    if (s.find(": ") != std::string_view::npos || s.find(" #") != std::string_view::npos) return false;
    // In a flow list these end the scalar; yaml-cpp also stops at `?` there ("unknown token").
    if (ctx == Context::Flow && s.find_first_of(",[]{}?") != std::string_view::npos) return false;
    return allPrintable(s);
}

void appendHex(std::string& out, char32_t cp, int digits) {
    constexpr std::string_view kHex = "0123456789ABCDEF";
    for (int shift = (digits - 1) * 4; shift >= 0; shift -= 4) out += kHex[(cp >> shift) & 0xF];
}

// One character inside double quotes; `bytes` is its UTF-8 form, copied when no escape is needed.
void appendQuotedChar(std::string& out, std::string_view bytes, char32_t cp) {
    switch (cp) {
    case '"':
        out += "\\\"";
        return;
    case '\\':
        out += "\\\\";
        return;
    case '\n':
        out += "\\n";
        return;
    case '\t':
        out += "\\t";
        return;
    default:
        break;
    }
    if (!needsEscape(cp)) {
        out += bytes;
        return;
    }
    // \xNN is the code point U+00NN (not a byte), so it also covers the C1 controls.
    out += cp <= 0xFF ? "\\x" : "\\u";
    appendHex(out, cp, cp <= 0xFF ? 2 : 4);
}

std::string doubleQuoted(std::string_view s) {
    std::string out = "\"";
    for (size_t i = 0; i < s.size();) {
        char32_t cp = 0;
        const size_t len = decodeUtf8(s, i, cp);
        if (len == 0) {
            // YAML has no escape for a raw byte; copied as is, yaml-cpp reads it back unchanged.
            out += s[i++];
            continue;
        }
        appendQuotedChar(out, s.substr(i, len), cp);
        i += len;
    }
    out += '"';
    return out;
}

std::string scalarText(std::string_view s, Context ctx) {
    return isPlainSafe(s, ctx) ? std::string(s) : doubleQuoted(s);
}

// Display columns: one per code point, so that `é` does not push a flow list to block style early.
int columns(std::string_view s) {
    return static_cast<int>(std::count_if(
        s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

// yaml-cpp refuses an implicit (plain `key: value`) key whose text, from its first character to the
// `:`, is longer than 1,024 bytes, as YAML 1.2 allows; such a key is written explicitly: `? key` then `:
// value`.
constexpr size_t kMaxImplicitKeyBytes = 1000;

bool needsExplicitKey(std::string_view written) {
    return written.size() > kMaxImplicitKeyBytes;
}

bool isScalarList(const Value& list) {
    return std::all_of(list.items().begin(), list.items().end(),
                       [](const Value& v) { return v.isNull() || v.isScalar(); });
}

std::string flowList(const Value& list) {
    std::string out = "[";
    for (size_t i = 0; i < list.items().size(); ++i) {
        const Value& v = list.items()[i];
        if (i > 0) out += ", ";
        out += v.isNull() ? std::string("~") : scalarText(v.text(), Context::Flow);
    }
    out += ']';
    return out;
}

class Writer {
  public:
    explicit Writer(const EmitOptions& opt) : indent_(std::max(2, opt.indent)), width_(opt.flowListWidth) {}

    std::string block(const Value& v, int col) {
        if (v.isMap() && !v.entries().empty())
            writeEntries(v, col, false, false);
        else if (v.isList() && !v.items().empty())
            writeItems(v, col, false);
        else
            writeItem(v, col);
        return std::move(out_);
    }

    std::string entry(std::string_view key, const Value& value, int col) {
        pad(col);
        writeEntry(key, value, col);
        return std::move(out_);
    }

    std::string document(const Value& root) {
        if (root.isMap() && !root.entries().empty())
            writeEntries(root, 0, /*firstInline=*/false, /*blankBetween=*/true);
        else
            writeItem(root, 0);
        return std::move(out_);
    }

  private:
    // The one-line form of v (null, scalar, empty collection, or a scalar list that fits when it starts at
    // column `startCol`), or nothing when v needs lines of its own.
    std::optional<std::string> inlineForm(const Value& v, int startCol) const {
        switch (v.kind()) {
        case Value::Kind::Null:
            return "~";
        case Value::Kind::Scalar:
            return scalarText(v.text(), Context::Block);
        case Value::Kind::Map:
            if (v.entries().empty()) return "{}";
            return std::nullopt;
        case Value::Kind::List:
            if (v.items().empty()) return "[]";
            if (!isScalarList(v)) return std::nullopt;
            if (std::string flow = flowList(v); startCol + columns(flow) <= width_) return flow;
            return std::nullopt;
        }
        return std::nullopt;
    }

    void pad(int col) { out_.append(static_cast<size_t>(col), ' '); }

    // Map entries with keys at column `col`. firstInline: the first key goes where the line already is
    // (after a list dash), so that the other keys line up under it.
    void writeEntries(const Value& map, int col, bool firstInline, bool blankBetween) {
        for (size_t i = 0; i < map.entries().size(); ++i) {
            const Value::Entry& e = map.entries()[i];
            if (i > 0 && blankBetween) out_ += '\n';
            if (i > 0 || !firstInline) pad(col);
            writeEntry(e.key, e.value, col);
        }
    }

    // `key: value` where the line is already at column `col`.
    void writeEntry(std::string_view keyText, const Value& value, int col) {
        const std::string key = scalarText(keyText, Context::Block);
        if (needsExplicitKey(key)) {
            out_ += "? " + key + '\n';
            pad(col);
            out_ += ':';
            writeEntryValue(value, col, col + 1);
            return;
        }
        out_ += key;
        out_ += ':';
        writeEntryValue(value, col, col + columns(key) + 1);
    }

    // The value after `key:` (lineCol columns used so far): on the same line when it has an inline form,
    // else on the next lines one level deeper.
    void writeEntryValue(const Value& v, int col, int lineCol) {
        if (auto text = inlineForm(v, lineCol + 1)) {
            out_ += ' ';
            out_ += *text;
            out_ += '\n';
            return;
        }
        out_ += '\n';
        if (v.isMap())
            writeEntries(v, col + indent_, false, false);
        else
            writeItems(v, col + indent_, false);
    }

    // List items with dashes at column `col`; firstInline as for writeEntries (`- - a` for nested lists).
    void writeItems(const Value& list, int col, bool firstInline) {
        for (size_t i = 0; i < list.items().size(); ++i) {
            if (i > 0 || !firstInline) pad(col);
            out_ += '-';
            pad(indent_ - 1);
            writeItem(list.items()[i], col + indent_);
        }
    }

    // A value whose first line starts at column `col`, where the line's prefix (if any) is already written.
    void writeItem(const Value& v, int col) {
        if (auto text = inlineForm(v, col)) {
            out_ += *text;
            out_ += '\n';
            return;
        }
        if (v.isMap())
            writeEntries(v, col, true, false);
        else
            writeItems(v, col, true);
    }

    int indent_;
    int width_;
    std::string out_;
};

} // namespace

std::string emitYaml(const Value& root, const EmitOptions& opt) {
    return Writer(opt).document(root);
}

std::string emitScalar(const std::string& text) {
    return scalarText(text, Context::Block);
}

std::string emitFlow(const Value& v) {
    switch (v.kind()) {
    case Value::Kind::Null:
        return "~";
    case Value::Kind::Scalar:
        return scalarText(v.text(), Context::Flow);
    case Value::Kind::List: {
        std::string out = "[";
        for (std::size_t i = 0; i < v.items().size(); ++i) {
            if (i > 0) out += ", ";
            out += emitFlow(v.items()[i]);
        }
        return out + "]";
    }
    case Value::Kind::Map: {
        std::string out = "{";
        for (std::size_t i = 0; i < v.entries().size(); ++i) {
            const Value::Entry& e = v.entries()[i];
            if (i > 0) out += ", ";
            const std::string key = scalarText(e.key, Context::Flow);
            // `{a: }` reads as null too, but `~` says so.
            out += (needsExplicitKey(key) ? "? " + key + " : " : key + ": ") + emitFlow(e.value);
        }
        return out + "}";
    }
    }
    return "~";
}

std::string emitBlock(const Value& v, int col, const EmitOptions& opt) {
    return Writer(opt).block(v, col);
}

std::string emitEntry(std::string_view key, const Value& value, int col, const EmitOptions& opt) {
    return Writer(opt).entry(key, value, col);
}

} // namespace tp
