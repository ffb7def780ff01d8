#include "js_memory.h"

#include "js_prelude.h"
#include "program.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

namespace tp {

namespace {

SourceLoc scriptLoc(const std::string& name, int line) {
    return {internPath(name), line > 0 ? line : 1, 1};
}

// Duktape names only the line of a syntax error. The character is found by compiling prefixes of the
// expression without their closing: a prefix that merely stops early fails at "end of input" (or an
// unterminated string); the shortest prefix that fails otherwise ends at the offending character. Such
// failures only grow with the prefix, so a binary search needs a dozen compiles, and only on an error.
SourceLoc syntaxErrorLoc(JsHeap& heap, const JsFunction& f, int line, const SourceLoc& fallback) {
    if (f.where.isNull() || f.textSize == 0) return fallback;
    auto failsHere = [&](std::size_t k) {
        JsError e;
        if (heap.checkFunction(f.source.substr(0, f.textBegin + k), "prefix", e)) return false;
        return e.message.find("end of input") == std::string::npos &&
               e.message.find("unterminated") == std::string::npos;
    };
    std::size_t lo = 1, hi = f.textSize;
    if (!failsHere(hi)) return f.where.locate(static_cast<int>(f.textSize)); // it failed at its end
    while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (failsHere(mid))
            hi = mid;
        else
            lo = mid + 1;
    }
    (void)line;
    SourceLoc at = f.where.locate(static_cast<int>(lo - 1));
    return at.known() ? at : fallback;
}

// The expression on one line, for a message.
std::string shortText(const JsFunction& f) {
    std::string t = f.source.substr(f.textBegin, f.textSize);
    for (char& c : t)
        if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    while (!t.empty() && t.back() == ' ') t.pop_back();
    while (!t.empty() && t.front() == ' ') t.erase(0, 1);
    return t.size() > 80 ? t.substr(0, 77) + "..." : t;
}

// "SyntaxError: parse error (line 1, end of input)" → "SyntaxError: parse error (at the end of input)":
// the line inside the compiled text means nothing to the user; the location says where.
std::string withoutInnerLine(std::string m) {
    const std::size_t p = m.rfind(" (line ");
    if (p == std::string::npos) return m;
    const bool end = m.find("end of input", p) != std::string::npos;
    return m.substr(0, p) + (end ? " (at the end of the expression)" : "");
}

} // namespace

JsMemory::JsMemory(const Program& p, Diagnostics* diags, JsLimits limits) : heap_(limits) {
    const JsProgram& js = p.js;
    JsError e;
    heap_.runScript(jsConstantsPrelude(), "<constants>", e);
    for (const JsScript& s : js.scripts)
        if (!heap_.runScript(s.source, s.name, e) && diags)
            diags->error(scriptLoc(s.name, e.line), "script `" + s.name + "` failed: " + e.message);
    heap_.runScript(jsRosPrelude(), "<ROS messages>", e);

    const std::size_t slots = p.slotNames.size();
    names_.reserve(slots);
    for (const std::string& n : p.slotNames) names_.push_back(heap_.name(n));
    for (std::int32_t s = 0; s < js.firstVariable && static_cast<std::size_t>(s) < slots; ++s)
        heap_.setNumber(names_[s], p.initial[s]);
    for (std::size_t s = static_cast<std::size_t>(js.firstVariable); s < slots; ++s) {
        const std::string& src = s < js.initial.size() ? js.initial[s] : std::string();
        if (src.empty()) {
            // Declared without a value: 0, unless a script defined it. Not declared: created by the sample
            // or action that sets it.
            if (s < js.declared.size() && js.declared[s] && heap_.text(names_[s]) == "undefined")
                heap_.setNumber(names_[s], 0);
            continue;
        }
        if (!heap_.setFromSource(names_[s], src, p.slotNames[s], e) && diags)
            diags->warning(s < js.initialLoc.size() ? js.initialLoc[s] : SourceLoc{},
                           "initial value `" + src + "` of `" + p.slotNames[s] + "` failed: " + e.message +
                               "; it starts undefined");
    }
    functionIndex_.reserve(js.functions.size());
    for (std::size_t f = 0; f < js.functions.size(); ++f) {
        const JsFunction& fn = js.functions[f];
        std::optional<int> i = heap_.compileFunction(fn.source, "node " + p.slotNames[fn.node].substr(9), e);
        if (!i) {
            ready_ = false;
            functionIndex_.push_back(-1);
            if (diags)
                diags->error(syntaxErrorLoc(heap_, fn, e.line, js.locate(f, e.line)),
                             withoutInnerLine(e.message) + " in `" + shortText(fn) + "`");
            continue;
        }
        functionIndex_.push_back(*i);
    }
    texts_.resize(slots);
    numbers_.assign(slots, std::nan(""));
    isNumber_.assign(slots, 0);
    for (std::size_t s = 0; s < slots; ++s) {
        double v = 0;
        texts_[s] = heap_.text(names_[s], &v);
        if (std::optional<double> n = heap_.number(names_[s])) numbers_[s] = *n, isNumber_[s] = 1;
    }
}

bool JsMemory::refresh(std::int32_t slot) {
    std::string t;
    if (std::optional<double> n = heap_.number(names_[slot])) {
        if (isNumber_[slot] && std::memcmp(&*n, &numbers_[slot], sizeof(double)) == 0) return false;
        numbers_[slot] = *n;
        isNumber_[slot] = 1;
        t = numberText(*n);
    } else {
        isNumber_[slot] = 0;
        t = heap_.text(names_[slot]);
    }
    if (t == texts_[slot]) return false;
    texts_[slot] = std::move(t);
    return true;
}

bool JsMemory::setText(std::int32_t slot, const std::string& text, JsError& error) {
    // texts() keeps the last value read: the next refresh() sees this one as a change.
    return heap_.setText(names_[slot], text, error);
}

std::optional<std::string> evaluateJsLiteral(const std::string& text, std::string& error) {
    std::string trimmed = text;
    while (!trimmed.empty() && std::isspace(static_cast<unsigned char>(trimmed.back()))) trimmed.pop_back();
    if (trimmed.find_first_not_of(" \t\r\n") == std::string::npos) {
        error = "a value is needed (a number, 'text', true, null, {...} or [...])";
        return std::nullopt;
    }
    // A heap of its own for each check (a few hundred microseconds): nothing typed before is kept.
    JsHeap heap(JsLimits{std::chrono::milliseconds(200), std::size_t(64) << 20});
    JsError e;
    heap.runScript(jsConstantsPrelude(), "<constants>", e);
    heap.runScript(jsRosPrelude(), "<ROS messages>", e);
    std::optional<std::string> v = heap.evaluate(trimmed, e);
    if (!v) error = e.message;
    return v;
}

} // namespace tp
