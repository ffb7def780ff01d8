#include "yaml_highlighter.h"

#include "colors.h"

#include <QRegularExpression>

namespace tp::ui {

namespace {

// What a line hands to the next one (QSyntaxHighlighter's block state).
struct LineState {
    int flow = 0;         // depth of open [ and {
    QChar quote;          // an open '…' or "…" scalar continues on the next line
    int blockIndent = -1; // inside a `|`/`>` scalar: the indentation of the line that opened it
};

int encode(const LineState& s) {
    const int quote = s.quote == u'\'' ? 1 : s.quote == u'"' ? 2 : 0;
    return std::min(s.flow, 255) | (quote << 8) | (std::min(s.blockIndent + 1, 0xfffff) << 10);
}

LineState decode(int v) {
    LineState s;
    if (v < 0) return s;
    s.flow = v & 0xff;
    const int quote = (v >> 8) & 3;
    s.quote = quote == 1 ? QChar(u'\'') : quote == 2 ? QChar(u'"') : QChar();
    s.blockIndent = (v >> 10) - 1;
    return s;
}

bool isFlowIndicator(QChar c) {
    return c == u',' || c == u'[' || c == u']' || c == u'{' || c == u'}';
}

// Just past the quote that closes a `quote` scalar, scanning from `from`; -1 when the line ends first.
int quoteEnd(const QString& text, int from, QChar quote) {
    for (int i = from; i < text.size(); ++i) {
        const QChar c = text[i];
        if (quote == u'"' && c == u'\\') {
            ++i;
        } else if (c == quote) {
            if (quote == u'\'' && i + 1 < text.size() && text[i + 1] == u'\'') {
                ++i; // '' is a quote inside '…'
                continue;
            }
            return i + 1;
        }
    }
    return -1;
}

QColor rgb(const char* hex) {
    return QColor(QString::fromLatin1(hex));
}

QTextCharFormat makeFormat(const QColor& color, bool bold = false, bool italic = false) {
    QTextCharFormat f;
    f.setForeground(color);
    if (bold) f.setFontWeight(QFont::Bold);
    if (italic) f.setFontItalic(true);
    return f;
}

} // namespace

YamlHighlighter::YamlHighlighter(QTextDocument* document) : QSyntaxHighlighter(document) {
    // Hues apart from each other and from the canvas's meanings: state words take the state colours
    // (darkened to read as text), templates the ABTM purple.
    formats_[Key] = makeFormat(rgb("#0451a5"));
    formats_[Comment] = makeFormat(rgb("#6f7a82"), false, true);
    formats_[String] = makeFormat(rgb("#a31515"));
    formats_[Number] = makeFormat(rgb("#098658"));
    formats_[Keyword] = makeFormat(rgb("#0000d0"), true);
    formats_[Success] = makeFormat(colors::state(State::Success).darker(160), true);
    formats_[Failure] = makeFormat(colors::state(State::Failure).darker(125), true);
    formats_[Running] = makeFormat(colors::state(State::Running).darker(130), true);
    formats_[Undefined] = makeFormat(colors::state(State::Undefined).darker(150), true);
    formats_[NodeType] = makeFormat(rgb("#795e26"), true);
    formats_[TemplatedType] = makeFormat(colors::templateAccent().darker(125), true);
    formats_[Substitution] = makeFormat(colors::templateAccent().darker(115));
    formats_[StateRef] = makeFormat(rgb("#267f99"));
    formats_[Anchor] = makeFormat(rgb("#b35c00"), false, true);
    formats_[DocumentMarker] = makeFormat(rgb("#808080"), true);
}

int YamlHighlighter::commentStart(const QString& line) {
    for (int i = 0; i < line.size(); ++i) {
        const QChar c = line[i];
        if (c == u'#' && (i == 0 || line[i - 1].isSpace())) return i;
        // A quote opens a scalar only where a token starts; `it's` is plain text.
        if ((c == u'"' || c == u'\'') &&
            (i == 0 || line[i - 1].isSpace() || isFlowIndicator(line[i - 1]) || line[i - 1] == u':')) {
            const int end = quoteEnd(line, i + 1, c);
            if (end < 0) return -1;
            i = end - 1;
        }
    }
    return -1;
}

void YamlHighlighter::overlay(int start, int length, Kind kind) {
    for (int i = start; i < start + length; ++i) {
        QTextCharFormat f = format(i);
        f.merge(formats_[kind]);
        setFormat(i, 1, f);
    }
}

void YamlHighlighter::highlightBlock(const QString& text) {
    LineState s = decode(previousBlockState());
    const int n = static_cast<int>(text.size());
    int indent = 0;
    while (indent < n && text[indent] == u' ') ++indent;

    if (s.blockIndent >= 0) {
        // A block scalar runs while lines are blank or indented deeper than the line that opened it.
        if (indent == n || indent > s.blockIndent) {
            setFormat(0, n, formats_[String]);
            setCurrentBlockState(encode(s));
            return;
        }
        s.blockIndent = -1;
    }

    int i = 0;
    if (!s.quote.isNull()) {
        const int end = quoteEnd(text, 0, s.quote);
        setFormat(0, end < 0 ? n : end, formats_[String]);
        if (end < 0) {
            setCurrentBlockState(encode(s));
            return;
        }
        s.quote = QChar();
        i = end;
    }

    if (i == 0 && s.flow == 0) {
        if ((text.startsWith(QLatin1String("---")) || text.startsWith(QLatin1String("..."))) &&
            (n == 3 || text[3].isSpace())) {
            setFormat(0, 3, formats_[DocumentMarker]);
            i = 3;
        } else if (text.startsWith(u'%')) { // %YAML, %TAG
            const int c = commentStart(text);
            setFormat(0, c < 0 ? n : c, formats_[DocumentMarker]);
            i = c < 0 ? n : c;
        }
    }

    auto spaceOrEnd = [&](int at) { return at >= n || text[at].isSpace(); };
    while (i < n) {
        const QChar c = text[i];
        if (c.isSpace()) {
            ++i;
        } else if (c == u'#' && (i == 0 || text[i - 1].isSpace())) {
            setFormat(i, n - i, formats_[Comment]);
            break;
        } else if ((c == u'-' || c == u'?') && s.flow == 0 && spaceOrEnd(i + 1)) {
            ++i; // a sequence entry or a complex key
        } else if (c == u':' && (spaceOrEnd(i + 1) || (s.flow > 0 && isFlowIndicator(text[i + 1])))) {
            ++i;
        } else if (c == u'[' || c == u'{') {
            ++s.flow;
            ++i;
        } else if (c == u']' || c == u'}') {
            s.flow = std::max(0, s.flow - 1);
            ++i;
        } else if (c == u',') {
            ++i;
        } else if (c == u'&' || c == u'*' || c == u'!') {
            int j = i + 1;
            while (j < n && !text[j].isSpace() && !(s.flow > 0 && isFlowIndicator(text[j]))) ++j;
            setFormat(i, j - i, formats_[Anchor]);
            i = j;
        } else if ((c == u'|' || c == u'>') && s.flow == 0) {
            // The header (`|`, `>-`, `|2+`, …); the scalar itself is on the following lines.
            int j = i + 1;
            while (j < n && (text[j].isDigit() || text[j] == u'-' || text[j] == u'+')) ++j;
            setFormat(i, j - i, formats_[Anchor]);
            s.blockIndent = indent;
            i = j;
        } else if (c == u'"' || c == u'\'') {
            const int end = quoteEnd(text, i + 1, c);
            if (end < 0) {
                setFormat(i, n - i, formats_[String]);
                s.quote = c;
                break;
            }
            int k = end;
            while (k < n && text[k] == u' ') ++k;
            setFormat(i, end - i, formats_[k < n && text[k] == u':' ? Key : String]);
            i = end;
        } else {
            // A plain scalar: up to `: `, ` #`, or (inside [ ] and { }) a flow indicator.
            int j = i;
            while (j < n) {
                const QChar d = text[j];
                if (d == u':' && (spaceOrEnd(j + 1) || (s.flow > 0 && isFlowIndicator(text[j + 1])))) break;
                if (d == u'#' && text[j - 1].isSpace()) break;
                if (s.flow > 0 && isFlowIndicator(d)) break;
                ++j;
            }
            int end = j;
            while (end > i && text[end - 1].isSpace()) --end;
            if (j < n && text[j] == u':') {
                setFormat(i, end - i, formats_[Key]);
                // `$name:` and `~mask:` are keys that a template substitutes.
                static const QRegularExpression sub(QStringLiteral("[$~][A-Za-z_]\\w*"));
                for (auto it = sub.globalMatch(QStringView(text).mid(i, end - i)); it.hasNext();) {
                    const auto m = it.next();
                    overlay(i + static_cast<int>(m.capturedStart()), static_cast<int>(m.capturedLength()),
                            Substitution);
                }
            } else {
                highlightValue(i, end - i, text);
            }
            i = j;
        }
    }
    setCurrentBlockState(encode(s));
}

void YamlHighlighter::highlightValue(int start, int length, const QString& text) {
    const QStringView v = QStringView(text).mid(start, length);
    static const QRegularExpression number(QStringLiteral(
        "^(?:[-+]?(?:\\d[\\d_]*(?:\\.\\d*)?|\\.\\d+)(?:[eE][-+]?\\d+)?|0x[0-9a-fA-F]+|0o[0-7]+|"
        "[-+]?\\.(?:inf|Inf|INF)|\\.(?:nan|NaN|NAN))$"));
    static const QRegularExpression keyword(QStringLiteral("^(?:true|false|yes|no|on|off|null|~|default)$"),
                                            QRegularExpression::CaseInsensitiveOption);
    static const QRegularExpression nodeType(
        QStringLiteral("^(?:sequence|selector|fallback|skipper|rssequence|parallel|action|condition)$"));
    static const QRegularExpression templated(QStringLiteral("^(?:t|template)/\\S+$"));

    auto whole = [&](Kind k) { setFormat(start, length, formats_[k]); };
    if (v == u"S" || v == u"SUCCESS")
        whole(Success);
    else if (v == u"F" || v == u"FAILURE" || v == u"FAILED")
        whole(Failure);
    else if (v == u"R" || v == u"RUNNING")
        whole(Running);
    else if (v == u"U" || v == u"UNDEFINED")
        whole(Undefined);
    else if (number.match(v).hasMatch())
        whole(Number);
    else if (keyword.match(v).hasMatch())
        whole(Keyword);
    else if (nodeType.match(v).hasMatch())
        whole(NodeType);
    else if (templated.match(v).hasMatch()) {
        whole(TemplatedType);
        highlightInner(start, length, text); // t/$kind
    } else
        highlightInner(start, length, text);
}

// The parts of an expression (`__STATE__$child = SUCCESS`, `x >= 1.5`) that mean something to the tree.
void YamlHighlighter::highlightInner(int start, int length, const QString& text) {
    static const QRegularExpression parts(QStringLiteral(
        "(__STATE__[\\w$~]*)|([$~][A-Za-z_]\\w*)|\\b(SUCCESS|FAILURE|FAILED|RUNNING|UNDEFINED)\\b|"
        "(?<![\\w.$~])(\\d+(?:\\.\\d+)?(?:[eE][-+]?\\d+)?)(?![\\w.])|\\b(true|false)\\b"));
    static const QRegularExpression sub(QStringLiteral("[$~][A-Za-z_]\\w*"));
    for (auto it = parts.globalMatch(QStringView(text).mid(start, length)); it.hasNext();) {
        const auto m = it.next();
        const int at = start + static_cast<int>(m.capturedStart());
        const int len = static_cast<int>(m.capturedLength());
        if (m.capturedLength(1) > 0) {
            setFormat(at, len, formats_[StateRef]);
            for (auto s = sub.globalMatch(m.capturedView(1)); s.hasNext();) {
                const auto sm = s.next();
                overlay(at + static_cast<int>(sm.capturedStart()), static_cast<int>(sm.capturedLength()),
                        Substitution);
            }
        } else if (m.capturedLength(2) > 0) {
            overlay(at, len, Substitution);
        } else if (m.capturedLength(3) > 0) {
            const QStringView w = m.capturedView(3);
            setFormat(at, len,
                      formats_[w == u"SUCCESS"     ? Success
                               : w == u"RUNNING"   ? Running
                               : w == u"UNDEFINED" ? Undefined
                                                   : Failure]);
        } else if (m.capturedLength(4) > 0) {
            setFormat(at, len, formats_[Number]);
        } else {
            setFormat(at, len, formats_[Keyword]);
        }
    }
}

} // namespace tp::ui
