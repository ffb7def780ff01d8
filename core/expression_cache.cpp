#include "expression_cache.h"

#include "expression_lowering.h"

#include <unordered_map>
#include <utility>

namespace tp {

ExprResult ExpressionCache::compile(std::string_view text, const SlotResolver& resolve) {
    if (const auto it = entries_.find(text); it != entries_.end()) {
        Entry& e = it->second;
        e.used = true;
        ++hits_;
        std::vector<std::int32_t> slots(e.names.size(), 0);
        for (const Read& r : e.reads) slots[r.name] = resolve(e.names[r.name], r.column);
        std::vector<FastInstr> code = e.code;
        mapSlots(code, [&](std::int32_t name) { return slots[name]; });
        ExprResult out;
        out.expr = CompiledExpr::fromLowered(std::move(code), e.maxStack);
        out.diags = e.diags;
        return out;
    }
    Entry e;
    // Index into e.names by slot (distinct names have distinct slots): a short list for most texts, a
    // table for a generated chain of thousands of names (no quadratic search).
    std::vector<std::pair<std::int32_t, std::int32_t>> few;
    std::unordered_map<std::int32_t, std::int32_t> many;
    const auto indexOf = [&](std::int32_t slot) -> std::int32_t {
        if (!many.empty()) {
            const auto it = many.find(slot);
            return it == many.end() ? -1 : it->second;
        }
        for (const auto& [s, i] : few)
            if (s == slot) return i;
        return -1;
    };
    const auto add = [&](std::int32_t slot, std::int32_t index) {
        if (many.empty() && few.size() < 32) {
            few.emplace_back(slot, index);
            return;
        }
        if (many.empty()) many.insert(few.begin(), few.end());
        many.emplace(slot, index);
    };
    ExprResult r = compileExpression(text, [&](std::string_view name, int column) {
        const std::int32_t slot = resolve(name, column);
        std::int32_t index = indexOf(slot);
        if (index < 0) {
            index = static_cast<std::int32_t>(e.names.size());
            add(slot, index);
            e.names.emplace_back(name);
        }
        e.reads.push_back({index, column});
        return slot;
    });
    if (!r.expr) return r;
    e.code = r.expr->lowered();
    e.maxStack = r.expr->maxStack();
    e.diags = r.diags;
    mapSlots(e.code, indexOf);
    entries_.emplace(std::string(text), std::move(e));
    return r;
}

void ExpressionCache::endBuild() {
    std::erase_if(entries_, [](const auto& kv) { return !kv.second.used; });
    for (auto& [text, e] : entries_) e.used = false;
}

} // namespace tp
