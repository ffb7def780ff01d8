// The expression language (SPEC §4): precedence, numbers, constants, IEEE division, diagnostics with exact
// columns, the mixed & | warning, identifiers, constant folding, limits, fuzzing and the no-allocation eval.
#include "expression.h"

#include <QtTest>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <memory>
#include <new>
#include <random>

// Counts heap allocations so a test can prove eval makes none.
static std::atomic<long> g_allocations{0};

void* operator new(std::size_t size) {
    ++g_allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}

namespace {

using tp::ExprResult;
using tp::Op;

// A small memory with named slots; records every resolver call.
struct Memory {
    std::vector<std::string> names{"a", "b", "c", "x", "y", "zero", "one", "x.y", "pose.x"};
    std::vector<double> values{3, 4, 0, 2, -5, 0, 1, 7, 1.5};
    std::vector<std::pair<std::string, int>> calls;

    tp::SlotResolver resolver() {
        return [this](std::string_view name, int column) -> std::int32_t {
            calls.emplace_back(std::string(name), column);
            for (size_t i = 0; i < names.size(); ++i)
                if (names[i] == name) return static_cast<std::int32_t>(i);
            return -1;
        };
    }
    ExprResult compile(const QByteArray& text) {
        return tp::compileExpression(text.toStdString(), resolver());
    }
};

bool hasError(const ExprResult& r) {
    for (const auto& d : r.diags)
        if (d.error) return true;
    return false;
}

QString describe(const ExprResult& r) {
    QStringList out;
    for (const auto& d : r.diags)
        out << QString("%1@%2: %3").arg(d.error ? "error" : "warning").arg(d.column).arg(d.message.c_str());
    return out.join("; ");
}

// Exact equality, NaN equal to NaN: folded and evaluated code must agree bit for bit on the value.
bool same(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

QStringList toQt(const std::vector<std::string>& v) {
    QStringList out;
    for (const auto& s : v) out << QString::fromStdString(s);
    return out;
}

QByteArray repeated(const char* piece, int n) {
    return QByteArray(piece).repeated(n);
}

// ---- A random expression tree with its own reference semantics, printed with the fewest parentheses the
// grammar needs (or fully parenthesized), for a differential test against the compiler.
struct Node {
    enum Kind { Number, Variable, Unary, Binary } kind = Number;
    double value = 0;
    std::string text; // number spelling, variable name or operator spelling
    int level = 0;    // Binary: precedence level, 0 lowest
    std::unique_ptr<Node> left, right;
};

struct BinarySpelling {
    const char* text;
    int level;
};
const BinarySpelling kBinary[] = {{"&", 0}, {"&&", 0}, {"|", 0}, {"||", 0}, {"=", 1},  {"==", 1},
                                  {"!", 1}, {"!=", 1}, {"<", 1}, {">", 1},  {"<=", 1}, {">=", 1},
                                  {"+", 2}, {"-", 2},  {"*", 3}, {"/", 3}};
const char* const kNumbers[] = {"0", "1", "2", "3", "0.5", ".25", "1e1", "2.5E-1", "7"};
const char* const kVariables[] = {"a", "b", "c", "x", "y", "zero", "x.y"};

std::unique_ptr<Node> randomTree(std::mt19937& rng, int depth) {
    auto node = std::make_unique<Node>();
    const int pick = depth <= 0 ? int(rng() % 2) : int(rng() % 6);
    if (pick == 0) {
        node->kind = Node::Number;
        node->text = kNumbers[rng() % std::size(kNumbers)];
        node->value = std::strtod(node->text.c_str(), nullptr);
    } else if (pick == 1) {
        node->kind = Node::Variable;
        node->text = kVariables[rng() % std::size(kVariables)];
    } else if (pick == 2) {
        node->kind = Node::Unary;
        node->text = std::string(1, "-+!"[rng() % 3]);
        node->left = randomTree(rng, depth - 1);
    } else {
        node->kind = Node::Binary;
        const BinarySpelling& b = kBinary[rng() % std::size(kBinary)];
        node->text = b.text;
        node->level = b.level;
        node->left = randomTree(rng, depth - 1);
        node->right = randomTree(rng, depth - 1);
    }
    return node;
}

double reference(const Node& n, const Memory& m) {
    switch (n.kind) {
    case Node::Number:
        return n.value;
    case Node::Variable:
        for (size_t i = 0; i < m.names.size(); ++i)
            if (m.names[i] == n.text) return m.values[i];
        return std::nan("");
    case Node::Unary: {
        const double v = reference(*n.left, m);
        if (n.text == "-") return -v;
        if (n.text == "!") return v == 0 ? 1 : 0;
        return v;
    }
    case Node::Binary:
        break;
    }
    const double a = reference(*n.left, m), b = reference(*n.right, m);
    const std::string& op = n.text;
    if (op == "&" || op == "&&") return (a != 0 && b != 0) ? 1 : 0;
    if (op == "|" || op == "||") return (a != 0 || b != 0) ? 1 : 0;
    if (op == "=" || op == "==") return a == b ? 1 : 0;
    if (op == "!" || op == "!=") return a != b ? 1 : 0;
    if (op == "<") return a < b ? 1 : 0;
    if (op == ">") return a > b ? 1 : 0;
    if (op == "<=") return a <= b ? 1 : 0;
    if (op == ">=") return a >= b ? 1 : 0;
    if (op == "+") return a + b;
    if (op == "-") return a - b;
    if (op == "*") return a * b;
    return a / b;
}

std::string print(const Node& n, bool minimal) {
    switch (n.kind) {
    case Node::Number:
    case Node::Variable:
        return n.text;
    case Node::Unary: {
        const bool wrap = !minimal || n.left->kind == Node::Binary;
        const std::string operand = print(*n.left, minimal);
        return n.text + " " + (wrap ? "(" + operand + ")" : operand);
    }
    case Node::Binary:
        break;
    }
    // Left to right at equal precedence: only a right operand of the same level needs parentheses.
    const bool wrapLeft = !minimal || (n.left->kind == Node::Binary && n.left->level < n.level);
    const bool wrapRight = !minimal || (n.right->kind == Node::Binary && n.right->level <= n.level);
    const std::string l = print(*n.left, minimal), r = print(*n.right, minimal);
    return (wrapLeft ? "(" + l + ")" : l) + " " + n.text + " " + (wrapRight ? "(" + r + ")" : r);
}

} // namespace

class TestExpression : public QObject {
    Q_OBJECT

  private slots:
    void evaluate_data();
    void evaluate();
    void stateConstants_data();
    void stateConstants();
    void divisionByZero_data();
    void divisionByZero();
    void errors_data();
    void errors();
    void firstErrorWins();
    void mixedAndOrWarning_data();
    void mixedAndOrWarning();
    void identifiers_data();
    void identifiers();
    void resolverCalls();
    void resolverNotCalledOnError();
    void unboundIdentifierIsError();
    void constantFolding_data();
    void constantFolding();
    void defaultCompiledExpr();
    void postfixCode();
    void maxStack_data();
    void maxStack();
    void nestingLimit();
    void stackLimit();
    void longInputs();
    void fuzzRandomText();
    void differentialRandomTrees();
    void evalDoesNotAllocate();
    void evalBenchmark();
};

void TestExpression::evaluate_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<double>("expected");
    auto row = [](const char* text, double expected) { QTest::newRow(text) << QByteArray(text) << expected; };
    // Arithmetic precedence and left associativity.
    row("1 + 2 * 3", 7);
    row("(1 + 2) * 3", 9);
    row("2 - 3 * 4 + 6 / 2", -7);
    row("10 - 4 - 3", 3);
    row("24 / 4 / 3", 2);
    row("a * b - x", 10);
    // & | && || share the lowest level, left to right (C would give 1 for the first and third).
    row("1 | 0 & 0", 0);
    row("0 & 0 | 1", 1);
    row("1 || 0 && 0", 0);
    row("c && a || b", 1);
    // Comparisons: one level above the logical operators, left to right among themselves.
    row("2 = 2 & 3 > 1", 1);
    row("a & b = 4", 1); // a & (b = 4); (a & b) = 4 would be 0
    row("3 > 2 > 1", 0); // (3 > 2) > 1
    row("1 < 2 = 1", 1);
    row("1 + 1 = 2", 1);
    row("1 - 2 < 0", 1);
    row("a == 3", 1);
    row("a != 3", 0);
    row("a <= 3", 1);
    row("a >= 4", 0);
    row("a < b && b < 5", 1);
    row("a > b || x >= 2", 1);
    row("c || zero", 0);
    row("a && c", 0);
    row("y && 1", 1); // any non-zero is true
    // `!` between operands is not-equal; before an operand it is logical not.
    row("a ! b", 1);
    row("a ! 3", 0);
    row("a!b", 1);
    row("!a", 0);
    row("!c", 1);
    row("!!a", 1);
    row("!a + 1", 1); // (!a) + 1
    row("a ! !c", 1); // a != (!c)
    row("!a ! c", 0); // (!a) != c
    row("a & !c", 1);
    // Unary minus and plus, at the start and after operators.
    row("-x", -2);
    row("-x + 5", 3);
    row("-a + 1", -2); // (-a) + 1
    row("- -1", 1);
    row("--x", 2);
    row("1 - -1", 2);
    row("1--1", 2);
    row("a * -b", -12);
    row("-2 * -3", 6);
    row("-(a + b)", -7);
    row("+a", 3);
    row("-+-a", 3);
    row("x - -x", 4);
    row("-a ! -3", 0);
    // Numbers.
    row("12", 12);
    row("007", 7);
    row(".5 + 1e-3", .5 + 1e-3);
    row("2.5E+3", 2500);
    row("1e3", 1000);
    row("0.25e1", 2.5);
    row("1.", 1);
    row("1e-400", 0); // underflows to zero
    // Identifiers with dots, whitespace anywhere between tokens.
    row("x.y", 7);
    row("pose.x * 2", 3);
    row("x.y - x", 5);
    row("\t1+\n2 ", 3);
    row("( ( a ) )", 3);
    row("  a  <=  b  ", 1);
}

void TestExpression::evaluate() {
    QFETCH(QByteArray, text);
    QFETCH(double, expected);
    Memory m;
    const ExprResult r = m.compile(text);
    QVERIFY2(r.expr && !hasError(r), qPrintable(describe(r))); // `1 | 0 & 0` also warns
    QCOMPARE(r.expr->eval(m.values.data()), expected);
}

void TestExpression::stateConstants_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<double>("expected");
    QTest::newRow("RUNNING") << QByteArray("RUNNING") << 0.0;
    QTest::newRow("SUCCESS") << QByteArray("SUCCESS") << 1.0;
    QTest::newRow("FAILURE") << QByteArray("FAILURE") << 2.0;
    QTest::newRow("UNDEFINED") << QByteArray("UNDEFINED") << 3.0;
    QTest::newRow("arithmetic") << QByteArray("SUCCESS + FAILURE * UNDEFINED") << 7.0;
    QTest::newRow("comparison") << QByteArray("a = UNDEFINED") << 1.0;
}

void TestExpression::stateConstants() {
    QFETCH(QByteArray, text);
    QFETCH(double, expected);
    Memory m;
    const ExprResult r = m.compile(text);
    QVERIFY2(r.expr && r.diags.empty(), qPrintable(describe(r)));
    QCOMPARE(r.expr->eval(m.values.data()), expected);
    for (const auto& call : m.calls) {
        QVERIFY2(call.first != "RUNNING" && call.first != "SUCCESS" && call.first != "FAILURE" &&
                     call.first != "UNDEFINED",
                 call.first.c_str());
    }
}

void TestExpression::divisionByZero_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("kind"); // 1: +inf, -1: -inf, 0: NaN
    QTest::newRow("1 / 0") << QByteArray("1 / 0") << 1;
    QTest::newRow("-1 / 0") << QByteArray("-1 / 0") << -1;
    QTest::newRow("0 / 0") << QByteArray("0 / 0") << 0;
    QTest::newRow("a / zero") << QByteArray("a / zero") << 1;
    QTest::newRow("y / zero") << QByteArray("y / zero") << -1;
    QTest::newRow("zero / zero") << QByteArray("zero / zero") << 0;
    QTest::newRow("1 / -zero") << QByteArray("1 / -zero") << -1; // IEEE negative zero
    QTest::newRow("1 / -0") << QByteArray("1 / -0") << -1;       // the same, folded
    QTest::newRow("a / (b - 4)") << QByteArray("a / (b - 4)") << 1;
}

void TestExpression::divisionByZero() {
    QFETCH(QByteArray, text);
    QFETCH(int, kind);
    Memory m;
    const ExprResult r = m.compile(text);
    QVERIFY2(r.expr && r.diags.empty(), qPrintable(describe(r)));
    const double v = r.expr->eval(m.values.data());
    if (kind == 0) {
        QVERIFY(std::isnan(v));
    } else {
        QVERIFY(std::isinf(v));
        QCOMPARE(v > 0, kind > 0);
    }
}

void TestExpression::errors_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("message");
    auto row = [](const char* name, const char* text, int column, const char* message) {
        QTest::newRow(name) << QByteArray(text) << column << QString(message);
    };
    row("empty", "", 1, "empty expression");
    row("blank", "  \t ", 1, "empty expression");
    row("hash", "a # b", 3, "unexpected character `#`");
    row("caret", "a ^ b", 3, "unexpected character `^`");
    row("lone dot", ". 5", 1, "unexpected character `.`");
    row("comma", "a, b", 2, "unexpected character `,`");
    row("backtick", "a ` b", 3, "unexpected character '`'");
    row("utf8", "a \xC3\xA9 b", 3, "unexpected character `\xC3\xA9`");
    row("control", "a\x01", 2, "unexpected character 0x01");
    row("plus at end", "1 +", 4, "expected an operand after `+`");
    row("operator after plus", "1 + * 2", 5, "expected an operand after `+`, found `*`");
    row("leading star", "* 2", 1, "expected an operand, found `*`");
    row("leading paren close", ")", 1, "expected an operand, found `)`");
    row("empty parens", "()", 2, "expected an operand after `(`, found `)`");
    row("minus alone", "-", 2, "expected an operand after `-`");
    row("not alone", "!", 2, "expected an operand after `!`");
    row("double equals spaced", "a = = b", 5, "expected an operand after `=`, found `=`");
    row("not then equals", "a ! = b", 5, "expected an operand after `!`, found `=`");
    row("less greater", "a <> b", 4, "expected an operand after `<`, found `>`");
    row("triple and", "a &&& b", 5, "expected an operand after `&&`, found `&`");
    row("close after op", "(1 + )", 6, "expected an operand after `+`, found `)`");
    row("missing close", "(1 + 2", 1, "missing `)`: this `(` is never closed");
    row("missing outer close", "a + (b * (c - 1)", 5, "missing `)`");
    row("missing inner close", "(((a)", 2, "missing `)`");
    row("operand inside parens", "(1 + 2 3)", 8, "expected an operator or `)` before `3`");
    row("unexpected close", "1 + 2)", 6, "unexpected `)` without a matching `(`");
    row("close then more", "1 + 2 ) * (3", 7, "unexpected `)`");
    row("two operands", "a b", 3, "expected an operator before `b`");
    row("operand then paren", "a (b)", 3, "expected an operator before `(`");
    row("overflow", "1e999", 1, "number out of range `1e999`");
    row("overflow later", "2 * 1e400", 5, "number out of range `1e400`");
    row("long overflow", QByteArray("1").repeated(400).constData(), 1, "number out of range");
    row("exponent without digits", "1e", 1, "malformed number `1e`");
    row("exponent sign without digits", "1e+ 2", 1, "malformed number `1e+`");
    row("two dots", "1.2.3", 1, "malformed number `1.2.3`");
    row("number glued to name", "x + 2y", 5, "malformed number `2y`");
    row("exponent glued to name", "1e5x", 1, "malformed number `1e5x`");
}

void TestExpression::errors() {
    QFETCH(QByteArray, text);
    QFETCH(int, column);
    QFETCH(QString, message);
    Memory m;
    const ExprResult r = m.compile(text);
    QVERIFY(!r.expr);
    QCOMPARE(r.diags.size(), size_t(1));
    QVERIFY(r.diags[0].error);
    QVERIFY2(QString::fromStdString(r.diags[0].message).contains(message), r.diags[0].message.c_str());
    QCOMPARE(r.diags[0].column, column);
    QVERIFY(tp::expressionIdentifiers(text.toStdString()).empty());
}

void TestExpression::firstErrorWins() {
    Memory m;
    const ExprResult r = m.compile("1 + ) #");
    QCOMPARE(r.diags.size(), size_t(1));
    QCOMPARE(r.diags[0].column, 5);
}

void TestExpression::mixedAndOrWarning_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("column"); // 0: no warning
    QTest::addColumn<QString>("operators");
    auto row = [](const char* text, int column, const char* operators) {
        QTest::newRow(text) << QByteArray(text) << column << QString(operators);
    };
    row("a & b | c", 7, "`&` and `|`");
    row("a | b & c", 7, "`|` and `&`");
    row("a && b || c", 8, "`&&` and `||`");
    row("a & b || c", 7, "`&` and `||`");
    row("a | b | c & x", 11, "`|` and `&`");
    row("a & b | c & x | y", 7, "`&` and `|`"); // once per chain
    row("a & b && c", 0, "");
    row("a | b || c", 0, "");
    row("(a & b) | c", 0, "");
    row("a & (b | c)", 0, "");
    row("a = b | c", 0, "");
}

void TestExpression::mixedAndOrWarning() {
    QFETCH(QByteArray, text);
    QFETCH(int, column);
    QFETCH(QString, operators);
    Memory m;
    const ExprResult r = m.compile(text);
    QVERIFY2(r.expr, qPrintable(describe(r))); // a warning, never an error
    if (column == 0) {
        QVERIFY2(r.diags.empty(), qPrintable(describe(r)));
        return;
    }
    QCOMPARE(r.diags.size(), size_t(1));
    QVERIFY(!r.diags[0].error);
    QCOMPARE(r.diags[0].column, column);
    const QString message = QString::fromStdString(r.diags[0].message);
    QVERIFY2(message.startsWith(operators + " mixed without parentheses"), qPrintable(message));
    QVERIFY2(message.contains("left to right"), qPrintable(message));
}

void TestExpression::identifiers_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QStringList>("expected");
    QTest::newRow("repeat") << QByteArray("a + b * a") << QStringList{"a", "b"};
    QTest::newRow("order") << QByteArray("c & b & a") << QStringList{"c", "b", "a"};
    QTest::newRow("constants excluded")
        << QByteArray("x.y > SUCCESS & __STATE__n = RUNNING") << QStringList{"x.y", "__STATE__n"};
    QTest::newRow("constants only") << QByteArray("FAILURE | UNDEFINED") << QStringList{};
    QTest::newRow("numbers only") << QByteArray("1 + 2") << QStringList{};
    QTest::newRow("constants are case sensitive") << QByteArray("success") << QStringList{"success"};
    QTest::newRow("dotted constant is a name") << QByteArray("SUCCESS.x") << QStringList{"SUCCESS.x"};
    QTest::newRow("trailing dot") << QByteArray("a. + _b9") << QStringList{"a.", "_b9"};
    QTest::newRow("syntax error") << QByteArray("a + (b") << QStringList{};
    QTest::newRow("lexical error") << QByteArray("a + b $") << QStringList{};
}

void TestExpression::identifiers() {
    QFETCH(QByteArray, text);
    QFETCH(QStringList, expected);
    QCOMPARE(toQt(tp::expressionIdentifiers(text.toStdString())), expected);
}

void TestExpression::resolverCalls() {
    Memory m;
    const ExprResult r = m.compile("a + b * a - SUCCESS");
    QVERIFY(r.expr);
    const std::vector<std::pair<std::string, int>> expected{{"a", 1}, {"b", 5}, {"a", 9}};
    QCOMPARE(m.calls, expected);
}

void TestExpression::resolverNotCalledOnError() {
    Memory m;
    const ExprResult r = m.compile("a + b +");
    QVERIFY(!r.expr);
    QVERIFY(m.calls.empty());
}

void TestExpression::unboundIdentifierIsError() {
    // A negative slot from the resolver means the name cannot be bound: an error at the name, not a crash.
    Memory m;
    const ExprResult r = m.compile("a + nowhere");
    QVERIFY(!r.expr);
    QCOMPARE(r.diags.size(), size_t(1));
    QCOMPARE(r.diags[0].column, 5);
    QVERIFY2(r.diags[0].message.find("`nowhere`") != std::string::npos, r.diags[0].message.c_str());

    const ExprResult none = tp::compileExpression("a", tp::SlotResolver{});
    QVERIFY(!none.expr);
    QVERIFY(hasError(none));
}

void TestExpression::constantFolding_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<bool>("isConstant");
    QTest::addColumn<double>("value");
    QTest::newRow("1 + 2 * 3") << QByteArray("1 + 2 * 3") << true << 7.0;
    QTest::newRow("-(2) * SUCCESS") << QByteArray("-(2) * SUCCESS") << true << -2.0;
    QTest::newRow("!0 & 3 > 2") << QByteArray("!0 & 3 > 2") << true << 1.0;
    QTest::newRow("FAILURE") << QByteArray("FAILURE") << true << 2.0;
    QTest::newRow("a + 1") << QByteArray("a + 1") << false << 0.0;
    QTest::newRow("0 * a") << QByteArray("0 * a") << false << 0.0; // NaN * 0 is NaN: not folded
    QTest::newRow("a - a") << QByteArray("a - a") << false << 0.0;
}

void TestExpression::constantFolding() {
    QFETCH(QByteArray, text);
    QFETCH(bool, isConstant);
    QFETCH(double, value);
    Memory m;
    const ExprResult r = m.compile(text);
    QVERIFY2(r.expr, qPrintable(describe(r)));
    const auto c = r.expr->constant();
    QCOMPARE(c.has_value(), isConstant);
    if (!isConstant) return;
    QCOMPARE(*c, value);
    QCOMPARE(r.expr->code().size(), size_t(1)); // folded into a single Const
    QCOMPARE(r.expr->code()[0].op, Op::Const);
    QCOMPARE(r.expr->eval(nullptr), value);
}

void TestExpression::defaultCompiledExpr() {
    const tp::CompiledExpr e;
    QVERIFY(!e.constant());
    QCOMPARE(e.eval(nullptr), 0.0);
    QCOMPARE(e.maxStack(), 0);
}

void TestExpression::postfixCode() {
    Memory m;
    const ExprResult r = m.compile("a + b * -c");
    QVERIFY(r.expr);
    const auto& code = r.expr->code();
    const std::vector<Op> ops{Op::Load, Op::Load, Op::Load, Op::Neg, Op::Mul, Op::Add};
    QCOMPARE(code.size(), ops.size());
    for (size_t i = 0; i < ops.size(); ++i) QCOMPARE(code[i].op, ops[i]);
    QCOMPARE(code[0].slot, 0); // a
    QCOMPARE(code[1].slot, 1); // b
    QCOMPARE(code[2].slot, 2); // c
}

void TestExpression::maxStack_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("depth");
    QTest::newRow("a") << QByteArray("a") << 1;
    QTest::newRow("-a") << QByteArray("-a") << 1;
    QTest::newRow("a + b") << QByteArray("a + b") << 2;
    QTest::newRow("a + b + c") << QByteArray("a + b + c") << 2;
    QTest::newRow("a + b * c") << QByteArray("a + b * c") << 3;
    QTest::newRow("a & b = c + x * y") << QByteArray("a & b = c + x * y") << 5;
    QTest::newRow("1 + 2 folded") << QByteArray("1 + 2") << 1;
    QTest::newRow("a + (b + (c + x))") << QByteArray("a + (b + (c + x))") << 4;
}

void TestExpression::maxStack() {
    QFETCH(QByteArray, text);
    QFETCH(int, depth);
    Memory m;
    const ExprResult r = m.compile(text);
    QVERIFY2(r.expr, qPrintable(describe(r)));
    QCOMPARE(r.expr->maxStack(), depth);
}

void TestExpression::nestingLimit() {
    Memory m;
    const ExprResult ok = m.compile(repeated("(", 64) + "a" + repeated(")", 64));
    QVERIFY2(ok.expr, qPrintable(describe(ok)));
    QCOMPARE(ok.expr->eval(m.values.data()), 3.0);

    const ExprResult deep = m.compile(repeated("(", 65) + "a" + repeated(")", 65));
    QVERIFY(!deep.expr);
    QCOMPARE(deep.diags.size(), size_t(1));
    QCOMPARE(deep.diags[0].column, 65);
    QCOMPARE(deep.diags[0].message, std::string("expression nested too deeply"));
}

void TestExpression::stackLimit() {
    // x * (x * (... x)): each level keeps one value on the stack; x = 2.
    Memory m;
    const ExprResult ok = m.compile(repeated("x*(", 63) + "x" + repeated(")", 63));
    QVERIFY2(ok.expr, qPrintable(describe(ok)));
    QCOMPARE(ok.expr->maxStack(), 64);
    QCOMPARE(ok.expr->eval(m.values.data()), std::ldexp(1.0, 64));

    const ExprResult deep = m.compile(repeated("x*(", 64) + "x" + repeated(")", 64));
    QVERIFY(!deep.expr);
    QCOMPARE(deep.diags.size(), size_t(1));
    QCOMPARE(deep.diags[0].column, 64 * 3 + 1); // the load that would be the 65th value
    QCOMPARE(deep.diags[0].message, std::string("expression nested too deeply"));

    // Fewer parentheses reach the limit when every precedence level holds a value.
    const ExprResult wide = m.compile(repeated("x&x=x+x*(", 16) + "x" + repeated(")", 16));
    QVERIFY(!wide.expr);
    QVERIFY(hasError(wide));
}

void TestExpression::longInputs() {
    Memory m;
    const ExprResult parens = m.compile(repeated("(", 100000));
    QVERIFY(!parens.expr);
    QCOMPARE(parens.diags.back().column, 65);

    const ExprResult minus = m.compile(repeated("-", 100000) + "1");
    QVERIFY2(minus.expr, qPrintable(describe(minus)));
    QCOMPARE(minus.expr->constant(), std::optional<double>(1.0));

    const ExprResult sum = m.compile("a" + repeated(" + a", 9999));
    QVERIFY(sum.expr);
    QCOMPARE(sum.expr->maxStack(), 2);
    QCOMPARE(sum.expr->eval(m.values.data()), 30000.0);
}

void TestExpression::fuzzRandomText() {
    std::mt19937 rng(20240611);
    const std::string alphabet = "0123456789.eE+-*/()&|=!<> \tabxy_#SUCCES";
    Memory m;
    m.names.clear();
    m.values.assign(4096, 1.5);
    std::int32_t nextSlot = 0; // every name gets a slot of its own
    const tp::SlotResolver anyName = [&](std::string_view, int) { return nextSlot++ % 4096; };
    int valid = 0;
    for (int i = 0; i < 30000; ++i) {
        std::string text(rng() % 24, ' ');
        const bool bytes = i % 10 == 0; // some inputs of arbitrary bytes
        for (char& c : text) c = bytes ? char(rng() % 256) : alphabet[rng() % alphabet.size()];
        const ExprResult r = tp::compileExpression(text, anyName);
        const int errors =
            int(std::count_if(r.diags.begin(), r.diags.end(), [](auto& d) { return d.error; }));
        for (const auto& d : r.diags) {
            QVERIFY2(d.column >= 1 && d.column <= int(text.size()) + 1, text.c_str());
            QVERIFY2(!d.message.empty(), text.c_str());
        }
        if (r.expr) {
            ++valid;
            QCOMPARE(errors, 0);
            QVERIFY(r.expr->maxStack() >= 1 && r.expr->maxStack() <= 64);
            const double v = r.expr->eval(m.values.data());
            Q_UNUSED(v);
        } else {
            QCOMPARE(errors, 1);
            QVERIFY2(tp::expressionIdentifiers(text).empty(), text.c_str());
        }
    }
    QVERIFY2(valid > 1000, qPrintable(QString::number(valid))); // the fuzzer does reach valid programs
}

void TestExpression::differentialRandomTrees() {
    std::mt19937 rng(7);
    Memory m;
    for (int i = 0; i < 5000; ++i) {
        const auto tree = randomTree(rng, 5);
        const double expected = reference(*tree, m);
        for (const bool minimal : {true, false}) {
            const std::string text = print(*tree, minimal);
            const ExprResult r = tp::compileExpression(text, m.resolver());
            QVERIFY2(r.expr && !hasError(r), qPrintable(QString::fromStdString(text) + " : " + describe(r)));
            const double got = r.expr->eval(m.values.data());
            QVERIFY2(same(got, expected),
                     qPrintable(QString("%1 = %2, expected %3").arg(text.c_str()).arg(got).arg(expected)));
        }
    }
}

void TestExpression::evalDoesNotAllocate() {
    Memory m;
    std::vector<tp::CompiledExpr> programs;
    for (const char* text : {"a > 3 & b < 2", "x.y * -pose.x + 1 / zero", "!(a = b) || c != SUCCESS"})
        programs.push_back(*m.compile(text).expr);
    double sum = 0;
    const long before = g_allocations.load();
    for (int i = 0; i < 1000; ++i)
        for (const auto& p : programs) sum += p.eval(m.values.data());
    const long after = g_allocations.load();
    QCOMPARE(after, before);
    QVERIFY(std::isinf(sum));
}

void TestExpression::evalBenchmark() {
    // One tick's worth of typical leaves: 1,024 conditions over a few variables.
    Memory m;
    std::vector<tp::CompiledExpr> leaves;
    const char* const texts[] = {"a > 3 & b < 5", "x.y = 7", "!c", "pose.x * 2 >= x + y"};
    for (int i = 0; i < 1024; ++i) leaves.push_back(*m.compile(texts[i % 4]).expr);
    double sum = 0;
    QBENCHMARK {
        sum = 0;
        for (const auto& leaf : leaves) sum += leaf.eval(m.values.data());
    }
    QCOMPARE(sum, 256.0 * (0 + 1 + 1 + 1));
}

QTEST_APPLESS_MAIN(TestExpression)
#include "test_expression.moc"
