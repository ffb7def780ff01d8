#include "expression_lowering.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace tp {

namespace {

constexpr int kMaxStack = 64; // as compileExpression's limit
// Deeper trees (long chains like a + b + c + ...) are translated one postfix instruction at a time instead
// of recursively, so lowering never recurses deeply.
constexpr int kMaxTreeDepth = 200;
// The smallest right side of & or | worth a branch that skips it (see emitLogic).
constexpr int kSkipWorth = 16;

// Instructions. A binary operation (Add..Ge, ten of them) comes in kForms forms, by where its operands are:
// l is the left operand, r the right one, `top` the stack's top, m[] the memory.
enum : std::uint8_t {
    kConst, // push k
    kLoad,  // push m[a]
    kNeg,
    kNot,
    kTruth, // top = (top != 0)
    kJz,    // & : if top == 0, top = 0 and jump to a; else pop (the right side gives the value)
    kJnz,   // | : if top != 0, top = 1 and jump to a; else pop
    kEnd,
    kBinary,
};
enum Form : std::uint8_t {
    kStack, // top = pop() op top
    kTopK,  // top = top op k
    kTopL,  // top = top op m[a]
    kKTop,  // top = k op top
    kLK,    // push m[a] op k
    kLL,    // push m[a] op m[b]
    kKL,    // push k op m[a]
    kForms,
};
constexpr int kBinaryOps = static_cast<int>(Op::Or) - static_cast<int>(Op::Add) + 1;
constexpr int kLogicCompare = kBinary + kBinaryOps * kForms;
constexpr int kCompareOps = static_cast<int>(Op::Ge) - static_cast<int>(Op::Eq) + 1;
static_assert(kLogicCompare + 4 * kCompareOps * 3 <= 256);

constexpr std::uint8_t binary(Op op, Form form) {
    return static_cast<std::uint8_t>(kBinary + (static_cast<int>(op) - static_cast<int>(Op::Add)) * kForms +
                                     form);
}

// `top & (l cmp r)` or `top | (l cmp r)` with the comparison's operands in the kLK, kLL or kKL places:
// the shape of every step of a chain like `a > 1 & b < 2 & c = 3`. truthTop: the left side is always 0 or
// 1 (a comparison, !, & or |), so the step combines the comparison's 0 or 1 with it arithmetically
// (`top * c` for &, `max(top, c)` for |: the same +0 or 1 without testing top against 0).
constexpr std::uint8_t logicCompare(Op logic, Op cmp, Form form, bool truthTop = false) {
    return static_cast<std::uint8_t>(kLogicCompare +
                                     ((truthTop * 2 + (logic == Op::Or)) * kCompareOps +
                                      (static_cast<int>(cmp) - static_cast<int>(Op::Eq))) *
                                         3 +
                                     (form - kLK));
}

bool isCompare(Op op) {
    return op >= Op::Eq && op <= Op::Ge;
}

// Whether a value is always exactly 0 or 1, so `& x` and `| x` need no kTruth after it.
bool isTruthOp(Op op) {
    return (op >= Op::Eq && op <= Op::Ge) || op == Op::Not || op == Op::And || op == Op::Or;
}

// Branch-free (setcc + convert), as the postfix interpreter.
inline double truth(bool b) {
    return static_cast<double>(b);
}

// The expression as a tree, built from the postfix code.
struct Node {
    enum Kind : std::uint8_t { Const, Load, Unary, Binary, Truth } kind = Const;
    Op op = Op::Const;
    int l = -1, r = -1;
    std::int32_t slot = 0;
    double k = 0;
    int depth = 1;
    int size = 1; // nodes in the subtree
};

class Lowering {
  public:
    explicit Lowering(const std::vector<Instr>& code) : code_(code) {}

    std::vector<FastInstr> run() {
        const int root = buildTree();
        if (root >= 0 && nodes_[static_cast<std::size_t>(root)].depth <= kMaxTreeDepth) {
            emit(root);
        } else {
            translate();
        }
        out_.push_back(make(kEnd));
        threadJumps();
        if (stackDepth() > kMaxStack) { // cannot happen (each form needs no more than the postfix code)
            out_.clear();
            translate();
            out_.push_back(make(kEnd));
        }
        out_.shrink_to_fit();
        return std::move(out_);
    }

  private:
    static FastInstr make(std::uint8_t op, std::int32_t a = 0) {
        FastInstr in;
        in.op = op;
        in.a = a;
        return in;
    }
    static FastInstr withK(std::uint8_t op, double k, std::int32_t a = 0) {
        FastInstr in = make(op, a);
        in.k = k;
        return in;
    }

    Node& at(int i) { return nodes_[static_cast<std::size_t>(i)]; }

    // Returns the root, or -1 when the code is not a well-formed expression (it always is).
    int buildTree() {
        std::vector<int> stack;
        for (const Instr& in : code_) {
            Node n;
            n.op = in.op;
            if (in.op == Op::Const || in.op == Op::Load) {
                n.kind = in.op == Op::Const ? Node::Const : Node::Load;
                n.slot = in.slot;
                n.k = in.value;
            } else if (in.op == Op::Neg || in.op == Op::Not) {
                if (stack.empty()) return -1;
                n.kind = Node::Unary;
                n.l = stack.back();
                n.depth = at(n.l).depth + 1;
                n.size = at(n.l).size + 1;
                stack.pop_back();
            } else {
                if (stack.size() < 2) return -1;
                n.kind = Node::Binary;
                n.r = stack.back();
                stack.pop_back();
                n.l = stack.back();
                stack.pop_back();
                n.depth = std::max(at(n.l).depth, at(n.r).depth) + 1;
                n.size = at(n.l).size + at(n.r).size + 1;
                if (n.op == Op::And || n.op == Op::Or) foldLogic(n);
            }
            nodes_.push_back(n);
            stack.push_back(static_cast<int>(nodes_.size()) - 1);
        }
        return stack.size() == 1 ? stack.back() : -1;
    }

    // `x & c`, `c & x`, `x | c`, `c | x` with a constant c: the result is a constant or (x != 0).
    // (a & b) is (a != 0) & (b != 0) and neither side has effects, so the other side's value is not needed.
    void foldLogic(Node& n) {
        const bool leftConst = at(n.l).kind == Node::Const, rightConst = at(n.r).kind == Node::Const;
        if (!leftConst && !rightConst) return;
        const double c = leftConst ? at(n.l).k : at(n.r).k;
        const int other = leftConst ? n.r : n.l;
        const bool decides = n.op == Op::And ? c == 0 : c != 0; // 0 & x is 0; c | x is 1 for c != 0
        if (decides) {
            const double value = truth(n.op == Op::Or);
            n = Node{};
            n.kind = Node::Const;
            n.k = value;
            return;
        }
        const int depth = at(other).depth + 1, size = at(other).size + 1;
        n = Node{};
        n.kind = Node::Truth;
        n.l = other;
        n.depth = depth;
        n.size = size;
    }

    bool isTruthValued(int i) {
        const Node& n = at(i);
        return n.kind == Node::Truth ||
               ((n.kind == Node::Unary || n.kind == Node::Binary) && isTruthOp(n.op));
    }

    void emit(int i) {
        const Node n = at(i);
        switch (n.kind) {
        case Node::Const:
            out_.push_back(withK(kConst, n.k));
            return;
        case Node::Load:
            out_.push_back(make(kLoad, n.slot));
            return;
        case Node::Truth:
            emit(n.l);
            if (!isTruthValued(n.l)) out_.push_back(make(kTruth));
            return;
        case Node::Unary:
            emit(n.l);
            out_.push_back(make(n.op == Op::Neg ? kNeg : kNot));
            return;
        case Node::Binary:
            if (n.op == Op::And || n.op == Op::Or) return emitLogic(n);
            return emitBinary(n);
        }
    }

    // A jump on data that changes from tick to tick is mispredicted about half the time, which costs more
    // than a few instructions: & and | skip only a right side of at least kSkipWorth tree nodes, and
    // otherwise compute both sides without a branch, the right one fused with them when it is a comparison.
    void emitLogic(const Node& n) {
        const Node& r = at(n.r);
        if (r.size >= kSkipWorth) {
            emit(n.l);
            const std::size_t jump = out_.size();
            out_.push_back(make(n.op == Op::And ? kJz : kJnz));
            emit(n.r);
            if (!isTruthValued(n.r)) out_.push_back(make(kTruth));
            out_[jump].a = static_cast<std::int32_t>(out_.size());
            return;
        }
        if (r.kind == Node::Binary && isCompare(r.op)) {
            const Node &rl = at(r.l), &rr = at(r.r);
            const bool t = isTruthValued(n.l);
            if (rl.kind == Node::Load && rr.kind == Node::Const) {
                emit(n.l);
                out_.push_back(withK(logicCompare(n.op, r.op, kLK, t), rr.k, rl.slot));
                return;
            }
            if (rl.kind == Node::Load && rr.kind == Node::Load) {
                emit(n.l);
                FastInstr in = make(logicCompare(n.op, r.op, kLL, t), rl.slot);
                in.b = rr.slot;
                out_.push_back(in);
                return;
            }
            if (rl.kind == Node::Const && rr.kind == Node::Load) {
                emit(n.l);
                out_.push_back(withK(logicCompare(n.op, r.op, kKL, t), rl.k, rr.slot));
                return;
            }
        }
        emitBinary(n);
    }

    void emitBinary(const Node& n) {
        const Node &l = at(n.l), &r = at(n.r);
        if (l.kind == Node::Load && r.kind == Node::Const) {
            out_.push_back(withK(binary(n.op, kLK), r.k, l.slot));
        } else if (l.kind == Node::Load && r.kind == Node::Load) {
            FastInstr in = make(binary(n.op, kLL), l.slot);
            in.b = r.slot;
            out_.push_back(in);
        } else if (l.kind == Node::Const && r.kind == Node::Load) {
            out_.push_back(withK(binary(n.op, kKL), l.k, r.slot));
        } else if (r.kind == Node::Const) {
            emit(n.l);
            out_.push_back(withK(binary(n.op, kTopK), r.k));
        } else if (r.kind == Node::Load) {
            emit(n.l);
            out_.push_back(make(binary(n.op, kTopL), r.slot));
        } else if (l.kind == Node::Const) {
            emit(n.r);
            out_.push_back(withK(binary(n.op, kKTop), l.k));
        } else {
            emit(n.l);
            emit(n.r);
            out_.push_back(make(binary(n.op, kStack)));
        }
    }

    // One instruction per postfix one (& and | without short-circuit: kStack forms of their own).
    void translate() {
        for (const Instr& in : code_) {
            switch (in.op) {
            case Op::Const:
                out_.push_back(withK(kConst, in.value));
                break;
            case Op::Load:
                out_.push_back(make(kLoad, in.slot));
                break;
            case Op::Neg:
                out_.push_back(make(kNeg));
                break;
            case Op::Not:
                out_.push_back(make(kNot));
                break;
            default:
                out_.push_back(make(binary(in.op, kStack)));
                break;
            }
        }
    }

    // A jump landing on a jump of the same kind takes it too (the value it lands with decides it again).
    void threadJumps() {
        for (FastInstr& in : out_) {
            if (in.op != kJz && in.op != kJnz) continue;
            while (out_[static_cast<std::size_t>(in.a)].op == in.op)
                in.a = out_[static_cast<std::size_t>(in.a)].a;
        }
    }

    int stackDepth() const {
        int depth = 0, most = 0;
        for (const FastInstr& in : out_) {
            if (in.op == kConst || in.op == kLoad) {
                ++depth;
            } else if (in.op == kJz || in.op == kJnz) {
                --depth; // falling through
            } else if (in.op >= kBinary && in.op < kLogicCompare) {
                const int form = (in.op - kBinary) % kForms;
                depth += form == kStack ? -1 : form >= kLK ? 1 : 0;
            }
            most = std::max(most, depth);
        }
        return most;
    }

    const std::vector<Instr>& code_;
    std::vector<Node> nodes_;
    std::vector<FastInstr> out_;
};

} // namespace

std::vector<FastInstr> lowerExpression(const std::vector<Instr>& code) {
    return Lowering(code).run();
}

void mapSlots(std::vector<FastInstr>& code, const std::function<std::int32_t(std::int32_t)>& slot) {
    for (FastInstr& in : code) {
        // Where the operands are: kLoad and the forms that read memory (see Form).
        int form = -1;
        if (in.op == kLoad)
            form = kTopL; // a slot in `a`, as kTopL
        else if (in.op >= kBinary && in.op < kLogicCompare)
            form = (in.op - kBinary) % kForms;
        else if (in.op >= kLogicCompare)
            form = kLK + (in.op - kLogicCompare) % 3;
        if (form == kTopL || form == kLK || form == kLL || form == kKL) in.a = slot(in.a);
        if (form == kLL) in.b = slot(in.b);
    }
}

// The interpreter. Under GCC and clang each instruction jumps straight to the next one's code through a
// table of label addresses (threaded code: one indirect jump per instruction, each predicted on its own,
// and no bounds check), elsewhere a switch in a loop does the same. TP_CASE names an instruction's code,
// TP_NEXT goes on with the next instruction and TP_JUMP with the one `ip` points at.
#if defined(__GNUC__)
#define TP_THREADED 1
#define TP_CASE(INDEX, LABEL)                                                                                \
    LABEL:
#define TP_JUMP goto* kTable[ip->op]
#else
#define TP_THREADED 0
#define TP_CASE(INDEX, LABEL) case INDEX:
#define TP_JUMP continue
#endif
#define TP_NEXT                                                                                              \
    ++ip;                                                                                                    \
    TP_JUMP

// Each binary operation in its kForms forms; EXPR computes it from `l` and `r`.
#define TP_BINARY_CASES(OP, EXPR)                                                                            \
    TP_CASE(binary(Op::OP, kStack), L_##OP##_kStack) {                                                       \
        const double l = *--sp, r = top;                                                                     \
        top = EXPR;                                                                                          \
        TP_NEXT;                                                                                             \
    }                                                                                                        \
    TP_CASE(binary(Op::OP, kTopK), L_##OP##_kTopK) {                                                         \
        const double l = top, r = ip->k;                                                                     \
        top = EXPR;                                                                                          \
        TP_NEXT;                                                                                             \
    }                                                                                                        \
    TP_CASE(binary(Op::OP, kTopL), L_##OP##_kTopL) {                                                         \
        const double l = top, r = memory[ip->a];                                                             \
        top = EXPR;                                                                                          \
        TP_NEXT;                                                                                             \
    }                                                                                                        \
    TP_CASE(binary(Op::OP, kKTop), L_##OP##_kKTop) {                                                         \
        const double l = ip->k, r = top;                                                                     \
        top = EXPR;                                                                                          \
        TP_NEXT;                                                                                             \
    }                                                                                                        \
    TP_CASE(binary(Op::OP, kLK), L_##OP##_kLK) {                                                             \
        const double l = memory[ip->a], r = ip->k;                                                           \
        *sp++ = top;                                                                                         \
        top = EXPR;                                                                                          \
        TP_NEXT;                                                                                             \
    }                                                                                                        \
    TP_CASE(binary(Op::OP, kLL), L_##OP##_kLL) {                                                             \
        const double l = memory[ip->a], r = memory[ip->b];                                                   \
        *sp++ = top;                                                                                         \
        top = EXPR;                                                                                          \
        TP_NEXT;                                                                                             \
    }                                                                                                        \
    TP_CASE(binary(Op::OP, kKL), L_##OP##_kKL) {                                                             \
        const double l = ip->k, r = memory[ip->a];                                                           \
        *sp++ = top;                                                                                         \
        top = EXPR;                                                                                          \
        TP_NEXT;                                                                                             \
    }

// `top & (l CMP r)` and `top | (l CMP r)`: as And and Or on the comparison's 0 or 1; the T forms when top
// is known to be 0 or 1.
#define TP_LOGIC_COMPARE_ONE(NAME, LOGIC, TRUTH_TOP, CMP, FORM, L, R, EXPR, COMBINE)                         \
    TP_CASE(logicCompare(Op::LOGIC, Op::CMP, FORM, TRUTH_TOP), L_##NAME##_##CMP##_##FORM) {                  \
        const double l = L, r = R;                                                                           \
        const bool c = EXPR;                                                                                 \
        top = COMBINE;                                                                                       \
        TP_NEXT;                                                                                             \
    }
#define TP_LOGIC_COMPARE_FORMS(NAME, LOGIC, TRUTH_TOP, CMP, EXPR, COMBINE)                                   \
    TP_LOGIC_COMPARE_ONE(NAME, LOGIC, TRUTH_TOP, CMP, kLK, memory[ip->a], ip->k, EXPR, COMBINE)              \
    TP_LOGIC_COMPARE_ONE(NAME, LOGIC, TRUTH_TOP, CMP, kLL, memory[ip->a], memory[ip->b], EXPR, COMBINE)      \
    TP_LOGIC_COMPARE_ONE(NAME, LOGIC, TRUTH_TOP, CMP, kKL, ip->k, memory[ip->a], EXPR, COMBINE)
#define TP_LOGIC_COMPARE_CASES(CMP, EXPR)                                                                    \
    TP_LOGIC_COMPARE_FORMS(And, And, false, CMP, EXPR, truth((top != 0) & c))                                \
    TP_LOGIC_COMPARE_FORMS(Or, Or, false, CMP, EXPR, truth((top != 0) | c))                                  \
    TP_LOGIC_COMPARE_FORMS(AndT, And, true, CMP, EXPR, (top * truth(c)))                                     \
    TP_LOGIC_COMPARE_FORMS(OrT, Or, true, CMP, EXPR, std::max(top, truth(c)))

#if TP_THREADED
// Label addresses and computed gotos are GNU extensions that -Wpedantic reports; they are used here only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
// The table lists the labels in the order of the instruction codes: kConst..kEnd, then binary(op, form)
// for op Add..Or and form kStack..kKL, then logicCompare(logic, cmp, form) for logic And, Or, cmp Eq..Ge
// and form kLK, kLL, kKL, then the same with a 0-or-1 top (test_expression_lowering runs nearly every one
// of them against the postfix program).
#define TP_BINARY_LABELS(OP)                                                                                 \
    &&L_##OP##_kStack, &&L_##OP##_kTopK, &&L_##OP##_kTopL, &&L_##OP##_kKTop, &&L_##OP##_kLK, &&L_##OP##_kLL, \
        &&L_##OP##_kKL
#define TP_LOGIC_COMPARE_LABELS(LOGIC)                                                                       \
    &&L_##LOGIC##_Eq_kLK, &&L_##LOGIC##_Eq_kLL, &&L_##LOGIC##_Eq_kKL, &&L_##LOGIC##_Ne_kLK,                  \
        &&L_##LOGIC##_Ne_kLL, &&L_##LOGIC##_Ne_kKL, &&L_##LOGIC##_Lt_kLK, &&L_##LOGIC##_Lt_kLL,              \
        &&L_##LOGIC##_Lt_kKL, &&L_##LOGIC##_Gt_kLK, &&L_##LOGIC##_Gt_kLL, &&L_##LOGIC##_Gt_kKL,              \
        &&L_##LOGIC##_Le_kLK, &&L_##LOGIC##_Le_kLL, &&L_##LOGIC##_Le_kKL, &&L_##LOGIC##_Ge_kLK,              \
        &&L_##LOGIC##_Ge_kLL, &&L_##LOGIC##_Ge_kKL
static_assert(binary(Op::Add, kStack) == kEnd + 1 && logicCompare(Op::And, Op::Eq, kLK) == kLogicCompare &&
                  logicCompare(Op::Or, Op::Eq, kLK) == kLogicCompare + 3 * kCompareOps &&
                  logicCompare(Op::Or, Op::Ge, kKL, true) == kLogicCompare + 12 * kCompareOps - 1,
              "the label table's order");
#endif

// The stack keeps its top in a register; a push first saves the old top (0 at the start) into the array.
double runLowered(const FastInstr* code, const double* memory) {
#if TP_THREADED
    static void* const kTable[256] = {
        &&L_Const,
        &&L_Load,
        &&L_Neg,
        &&L_Not,
        &&L_Truth,
        &&L_Jz,
        &&L_Jnz,
        &&L_End,
        TP_BINARY_LABELS(Add),
        TP_BINARY_LABELS(Sub),
        TP_BINARY_LABELS(Mul),
        TP_BINARY_LABELS(Div),
        TP_BINARY_LABELS(Eq),
        TP_BINARY_LABELS(Ne),
        TP_BINARY_LABELS(Lt),
        TP_BINARY_LABELS(Gt),
        TP_BINARY_LABELS(Le),
        TP_BINARY_LABELS(Ge),
        TP_BINARY_LABELS(And),
        TP_BINARY_LABELS(Or),
        TP_LOGIC_COMPARE_LABELS(And),
        TP_LOGIC_COMPARE_LABELS(Or),
        TP_LOGIC_COMPARE_LABELS(AndT),
        TP_LOGIC_COMPARE_LABELS(OrT),
    };
#endif
    std::array<double, kMaxStack> stack;
    double* sp = stack.data();
    double top = 0;
    const FastInstr* ip = code;
#if TP_THREADED
    TP_JUMP;
    {
#else
    for (;;) {
        switch (ip->op) {
#endif
        TP_CASE(kConst, L_Const) {
            *sp++ = top;
            top = ip->k;
            TP_NEXT;
        }
        TP_CASE(kLoad, L_Load) {
            *sp++ = top;
            top = memory[ip->a];
            TP_NEXT;
        }
        TP_CASE(kNeg, L_Neg) {
            top = -top;
            TP_NEXT;
        }
        TP_CASE(kNot, L_Not) {
            top = truth(top == 0);
            TP_NEXT;
        }
        TP_CASE(kTruth, L_Truth) {
            top = truth(top != 0);
            TP_NEXT;
        }
        TP_CASE(kJz, L_Jz) {
            if (top == 0) {
                top = 0;
                ip = code + ip->a;
                TP_JUMP;
            }
            top = *--sp;
            TP_NEXT;
        }
        TP_CASE(kJnz, L_Jnz) {
            if (top != 0) {
                top = 1;
                ip = code + ip->a;
                TP_JUMP;
            }
            top = *--sp;
            TP_NEXT;
        }
        TP_CASE(kEnd, L_End) {
            return top;
        }
        TP_BINARY_CASES(Add, l + r)
        TP_BINARY_CASES(Sub, l - r)
        TP_BINARY_CASES(Mul, l * r)
        TP_BINARY_CASES(Div, l / r)
        TP_BINARY_CASES(Eq, truth(l == r))
        TP_BINARY_CASES(Ne, truth(l != r))
        TP_BINARY_CASES(Lt, truth(l < r))
        TP_BINARY_CASES(Gt, truth(l > r))
        TP_BINARY_CASES(Le, truth(l <= r))
        TP_BINARY_CASES(Ge, truth(l >= r))
        TP_BINARY_CASES(And, truth((l != 0) & (r != 0)))
        TP_BINARY_CASES(Or, truth((l != 0) | (r != 0)))
        TP_LOGIC_COMPARE_CASES(Eq, l == r)
        TP_LOGIC_COMPARE_CASES(Ne, l != r)
        TP_LOGIC_COMPARE_CASES(Lt, l < r)
        TP_LOGIC_COMPARE_CASES(Gt, l > r)
        TP_LOGIC_COMPARE_CASES(Le, l <= r)
        TP_LOGIC_COMPARE_CASES(Ge, l >= r)
#if TP_THREADED
    }
#else
        }
    }
#endif
    return top; // not reached: every program ends with kEnd
}

#if TP_THREADED
#pragma GCC diagnostic pop
#endif

#undef TP_THREADED
#undef TP_CASE
#undef TP_JUMP
#undef TP_NEXT
#undef TP_BINARY_CASES
#undef TP_LOGIC_COMPARE_CASES
#undef TP_LOGIC_COMPARE_ONE
#undef TP_LOGIC_COMPARE_FORMS
#undef TP_BINARY_LABELS
#undef TP_LOGIC_COMPARE_LABELS

} // namespace tp
