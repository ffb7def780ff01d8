#!/usr/bin/env python3
"""Writes the big loading inputs of issues 11 and 13 to standard output, for timing treeplate-cli cold:
    tests/gen_big_trees.py flat 999999 > flat.yaml      # one sequence over N conditions (test_hostile_input)
    tests/gen_big_trees.py latches 10000 > latches.yaml # N `t/latch` instances under one parallel
    tests/gen_big_trees.py abtm1-latches 10000 > a.yaml # the same with ABTM-1's own latch template inline
    /usr/bin/time -f '%e s, %M KB' build/app/treeplate-cli validate flat.yaml
The flat tree is the one test_hostile_input's million-node test builds; the latch tree has the shape of
bench_engine's latchText (its thresholds are not random here).
"""
import sys


def flat(n: int) -> str:
    out = ["vars: {x: 0}", "nodes:",
           "  root: {type: sequence, children: [" + ", ".join(f"c{i}" for i in range(n)) + "]}"]
    out += [f"  c{i}: {{type: condition, S: x = 0}}" for i in range(n)]
    return "\n".join(out) + "\n"


def latches(n: int) -> str:
    out = ["vars: {x: 0}", "nodes:", "  root:", "    type: parallel",
           "    children: [" + ", ".join(f"l{k}" for k in range(n)) + "]"]
    for k in range(n):
        out.append(f"  l{k}: {{type: t/latch, child: c{k}}}")
        out.append(f'  c{k}: {{type: condition, S: "x > 0.{k % 99 + 1}", F: "x < -0.{(k * 7) % 99 + 1}", R: default}}')
    return "\n".join(out) + "\n"


# ABTM-1's latch template as its test_template_parser.yaml writes it (a skipper over a memory condition and
# a selector that remembers S or F in variables): 6 nodes an instance, so N instances and their children
# make 7N + 1 nodes. ABTM-1 itself loads this file (issue 13 timed it against ABTM-1 so).
ABTM1_LATCH = """templates:
  latch:
    args:
      required: [child]
      optional:
        mem: ~mem
    nodes:
      $name:
        type: skipper
        children: [~cond, ~sel]
      ~cond:
        type: condition
        S: ~sub = 1 & $mem = 1
        F: ~sub = 2 & $mem = 1
        R: default
      ~sel:
        type: selector
        children: [~seq, ~remember_F]
      ~seq:
        type: sequence
        children: [$child, ~remember_S]
      ~remember_F:
        type: action
        assign:
          $mem: 1
          ~sub: 2
      ~remember_S:
        type: action
        assign:
          $mem: 1
          ~sub: 1
    children: [$child]
"""


def abtm1_latches(n: int) -> str:
    out = ["common:", "  root_child: root", "variables:", "  input: [x]", ABTM1_LATCH.rstrip("\n"), "nodes:",
           "  root:", "    type: parallel", "    children: [" + ", ".join(f"l{k}" for k in range(n)) + "]"]
    for k in range(n):
        out.append(f"  l{k}: {{type: t/latch, child: c{k}}}")
        out.append(f'  c{k}: {{type: condition, S: "x > 0.{k % 99 + 1}", F: "x < -0.{(k * 7) % 99 + 1}", R: default}}')
    return "\n".join(out) + "\n"


def main() -> None:
    kinds = {"flat": flat, "latches": latches, "abtm1-latches": abtm1_latches}
    if len(sys.argv) != 3 or sys.argv[1] not in kinds:
        sys.exit("usage: gen_big_trees.py flat|latches|abtm1-latches N")
    sys.stdout.write(kinds[sys.argv[1]](int(sys.argv[2])))


if __name__ == "__main__":
    main()
