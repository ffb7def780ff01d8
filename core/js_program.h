// The JavaScript side of a compiled Program (SPEC §9): the sources a JsMemory compiles into its heap once,
// and where each was written, so that an error inside one is reported at its line in the file.
#pragma once

#include "sample_rows.h"
#include "source_loc.h"
#include "value.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tp {

struct JsFunction {
    std::string source;        // a function expression: `function () { ... }`
    std::size_t textBegin = 0; // the expression's text is source[textBegin, textBegin + textSize)
    std::size_t textSize = 0;
    Value where;                          // the scalar it was written as: locates a character of the text
    std::int32_t node = -1;               // the node whose condition or action it is
    std::vector<SourceLoc> lines;         // where each line of the source starts in the file (line 1 first)
    std::vector<std::int32_t> stateSlots; // node states it may assign: read back after each call
};

struct JsScript {
    std::string name; // the path, for messages
    std::string source;
};

struct JsProgram {
    std::vector<JsFunction> functions;
    std::vector<JsScript> scripts;     // `import.memory.scripts`, run in order before the variables
    std::int32_t firstVariable = 0;    // slots [0, firstVariable) are node states (numbers)
    std::vector<std::string> initial;  // per slot: the initial value's JavaScript source ("" = 0)
    std::vector<SourceLoc> initialLoc; // where it is written
    std::vector<char> declared;        // per slot: declared (vars, variables, set, ros:), with a value or not
    // One row per tick: (slot, value text) of the input sample.
    SampleTextRows samples;

    // The file location of line `line` (1-based) of function `fn`'s source.
    SourceLoc locate(std::size_t fn, int line) const {
        const auto& l = functions[fn].lines;
        if (l.empty()) return {};
        return l[static_cast<std::size_t>(line >= 1 && static_cast<std::size_t>(line) <= l.size() ? line - 1
                                                                                                  : 0)];
    }
};

} // namespace tp
