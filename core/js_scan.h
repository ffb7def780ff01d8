// A light reading of JavaScript source, without running it: what the memory choice and the variable table
// need to know of an expression (which syntax only JavaScript reads, which globals an action assigns,
// which node states it names). Strings, template literals and comments are skipped as JavaScript does.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tp {

// What an expression's syntax says about the memory it was written for.
struct SyntaxHint {
    enum Kind {
        None,        // nothing either way (`a > b`, `x + 1`)
        Shared,      // `==` `!=` `&&` `||`: JavaScript, also read by the numeric grammar
        JsOnly,      // quotes, `;` in a condition, `+=`, `++`, calls, `{`, `[`, `===`, keywords, comments
        NumericOnly, // `:=`, a single `=` comparing in a condition, a single `&` or `|`
    };
    Kind kind = None;
    int offset = -1;  // of the first character that says so
    std::string what; // the text that says so (`'`, `==`, `Math.floor(`)
};

// The strongest hint of `text` (JsOnly and NumericOnly over Shared over None; the first of a kind).
// `condition`: a condition's expression (where `=` alone compares), else an action's.
SyntaxHint syntaxHint(std::string_view text, bool condition);

// The globals an action's statements assign (`x = ...`, `n++`, `k += 1`: x, n, k), first use first; a
// member assignment (`a.b = 1`) does not count, and names declared with var, let or const are local.
std::vector<std::string> assignedGlobals(std::string_view text);

// Every identifier of the text that starts with __STATE__ (a node's state), in order, once each.
std::vector<std::string> stateMentions(std::string_view text);

// Whether the text has any assignment (=, op=, ++, --): only then can it change a node's state.
bool mayAssign(std::string_view text);

} // namespace tp
