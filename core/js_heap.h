// One Duktape heap: the JavaScript memory of ABTM-2 (its MemoryDuktape). Variables are the heap's globals.
// Functions are compiled once and then called by index; names are interned once and then read or written
// by index, so a tick does no compiling and no string interning. A call that runs past the time limit is
// stopped, and the heap's memory is capped, so a hostile script cannot hang or exhaust the process.
// A heap is single-threaded; separate heaps may live in separate threads.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace tp {

// A failed compile or call: the message as JavaScript gives it ("ReferenceError: identifier 'x'
// undefined") and the 1-based line inside the compiled text when known.
struct JsError {
    std::string message;
    int line = 0;
    std::string file; // the compiled text's name where it was thrown (a function's, or a script's path)
    bool timeout = false;
};

struct JsLimits {
    std::chrono::milliseconds callTime{
        1000}; // one call (a condition, an action, a script), or a tick's calls
    std::size_t heapBytes = std::size_t(512) << 20;
};

class JsHeap {
  public:
    explicit JsHeap(JsLimits limits = {});
    ~JsHeap();
    JsHeap(const JsHeap&) = delete;
    JsHeap& operator=(const JsHeap&) = delete;

    // Runs global code once (a script file, the built-in prelude).
    bool runScript(const std::string& source, const std::string& name, JsError& error);
    // Compiles `source`, the text of a function expression `function () {...}`; returns its index.
    std::optional<int> compileFunction(const std::string& source, const std::string& name, JsError& error);
    // Whether `source` compiles as a function expression (nothing is kept).
    bool checkFunction(const std::string& source, const std::string& name, JsError& error);
    // Calls function `fn` with no arguments. `truthy` (when given) receives the result's `!= false`.
    bool call(int fn, JsError& error, bool* truthy = nullptr);

    // Interns a global's name; the index is used by the accessors below.
    int name(const std::string& global);
    void setNumber(int name, double v);
    // The global's value when it is a number (booleans are not numbers here).
    std::optional<double> number(int name);
    // The global's value as a value text (see valueText below); `numberOut` receives it when a number.
    std::string text(int name, double* numberOut = nullptr);
    // Sets a global from a value text (JSON, or NaN / Infinity / -Infinity); `undefined` removes it.
    bool setText(int name, const std::string& valueText, JsError& error);
    // Evaluates an expression's source and sets the global to its result (a `vars:` initial value).
    bool setFromSource(int name, const std::string& source, const std::string& where, JsError& error);
    // Evaluates an expression and returns its value text.
    std::optional<std::string> evaluate(const std::string& source, JsError& error);

    // Between these, the calls share one deadline set at beginTick (a call stopped by it gives the next
    // call a full limit again): a tick reads the clock once instead of once per call.
    void beginTick();
    void endTick();

    struct Impl; // public only so that Duktape's C callbacks can reach it

  private:
    std::unique_ptr<Impl> d_;
};

// A value as Treeplate records and shows it: the JSON.stringify text of the value, except that a value
// JSON cannot write is `undefined`, `NaN`, `Infinity`, `-Infinity` or `function`. Two values are the same
// when their texts are (ABTM-2 compares JSON.stringify texts to decide that a variable changed).
std::string numberText(double v);
// The value texts that are not JSON: undefined, NaN, Infinity, -Infinity, function.
bool isSpecialValueText(std::string_view text);

} // namespace tp
