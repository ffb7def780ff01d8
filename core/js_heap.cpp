#include "js_heap.h"

#include <duktape.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace tp {

struct JsHeap::Impl {
    JsLimits limits;
    duk_context* ctx = nullptr;
    // Allocation bookkeeping: every block carries its size in a header, so the cap can be kept.
    std::size_t used = 0;
    // The cap holds while script code runs (inside protected calls, where running out is a catchable
    // error); Treeplate's own small pushes between calls may pass it rather than abort the process.
    bool capped = false;
    // The current call's deadline; the time point's maximum when no call runs.
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    bool timedOut = false;
    // Value-stack slots: [0] is the global object, then every interned name and compiled function.
    std::vector<duk_idx_t> names, functions;

    bool inTick = false; // between beginTick and endTick the deadline is the tick's, set once
    void arm() {
        capped = true;
        if (inTick && deadline != std::chrono::steady_clock::time_point::max()) return;
        timedOut = false;
        deadline = std::chrono::steady_clock::now() + limits.callTime;
    }
    void disarm() {
        capped = false;
        if (!inTick) deadline = std::chrono::steady_clock::time_point::max();
    }
    // After a call was stopped, or ran past the tick's deadline and ended by an error of its own (on a slow
    // build Duktape's regexp step limit can come first), the next one gets a full time limit again.
    void rearmAfterTimeout() {
        if (inTick && (timedOut || std::chrono::steady_clock::now() >= deadline)) {
            timedOut = false;
            deadline = std::chrono::steady_clock::now() + limits.callTime;
        }
    }
    void takeError(JsError& e);
    bool run(const std::string& source, const std::string& name, unsigned flags, JsError& e);
    std::string textAt(duk_idx_t idx, double* numberOut);
    // Pushes the global `name` (undefined when reading it threw); true when it did not throw.
    bool get(int name);
    // Pops a value and stores it in the global `name`; false (error set) when that threw.
    bool put(int name, JsError* error);
    duk_idx_t keep() {
        duk_idx_t i = duk_get_top_index(ctx);
        duk_require_stack(ctx, 4);
        return i;
    }
};

} // namespace tp

namespace {

constexpr std::size_t kHeader = 16; // keeps the blocks 16-byte aligned

tp::JsHeap::Impl* implOf(void* udata) {
    return static_cast<tp::JsHeap::Impl*>(udata);
}

void* heapAlloc(void* udata, duk_size_t size) {
    auto* d = implOf(udata);
    if (d->capped && (size > d->limits.heapBytes || d->used + size > d->limits.heapBytes)) return nullptr;
    auto* p = static_cast<unsigned char*>(std::malloc(size + kHeader));
    if (!p) return nullptr;
    std::memcpy(p, &size, sizeof size);
    d->used += size;
    return p + kHeader;
}

void heapFree(void* udata, void* ptr) {
    if (!ptr) return;
    auto* p = static_cast<unsigned char*>(ptr) - kHeader;
    std::size_t size;
    std::memcpy(&size, p, sizeof size);
    implOf(udata)->used -= size;
    std::free(p);
}

void* heapRealloc(void* udata, void* ptr, duk_size_t size) {
    if (!ptr) return heapAlloc(udata, size);
    if (size == 0) {
        heapFree(udata, ptr);
        return nullptr;
    }
    auto* d = implOf(udata);
    auto* p = static_cast<unsigned char*>(ptr) - kHeader;
    std::size_t old;
    std::memcpy(&old, p, sizeof old);
    if (d->capped && size > old && d->used - old + size > d->limits.heapBytes) return nullptr;
    auto* q = static_cast<unsigned char*>(std::realloc(p, size + kHeader));
    if (!q) return nullptr;
    std::memcpy(q, &size, sizeof size);
    d->used = d->used - old + size;
    return q + kHeader;
}

// Only reached for an error outside any protected call, which this file never makes.
void heapFatal(void*, const char* msg) {
    std::fprintf(stderr, "treeplate: fatal JavaScript engine error: %s\n", msg ? msg : "");
    std::abort();
}

// [thrown] -> [] ; fills the JsError that udata points to.
duk_ret_t describeError(duk_context* ctx, void* udata) {
    auto* e = static_cast<tp::JsError*>(udata);
    if (duk_is_error(ctx, -1)) {
        if (duk_get_prop_string(ctx, -1, "lineNumber")) e->line = duk_to_int(ctx, -1);
        duk_pop(ctx);
        if (duk_get_prop_string(ctx, -1, "fileName") && duk_is_string(ctx, -1))
            e->file = duk_get_string(ctx, -1);
        duk_pop(ctx);
    }
    e->message = duk_to_string(ctx, -1);
    return 0;
}

duk_ret_t encodeTop(duk_context* ctx, void*) {
    duk_json_encode(ctx, -1);
    return 1;
}

duk_ret_t decodeTop(duk_context* ctx, void*) {
    duk_json_decode(ctx, -1);
    return 1;
}

// Reading or writing a global may run code (a getter or setter a script defined): always protected.
// A safe call sees the caller's whole value stack, so these address their arguments from the top.
// [key] -> [value]
duk_ret_t getGlobal(duk_context* ctx, void*) {
    duk_push_global_object(ctx); // [key, global]
    duk_dup(ctx, -2);            // [key, global, key]
    duk_get_prop(ctx, -2);       // [key, global, value]
    return 1;
}

// [key] -> []
duk_ret_t deleteGlobal(duk_context* ctx, void*) {
    duk_push_global_object(ctx); // [key, global]
    duk_dup(ctx, -2);
    duk_del_prop(ctx, -2);
    return 0;
}

// [key, value] -> []
duk_ret_t putGlobal(duk_context* ctx, void*) {
    duk_push_global_object(ctx); // [key, value, global]
    duk_dup(ctx, -3);
    duk_dup(ctx, -3); // [key, value, global, key, value]
    duk_put_prop(ctx, -3);
    return 0;
}

} // namespace

// Called by Duktape every so many bytecode instructions (DUK_USE_EXEC_TIMEOUT_CHECK): true stops the call
// with a RangeError that no `catch` keeps, since every later check is true as well.
extern "C" int treeplate_duk_exec_timeout(void* udata) {
    auto* d = implOf(udata);
    if (!d || std::chrono::steady_clock::now() < d->deadline) return 0;
    d->timedOut = true;
    return 1;
}

namespace tp {

void JsHeap::Impl::takeError(JsError& e) {
    e = {};
    e.timeout = timedOut;
    if (e.timeout) {
        duk_pop(ctx);
        e.message = "stopped after " + std::to_string(limits.callTime.count()) + " ms (an endless loop?)";
        return;
    }
    // What was thrown may run code when read (a getter on lineNumber, a toString that loops): read it in a
    // protected call under a short deadline of its own, then give the caller's deadline back.
    const auto saved = deadline;
    const bool savedCap = capped;
    deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
    capped = true;
    if (duk_safe_call(ctx, describeError, &e, 1, 1) != DUK_EXEC_SUCCESS)
        e.message = "an error that cannot be described (what was thrown itself throws)";
    duk_pop(ctx);
    deadline = saved;
    capped = savedCap;
    timedOut = false;
}

std::string JsHeap::Impl::textAt(duk_idx_t idx, double* numberOut) {
    switch (duk_get_type(ctx, idx)) {
    case DUK_TYPE_UNDEFINED:
    case DUK_TYPE_NONE:
        return "undefined";
    case DUK_TYPE_NULL:
        return "null";
    case DUK_TYPE_BOOLEAN:
        return duk_get_boolean(ctx, idx) ? "true" : "false";
    case DUK_TYPE_NUMBER: {
        double v = duk_get_number(ctx, idx);
        if (numberOut) *numberOut = v;
        return numberText(v);
    }
    default:
        break;
    }
    if (duk_is_function(ctx, idx)) return "function";
    duk_dup(ctx, idx);
    // JSON.stringify throws on cycles and may call getters or toJSON: protected, and timed.
    arm();
    const bool ok = duk_safe_call(ctx, encodeTop, nullptr, 1, 1) == DUK_EXEC_SUCCESS;
    disarm();
    if (!ok) {
        rearmAfterTimeout();
        std::string why =
            timedOut ? std::string("stopped after ") + std::to_string(limits.callTime.count()) + " ms"
                     : duk_safe_to_string(ctx, -1);
        duk_pop(ctx);
        std::string quoted = "\"<not writable as JSON: ";
        for (char c : why)
            if (c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20) quoted += c;
        return quoted + ">\"";
    }
    std::string out = duk_is_string(ctx, -1) ? duk_get_string(ctx, -1) : "undefined";
    duk_pop(ctx);
    return out;
}

bool JsHeap::Impl::get(int name) {
    duk_dup(ctx, names[static_cast<std::size_t>(name)]);
    arm();
    const bool ok = duk_safe_call(ctx, getGlobal, nullptr, 1, 1) == DUK_EXEC_SUCCESS;
    disarm();
    if (!ok) {
        duk_pop(ctx);
        duk_push_undefined(ctx);
        rearmAfterTimeout();
    }
    return ok;
}

bool JsHeap::Impl::put(int name, JsError* error) {
    duk_dup(ctx, names[static_cast<std::size_t>(name)]);
    duk_swap_top(ctx, -2); // [key, value]
    arm();
    const bool ok = duk_safe_call(ctx, putGlobal, nullptr, 2, 1) == DUK_EXEC_SUCCESS;
    disarm();
    if (!ok) rearmAfterTimeout();
    if (!ok && error) {
        takeError(*error); // pops the error
        return false;
    }
    duk_pop(ctx);
    return ok;
}

JsHeap::JsHeap(JsLimits limits) : d_(std::make_unique<Impl>()) {
    d_->limits = limits;
    d_->ctx = duk_create_heap(heapAlloc, heapRealloc, heapFree, d_.get(), heapFatal);
    if (!d_->ctx) {
        std::fprintf(stderr, "treeplate: cannot create a JavaScript heap\n");
        std::abort();
    }
    duk_push_global_object(d_->ctx);
    d_->keep();
}

JsHeap::~JsHeap() {
    if (d_->ctx) duk_destroy_heap(d_->ctx);
}

// Compiles `source` (global code, or an expression with DUK_COMPILE_EVAL) and runs it under the time limit;
// true leaves its result on the stack, false fills `e`.
bool JsHeap::Impl::run(const std::string& source, const std::string& name, unsigned flags, JsError& e) {
    duk_push_string(ctx, name.c_str());
    if (duk_pcompile_lstring_filename(ctx, flags, source.data(), source.size()) != 0) {
        takeError(e);
        return false;
    }
    arm();
    const bool ok = duk_pcall(ctx, 0) == DUK_EXEC_SUCCESS;
    disarm();
    if (!ok) takeError(e);
    return ok;
}

bool JsHeap::runScript(const std::string& source, const std::string& name, JsError& error) {
    if (!d_->run(source, name, 0, error)) return false;
    duk_pop(d_->ctx);
    return true;
}

std::optional<int> JsHeap::compileFunction(const std::string& source, const std::string& name,
                                           JsError& error) {
    duk_context* ctx = d_->ctx;
    duk_push_string(ctx, name.c_str());
    if (duk_pcompile_lstring_filename(ctx, DUK_COMPILE_FUNCTION, source.data(), source.size()) != 0) {
        d_->takeError(error);
        return std::nullopt;
    }
    d_->functions.push_back(d_->keep());
    return static_cast<int>(d_->functions.size() - 1);
}

bool JsHeap::checkFunction(const std::string& source, const std::string& name, JsError& error) {
    duk_context* ctx = d_->ctx;
    duk_push_string(ctx, name.c_str());
    if (duk_pcompile_lstring_filename(ctx, DUK_COMPILE_FUNCTION, source.data(), source.size()) != 0) {
        d_->takeError(error);
        return false;
    }
    duk_pop(ctx);
    return true;
}

bool JsHeap::call(int fn, JsError& error, bool* truthy) {
    duk_context* ctx = d_->ctx;
    duk_dup(ctx, d_->functions[static_cast<std::size_t>(fn)]);
    d_->arm();
    const bool ok = duk_pcall(ctx, 0) == DUK_EXEC_SUCCESS;
    d_->disarm();
    if (!ok) {
        d_->takeError(error);
        d_->rearmAfterTimeout();
        return false;
    }
    if (truthy) *truthy = duk_to_boolean(ctx, -1);
    duk_pop(ctx);
    return true;
}

int JsHeap::name(const std::string& global) {
    duk_push_lstring(d_->ctx, global.data(), global.size());
    d_->names.push_back(d_->keep());
    return static_cast<int>(d_->names.size() - 1);
}

void JsHeap::setNumber(int name, double v) {
    duk_push_number(d_->ctx, v);
    d_->put(name, nullptr);
}

std::optional<double> JsHeap::number(int name) {
    duk_context* ctx = d_->ctx;
    d_->get(name);
    std::optional<double> v;
    if (duk_is_number(ctx, -1)) v = duk_get_number(ctx, -1);
    duk_pop(ctx);
    return v;
}

std::string JsHeap::text(int name, double* numberOut) {
    duk_context* ctx = d_->ctx;
    d_->get(name);
    std::string t = d_->textAt(-1, numberOut);
    duk_pop(ctx);
    return t;
}

bool JsHeap::setText(int name, const std::string& valueText, JsError& error) {
    duk_context* ctx = d_->ctx;
    if (valueText == "function") return true; // a function is not recorded: it stays as it is
    if (valueText == "undefined") {
        // Not there (or undefined): removed, so that reading it is a ReferenceError again, as before
        // the sample or action that created it.
        duk_dup(ctx, d_->names[static_cast<std::size_t>(name)]);
        d_->arm();
        const bool ok = duk_safe_call(ctx, deleteGlobal, nullptr, 1, 1) == DUK_EXEC_SUCCESS;
        d_->disarm();
        if (!ok) {
            d_->takeError(error);
            return false;
        }
        duk_pop(ctx);
        return true;
    }
    if (valueText == "NaN")
        duk_push_nan(ctx);
    else if (valueText == "Infinity" || valueText == "-Infinity")
        duk_push_number(ctx, valueText[0] == '-' ? -HUGE_VAL : HUGE_VAL);
    else {
        duk_push_lstring(ctx, valueText.data(), valueText.size());
        if (duk_safe_call(ctx, decodeTop, nullptr, 1, 1) != DUK_EXEC_SUCCESS) {
            d_->takeError(error);
            return false;
        }
    }
    return d_->put(name, &error);
}

bool JsHeap::setFromSource(int name, const std::string& source, const std::string& where, JsError& error) {
    if (!d_->run("(" + source + "\n)", where, DUK_COMPILE_EVAL, error)) return false;
    return d_->put(name, &error);
}

std::optional<std::string> JsHeap::evaluate(const std::string& source, JsError& error) {
    if (!d_->run("(" + source + "\n)", "value", DUK_COMPILE_EVAL, error)) return std::nullopt;
    std::string t = d_->textAt(-1, nullptr);
    duk_pop(d_->ctx);
    return t;
}

void JsHeap::beginTick() {
    d_->inTick = false;
    d_->arm();
    d_->inTick = true;
}

void JsHeap::endTick() {
    d_->inTick = false;
    d_->disarm();
}

bool isSpecialValueText(std::string_view t) {
    return t == "undefined" || t == "NaN" || t == "Infinity" || t == "-Infinity" || t == "function";
}

// ECMAScript's Number::toString: the shortest digits that read back, placed as JavaScript places them.
std::string numberText(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
    if (v == 0) return "0";
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    std::string s(buf, r.ptr);
    std::string sign;
    if (s[0] == '-') sign = "-", s.erase(0, 1);
    const std::size_t e = s.find('e');
    const int exp = std::atoi(s.c_str() + e + 1);
    std::string digits = s.substr(0, e);
    digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
    const int k = static_cast<int>(digits.size()), n = exp + 1;
    std::string out;
    if (k <= n && n <= 21)
        out = digits + std::string(static_cast<std::size_t>(n - k), '0');
    else if (0 < n && n <= 21)
        out =
            digits.substr(0, static_cast<std::size_t>(n)) + "." + digits.substr(static_cast<std::size_t>(n));
    else if (-6 < n && n <= 0)
        out = "0." + std::string(static_cast<std::size_t>(-n), '0') + digits;
    else
        out = digits.substr(0, 1) + (k > 1 ? "." + digits.substr(1) : "") + "e" + (n - 1 >= 0 ? "+" : "-") +
              std::to_string(std::abs(n - 1));
    return sign + out;
}

} // namespace tp
