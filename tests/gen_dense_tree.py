#!/usr/bin/env python3
"""Writes issue 13's tick inputs to standard output, for timing treeplate-cli cold:
    tests/gen_dense_tree.py dense 1024 > dense.yaml     # all parallel: every leaf ticked every tick
    tests/gen_dense_tree.py typical 1024 > typical.yaml # the same leaves under sequences and selectors
    /usr/bin/time -f '%e s, %M KB' build/app/treeplate-cli run dense.yaml --format jsonl --ticks 100000 >/dev/null
A random tree of N leaves as bench_engine's BM_TickDense / BM_TickTypical build it (control nodes of 2-4
children, each leaf a condition of 4 comparisons over x1..x3; the random numbers are Python's here, so the
tree is of the same shape, not the same one). An action first moves x1..x3 along three logistic maps, so
the inputs change every tick without a samples file.
"""
import random
import sys


def tree(n: int, controls: list) -> str:
    rng = random.Random(20240611)
    out = ["vars: {x1: 0.1, x2: 0.2, x3: 0.3}", "nodes:",
           "  main: {type: parallel, children: [inputs, n0]}",
           "  inputs: {type: action, assign: {x1: 3.9 * x1 * (1 - x1), x2: 3.7 * x2 * (1 - x2), "
           "x3: 3.99 * x3 * (1 - x3)}}"]
    count = 0

    def var() -> str:
        return f"x{rng.randint(1, 3)}"

    def threshold() -> str:
        return f"0.{rng.randint(1, 9)}"

    def node(leaves: int) -> str:
        nonlocal count
        name = f"n{count}"
        count += 1
        if leaves == 1:
            s = f"{var()} > {threshold()} & {var()} < {threshold()} & {var()} > {threshold()} & {var()} < {threshold()}"
            out.append(f'  {name}: {{type: condition, S: "{s}", F: default}}')
            return name
        kind = rng.choice(controls)
        branching = rng.randint(2, min(4, leaves))
        parts = [1] * branching
        for _ in range(leaves - branching):
            parts[rng.randrange(branching)] += 1
        children = [node(p) for p in parts]
        out.append(f"  {name}: {{type: {kind}, children: [{', '.join(children)}]}}")
        return name

    node(n)
    return "\n".join(out) + "\n"


def main() -> None:
    kinds = {"dense": ["parallel"], "typical": ["sequence", "selector"]}
    if len(sys.argv) != 3 or sys.argv[1] not in kinds:
        sys.exit("usage: gen_dense_tree.py dense|typical N")
    sys.stdout.write(tree(int(sys.argv[2]), kinds[sys.argv[1]]))


if __name__ == "__main__":
    main()
