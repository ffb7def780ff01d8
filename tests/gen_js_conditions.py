#!/usr/bin/env python3
"""Writes a tree of N JavaScript conditions under one parallel (default 1,000) to standard output: the
shapes tests/bench_js.cpp ticks in process, for timing treeplate-cli cold:
    tests/gen_js_conditions.py > js1000.yaml
    /usr/bin/time -f '%e s, %M KB' build/app/treeplate-cli run js1000.yaml --ticks 1000 --format jsonl >/dev/null
"""
import sys


def condition(k: int) -> str:
    t, a = k % 20, (k * 7) % 11
    return [
        f"mode === 'moving' && Math.abs(pose.x - {t}) < 0.5",
        f"mode === 'moving' && Math.abs(pose.y - {a}) < limit",
        f"mode !== 'stopped' && speed > {a} * 0.25 && pose.z < 1",
        f"Math.abs(pose.x - {t}) + Math.abs(pose.y - 3) < limit * 4",
    ][k % 4]


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    out = ["memory: javascript",
           "vars: {mode: \"'moving'\", pose: \"{x: 10.2, y: 3.5, z: 0}\", limit: 0.5, speed: 1.5}",
           "nodes:",
           "  root: {type: parallel, children: [" + ", ".join(f"c{k}" for k in range(n)) + "]}"]
    out += [f"  c{k}: {{type: condition, expr: \"{condition(k)}\", true_state: S, false_state: F}}" for k in range(n)]
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
