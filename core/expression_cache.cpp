#include "expression_cache.h"

#include "expression_lowering.h"

#include <algorithm>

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
    std::vector<std::int32_t> slotOf; // by index into e.names
    ExprResult r = compileExpression(text, [&](std::string_view name, int column) {
        const std::int32_t slot = resolve(name, column);
        auto known = std::find(e.names.begin(), e.names.end(), name);
        if (known == e.names.end()) {
            e.names.emplace_back(name);
            slotOf.push_back(slot);
            known = e.names.end() - 1;
        }
        e.reads.push_back({static_cast<std::int32_t>(known - e.names.begin()), column});
        return slot;
    });
    if (!r.expr) return r;
    e.code = r.expr->lowered();
    e.maxStack = r.expr->maxStack();
    e.diags = r.diags;
    mapSlots(e.code, [&](std::int32_t slot) {
        return static_cast<std::int32_t>(std::find(slotOf.begin(), slotOf.end(), slot) - slotOf.begin());
    });
    entries_.emplace(std::string(text), std::move(e));
    return r;
}

void ExpressionCache::endBuild() {
    std::erase_if(entries_, [](const auto& kv) { return !kv.second.used; });
    for (auto& [text, e] : entries_) e.used = false;
}

} // namespace tp
