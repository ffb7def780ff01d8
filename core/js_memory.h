// The JavaScript memory of one run (ABTM-2's MemoryDuktape): a heap with the built-in constants and ROS
// message shapes, the document's scripts, every condition and action compiled once, and the variables
// set from their initial values. Node states are numbers kept by the executor and mirrored here as
// `__STATE__N` globals; variables are the heap's globals, read back as value texts (js_heap.h).
#pragma once

#include "diagnostics.h"
#include "js_heap.h"
#include "js_program.h"

#include <memory>
#include <string>
#include <vector>

namespace tp {

struct Program;

class JsMemory {
  public:
    // Sets up the heap for `program`. Problems (a script that throws, an initial value that fails) are
    // reported into `diags` when it is given: the build's check; the executor passes none.
    JsMemory(const Program& program, Diagnostics* diags, JsLimits limits = {});

    // Calls function `fn` (a condition when `truthy` is given). False: it threw, `error` says why.
    bool call(int fn, JsError& error, bool* truthy = nullptr) {
        return heap_.call(functionIndex_[fn], error, truthy);
    }
    void beginTick() { heap_.beginTick(); }
    void endTick() { heap_.endTick(); }
    // A node state as the executor set it: mirrored into `__STATE__<node>`.
    void setState(std::int32_t slot, double v) { heap_.setNumber(names_[slot], v); }
    // The number a state global now holds (an action may have assigned it), if it is a number.
    std::optional<double> state(std::int32_t slot) { return heap_.number(names_[slot]); }

    // Value texts of every variable slot as last read (state slots: as after set-up).
    const std::vector<std::string>& texts() const { return texts_; }
    // Re-reads variable `slot`; true when its value text changed (texts()[slot] is then the new one).
    bool refresh(std::int32_t slot);
    // Sets a variable from a value text (a sample, a step back, the user's edit); texts() shows it after
    // the next refresh() of the slot.
    bool setText(std::int32_t slot, const std::string& text, JsError& error);
    // Whether every function compiled: false when the heap could not be set up for running.
    bool ready() const { return ready_; }

  private:
    JsHeap heap_;
    std::vector<int> names_;         // per slot: the interned global name
    std::vector<int> functionIndex_; // per JsProgram function: the heap's function index
    std::vector<std::string> texts_;
    std::vector<double> numbers_; // per slot: the number last read (NaN bits when not a number)
    std::vector<char> isNumber_;
    bool ready_ = true;
};

// Checks a value typed by the user (a JavaScript or JSON literal: 5, 'abc', {x: 1}, [1, 2], true, null,
// ROS.std_msgs.Float32()); returns its value text, or nullopt with the reason in `error`.
std::optional<std::string> evaluateJsLiteral(const std::string& text, std::string& error);

} // namespace tp
