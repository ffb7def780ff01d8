// The expression compiler on any text, then one evaluation: no crash, no undefined behaviour, and the
// compiler's own promises (an error exactly when nothing compiled, columns inside the text, a constant's
// value is what evaluating gives).
#include "expression.h"
#include "fuzz_util.h"

#include <cmath>
#include <cstring>
#include <map>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = fuzz::text(data, size);
    std::map<std::string, std::int32_t, std::less<>> slots;
    const tp::SlotResolver resolve = [&](std::string_view name, int column) {
        if (column < 1 || static_cast<std::size_t>(column) > text.size())
            fuzz::fail("resolver column outside the text", text);
        return slots.try_emplace(std::string(name), static_cast<std::int32_t>(slots.size())).first->second;
    };
    const tp::ExprResult r = tp::compileExpression(text, resolve);

    bool error = false;
    for (const tp::ExprDiag& d : r.diags) {
        error = error || d.error;
        if (d.column < 1 || static_cast<std::size_t>(d.column) > text.size() + 1)
            fuzz::fail("diagnostic column outside the text", text + "\n" + d.message);
        if (d.message.empty()) fuzz::fail("diagnostic without a message", text);
    }
    if (error == r.expr.has_value()) fuzz::fail("an error must come exactly when nothing compiled", text);
    (void)tp::expressionIdentifiers(text);
    if (!r.expr) return 0;

    // Memory as the executor keeps it: one double per slot, the states' small integers and others.
    std::vector<double> memory(slots.size() + 1);
    for (std::size_t i = 0; i < memory.size(); ++i) memory[i] = static_cast<double>(i % 4) - 0.5 * (i % 3);
    const double value = r.expr->eval(memory.data());
    if (const std::optional<double> c = r.expr->constant()) {
        const bool same = std::isnan(*c) ? std::isnan(value) : std::memcmp(&*c, &value, sizeof value) == 0;
        if (!same) fuzz::fail("constant() differs from eval()", text);
    }
    return 0;
}
