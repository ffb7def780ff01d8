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
static_assert(kLogicCompare + 2 * kCompareOps * 3 <= 256);

constexpr std::uint8_t binary(Op op, Form form) {
    return static_cast<std::uint8_t>(kBinary + (static_cast<int>(op) - static_cast<int>(Op::Add)) * kForms +
                                     form);
}

// `top & (l cmp r)` or `top | (l cmp r)` with the comparison's operands in the kLK, kLL or kKL places:
// the shape of every step of a chain like `a > 1 & b < 2 & c = 3`.
constexpr std::uint8_t logicCompare(Op logic, Op cmp, Form form) {
    return static_cast<std::uint8_t>(
        kLogicCompare +
        ((logic == Op::Or) * kCompareOps + (static_cast<int>(cmp) - static_cast<int>(Op::Eq))) * 3 +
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
            if (rl.kind == Node::Load && rr.kind == Node::Const) {
                emit(n.l);
                out_.push_back(withK(logicCompare(n.op, r.op, kLK), rr.k, rl.slot));
                return;
            }
            if (rl.kind == Node::Load && rr.kind == Node::Load) {
                emit(n.l);
                FastInstr in = make(logicCompare(n.op, r.op, kLL), rl.slot);
                in.b = rr.slot;
                out_.push_back(in);
                return;
            }
            if (rl.kind == Node::Const && rr.kind == Node::Load) {
                emit(n.l);
                out_.push_back(withK(logicCompare(n.op, r.op, kKL), rl.k, rr.slot));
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

// Each binary operation in its kForms forms; EXPR computes it from `l` and `r`.
#define TP_BINARY_CASES(OP, EXPR)                                                                            \
    case binary(OP, kStack): {                                                                               \
        const double l = *--sp, r = top;                                                                     \
        top = EXPR;                                                                                          \
        break;                                                                                               \
    }                                                                                                        \
    case binary(OP, kTopK): {                                                                                \
        const double l = top, r = ip->k;                                                                     \
        top = EXPR;                                                                                          \
        break;                                                                                               \
    }                                                                                                        \
    case binary(OP, kTopL): {                                                                                \
        const double l = top, r = memory[ip->a];                                                             \
        top = EXPR;                                                                                          \
        break;                                                                                               \
    }                                                                                                        \
    case binary(OP, kKTop): {                                                                                \
        const double l = ip->k, r = top;                                                                     \
        top = EXPR;                                                                                          \
        break;                                                                                               \
    }                                                                                                        \
    case binary(OP, kLK): {                                                                                  \
        const double l = memory[ip->a], r = ip->k;                                                           \
        *sp++ = top;                                                                                         \
        top = EXPR;                                                                                          \
        break;                                                                                               \
    }                                                                                                        \
    case binary(OP, kLL): {                                                                                  \
        const double l = memory[ip->a], r = memory[ip->b];                                                   \
        *sp++ = top;                                                                                         \
        top = EXPR;                                                                                          \
        break;                                                                                               \
    }                                                                                                        \
    case binary(OP, kKL): {                                                                                  \
        const double l = ip->k, r = memory[ip->a];                                                           \
        *sp++ = top;                                                                                         \
        top = EXPR;                                                                                          \
        break;                                                                                               \
    }

// `top & (l CMP r)` and `top | (l CMP r)`: as And and Or on the comparison's 0 or 1.
#define TP_LOGIC_COMPARE_ONE(LOGIC, CMP, FORM, L, R, EXPR, OPERATOR)                                         \
    case logicCompare(LOGIC, CMP, FORM): {                                                                   \
        const double l = L, r = R;                                                                           \
        top = truth((top != 0) OPERATOR(EXPR));                                                              \
        break;                                                                                               \
    }
#define TP_LOGIC_COMPARE_CASES(CMP, EXPR)                                                                    \
    TP_LOGIC_COMPARE_ONE(Op::And, CMP, kLK, memory[ip->a], ip->k, EXPR, &)                                   \
    TP_LOGIC_COMPARE_ONE(Op::And, CMP, kLL, memory[ip->a], memory[ip->b], EXPR, &)                           \
    TP_LOGIC_COMPARE_ONE(Op::And, CMP, kKL, ip->k, memory[ip->a], EXPR, &)                                   \
    TP_LOGIC_COMPARE_ONE(Op::Or, CMP, kLK, memory[ip->a], ip->k, EXPR, |)                                    \
    TP_LOGIC_COMPARE_ONE(Op::Or, CMP, kLL, memory[ip->a], memory[ip->b], EXPR, |)                            \
    TP_LOGIC_COMPARE_ONE(Op::Or, CMP, kKL, ip->k, memory[ip->a], EXPR, |)

// The stack keeps its top in a register; a push first saves the old top (0 at the start) into the array.
double runLowered(const FastInstr* code, const double* memory) {
    std::array<double, kMaxStack> stack;
    double* sp = stack.data();
    double top = 0;
    for (const FastInstr* ip = code;; ++ip) {
        switch (ip->op) {
        case kConst:
            *sp++ = top;
            top = ip->k;
            break;
        case kLoad:
            *sp++ = top;
            top = memory[ip->a];
            break;
        case kNeg:
            top = -top;
            break;
        case kNot:
            top = truth(top == 0);
            break;
        case kTruth:
            top = truth(top != 0);
            break;
        case kJz:
            if (top == 0) {
                top = 0;
                ip = code + ip->a - 1;
            } else {
                top = *--sp;
            }
            break;
        case kJnz:
            if (top != 0) {
                top = 1;
                ip = code + ip->a - 1;
            } else {
                top = *--sp;
            }
            break;
        case kEnd:
            return top;
            TP_BINARY_CASES(Op::Add, l + r)
            TP_BINARY_CASES(Op::Sub, l - r)
            TP_BINARY_CASES(Op::Mul, l * r)
            TP_BINARY_CASES(Op::Div, l / r)
            TP_BINARY_CASES(Op::Eq, truth(l == r))
            TP_BINARY_CASES(Op::Ne, truth(l != r))
            TP_BINARY_CASES(Op::Lt, truth(l < r))
            TP_BINARY_CASES(Op::Gt, truth(l > r))
            TP_BINARY_CASES(Op::Le, truth(l <= r))
            TP_BINARY_CASES(Op::Ge, truth(l >= r))
            TP_BINARY_CASES(Op::And, truth((l != 0) & (r != 0)))
            TP_BINARY_CASES(Op::Or, truth((l != 0) | (r != 0)))
            TP_LOGIC_COMPARE_CASES(Op::Eq, l == r)
            TP_LOGIC_COMPARE_CASES(Op::Ne, l != r)
            TP_LOGIC_COMPARE_CASES(Op::Lt, l < r)
            TP_LOGIC_COMPARE_CASES(Op::Gt, l > r)
            TP_LOGIC_COMPARE_CASES(Op::Le, l <= r)
            TP_LOGIC_COMPARE_CASES(Op::Ge, l >= r)
        }
    }
}

#undef TP_BINARY_CASES
#undef TP_LOGIC_COMPARE_CASES
#undef TP_LOGIC_COMPARE_ONE

} // namespace tp
