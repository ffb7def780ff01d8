// The expression language of conditions and actions (SPEC §4), compiled once into a small stack
// program bound to memory slots. Evaluating does no string work and no look-ups.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tp {

enum class Op : std::uint8_t {
    Const,
    Load, // push value / push mem[slot]
    Neg,
    Not, // unary -x, !x (1 if x == 0 else 0)
    Add,
    Sub,
    Mul,
    Div,
    Eq,
    Ne,
    Lt,
    Gt,
    Le,
    Ge,
    And,
    Or, // logical on non-zero, result 1/0
};

struct Instr {
    Op op;
    std::int32_t slot = 0; // Load
    double value = 0;      // Const
};

// The form eval runs (expression_lowering.h): `code()` lowered to fused instructions with short-circuit
// jumps; it computes exactly what `code()` does.
struct FastInstr {
    std::uint8_t op = 0;
    std::int32_t a = 0; // a slot, or a jump's target
    union {
        double k = 0;   // a constant
        std::int32_t b; // a second slot
    };
};

class CompiledExpr {
  public:
    double eval(const double* memory) const;
    // The postfix program as parsed (constants folded); eval runs its lowered form.
    const std::vector<Instr>& code() const { return code_; }
    const std::vector<FastInstr>& lowered() const { return fast_; }
    int maxStack() const { return maxStack_; }
    // The constant value when the expression reads no variable.
    std::optional<double> constant() const;
    // Frees the postfix program, keeping what eval runs: a program compiles a million conditions and never
    // reads their postfix form again. Afterwards code() is empty and constant() has no value.
    void dropPostfix() { std::vector<Instr>().swap(code_); }
    // An expression of lowered code alone (no postfix form), as dropPostfix leaves one: a kept compilation
    // with this build's slots bound into it (expression_cache.h).
    static CompiledExpr fromLowered(std::vector<FastInstr> lowered, int maxStack) {
        CompiledExpr e;
        e.fast_ = std::move(lowered);
        e.maxStack_ = maxStack;
        return e;
    }

  private:
    friend class ExprCompiler;
    std::vector<Instr> code_;
    std::vector<FastInstr> fast_;
    int maxStack_ = 0;
};

// A problem inside an expression; column is 1-based inside the expression text.
struct ExprDiag {
    bool error = true;
    int column = 1;
    std::string message;
};

// Called once per identifier occurrence; returns the memory slot the identifier is bound to.
// `column` is the identifier's 1-based column inside the text (for "undeclared" warnings).
using SlotResolver = std::function<std::int32_t(std::string_view name, int column)>;

struct ExprResult {
    std::optional<CompiledExpr> expr; // empty when there was an error
    std::vector<ExprDiag> diags;      // errors and warnings (mixed & and | without parentheses)
};

// Grammar, lowest precedence first: & | && || (equal, left to right); = == ! != < > <= >= (equal, left to
// right); + -; * /; unary - + !; numbers, identifiers [A-Za-z_][A-Za-z0-9_.]*, parentheses. The names
// RUNNING SUCCESS FAILURE UNDEFINED are constants 0 1 2 3 and are never passed to the resolver.
ExprResult compileExpression(std::string_view text, const SlotResolver& resolve);

// Identifiers the text mentions, in order of first appearance (constants excluded). Empty on syntax error.
std::vector<std::string> expressionIdentifiers(std::string_view text);

} // namespace tp
