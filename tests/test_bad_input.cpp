// Bad input: every kind of broken file gives an error (or a warning) at the exact line and column, with a
// message that says what is wrong, formatted `bad.yaml:L:C: error: ...`; nothing crashes or hangs, and a
// build with an error is never runnable.
#include "build.h"
#include "executor.h"

#include <QtTest>

#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace {

struct RowOptions {
    bool strict = false;
    int maxNodes = 0; // 0 = the default limit
    int errors = -1;  // expected number of errors (-1: not checked)
    const char* file = "bad.yaml";
    const char* locationBug = nullptr; // a known core bug makes the location wrong (QEXPECT_FAIL)
    const char* countBug = nullptr;    // a known core bug adds follow-up errors (QEXPECT_FAIL)
};

struct Case {
    const char* tag;
    std::string text;
    const char* severity; // "error" or "warning"
    int line;
    int column;
    const char* message; // a substring of the message
    RowOptions opt;
};

// A sequence_star with 31 children: 94 nodes once expanded.
std::string bigSequenceStar() {
    std::string s = "nodes:\n  r: {type: t/sequence_star, children: [";
    for (int i = 1; i <= 30; ++i) s += "a" + std::to_string(i) + ", ";
    s += "a31]}\n";
    for (int i = 1; i <= 31; ++i) s += "  a" + std::to_string(i) + ": {type: action, assign: {v: 1}}\n";
    return s;
}

const std::string kBigSequenceStar = bigSequenceStar();

// 20 actions under a sequence, then `n3` again: the duplicate check of a large map.
std::string manyNodes() {
    std::string s = "nodes:\n  r: {type: sequence, children: [";
    for (int i = 0; i < 20; ++i) s += (i ? ", n" : "n") + std::to_string(i);
    s += "]}\n";
    for (int i = 0; i < 20; ++i) s += "  n" + std::to_string(i) + ": {type: action, assign: {v: 1}}\n";
    s += "  n3: {type: action, assign: {v: 2}}\n";
    return s;
}

const std::string kManyNodes = manyNodes();

// A template `four` with four members, nested three deep: 85 nodes once expanded.
constexpr const char* kNestedTemplates = R"(templates:
  four:
    args: {required: [c]}
    nodes:
      $name: {type: sequence, children: [~a, ~b, ~c, ~d]}
      ~a: {type: t/$c}
      ~b: {type: t/$c}
      ~c: {type: t/$c}
      ~d: {type: t/$c}
  leaf:
    nodes:
      $name: {type: action, assign: {v: 1}}
  l2:
    nodes:
      $name: {type: t/four, c: leaf}
  l3:
    nodes:
      $name: {type: t/four, c: l2}
nodes:
  r: {type: t/four, c: l3}
)";

const std::vector<Case>& cases() {
    static const std::vector<Case> all = [] {
        std::vector<Case> v;
        auto add = [&v](const char* tag, std::string text, const char* severity, int line, int column,
                        const char* message, RowOptions opt = {}) {
            v.push_back({tag, std::move(text), severity, line, column, message, opt});
        };

        // --- YAML syntax
        add("yaml: unclosed flow map", "nodes:\n  a: {type: action\n  b: 1\n", "error", 3, 4,
            "YAML syntax error: end of map flow not found", {.errors = 1});
        add("yaml: unclosed flow sequence", "nodes:\n  a: [1, 2\n", "error", 3, 1,
            "YAML syntax error: end of sequence flow not found", {.errors = 1});
        add("yaml: bad indentation", "nodes:\n  a: {type: action}\n b: 1\n", "error", 3, 2,
            "YAML syntax error: end of map not found", {.errors = 1});
        add("yaml: tab indentation", "nodes:\n\ta: 1\n", "error", 2, 3,
            "YAML syntax error: illegal map value", {.errors = 1});

        add("yaml: recursive alias", "nodes:\n  a: &x {type: sequence, children: [*x]}\n", "error", 2, 37,
            "an alias cannot refer to a node that contains it", {});

        // --- warnings about a templated node point at the templated node, not at its template's `$name`
        add("tree: templated node not reachable",
            "root: root\ntemplates:\n  t:\n    nodes:\n      $name: {type: condition, S: x = 1}\n"
            "nodes:\n  root: {type: condition, S: x = 2}\n  a: {type: t/t}\n",
            "warning", 8, 3, "node `a` is not reachable from the root", {});
        add("tree: plain node not reachable",
            "root: root\nnodes:\n  root: {type: condition, S: x = 2}\n  b: {type: condition, S: x = 1}\n",
            "warning", 4, 3, "node `b` is not reachable from the root", {});

        // --- the file's shape
        add("file: a list, not a map", "- a\n- b\n", "error", 1, 1, "the top level must be a map",
            {.errors = 1});
        add("file: a scalar, not a map", "hello\n", "error", 1, 1, "the top level must be a map",
            {.errors = 1});
        add("file: empty", "", "error", 1, 1, "the file is empty", {.errors = 1});
        add("file: only a comment", "# only a comment\n", "error", 1, 1, "the file is empty", {.errors = 1});
        add("file: nodes is a list", "nodes: [a, b]\n", "error", 1, 8, "`nodes` must be a map",
            {.errors = 1});
        add("node: a number, not a map", "nodes:\n  a: 12\n", "error", 2, 3,
            "node `a` must be a map of fields (type, children, ...)", {.errors = 1});
        add("node: a list, not a map", "nodes:\n  a: [1]\n", "error", 2, 3,
            "node `a` must be a map of fields", {.errors = 1});
        add("node: duplicate name",
            "nodes:\n  a: {type: action, assign: {x: 1}}\n  a: {type: action, assign: {x: 2}}\n", "error", 3,
            3, "duplicate key `a` (first written at line 2)", {.errors = 1});
        add("node: duplicate name in a large map", kManyNodes, "error", 23, 3,
            "duplicate key `n3` (first written at line 6)", {.errors = 1});
        add("node: no type", "nodes:\n  a: {children: [b]}\n  b: {type: action, assign: {v: 1}}\n", "error",
            2, 3, "node `a` has no `type`", {.errors = 1});
        add("node: unknown type",
            "nodes:\n  a: {type: seqence, children: [b]}\n  b: {type: action, assign: {x: 1}}\n", "error", 2,
            13, "unknown node type `seqence` for node `a`", {.errors = 1});
        add("condition: neither S/F/R nor expr", "nodes:\n  a: {type: condition}\n", "error", 2, 3,
            "condition `a` has neither S/F/R nor `expr`", {.errors = 1});
        add("samples: value not a number",
            "nodes:\n  a: {type: condition, S: x = 1, R: default}\nsamples: [{x: one}]\n", "error", 3, 15,
            "sample value of `x` must be a number", {.errors = 1});

        // --- templates
        add("template: unknown (t/)",
            "nodes:\n  a: {type: t/nosuch, child: b}\n  b: {type: action, assign: {x: 1}}\n", "error", 2, 13,
            "unknown template `nosuch` for node `a`", {.errors = 1});
        add("template: unknown (template/)",
            "nodes:\n  a: {type: template/nosuch, child: b}\n  b: {type: action, assign: {x: 1}}\n", "error",
            2, 13, "unknown template `nosuch` for node `a`", {.errors = 1});
        add("template: missing required argument", "nodes:\n  a: {type: t/latch}\n", "error", 2, 3,
            "instance `a` of template `latch` misses the required argument `child`", {.errors = 1});
        add("template: unknown argument",
            "nodes:\n  a: {type: t/latch, child: b, chld: b}\n  b: {type: action, assign: {x: 1}}\n", "error",
            2, 32, "unknown argument `chld` for template `latch` (it takes child)", {.errors = 1});
        add("template: reserved argument name",
            R"(templates:
  t:
    args: {required: [type]}
    nodes:
      $name: {type: action, assign: {v: 1}}
nodes:
  r: {type: t/t}
)",
            "error", 3, 23, "`type` cannot be an argument name", {.errors = 1});
        add("template: recursion a -> b -> a",
            R"(templates:
  ta:
    args: {required: [c]}
    nodes:
      $name: {type: t/tb, c: $c}
  tb:
    args: {required: [c]}
    nodes:
      $name: {type: t/ta, c: $c}
nodes:
  r: {type: t/ta, c: x}
  x: {type: action, assign: {v: 1}}
)",
            "error", 9, 7, "template recursion without end: `ta` instantiates itself with the same arguments",
            {.errors = 1});
        add("template: instantiates itself (member)",
            R"(templates:
  me:
    nodes:
      $name: {type: sequence, children: [~inner]}
      ~inner: {type: t/me}
nodes:
  r: {type: t/me}
)",
            "error", 5, 7, "template recursion without end: `me` instantiates itself", {.errors = 1});
        add("template: instantiates itself ($name)",
            R"(templates:
  me:
    args: {required: [c]}
    nodes:
      $name: {type: t/me, c: $c}
nodes:
  r: {type: t/me, c: x}
  x: {type: action, assign: {v: 1}}
)",
            "error", 5, 7, "template recursion without end: `me` instantiates itself", {.errors = 1});
        add("template: recursion with growing arguments",
            R"(templates:
  me:
    args: {required: [c]}
    nodes:
      $name: {type: t/me, c: x$c}
nodes:
  r: {type: t/me, c: x}
)",
            "error", 5, 7, "templates nested deeper than 64 levels: recursion without end?", {.errors = 1});
        // The limit is reported at the user's outermost instance, with no cascade of missing children.
        add("limit: sequence_star beyond maxNodes", kBigSequenceStar, "error", 2, 3,
            "the expanded tree exceeds the limit of 50 nodes (while expanding instance `r` of template "
            "`sequence_star`; raise it with --max-nodes)",
            {.maxNodes = 50, .errors = 1});
        add("limit: nested templates beyond maxNodes", kNestedTemplates, "error", 20, 3,
            "the expanded tree exceeds the limit of 50 nodes (while expanding instance `r` of template "
            "`four`; raise it with --max-nodes)",
            {.maxNodes = 50, .errors = 1});
        add("limit: one node short", kNestedTemplates, "error", 20, 3,
            "the expanded tree exceeds the limit of 84 nodes (while expanding instance `r`",
            {.maxNodes = 84});
        add("expansion: two instances make the same name",
            R"(templates:
  fixed:
    nodes:
      $name: {type: sequence, children: [helper]}
      helper: {type: action, assign: {v: 1}}
nodes:
  r: {type: sequence, children: [i1, i2]}
  i1: {type: t/fixed}
  i2: {type: t/fixed}
)",
            "error", 5, 7,
            "duplicate node name `helper`: made by instance `i2` of template `fixed` and already by instance "
            "`i1` "
            "of template `fixed` at bad.yaml:5",
            {.errors = 1});
        add("expansion: an instance makes a file node's name",
            R"(templates:
  fixed:
    nodes:
      $name: {type: sequence, children: [helper]}
      helper: {type: action, assign: {v: 1}}
nodes:
  helper: {type: action, assign: {v: 2}}
  r: {type: sequence, children: [i1, helper]}
  i1: {type: t/fixed}
)",
            "error", 5, 7,
            "duplicate node name `helper`: made by instance `i1` of template `fixed` and already by the file "
            "at "
            "bad.yaml:7",
            {.errors = 1});
        add("template: view child does not exist",
            R"(templates:
  t:
    nodes:
      $name: {type: action, assign: {v: 1}}
    children: [nosuch]
nodes:
  r: {type: t/t}
)",
            "error", 7, 3, "view child `nosuch` of instance `r` of template `t` does not exist",
            {.errors = 1});
        add("template: lone ~ child stays null",
            R"(templates:
  t:
    nodes:
      $name: {type: sequence, children: [~a, ~]}
      ~a: {type: action, assign: {v: 1}}
nodes:
  r: {type: t/t}
)",
            "error", 4, 46, "a child is a node name", {.errors = 1});
        add("template: lone ~ argument stays empty",
            R"(templates:
  t:
    args: {required: [c]}
    nodes:
      $name: {type: sequence, children: [~a]}
      ~a: {type: action, assign: {v: $c}}
nodes:
  r: {type: t/t, c: ~}
)",
            "error", 6, 38, "empty expression", {.errors = 1});
        add("template: list argument inside a text",
            R"(templates:
  bad:
    args: {required: [kids]}
    nodes:
      $name: {type: sequence, children: [first_$kids]}
nodes:
  r: {type: t/bad, kids: [a, b]}
  a: {type: action, assign: {v: 1}}
  b: {type: action, assign: {v: 1}}
)",
            "error", 5, 42,
            "list argument `$kids` is used inside a text (`first_$kids`); a list can only stand alone", {});
        // Defaults are settled to a fixed point in rounds: the message is given once, not once a round.
        add("template: list argument inside a default",
            R"(templates:
  t:
    args:
      required: [xs]
      optional: {y: "pre_$xs"}
    nodes:
      $name: {type: action, assign: {v: 1}}
nodes:
  r: {type: t/t, xs: [a, b]}
)",
            "error", 5, 21,
            "list argument `$xs` is used inside a text (`pre_$xs`); a list can only stand alone",
            {.errors = 1});

        // --- linking
        add("link: child does not exist",
            "nodes:\n  r: {type: sequence, children: [a, ghost]}\n  a: {type: action, assign: {v: 1}}\n",
            "error", 2, 37, "child `ghost` of `r` does not exist", {.errors = 1});
        add("link: two parents",
            R"(nodes:
  r: {type: sequence, children: [p, q]}
  p: {type: sequence, children: [a]}
  q: {type: sequence, children: [a]}
  a: {type: action, assign: {v: 1}}
)",
            "error", 4, 34, "node `a` has two parents: `p` and `q`", {.errors = 1});
        add("link: its own child", "nodes:\n  a: {type: sequence, children: [a]}\n", "error", 2, 34,
            "node `a` is its own child", {.errors = 1});
        add("link: cycle, root elsewhere",
            R"(nodes:
  r: {type: sequence, children: [c]}
  c: {type: action, assign: {v: 1}}
  a: {type: sequence, children: [b]}
  b: {type: sequence, children: [a]}
)",
            "error", 4, 3, "cycle in the tree", {.errors = 1});
        add("link: cycle through the root (root: a)",
            R"(root: a
nodes:
  a: {type: sequence, children: [b]}
  b: {type: sequence, children: [a]}
)",
            "error", 3, 3, "cycle in the tree", {.errors = 1});
        add("link: cycle, no node outside it",
            R"(nodes:
  a: {type: sequence, children: [b]}
  b: {type: sequence, children: [a]}
)",
            "error", 2, 3, "cycle in the tree", {});
        add("link: empty children", "nodes:\n  r: {type: sequence, children: []}\n", "error", 2, 33,
            "control node `r` has no children", {.errors = 1});
        add("link: missing children", "nodes:\n  r: {type: selector}\n", "error", 2, 3,
            "control node `r` has no children", {.errors = 1});
        add("root: ambiguous (two orphans)",
            "nodes:\n  a: {type: action, assign: {v: 1}}\n  b: {type: action, assign: {v: 2}}\n", "error", 2,
            3, "2 nodes are nobody's child, so the root is ambiguous: a, b", {.errors = 1});
        add("root: ambiguous (three orphans)",
            R"(nodes:
  s: {type: sequence, children: [a]}
  a: {type: action, assign: {v: 1}}
  b: {type: action, assign: {v: 2}}
  c: {type: action, assign: {v: 3}}
)",
            "error", 2, 3, "3 nodes are nobody's child, so the root is ambiguous: s, b, c", {.errors = 1});
        add("root: names a missing node", "root: ghost\nnodes:\n  a: {type: action, assign: {v: 1}}\n",
            "error", 1, 7, "the root `ghost` (root:) does not exist", {.errors = 1});

        // --- expressions: the column inside the expression is the file's column
        add("expr: x = = 1 (flow map)", "nodes:\n  c: {type: condition, S: x = = 1, R: default}\n", "error",
            2, 31, "expected an operand after `=`, found `=` in `x = = 1`", {.errors = 1});
        add("expr: x = = 1 (double-quoted)",
            "nodes:\n  c:\n    type: condition\n    S: \"x = = 1\"\n    R: default\n", "error", 4, 13,
            "expected an operand after `=`, found `=` in `x = = 1`", {.errors = 1});
        add("expr: x = = 1 (single-quoted)", "nodes:\n  c: {type: condition, S: 'x = = 1', R: default}\n",
            "error", 2, 32, "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: in assign", "nodes:\n  c: {type: action, assign: {y: 1 + * 2}}\n", "error", 2, 37,
            "expected an operand after `+`, found `*` in `1 + * 2`", {.errors = 1});
        add("expr: in assign after spaces", "nodes:\n  c: {type: action, assign: {y:    1 + * 2}}\n", "error",
            2, 40, "expected an operand after `+`, found `*`", {.errors = 1});
        add("expr: second part of ABTM-2 expr", "nodes:\n  c: {type: action, expr: \"a = 1; b = = 2\"}\n",
            "error", 2, 39, "expected an operand, found `=`", {.errors = 1});
        add("expr: unclosed parenthesis", "nodes:\n  c: {type: condition, S: (x = 1, R: default}\n", "error",
            2, 27, "missing `)`: this `(` is never closed", {.errors = 1});
        add("expr: unexpected character", "nodes:\n  c: {type: condition, S: x @ 1, R: default}\n", "error",
            2, 29, "unexpected character `@`", {.errors = 1});
        add("expr: operand without operator", "nodes:\n  c: {type: condition, S: x = 1 y, R: default}\n",
            "error", 2, 33, "expected an operator before `y`", {.errors = 1});
        add("expr: empty", "nodes:\n  c: {type: condition, S: \"\", R: default}\n", "error", 2, 28,
            "empty expression", {.errors = 1});
        add("expr: mixed & and |",
            "vars: {x: 0, y: 0, z: 0}\nnodes:\n  c: {type: condition, S: x & y | z, R: default}\n", "warning",
            3, 33, "`&` and `|` mixed without parentheses", {.errors = 0});
        add("expr: folded block scalar",
            "nodes:\n  c:\n    type: condition\n    S: >-\n      x = = 1\n    R: default\n", "error", 5, 11,
            "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: multi-line plain scalar",
            "nodes:\n  c:\n    type: condition\n    S: x = 1 &\n      y = = 1\n    R: default\n", "error", 5,
            11, "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: after an escape in double quotes",
            "nodes:\n  c: {type: condition, S: \"\\ty = = 1\", R: default}\n", "error", 2, 34,
            "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: inside a template",
            R"(templates:
  t:
    args: {required: [child]}
    nodes:
      $name: {type: skipper, children: [~m, $child]}
      ~m: {type: condition, S: __STATE__$child = = 1, R: default}
nodes:
  r: {type: t/t, child: averyveryverylongname}
  averyveryverylongname: {type: action, assign: {v: 1}}
)",
            "error", 6, 50, "expected an operand after `=`, found `=`", {.errors = 1});

        // The column is the character's own, wherever the YAML scalar puts it: block and multi-line scalars,
        // escapes (`\t` is two characters, `''` two), tags.
        add("expr: literal block scalar, second line",
            "nodes:\n  c:\n    type: condition\n    S: |\n      x = 1 &\n      y = = 1\n    R: default\n",
            "error", 6, 11, "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: folded block scalar with a header comment",
            "nodes:\n  c:\n    type: condition\n"
            "    S: >-  # the rule\n      x = 1 &\n\n      y = = 1\n    R: default\n",
            "error", 7, 11, "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: multi-line plain scalar in a flow map",
            "nodes:\n  c: {type: condition, S: x = 1 &\n      y = = 1, R: default}\n", "error", 3, 11,
            "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: multi-line double-quoted scalar",
            "nodes:\n  c: {type: condition, S: \"x = 1 &\n      y = = 1\", R: default}\n", "error", 3, 11,
            "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: tagged scalar", "nodes:\n  c: {type: condition, S: !!str x = = 1, R: default}\n", "error",
            2, 37, "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: ABTM-2 expr in a literal block",
            "nodes:\n  c:\n    type: action\n    expr: |\n      a = 1;\n      b = = 2\n", "error", 6, 11,
            "expected an operand, found `=`", {.errors = 1});
        add("expr: ABTM-2 expr in a literal block, not an assignment",
            "nodes:\n  c:\n    type: action\n    expr: |\n      a = 1;\n      b + 2\n", "error", 6, 7,
            "expected `variable = expression` in action `c`: `b + 2`", {.errors = 1});
        add("expr: after a hex escape in double quotes",
            "nodes:\n  c: {type: condition, S: \"x\\x20= = 1\", R: default}\n", "error", 2, 35,
            "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: an escape is where its backslash is",
            "nodes:\n  c: {type: condition, S: \"x\\t= \\x40\", R: default}\n", "error", 2, 33,
            "unexpected character `@`", {.errors = 1});
        add("expr: after an escaped line break",
            "nodes:\n  c: {type: condition, S: \"x = 1 \\\n      & y = = 1\", R: default}\n", "error", 3, 13,
            "expected an operand after `=`, found `=`", {.errors = 1});
        // A quote reads as JavaScript (README: which memory): these two ask for the calculator by name.
        add("expr: after '' in single quotes",
            "memory: numeric\nnodes:\n  c: {type: action, expr: 'a = ''; b = = 2'}\n", "error", 3, 40,
            "expected an operand, found `=`", {.errors = 2});
        add("expr: after \\\" in double quotes",
            "memory: numeric\nnodes:\n  c: {type: action, expr: \"a = \\\"; b = = 2\"}\n", "error", 3, 40,
            "expected an operand, found `=`", {.errors = 2});
        // Inside a template, the column is in the text as written there; a character that an argument's
        // text put there is at its `$arg`.
        add("expr: inside a template, after ~",
            R"(templates:
  t:
    nodes:
      $name: {type: sequence, children: [~c]}
      ~c: {type: condition, S: ~flag = = 1, R: default}
nodes:
  averyveryverylongname: {type: t/t}
)",
            "error", 5, 40, "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: in an argument's text",
            R"(templates:
  t:
    args: {required: [cond]}
    nodes:
      $name: {type: condition, S: x = 1 & $cond, R: default}
nodes:
  r: {type: t/t, cond: y = = 2}
)",
            "error", 5, 43, "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: in a template's assign",
            R"(templates:
  t:
    args: {required: [child]}
    nodes:
      $name: {type: action, assign: {v: __STATE__$child + * 1}}
nodes:
  r: {type: t/t, child: averyveryverylongname}
)",
            "error", 5, 59, "expected an operand after `+`, found `*`", {.errors = 1});
        add("expr: in a template's ABTM-2 expr",
            R"(templates:
  t:
    nodes:
      $name: {type: action, expr: "~a = 1; ~b = = 2"}
nodes:
  averyveryverylongname: {type: t/t}
)",
            "error", 4, 49, "expected an operand, found `=`", {.errors = 1});
        add("expr: in a template's block scalar",
            R"(templates:
  t:
    args: {required: [child]}
    nodes:
      $name: {type: skipper, children: [~m, $child]}
      ~m:
        type: condition
        S: >-
          __STATE__$child = 1 &
          __STATE__$child = = 2
        R: default
nodes:
  r: {type: t/t, child: averyveryverylongname}
  averyveryverylongname: {type: action, assign: {v: 1}}
)",
            "error", 10, 29, "expected an operand after `=`, found `=`", {.errors = 1});
        add("expr: through a nested template's argument",
            R"(templates:
  outer:
    args: {required: [child]}
    nodes:
      $name: {type: t/inner, c: __STATE__$child = = 1, child: $child}
  inner:
    args: {required: [c, child]}
    nodes:
      $name: {type: skipper, children: [~m, $child]}
      ~m: {type: condition, S: x = 1 & $c, R: default}
nodes:
  r: {type: t/outer, child: averyveryverylongname}
  averyveryverylongname: {type: action, assign: {v: 1}}
)",
            "error", 10, 40, "expected an operand after `=`, found `=`", {.errors = 1});

        // --- undeclared variables: a warning, an error under strict
        add("undeclared: warning", "nodes:\n  c: {type: condition, S: zz > 1, R: default}\n", "warning", 2,
            27, "variable `zz` is read but declared nowhere (it starts at 0)", {.errors = 0});
        add("undeclared: error when strict", "nodes:\n  c: {type: condition, S: zz > 1, R: default}\n",
            "error", 2, 27, "variable `zz` is read but declared nowhere", {.strict = true, .errors = 1});
        add("undeclared: in assign, strict", "nodes:\n  a: {type: action, assign: {y: zz + 1}}\n", "error", 2,
            33, "variable `zz` is read but declared nowhere", {.strict = true, .errors = 1});
        add("undeclared: inside a template",
            R"(templates:
  t:
    args: {required: [child]}
    nodes:
      $name: {type: skipper, children: [~m, $child]}
      ~m: {type: condition, S: __STATE__$child = 1 & zz, R: default}
nodes:
  r: {type: t/t, child: averyveryverylongname}
  averyveryverylongname: {type: action, assign: {v: 1}}
)",
            "warning", 6, 54, "variable `zz` is read but declared nowhere", {.errors = 0});
        add("undeclared: second line of a folded block",
            "vars: {x: 0}\nnodes:\n  c:\n    type: condition\n"
            "    S: >\n      x = 1 &\n      zz > 2\n    R: default\n",
            "warning", 7, 7, "variable `zz` is read but declared nowhere", {.errors = 0});
        add("undeclared: after ~ in a template",
            R"(templates:
  t:
    nodes:
      $name: {type: sequence, children: [~c]}
      ~c: {type: condition, S: ~flag = 1 & zz, R: default}
nodes:
  averyveryverylongname: {type: t/t}
)",
            "warning", 5, 44, "variable `zz` is read but declared nowhere", {.errors = 0});
        return v;
    }();
    return all;
}

std::unique_ptr<tp::Build> build(const std::string& text, bool strict = false, int maxNodes = 0) {
    tp::BuildOptions opt;
    opt.strict = strict;
    if (maxNodes > 0) opt.expand.maxNodes = static_cast<std::size_t>(maxNodes);
    return tp::buildFromText(text, "bad.yaml", opt);
}

QString all(const tp::Build& b) {
    return QString::fromStdString(b.diags.formatAll());
}

// The lines of `text`, 1-based (index 0 unused).
std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out{""};
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t end = text.find('\n', pos);
        if (end == std::string::npos) end = text.size();
        out.push_back(text.substr(pos, end - pos));
        pos = end + 1;
    }
    return out;
}

// Ticks a runnable build a few times: a broken input must not break the executor either.
void exercise(const tp::Build& b) {
    if (!b.runnable()) return;
    tp::Executor ex(b.program);
    for (int k = 0; k < 4; ++k) ex.tick();
}

} // namespace

class TestBadInput : public QObject {
    Q_OBJECT

  private slots:
    void diagnostic_data();
    void diagnostic();
    void diagnosticFormat();
    void cycleMessageFollowsTheEdges();
    void loneTildeIsLeftAlone();
    void strictOnlyChangesSeverity();
    void limitAtExactSize();
    void prefixesNeverCrash();
    void mutationsNeverCrash();
};

void TestBadInput::diagnostic_data() {
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QString>("severity");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("message");
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("strict");
    QTest::addColumn<int>("maxNodes");
    QTest::addColumn<int>("errors");
    QTest::addColumn<QString>("locationBug");
    QTest::addColumn<QString>("countBug");
    for (const Case& c : cases())
        QTest::newRow(c.tag) << QByteArray::fromStdString(c.text) << QString(c.severity) << c.line << c.column
                             << QString(c.message) << QString(c.opt.file) << c.opt.strict << c.opt.maxNodes
                             << c.opt.errors << QString(c.opt.locationBug ? c.opt.locationBug : "")
                             << QString(c.opt.countBug ? c.opt.countBug : "");
}

void TestBadInput::diagnostic() {
    QFETCH(QByteArray, text);
    QFETCH(QString, severity);
    QFETCH(int, line);
    QFETCH(int, column);
    QFETCH(QString, message);
    QFETCH(QString, file);
    QFETCH(bool, strict);
    QFETCH(int, maxNodes);
    QFETCH(int, errors);
    QFETCH(QString, locationBug);
    QFETCH(QString, countBug);

    auto b = build(text.toStdString(), strict, maxNodes);
    exercise(*b);

    const tp::Severity want = severity == "error" ? tp::Severity::Error : tp::Severity::Warning;
    const tp::Diagnostic* found = nullptr;
    for (const auto& d : b->diags.all())
        if (d.severity == want && QString::fromStdString(d.message).contains(message)) {
            found = &d;
            break;
        }
    QVERIFY2(found, qPrintable("no " + severity + " containing `" + message + "` in:\n" + all(*b)));

    QCOMPARE(QString::fromStdString(found->loc.fileName()), file);
    if (!locationBug.isEmpty()) QEXPECT_FAIL("", qPrintable(locationBug), Continue);
    QCOMPARE(QStringLiteral("%1:%2").arg(found->loc.line).arg(found->loc.column),
             QStringLiteral("%1:%2").arg(line).arg(column));

    // The formatted line is `file:line:col: severity: message`.
    const QString expected = QStringLiteral("%1:%2:%3: %4: %5")
                                 .arg(file)
                                 .arg(found->loc.line)
                                 .arg(found->loc.column)
                                 .arg(severity, QString::fromStdString(found->message));
    QCOMPARE(QString::fromStdString(found->format()), expected);

    // An error makes the build unrunnable; a warning alone does not.
    if (want == tp::Severity::Error) QVERIFY(b->diags.hasErrors());
    if (b->diags.hasErrors())
        QVERIFY2(!b->runnable(), qPrintable(all(*b)));
    else
        QVERIFY2(b->runnable(), qPrintable(all(*b)));

    if (errors >= 0) {
        if (!countBug.isEmpty()) QEXPECT_FAIL("", qPrintable(countBug), Continue);
        QVERIFY2(b->diags.errorCount() == errors,
                 qPrintable(QStringLiteral("expected %1 errors, got:\n").arg(errors) + all(*b)));
    }

    // Every diagnostic in this file has a place, and that place is inside the text (a column may point just
    // past the end of a line, at the end of the input).
    if (locationBug.isEmpty()) {
        const std::string src = text.toStdString();
        const std::vector<std::string> ls = lines(src);
        for (const auto& d : b->diags.all()) {
            if (d.loc.fileName() != "bad.yaml") continue;
            QVERIFY2(d.loc.line >= 1 && d.loc.column >= 1, d.format().c_str());
            QVERIFY2(d.loc.line < static_cast<int>(ls.size()), d.format().c_str());
            QVERIFY2(d.loc.column <= static_cast<int>(ls[d.loc.line].size()) + 1, d.format().c_str());
        }
    }
}

void TestBadInput::diagnosticFormat() {
    const QRegularExpression shape(QStringLiteral(R"(^bad\.yaml:[1-9]\d*:[1-9]\d*: (error|warning): \S.*$)"));
    int checked = 0;
    for (const Case& c : cases()) {
        auto b = build(c.text, c.opt.strict, c.opt.maxNodes);
        QVERIFY2(!b->diags.empty(), c.tag);
        for (const auto& d : b->diags.all()) {
            if (d.loc.fileName() != "bad.yaml") continue;
            const QString line = QString::fromStdString(d.format());
            QVERIFY2(shape.match(line).hasMatch(), qPrintable(QString(c.tag) + ": " + line));
            ++checked;
        }
        // formatAll() is the same lines, one per diagnostic.
        QCOMPARE(QString::fromStdString(b->diags.formatAll()).count('\n'), qsizetype(b->diags.all().size()));
    }
    QVERIFY(checked >= static_cast<int>(cases().size()));

    // A location without a column, and one without a line.
    tp::Diagnostic d{tp::Severity::Warning, {tp::internPath("f.yaml"), 4, 0}, "careful"};
    QCOMPARE(QString::fromStdString(d.format()), QStringLiteral("f.yaml:4: warning: careful"));
    d.loc.line = 0;
    QCOMPARE(QString::fromStdString(d.format()), QStringLiteral("f.yaml: warning: careful"));
}

// The cycle's message lists the nodes along parent -> child edges and comes back to where it started.
void TestBadInput::cycleMessageFollowsTheEdges() {
    const std::vector<std::pair<const char*, std::set<std::pair<std::string, std::string>>>> inputs = {
        {"nodes:\n  a: {type: sequence, children: [b]}\n  b: {type: sequence, children: [a]}\n",
         {{"a", "b"}, {"b", "a"}}},
        {"nodes:\n  r: {type: sequence, children: [x]}\n  x: {type: action, assign: {v: 1}}\n"
         "  a: {type: sequence, children: [b]}\n  b: {type: sequence, children: [c]}\n"
         "  c: {type: sequence, children: [a]}\n",
         {{"a", "b"}, {"b", "c"}, {"c", "a"}}},
    };
    for (const auto& [text, edges] : inputs) {
        auto b = build(text);
        QVERIFY(!b->runnable());
        QString msg;
        for (const auto& d : b->diags.all())
            if (d.message.rfind("cycle in the tree: ", 0) == 0) msg = QString::fromStdString(d.message);
        QVERIFY2(!msg.isEmpty(), qPrintable(all(*b)));
        const QStringList path =
            msg.mid(int(std::strlen("cycle in the tree: "))).split(QStringLiteral(" -> "));
        QCOMPARE(path.size(), qsizetype(edges.size() + 1));
        bool follows = path.front() == path.back();
        for (qsizetype i = 0; i + 1 < path.size(); ++i)
            follows = follows && edges.count({path[i].toStdString(), path[i + 1].toStdString()});
        QVERIFY2(follows, qPrintable(msg));
    }
}

// SPEC §6.1: `~` followed by an identifier character is renamed, a lone `~` (YAML null) is left alone.
void TestBadInput::loneTildeIsLeftAlone() {
    const char* text = R"(templates:
  t:
    args: {optional: {mark: ~}}
    nodes:
      $name: {type: sequence, children: [~step], color: ~}
      ~step: {type: condition, S: ~flag = 1, R: default, note: ~, tag: $mark}
nodes:
  r: {type: t/t}
)";
    auto b = build(text);
    QVERIFY2(b->runnable(), qPrintable(all(*b)));
    QVERIFY2(!b->diags.hasErrors(), qPrintable(all(*b)));
    const int r = b->tree.find("r");
    const int step = b->tree.find("_r_step");
    QVERIFY(r >= 0 && step >= 0);
    QCOMPARE(b->tree.nodes.size(), std::size_t(2));
    const tp::Value* color = b->tree.nodes[r].fields.find("color");
    QVERIFY(color && color->isNull());
    const tp::Value* note = b->tree.nodes[step].fields.find("note");
    QVERIFY(note && note->isNull());
    const tp::Value* s = b->tree.nodes[step].fields.find("S");
    QVERIFY(s);
    QCOMPARE(QString::fromStdString(s->text()), QStringLiteral("_r_flag = 1"));
    const tp::Value* tag = b->tree.nodes[step].fields.find("tag");
    QVERIFY(tag);
    QVERIFY2(tag->text().find('_') == std::string::npos, tag->text().c_str()); // not `_r_`
    // `_r_flag` is read but declared nowhere: a warning at its place in the template (`~flag`, column 35).
    bool warned = false;
    for (const auto& d : b->diags.all())
        if (d.severity == tp::Severity::Warning && d.message.find("`_r_flag`") != std::string::npos) {
            warned = true;
            QCOMPARE(d.loc.line, 6);
            QCOMPARE(d.loc.column, 35);
        }
    QVERIFY2(warned, qPrintable(all(*b)));
}

// The same file gives the same diagnostics with and without strict, except that undeclared variables are
// errors under strict.
void TestBadInput::strictOnlyChangesSeverity() {
    const std::string text = "vars: {x: 0}\nnodes:\n  s: {type: sequence, children: [c, a]}\n"
                             "  c: {type: condition, S: x = 1 & u1, F: u2, R: default}\n"
                             "  a: {type: action, assign: {x: u3 + 1}}\n";
    auto loose = build(text);
    auto strict = build(text, true);
    QVERIFY2(loose->runnable(), qPrintable(all(*loose)));
    QVERIFY(!strict->runnable());
    QCOMPARE(loose->diags.errorCount(), 0);
    QCOMPARE(strict->diags.errorCount(), 3);
    QCOMPARE(loose->diags.all().size(), strict->diags.all().size());
    for (std::size_t i = 0; i < loose->diags.all().size(); ++i) {
        const auto& w = loose->diags.all()[i];
        const auto& e = strict->diags.all()[i];
        QCOMPARE(w.severity, tp::Severity::Warning);
        QCOMPARE(e.severity, tp::Severity::Error);
        QCOMPARE(QString::fromStdString(e.message), QString::fromStdString(w.message));
        QCOMPARE(e.loc.line, w.loc.line);
        QCOMPARE(e.loc.column, w.loc.column);
    }
    // u1, u2, u3 at their columns (in any order: a condition compiles F before S).
    QStringList got = all(*loose).split('\n', Qt::SkipEmptyParts);
    got.sort();
    QCOMPARE(
        got,
        QStringList({"bad.yaml:4:35: warning: variable `u1` is read but declared nowhere (it starts at 0)",
                     "bad.yaml:4:42: warning: variable `u2` is read but declared nowhere (it starts at 0)",
                     "bad.yaml:5:33: warning: variable `u3` is read but declared nowhere (it starts at 0)"}));
}

// The limit is the largest tree allowed: exactly maxNodes nodes still builds.
void TestBadInput::limitAtExactSize() {
    auto fits = build(kNestedTemplates, false, 85);
    QVERIFY2(fits->runnable(), qPrintable(all(*fits)));
    QCOMPARE(fits->tree.nodes.size(), std::size_t(85));
    auto star = build(kBigSequenceStar, false, 94);
    QVERIFY2(star->runnable(), qPrintable(all(*star)));
    QCOMPARE(star->tree.nodes.size(), std::size_t(94));
    auto over = build(kBigSequenceStar, false, 93);
    QVERIFY(!over->runnable());
    QVERIFY(over->diags.formatAll().find("exceeds the limit of 93 nodes") != std::string::npos);
    QVERIFY(over->tree.nodes.size() <= 93);
}

// Every prefix of every bad input (cut anywhere) builds without crashing; errors mean not runnable.
void TestBadInput::prefixesNeverCrash() {
    int builds = 0;
    for (const Case& c : cases()) {
        const std::string text = c.text;
        const std::size_t step = text.size() > 400 ? 7 : 1;
        for (std::size_t n = 0; n <= text.size(); n += step) {
            auto b = build(text.substr(0, n), c.opt.strict, c.opt.maxNodes);
            if (b->diags.hasErrors())
                QVERIFY2(!b->runnable(), qPrintable(QString(c.tag) + QString::number(n)));
            exercise(*b);
            ++builds;
        }
    }
    QVERIFY(builds > 1000);
}

// Random edits of the bad inputs (a fixed seed, so a failure reproduces) build without crashing.
void TestBadInput::mutationsNeverCrash() {
    std::mt19937 rng(20240611);
    const std::string alphabet = "{}[]:,-~$#&|=!<>()\"' \n\tabcxyz019t/_.";
    int builds = 0;
    for (const Case& c : cases()) {
        for (int k = 0; k < 40; ++k) {
            std::string text = c.text;
            const int edits = 1 + static_cast<int>(rng() % 4);
            for (int e = 0; e < edits && !text.empty(); ++e) {
                const std::size_t at = rng() % text.size();
                const char ch = alphabet[rng() % alphabet.size()];
                switch (rng() % 3) {
                case 0:
                    text[at] = ch;
                    break;
                case 1:
                    text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), ch);
                    break;
                default:
                    text.erase(at, 1);
                    break;
                }
            }
            auto b = build(text, c.opt.strict, c.opt.maxNodes);
            if (b->diags.hasErrors()) QVERIFY2(!b->runnable(), text.c_str());
            exercise(*b);
            ++builds;
        }
    }
    QCOMPARE(builds, static_cast<int>(cases().size()) * 40);
}

QTEST_GUILESS_MAIN(TestBadInput)
#include "test_bad_input.moc"
