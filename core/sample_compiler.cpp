#include "sample_compiler.h"

#include "program.h"

namespace tp {

SampleCompiler::SampleCompiler(Program& program, Diagnostics& diags, SlotFor slotFor)
    : program_(program), diags_(diags), slotFor_(std::move(slotFor)),
      js_(program.memory == MemoryKind::JavaScript) {}

void SampleCompiler::error(const SourceLoc& loc, std::string message) {
    if (++errors_ <= kMaxListedErrors)
        diags_.error(loc, std::move(message));
    else if (errors_ == kMaxListedErrors + 1)
        firstUnlisted_ = loc;
}

void SampleCompiler::add(const Value& s) {
    rows_.addRow();
    if (js_) texts_.addRow();
    if (s.isNull()) return;
    if (!s.isMap()) {
        error(s.loc, "a sample must be a map {variable: value}");
        return;
    }
    for (const auto& e : s.entries()) {
        const std::int32_t slot = slotFor_(e.key, e.keyLoc);
        if (js_ && slot >= program_.js.firstVariable) {
            // A sample sets the whole variable: any YAML value, as JSON.
            texts_.add(slot, yamlToValueText(e.value));
            continue;
        }
        std::optional<double> v = e.value.isScalar() ? parseNumber(e.value.text()) : std::nullopt;
        if (!v) {
            error(e.value.loc, "sample value of `" + e.key + "` must be a number");
            continue;
        }
        rows_.add(slot, *v);
    }
}

void SampleCompiler::addList(const Value& samples) {
    if (samples.isNull()) return;
    if (!samples.isList()) {
        error(samples.loc, "`samples` must be a list of {variable: value} maps, one per tick");
        return;
    }
    for (const auto& s : samples.items()) add(s);
}

SampleRows SampleCompiler::finish() {
    if (errors_ > kMaxListedErrors)
        diags_.error(firstUnlisted_, "and " + std::to_string(errors_ - kMaxListedErrors) +
                                         " more errors in the samples from here on (only the first " +
                                         std::to_string(kMaxListedErrors) + " are listed)");
    rows_.shrinkToFit();
    texts_.shrinkToFit();
    program_.js.samples = std::move(texts_);
    return std::move(rows_);
}

} // namespace tp
