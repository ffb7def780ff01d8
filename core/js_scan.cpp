#include "js_scan.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace tp {

namespace {

struct Token {
    enum Kind { Ident, Number, String, Punct, Comment } kind;
    std::string_view text;
    int offset;
};

bool identStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '$';
}
bool identPart(char c) {
    return identStart(c) || std::isdigit(static_cast<unsigned char>(c));
}

// Longest first, so that `===` is not read as `==` then `=`.
constexpr std::array<std::string_view, 27> kPuncts = {
    ">>>=", "===", "!==", "**=", "<<=", ">>=", ">>>", "&&=", "||=", "==", "!=", "<=", ">=", "&&",
    "||",   "+=",  "-=",  "*=",  "/=",  "%=",  "&=",  "|=",  "^=",  "++", "--", "=>", ":="};

std::vector<Token> tokenize(std::string_view s) {
    std::vector<Token> out;
    out.reserve(s.size() / 2 + 1); // one allocation: every expression of a file is tokenized once
    std::size_t i = 0;
    while (i < s.size()) {
        const char c = s[i];
        const int at = static_cast<int>(i);
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (identStart(c)) {
            std::size_t j = i + 1;
            while (j < s.size() && identPart(s[j])) ++j;
            out.push_back({Token::Ident, s.substr(i, j - i), at});
            i = j;
        } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                   (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
            std::size_t j = i + 1;
            while (j < s.size() && (identPart(s[j]) || s[j] == '.' ||
                                    ((s[j] == '+' || s[j] == '-') && (s[j - 1] == 'e' || s[j - 1] == 'E'))))
                ++j;
            out.push_back({Token::Number, s.substr(i, j - i), at});
            i = j;
        } else if (c == '\'' || c == '"' || c == '`') {
            std::size_t j = i + 1;
            while (j < s.size() && s[j] != c) j += s[j] == '\\' ? 2 : 1;
            j = std::min(j + 1, s.size());
            out.push_back({Token::String, s.substr(i, j - i), at});
            i = j;
        } else if (c == '/' && i + 1 < s.size() && (s[i + 1] == '/' || s[i + 1] == '*')) {
            std::size_t j = s[i + 1] == '/' ? s.find('\n', i) : s.find("*/", i + 2);
            j = j == std::string_view::npos ? s.size() : j + (s[i + 1] == '/' ? 0 : 2);
            out.push_back({Token::Comment, s.substr(i, j - i), at});
            i = j;
        } else {
            std::size_t len = 1;
            for (std::string_view p : kPuncts)
                if (p[0] == c && s.substr(i, p.size()) == p) {
                    len = p.size();
                    break;
                }
            out.push_back({Token::Punct, s.substr(i, len), at});
            i += len;
        }
    }
    return out;
}

bool isKeyword(std::string_view w) {
    static constexpr std::array<std::string_view, 17> kw = {
        "var",    "let", "const", "for",        "while", "if",     "else",  "function", "return",
        "typeof", "new", "in",    "instanceof", "do",    "switch", "break", "continue"};
    return std::find(kw.begin(), kw.end(), w) != kw.end();
}

bool isAssignOp(std::string_view p) {
    return p == "=" || (p.size() >= 2 && p.back() == '=' && p != "==" && p != "!=" && p != "<=" &&
                        p != ">=" && p != "===" && p != "!==");
}

bool precededByDot(const std::vector<Token>& t, std::size_t i) {
    return i > 0 && t[i - 1].text == ".";
}

// Whether token i follows an operand (a name, a number, a string, a closing bracket): a `!` there is binary.
bool afterOperand(const std::vector<Token>& t, std::size_t i) {
    if (i == 0) return false;
    const Token& p = t[i - 1];
    return (p.kind == Token::Ident && !isKeyword(p.text)) || p.kind == Token::Number ||
           p.kind == Token::String || p.text == ")" || p.text == "]";
}

} // namespace

SyntaxHint syntaxHint(std::string_view text, bool condition) {
    const std::vector<Token> t = tokenize(text);
    SyntaxHint shared, strong;
    auto note = [](SyntaxHint& h, SyntaxHint::Kind k, const Token& tok, std::string what) {
        if (h.kind != SyntaxHint::None) return;
        h = {k, tok.offset, std::move(what)};
    };
    for (std::size_t i = 0; i < t.size(); ++i) {
        const Token& tok = t[i];
        const std::string_view p = tok.text;
        switch (tok.kind) {
        case Token::String:
            note(strong, SyntaxHint::JsOnly, tok, std::string(1, p[0]));
            break;
        case Token::Comment:
            note(strong, SyntaxHint::JsOnly, tok, std::string(p.substr(0, 2)));
            break;
        case Token::Ident:
            if (isKeyword(p) && !precededByDot(t, i))
                note(strong, SyntaxHint::JsOnly, tok, std::string(p));
            else if (i + 1 < t.size() && t[i + 1].text == "(") {
                // The whole callee, `Math.floor(` rather than `floor(`.
                std::size_t from = i;
                while (from >= 2 && t[from - 1].text == "." && t[from - 2].kind == Token::Ident) from -= 2;
                const std::size_t begin = static_cast<std::size_t>(t[from].offset);
                const std::size_t end = static_cast<std::size_t>(tok.offset) + p.size();
                note(strong, SyntaxHint::JsOnly, t[from], std::string(text.substr(begin, end - begin)) + "(");
            }
            break;
        case Token::Number:
            break;
        case Token::Punct:
            if (p == "==" || p == "!=" || p == "&&" || p == "||")
                note(shared, SyntaxHint::Shared, tok, std::string(p));
            else if (p == ":=" || p == "&" || p == "|" || (p == "=" && condition) ||
                     (p == "!" && afterOperand(t, i)))
                note(strong, SyntaxHint::NumericOnly, tok,
                     std::string(p)); // binary `!` is the calculator's ≠
            else if (p == "===" || p == "!==" || p == "++" || p == "--" || p == "{" || p == "[" ||
                     (p == ";" && condition) || (isAssignOp(p) && p != "="))
                note(strong, SyntaxHint::JsOnly, tok, std::string(p));
            break;
        }
    }
    return strong.kind != SyntaxHint::None ? strong : shared;
}

std::vector<std::string> assignedGlobals(std::string_view text) {
    const std::vector<Token> t = tokenize(text);
    std::vector<std::string> locals, out;
    // `var a = 1, b = f(x, y);` declares a and b: the names after the keyword and after each comma that
    // is not inside brackets, up to the end of the statement.
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        if (t[i].kind != Token::Ident || (t[i].text != "var" && t[i].text != "let" && t[i].text != "const"))
            continue;
        int depth = 0;
        bool expectName = true;
        for (std::size_t j = i + 1; j < t.size(); ++j) {
            const std::string_view p = t[j].text;
            if (p == "(" || p == "[" || p == "{")
                ++depth;
            else if (p == ")" || p == "]" || p == "}") {
                if (--depth < 0) break;
            } else if (depth == 0 && p == ";")
                break;
            else if (depth == 0 && p == ",")
                expectName = true;
            else if (expectName && t[j].kind == Token::Ident) {
                locals.emplace_back(p);
                expectName = false;
            } else if (t[j].kind != Token::Comment) {
                expectName = false;
            }
        }
    }
    auto add = [&](std::string_view name) {
        std::string n(name);
        if (isKeyword(n) || std::find(locals.begin(), locals.end(), n) != locals.end()) return;
        if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(std::move(n));
    };
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i].kind != Token::Ident || precededByDot(t, i)) continue;
        // Only the name itself: `a.b = 1` assigns a member of `a`, which must exist already (else, as in
        // ABTM-2, a ReferenceError tells so).
        const std::size_t j = i + 1;
        const bool member = j < t.size() && (t[j].text == "." || t[j].text == "[");
        const bool prefixed = i > 0 && (t[i - 1].text == "++" || t[i - 1].text == "--");
        const bool assigned = j < t.size() && t[j].kind == Token::Punct &&
                              (isAssignOp(t[j].text) || t[j].text == "++" || t[j].text == "--");
        if (!member && (assigned || prefixed)) add(t[i].text);
    }
    return out;
}

std::vector<std::string> stateMentions(std::string_view text) {
    std::vector<std::string> out;
    for (const Token& tok : tokenize(text))
        if (tok.kind == Token::Ident && tok.text.substr(0, 9) == "__STATE__" && tok.text.size() > 9 &&
            std::find(out.begin(), out.end(), tok.text) == out.end())
            out.emplace_back(tok.text);
    return out;
}

bool mayAssign(std::string_view text) {
    for (const Token& tok : tokenize(text))
        if (tok.kind == Token::Punct && (isAssignOp(tok.text) || tok.text == "++" || tok.text == "--"))
            return true;
    return false;
}

} // namespace tp
