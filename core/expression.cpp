#include "expression.h"

#include "expression_lowering.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <iterator>

namespace tp {

namespace {

// Both the deepest nesting of parentheses and the largest evaluation stack: eval keeps its stack in a
// fixed local array of this size, so deeper expressions are rejected when compiled.
constexpr int kMaxDepth = 64;

// The parser stops at the first error; it is carried out by this exception and becomes an ExprDiag.
struct SyntaxError {
    int column;
    std::string message;
};

// ---- The interpreter, shared by eval and by constant folding so both compute exactly the same values.

// Branch-free (setcc + convert): condition values change from tick to tick and would defeat prediction.
inline double truth(bool b) {
    return static_cast<double>(b);
}

// The stack keeps its top in a register. A push first saves the old top (0 at the start) into the array,
// so a program whose stack is at most kMaxDepth deep writes at most kMaxDepth entries.
inline double run(const Instr* ip, const Instr* end, const double* memory) {
    std::array<double, kMaxDepth> stack;
    double* sp = stack.data();
    double top = 0;
    for (; ip != end; ++ip) {
        switch (ip->op) {
        case Op::Const:
            *sp++ = top;
            top = ip->value;
            break;
        case Op::Load:
            *sp++ = top;
            top = memory[ip->slot];
            break;
        case Op::Neg:
            top = -top;
            break;
        case Op::Not:
            top = truth(top == 0);
            break;
        case Op::Add:
            top = *--sp + top;
            break;
        case Op::Sub:
            top = *--sp - top;
            break;
        case Op::Mul:
            top = *--sp * top;
            break;
        case Op::Div:
            top = *--sp / top;
            break;
        case Op::Eq:
            top = truth(*--sp == top);
            break;
        case Op::Ne:
            top = truth(*--sp != top);
            break;
        case Op::Lt:
            top = truth(*--sp < top);
            break;
        case Op::Gt:
            top = truth(*--sp > top);
            break;
        case Op::Le:
            top = truth(*--sp <= top);
            break;
        case Op::Ge:
            top = truth(*--sp >= top);
            break;
        case Op::And: {
            const double a = *--sp;
            top = truth((a != 0) & (top != 0));
            break;
        }
        case Op::Or: {
            const double a = *--sp;
            top = truth((a != 0) | (top != 0));
            break;
        }
        }
    }
    return top;
}

int stackEffect(Op op) {
    switch (op) {
    case Op::Const:
    case Op::Load:
        return 1;
    case Op::Neg:
    case Op::Not:
        return 0;
    default:
        return -1;
    }
}

// ---- Tokens

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
bool isIdentStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool isIdentChar(char c) {
    return isIdentStart(c) || isDigit(c) || c == '.';
}
bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

enum class Tok : std::uint8_t { End, Number, Ident, LParen, RParen, Operator };

// Precedence levels of binary operators, lowest first; unary operators bind tighter than all of them.
constexpr int kLogicLevel = 0;
constexpr int kUnaryLevel = 4;

struct Token {
    Tok kind = Tok::End;
    std::string_view text;
    int column = 1;
    Op op = Op::Const; // Operator: the binary operation (`!` is binary not-equal)
    int level = 0;     // Operator: precedence level
    double number = 0; // Number
};

struct Punctuation {
    std::string_view text;
    Op op;
    int level;
};

// Two-character spellings first, so the longest match wins.
constexpr Punctuation kOperators[] = {
    {"&&", Op::And, 0}, {"||", Op::Or, 0}, {"==", Op::Eq, 1}, {"!=", Op::Ne, 1},
    {"<=", Op::Le, 1},  {">=", Op::Ge, 1}, {"&", Op::And, 0}, {"|", Op::Or, 0},
    {"=", Op::Eq, 1},   {"!", Op::Ne, 1},  {"<", Op::Lt, 1},  {">", Op::Gt, 1},
    {"+", Op::Add, 2},  {"-", Op::Sub, 2}, {"*", Op::Mul, 3}, {"/", Op::Div, 3},
};

std::string quoted(std::string_view s) {
    std::string out(1, '`'); // appended, not "literal" + string: GCC 12 -O3 warns falsely (-Wrestrict)
    out.append(s);
    out += '`';
    return out;
}

std::string hexByte(unsigned char c) {
    constexpr char digits[] = "0123456789ABCDEF";
    return std::string("0x") + digits[c >> 4] + digits[c & 15];
}

// Whether a number that from_chars found out of range is too large (rather than too small): estimates
// the decimal exponent of its first significant digit.
bool overflows(std::string_view s) {
    long magnitude = 0;
    size_t i = 0;
    bool significant = false;
    for (; i < s.size() && isDigit(s[i]); ++i) {
        significant = significant || s[i] != '0';
        if (significant) ++magnitude;
    }
    if (i < s.size() && s[i] == '.') {
        for (++i; i < s.size() && isDigit(s[i]); ++i) {
            if (!significant && s[i] == '0') --magnitude;
            significant = significant || s[i] != '0';
        }
    }
    long exponent = 0;
    bool negative = false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
        for (; i < s.size() && isDigit(s[i]); ++i)
            exponent = std::min(exponent * 10 + (s[i] - '0'), 1000000L);
    }
    return magnitude + (negative ? -exponent : exponent) > 0;
}

// Splits the text lazily, one token ahead of the parser, so errors are reported in text order.
class Lexer {
  public:
    explicit Lexer(std::string_view text) : text_(text) {}

    Token next() {
        while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
        const size_t start = pos_;
        if (start == text_.size()) return make(Tok::End, start, start);
        const char c = text_[start];
        if (isDigit(c) || (c == '.' && start + 1 < text_.size() && isDigit(text_[start + 1])))
            return number();
        if (isIdentStart(c)) return identifier();
        if (c == '(' || c == ')') {
            ++pos_;
            return make(c == '(' ? Tok::LParen : Tok::RParen, start, pos_);
        }
        return punctuation();
    }

  private:
    Token make(Tok kind, size_t start, size_t end) const {
        Token t;
        t.kind = kind;
        t.text = text_.substr(start, end - start);
        t.column = static_cast<int>(start) + 1;
        return t;
    }

    size_t skipDigits(size_t p) const {
        while (p < text_.size() && isDigit(text_[p])) ++p;
        return p;
    }

    size_t skipIdentChars(size_t p) const {
        while (p < text_.size() && isIdentChar(text_[p])) ++p;
        return p;
    }

    [[noreturn]] void malformed(size_t start, size_t end) const {
        const std::string_view bad = text_.substr(start, skipIdentChars(end) - start);
        throw SyntaxError{static_cast<int>(start) + 1, "malformed number " + quoted(bad)};
    }

    // digits [. digits] | . digits, then an optional exponent e[+-]digits.
    Token number() {
        const size_t start = pos_;
        size_t p = skipDigits(start);
        if (p < text_.size() && text_[p] == '.') p = skipDigits(p + 1);
        if (p < text_.size() && (text_[p] == 'e' || text_[p] == 'E')) {
            size_t q = p + 1;
            if (q < text_.size() && (text_[q] == '+' || text_[q] == '-')) ++q;
            if (q == text_.size() || !isDigit(text_[q])) malformed(start, q);
            p = skipDigits(q);
        }
        // `1.2.3`, `2x`: a number glued to more name characters.
        if (p < text_.size() && isIdentChar(text_[p])) malformed(start, p);
        Token t = make(Tok::Number, start, p);
        pos_ = p;
        const auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), t.number);
        if (ec == std::errc::result_out_of_range) {
            if (overflows(t.text)) throw SyntaxError{t.column, "number out of range " + quoted(t.text)};
            t.number = 0; // too small to represent: underflows to zero
        } else if (ec != std::errc() || ptr != t.text.data() + t.text.size()) {
            malformed(start, p);
        }
        return t;
    }

    Token identifier() {
        const size_t start = pos_;
        pos_ = skipIdentChars(start);
        return make(Tok::Ident, start, pos_);
    }

    Token punctuation() {
        const size_t start = pos_;
        const std::string_view rest = text_.substr(start);
        for (const Punctuation& p : kOperators) {
            if (!rest.starts_with(p.text)) continue;
            pos_ += p.text.size();
            Token t = make(Tok::Operator, start, pos_);
            t.op = p.op;
            t.level = p.level;
            return t;
        }
        throw SyntaxError{static_cast<int>(start) + 1, "unexpected character " + describe(start)};
    }

    // The character at `p` as a message shows it: printable ASCII quoted, a UTF-8 sequence whole.
    std::string describe(size_t p) const {
        const auto c = static_cast<unsigned char>(text_[p]);
        if (c == '`') return "'`'";
        if (c >= 0x20 && c < 0x7F) return quoted(text_.substr(p, 1));
        if (c < 0x80) return hexByte(c);
        size_t end = p + 1;
        while (end < text_.size() && end - p < 4 && (static_cast<unsigned char>(text_[end]) & 0xC0) == 0x80)
            ++end;
        if (c >= 0xC0 && end > p + 1) return quoted(text_.substr(p, end - p));
        return hexByte(c);
    }

    std::string_view text_;
    size_t pos_ = 0;
};

std::optional<double> stateConstant(std::string_view name) {
    if (name == "RUNNING") return 0.0;
    if (name == "SUCCESS") return 1.0;
    if (name == "FAILURE") return 2.0;
    if (name == "UNDEFINED") return 3.0;
    return std::nullopt;
}

bool isUnaryOperator(const Token& t) {
    return t.kind == Tok::Operator && (t.text == "-" || t.text == "+" || t.text == "!");
}

} // namespace

// ---- The compiler: recursive descent, one function per precedence level, emitting postfix code.

class ExprCompiler {
  public:
    struct Occurrence {
        std::string_view name;
        int column;
    };

    explicit ExprCompiler(std::string_view text) : lexer_(text) {}

    // Parses the whole text. Loads hold the index of their identifier occurrence until bind().
    void parse() {
        advance();
        if (tok_.kind == Tok::End) throw SyntaxError{1, "empty expression"};
        parseLevel(kLogicLevel);
        if (tok_.kind == Tok::RParen) throw SyntaxError{tok_.column, "unexpected `)` without a matching `(`"};
        if (tok_.kind != Tok::End)
            throw SyntaxError{tok_.column, "expected an operator before " + quoted(tok_.text)};
        checkStack();
    }

    // Replaces each Load's occurrence index by the slot the resolver gives, in text order. A negative slot
    // (or no resolver) would read outside memory: it is an error at the name.
    void bind(const SlotResolver& resolve) {
        for (Instr& in : code_) {
            if (in.op != Op::Load) continue;
            const Occurrence& id = idents_[static_cast<size_t>(in.slot)];
            in.slot = resolve ? resolve(id.name, id.column) : -1;
            if (in.slot < 0) throw SyntaxError{id.column, "no memory slot for " + quoted(id.name)};
        }
    }

    CompiledExpr take() {
        CompiledExpr e;
        code_.shrink_to_fit(); // kept for the whole run, one per expression of the tree
        e.code_ = std::move(code_);
        e.fast_ = lowerExpression(e.code_);
        e.maxStack_ = maxStack_;
        return e;
    }

    const std::vector<Occurrence>& identifiers() const { return idents_; }
    std::vector<ExprDiag>& warnings() { return warnings_; }

  private:
    void advance() {
        prev_ = tok_;
        hasPrev_ = !prev_.text.empty(); // false before the first token
        tok_ = lexer_.next();
    }

    void parseLevel(int level) {
        if (level == kUnaryLevel) return parseUnary();
        parseLevel(level + 1);
        Token last; // the previous operator of this chain, for the mixed & | warning
        bool warned = false;
        while (tok_.kind == Tok::Operator && tok_.level == level) {
            const Token op = tok_;
            if (level == kLogicLevel && last.kind == Tok::Operator && last.op != op.op && !warned) {
                warnMixed(last, op);
                warned = true;
            }
            last = op;
            advance();
            parseLevel(level + 1);
            emitBinary(op.op, op.column);
        }
    }

    // Unary operators apply right to left (`- !x` is -(!x)); they are collected, not recursed into.
    void parseUnary() {
        std::vector<Token> ops;
        while (isUnaryOperator(tok_)) {
            ops.push_back(tok_);
            advance();
        }
        parsePrimary();
        for (auto it = ops.rbegin(); it != ops.rend(); ++it) {
            if (it->text == "-") emitUnary(Op::Neg, it->column);
            if (it->text == "!") emitUnary(Op::Not, it->column);
        }
    }

    void parsePrimary() {
        switch (tok_.kind) {
        case Tok::Number:
            emit({Op::Const, 0, tok_.number}, tok_.column);
            break;
        case Tok::Ident:
            if (const auto c = stateConstant(tok_.text)) {
                emit({Op::Const, 0, *c}, tok_.column);
            } else {
                emit({Op::Load, static_cast<std::int32_t>(idents_.size()), 0}, tok_.column);
                idents_.push_back({tok_.text, tok_.column});
            }
            break;
        case Tok::LParen:
            return parseParenthesized();
        default:
            throw missingOperand();
        }
        advance();
    }

    void parseParenthesized() {
        const Token open = tok_;
        if (++depth_ > kMaxDepth) throw SyntaxError{open.column, "expression nested too deeply"};
        advance();
        parseLevel(kLogicLevel);
        if (tok_.kind == Tok::End) throw SyntaxError{open.column, "missing `)`: this `(` is never closed"};
        if (tok_.kind != Tok::RParen)
            throw SyntaxError{tok_.column, "expected an operator or `)` before " + quoted(tok_.text)};
        --depth_;
        advance();
    }

    SyntaxError missingOperand() const {
        std::string message =
            hasPrev_ ? "expected an operand after " + quoted(prev_.text) : "expected an operand";
        if (tok_.kind != Tok::End) message += ", found " + quoted(tok_.text);
        return {tok_.column, message};
    }

    void warnMixed(const Token& first, const Token& second) {
        warnings_.push_back(
            {false, second.column,
             quoted(first.text) + " and " + quoted(second.text) +
                 " mixed without parentheses: they have equal precedence here, evaluated left "
                 "to right (unlike C)"});
    }

    void emit(Instr in, int column) {
        code_.push_back(in);
        columns_.push_back(column);
    }

    // An operand that compiled to a single Const is the last instruction: fold it.
    void emitUnary(Op op, int column) {
        if (code_.back().op == Op::Const) {
            const Instr prog[] = {code_.back(), {op, 0, 0}};
            code_.back().value = run(std::begin(prog), std::end(prog), nullptr);
            return;
        }
        emit({op, 0, 0}, column);
    }

    void emitBinary(Op op, int column) {
        const size_t n = code_.size();
        if (code_[n - 1].op == Op::Const && code_[n - 2].op == Op::Const) {
            const Instr prog[] = {code_[n - 2], code_[n - 1], {op, 0, 0}};
            code_[n - 2].value = run(std::begin(prog), std::end(prog), nullptr);
            code_.pop_back();
            columns_.pop_back();
            return;
        }
        emit({op, 0, 0}, column);
    }

    void checkStack() {
        int depth = 0;
        for (size_t i = 0; i < code_.size(); ++i) {
            depth += stackEffect(code_[i].op);
            if (depth > kMaxDepth) throw SyntaxError{columns_[i], "expression nested too deeply"};
            maxStack_ = std::max(maxStack_, depth);
        }
    }

    Lexer lexer_;
    Token tok_;
    Token prev_;
    bool hasPrev_ = false;
    int depth_ = 0;
    std::vector<Instr> code_;
    std::vector<int> columns_; // the column of each instruction, for errors found after parsing
    std::vector<Occurrence> idents_;
    std::vector<ExprDiag> warnings_;
    int maxStack_ = 0;
};

double CompiledExpr::eval(const double* memory) const {
    return fast_.empty() ? 0.0 : runLowered(fast_.data(), memory);
}

std::optional<double> CompiledExpr::constant() const {
    if (code_.empty()) return std::nullopt;
    for (const Instr& in : code_)
        if (in.op == Op::Load) return std::nullopt;
    return eval(nullptr);
}

ExprResult compileExpression(std::string_view text, const SlotResolver& resolve) {
    ExprResult result;
    ExprCompiler compiler(text);
    try {
        compiler.parse();
        compiler.bind(resolve);
        result.expr = compiler.take();
        result.diags = std::move(compiler.warnings());
    } catch (const SyntaxError& e) {
        result.diags = std::move(compiler.warnings());
        result.diags.push_back({true, e.column, e.message});
    }
    return result;
}

std::vector<std::string> expressionIdentifiers(std::string_view text) {
    ExprCompiler compiler(text);
    try {
        compiler.parse();
    } catch (const SyntaxError&) {
        return {};
    }
    std::vector<std::string> names;
    for (const ExprCompiler::Occurrence& id : compiler.identifiers())
        if (std::find(names.begin(), names.end(), id.name) == names.end()) names.emplace_back(id.name);
    return names;
}

} // namespace tp
