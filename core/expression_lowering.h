// The form of a compiled expression that eval runs: the postfix program (expression.h) rebuilt as a tree
// and emitted again as fused instructions. A comparison or arithmetic operation reads its variable and
// constant operands itself (x > 0.5 is one instruction, not three), `top & (x < y)` and `top | (x < 1)` are
// one instruction, and & or | with a constant side is folded. & and | skip their right side when the left
// one decides only when that side is long (16 tree nodes or more): numeric evaluation has no side effects
// and no errors, so skipping changes no result, but a branch on values that change every tick is
// mispredicted about half the time and costs more than a few instructions (measured in bench_engine's
// BM_TickDense). Every instruction computes what the postfix one did, in the same C++ expression on the
// same values, so results are bit-identical. Measured and not kept: evaluating a chain of comparisons
// (`a > 1 & b < 2 & ...`, most conditions) as a branch-free loop over compact steps, each computing its
// comparison's outcome bits with no dispatch, is slower than this code on BM_TickDense (15.6 against 13.3
// µs; as written with loads selected by form, 22 µs): the fused instructions do less work per comparison
// and their indirect jumps are well predicted.
#pragma once

#include "expression.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace tp {

// `code` lowered, ending with an End instruction; its stack is never deeper than `code`'s.
std::vector<FastInstr> lowerExpression(const std::vector<Instr>& code);

// Replaces every memory slot the code reads by slot(it), in place (jump targets and constants stay).
void mapSlots(std::vector<FastInstr>& code, const std::function<std::int32_t(std::int32_t)>& slot);

// Runs a lowered program (at most 64 values deep, as the postfix programs compileExpression accepts).
double runLowered(const FastInstr* code, const double* memory);

} // namespace tp
