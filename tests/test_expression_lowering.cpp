// The lowered form eval runs (expression_lowering.h): fused instructions and short-circuit & | give
// bit-identical results to the postfix program they come from, on random expressions over memories of
// ordinary and special values (NaN, infinities, -0), and the common shapes take few instructions.
#include "expression.h"
#include "expression_lowering.h"

#include <QtTest>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using tp::Instr;
using tp::Op;

bool truth(bool b) {
    return b;
}

// The postfix program run plainly, every operand evaluated: what eval computed before the lowering.
double runPostfix(const std::vector<Instr>& code, const double* m) {
    std::vector<double> s;
    for (const Instr& in : code) {
        if (in.op == Op::Const) {
            s.push_back(in.value);
            continue;
        }
        if (in.op == Op::Load) {
            s.push_back(m[in.slot]);
            continue;
        }
        if (in.op == Op::Neg || in.op == Op::Not) {
            s.back() = in.op == Op::Neg ? -s.back() : double(truth(s.back() == 0));
            continue;
        }
        const double b = s.back();
        s.pop_back();
        const double a = s.back();
        double v = 0;
        switch (in.op) {
        case Op::Add:
            v = a + b;
            break;
        case Op::Sub:
            v = a - b;
            break;
        case Op::Mul:
            v = a * b;
            break;
        case Op::Div:
            v = a / b;
            break;
        case Op::Eq:
            v = a == b;
            break;
        case Op::Ne:
            v = a != b;
            break;
        case Op::Lt:
            v = a < b;
            break;
        case Op::Gt:
            v = a > b;
            break;
        case Op::Le:
            v = a <= b;
            break;
        case Op::Ge:
            v = a >= b;
            break;
        case Op::And:
            v = (a != 0) & (b != 0);
            break;
        case Op::Or:
            v = (a != 0) | (b != 0);
            break;
        default:
            break;
        }
        s.back() = v;
    }
    return s.back();
}

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Random expression text over variables v0..v5 and constants that include 0, -0 and 1.
std::string randomText(std::mt19937& rng, int depth) {
    static const char* const kBinary[] = {"+", "-", "*", "/", "=", "!=", "<", ">", "<=", ">=", "&", "|"};
    static const char* const kLeaves[] = {"0", "-0", "1", "0.5", "2", "1e308", "UNDEFINED"};
    const unsigned pick = rng() % 10;
    if (depth == 0 || pick < 3) {
        if (rng() % 3 == 0) return kLeaves[rng() % std::size(kLeaves)];
        return "v" + std::to_string(rng() % 6);
    }
    if (pick == 3) return std::string(rng() % 2 ? "-" : "!") + "(" + randomText(rng, depth - 1) + ")";
    return "(" + randomText(rng, depth - 1) + " " + kBinary[rng() % std::size(kBinary)] + " " +
           randomText(rng, depth - 1) + ")";
}

tp::SlotResolver resolver() {
    return [](std::string_view name, int) { return std::int32_t(name[1] - '0'); };
}

} // namespace

class TestExpressionLowering : public QObject {
    Q_OBJECT
  private slots:
    void randomExpressionsAreBitIdentical();
    void equalPrecedenceChainsShortCircuit();
    void commonShapesAreFused();
    void constantLogicIsFolded();
    void longChainsStillRun();
    void everyLogicStepIsExact();
};

// Each fused step `top & (l CMP r)` / `top | (l CMP r)`: both logics, the six comparisons, the three operand
// places, a top that is any number or one that is always 0 or 1, on ordinary and special values.
void TestExpressionLowering::everyLogicStepIsExact() {
    const double nan = std::numeric_limits<double>::quiet_NaN(),
                 inf = std::numeric_limits<double>::infinity();
    const std::array<double, 7> values{0.0, -0.0, 1.0, 0.5, -2.0, nan, inf};
    const char* const logics[] = {"&", "|"};
    const char* const compares[] = {"=", "!=", "<", ">", "<=", ">="};
    const char* const places[] = {"v1 %1 0.5", "v1 %1 v2", "0.5 %1 v2"};
    const char* const tops[] = {"v0", "(v0 > 0)", "!v0"};
    std::array<bool, 256> steps{};
    for (const char* logic : logics)
        for (const char* cmp : compares)
            for (const char* place : places)
                for (const char* top : tops) {
                    const QString text = QString("%1 %2 (%3)").arg(top, logic, QString(place).arg(cmp));
                    const tp::ExprResult r = tp::compileExpression(text.toStdString(), resolver());
                    QVERIFY2(r.expr, qPrintable(text));
                    const auto& low = r.expr->lowered(); // [top..., the step, End]
                    QVERIFY(low.size() >= 3);
                    steps[low[low.size() - 2].op] = true;
                    for (double a : values)
                        for (double b : values)
                            for (double c : values) {
                                const std::array<double, 3> m{a, b, c};
                                const double expected = runPostfix(r.expr->code(), m.data());
                                const double got = r.expr->eval(m.data());
                                QVERIFY2(sameBits(got, expected),
                                         qPrintable(QString("%1 on %2 %3 %4: %5, expected %6")
                                                        .arg(text)
                                                        .arg(a)
                                                        .arg(b)
                                                        .arg(c)
                                                        .arg(got)
                                                        .arg(expected)));
                            }
                }
    // 2 logics x 6 comparisons x 3 places, each with a plain and a 0-or-1 top: 72 fused steps.
    QCOMPARE(std::count(steps.begin(), steps.end(), true), 72);
}

void TestExpressionLowering::randomExpressionsAreBitIdentical() {
    const double nan = std::numeric_limits<double>::quiet_NaN(),
                 inf = std::numeric_limits<double>::infinity();
    const std::array<double, 10> special{0.0, -0.0, 1.0, -1.0, 0.5, nan, inf, -inf, 3.0, 1e308};
    std::mt19937 rng(13);
    int compared = 0, skipped = 0;
    std::array<bool, 256> seen{};
    for (int i = 0; i < 4000; ++i) {
        const std::string text = randomText(rng, 1 + i % 8);
        const tp::ExprResult r = tp::compileExpression(text, resolver());
        QVERIFY2(r.expr, text.c_str());
        for (int trial = 0; trial < 20; ++trial) {
            std::array<double, 6> memory;
            for (double& v : memory) v = special[rng() % special.size()];
            const double expected = runPostfix(r.expr->code(), memory.data());
            const double got = r.expr->eval(memory.data());
            QVERIFY2(sameBits(got, expected) || (std::isnan(got) && std::isnan(expected)),
                     qPrintable(QString("%1 = %2, expected %3").arg(text.c_str()).arg(got).arg(expected)));
            ++compared;
        }
        const auto& low = r.expr->lowered();
        for (const auto& in : low) {
            skipped += in.op == 5 || in.op == 6; // the short-circuit jumps
            seen[in.op] = true;
        }
    }
    // The interpreter's table of instruction codes (threaded dispatch) is exercised nearly whole (of its 164
    // codes the & and | forms with a constant side never come out of the lowering: they are folded), and a
    // code out of place in the table would compute another operation here. everyLogicStepIsExact covers
    // the & and | steps one by one.
    QVERIFY(std::count(seen.begin(), seen.end(), true) >= 140);
    QVERIFY(compared == 80000);
    QVERIFY(skipped > 100); // the random texts do exercise the short-circuit path
}

// & and | have equal precedence, left to right: `a | b & c` is `(a | b) & c`, skipping or not.
void TestExpressionLowering::equalPrecedenceChainsShortCircuit() {
    std::array<double, 6> m{1, 0, 0, 0, 0, 0};
    const auto eval = [&](const char* text) {
        return tp::compileExpression(text, resolver()).expr->eval(m.data());
    };
    QCOMPARE(eval("v0 | v1 & v2"), 0.0); // (1 | 0) & 0; C precedence would give 1
    QCOMPARE(eval("v1 & v2 | v0"), 1.0); // (0 & 0) | 1
    QCOMPARE(eval("v1 & v0 | v0 & v2"), 0.0);
    QCOMPARE(eval("v0 & (v1 / v1) | v1"), 1.0); // NaN is non-zero: 1 & NaN is 1
    QCOMPARE(eval("-0 | v1"), 0.0);
    QVERIFY(!std::signbit(eval("v0 * -0 & v0"))); // a logical result is +0, never the -0 it tested
    // The same with right sides long enough to be skipped.
    const char* const longRight = "(v1 + v2 + v3 + v4 + v5 + v1 + v2 + v3 + v4)";
    QCOMPARE(eval(qPrintable(QString("v1 & %1 | v0").arg(longRight))), 1.0);
    QCOMPARE(eval(qPrintable(QString("v0 | %1 & v1").arg(longRight))), 0.0);
    QVERIFY(!std::signbit(eval(qPrintable(QString("v0 * -0 & %1").arg(longRight)))));
    QCOMPARE(eval(qPrintable(QString("v0 & %1 / v1").arg(longRight))), 1.0); // 1 & 0/0 (NaN) is 1
}

void TestExpressionLowering::commonShapesAreFused() {
    const auto count = [](const char* text) {
        return tp::compileExpression(text, resolver()).expr->lowered().size() - 1; // without End
    };
    QCOMPARE(count("v0 > 0.5"), size_t(1));
    QCOMPARE(count("v0 < v1"), size_t(1));
    QCOMPARE(count("0.5 < v1"), size_t(1));
    QCOMPARE(count("v0 + v1 > 1"), size_t(2));
    // Four comparisons joined by &: 15 postfix instructions, 4 lowered, without a branch (a jump on the
    // changing values would be mispredicted half the time).
    const tp::ExprResult four =
        tp::compileExpression("v0 > 0.1 & v1 < 0.2 & v2 > 0.3 & v3 < 0.4", resolver());
    QCOMPARE(four.expr->code().size(), size_t(15));
    QCOMPARE(four.expr->lowered().size() - 1, size_t(4));
    QCOMPARE(count("v0 < 1 | v1 = v2 & 2 > v3"), size_t(3));
    // A long right side is skipped: its jump goes straight past it, to the end.
    const tp::ExprResult skip =
        tp::compileExpression("v0 > 1 & v1 + v2 * v3 - v4 / v5 + v1 * v2 - v3 + v4 * v5 > 2", resolver());
    QCOMPARE(skip.expr->lowered()[1].op, std::uint8_t(5)); // the & jump
    QCOMPARE(skip.expr->lowered()[1].a, std::int32_t(skip.expr->lowered().size() - 1));
}

void TestExpressionLowering::constantLogicIsFolded() {
    std::array<double, 6> m{2, 0, 0, 0, 0, 0};
    const auto check = [&](const char* text, double value, size_t size) {
        const tp::ExprResult r = tp::compileExpression(text, resolver());
        QCOMPARE(r.expr->eval(m.data()), value);
        QCOMPARE(r.expr->lowered().size() - 1, size);
    };
    check("v0 & 0", 0.0, 1);
    check("0 & v0", 0.0, 1);
    check("v0 | 3", 1.0, 1);
    check("v0 & 3", 1.0, 2); // v0 != 0
    check("0 | v1", 0.0, 2);
    check("1 & v0 > 1", 1.0, 1);
}

void TestExpressionLowering::longChainsStillRun() {
    std::string text = "v0";
    for (int i = 0; i < 5000; ++i) text += i % 2 ? " + v0" : " - v1";
    std::array<double, 6> m{1, 2, 0, 0, 0, 0};
    const tp::ExprResult r = tp::compileExpression(text, resolver());
    QVERIFY(r.expr);
    QCOMPARE(r.expr->eval(m.data()), runPostfix(r.expr->code(), m.data()));
}

QTEST_APPLESS_MAIN(TestExpressionLowering)
#include "test_expression_lowering.moc"
