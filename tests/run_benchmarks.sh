#!/usr/bin/env bash
# Builds the benchmarks in Release (./build-bench), runs them and prints one Markdown table for README.md.
# Build output and progress go to stderr, the table alone to stdout:
#   tests/run_benchmarks.sh > bench.md
# Extra arguments go to every benchmark binary, e.g. --benchmark_filter=Tick or --benchmark_repetitions=5
# (with repetitions, the table shows the medians).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=build-bench

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
cmake --build "$build" --target bench_engine treeplate-cli >&2
benches=(bench_engine)
# bench_layout is optional: skipped when its source is missing or does not build.
if [[ -f tests/bench_layout.cpp ]]; then
    if cmake --build "$build" --target bench_layout >&2; then
        benches+=(bench_layout)
    else
        echo "warning: bench_layout did not build; skipped" >&2
    fi
fi
# bench_js (the JavaScript memory): likewise optional.
if [[ -f tests/bench_js.cpp ]]; then
    if cmake --build "$build" --target bench_js >&2; then
        benches+=(bench_js)
    else
        echo "warning: bench_js did not build; skipped" >&2
    fi
fi

# bench_patch (the text patch of a structured edit): likewise optional.
if [[ -f tests/bench_patch.cpp ]]; then
    if cmake --build "$build" --target bench_patch >&2; then
        benches+=(bench_patch)
    else
        echo "warning: bench_patch did not build; skipped" >&2
    fi
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

results=()
for bench in "${benches[@]}"; do
    echo "running $bench ..." >&2
    "$build/tests/$bench" --benchmark_format=json "$@" > "$tmp/$bench.json"
    results+=("$tmp/$bench.json")
done

python3 - "${results[@]}" <<'PY'
import json
import sys

# Targets (from the project brief), by benchmark name without the run options (/min_time:..., ...).
TARGETS = {
    "BM_BuildLatches/10000": ("time", 0.5e9, "< 0.5 s"),
    "BM_TickRandom/1024": ("time", 10e3, "< 10 µs"),
    "BM_TickDense/1024": ("time", 10e3, "<= 10 µs"),
    "BM_TickTypical/1024": ("time", 0.7e3, "<= 0.7 µs"),
    "BM_Tidy/100000": ("time", 60e6, "<= 60 ms"),
    "BM_TraceMemory": ("memory", 100e6, "< 100 MB"),
    "BM_JsTickCompiled/1000": ("time", 0.6e6, "< 0.6 ms, >= 20x eval"),
}


def base_name(run_name):
    options = ("min_time:", "min_warmup_time:", "iterations:", "repeats:", "real_time", "manual_time")
    return "/".join(p for p in run_name.split("/") if not p.startswith(options))
NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def human_time(ns):
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale or unit == "µs":
            v = ns / scale
            return f"{v:.3g} {unit}" if v >= 1 else f"{v:.2f} {unit}"


def human_rate(v):
    for suffix, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if v >= scale:
            return f"{v / scale:.3g}{suffix} "
    return f"{v:.3g} "


def human_bytes(b):
    return f"{b / 1e6:.1f} MB" if b >= 1e5 else f"{b:.0f} B"


def verdict(value, limit, text):
    return f"{text} {'✓' if value < limit else '✗'}"


rows, context = [], None
for path in sys.argv[1:]:
    with open(path) as f:
        data = json.load(f)
    context = context or data.get("context", {})
    runs = data.get("benchmarks", [])
    # With --benchmark_repetitions, keep the medians only.
    medians = {r["run_name"] for r in runs if r.get("aggregate_name") == "median"}
    for r in runs:
        if r.get("run_type") == "aggregate" and r.get("aggregate_name") != "median":
            continue
        if r.get("run_type") != "aggregate" and r.get("run_name") in medians:
            continue
        name = r.get("run_name", r["name"])
        title = r.get("label") or name
        if r.get("error_occurred"):
            rows.append((title, "error: " + r.get("error_message", "?"), "", ""))
            continue
        ns = r["cpu_time"] * NS[r.get("time_unit", "ns")]
        if "ticked/tick" in r:
            title += f"; {r['ticked/tick']:,.0f} ticked per tick"
        if "trace B/tick" in r:
            title += f"; trace {r['trace B/tick']:,.0f} B/tick"
        rates = [(k, v) for k, v in r.items() if k.endswith("/s") and isinstance(v, (int, float))]
        per_second = (" / ".join(f"{human_rate(v)}{k}" for k, v in rates) if rates
                      else f"{human_rate(1e9 / ns)}runs/s" if ns > 0 else "")
        target = ""
        kind = TARGETS.get(base_name(name))
        if kind and kind[0] == "time":
            target = verdict(ns, kind[1], kind[2])
        rows.append((title, human_time(ns), target, per_second))
        if "trace_bytes" in r:
            per_tick = f", {r['bytes/tick']:.0f} B/tick" if "bytes/tick" in r else ""
            target = verdict(r["trace_bytes"], kind[1], kind[2]) if kind and kind[0] == "memory" else ""
            rows.append((f"trace memory after {title}{per_tick}", human_bytes(r["trace_bytes"]), target, ""))

print("| benchmark | time | target | per second |")
print("|---|---:|---|---:|")
for title, t, target, ps in rows:
    print(f"| {title} | {t} | {target} | {ps} |")
if context:
    cpus = context.get("num_cpus", "?")
    mhz = context.get("mhz_per_cpu", "?")
    print()
    print(f"CPU time per operation, one thread, Release build, {cpus} × {mhz} MHz, {context.get('date', '')[:10]}.")
PY

# Issue 13's cold figures: the CLI, one process a run, timed by /usr/bin/time (wall seconds and the peak
# resident size), on the inputs the generators in tests/ write. Each command runs three times; the table
# has the medians. A run of ticks is timed at 1 and at 20,001 ticks: the difference is 20,000 ticks.
if [[ ! -x /usr/bin/time ]]; then
    echo "warning: /usr/bin/time is missing (Debian package \`time\`): the CLI's cold figures are skipped" >&2
    exit 0
fi
cli="$build/app/treeplate-cli"
python3 tests/gen_big_trees.py latches 10000 > "$tmp/latches10k.yaml"
python3 tests/gen_big_trees.py latches 100000 > "$tmp/latches100k.yaml"
python3 tests/gen_big_trees.py abtm1-latches 10000 > "$tmp/abtm1-latches10k.yaml"
python3 tests/gen_dense_tree.py dense 1024 > "$tmp/dense.yaml"
cold() { # cold NAME COMMAND...: three runs, "NAME wall-seconds peak-KB" each, into $tmp/cold.txt
    local name="$1" i
    shift
    echo "timing $name ..." >&2
    for i in 1 2 3; do
        /usr/bin/time -f "$name %e %M" -a -o "$tmp/cold.txt" "$@" > /dev/null 2>&1 ||
            { echo "error: $name failed" >&2; exit 1; }
    done
}
cold expand10k "$cli" expand "$tmp/latches10k.yaml" -o "$tmp/out.yaml"
cold validate10k "$cli" validate "$tmp/latches10k.yaml"
cold expand100k "$cli" expand "$tmp/latches100k.yaml" -o "$tmp/out.yaml"
cold abtm1expand10k "$cli" expand "$tmp/abtm1-latches10k.yaml" -o "$tmp/out.yaml"
cold validate100k "$cli" validate "$tmp/latches100k.yaml"
cold dense1 "$cli" run "$tmp/dense.yaml" --format jsonl --ticks 1
cold dense20001 "$cli" run "$tmp/dense.yaml" --format jsonl --ticks 20001

python3 - "$tmp/cold.txt" <<'PY'
import statistics
import sys

runs = {}
for line in open(sys.argv[1]):
    parts = line.split()
    if len(parts) == 3:
        runs.setdefault(parts[0], []).append((float(parts[1]), int(parts[2])))
wall = {k: statistics.median(w for w, _ in v) for k, v in runs.items()}
peak = {k: statistics.median(m for _, m in v) / 1024 for k, v in runs.items()}  # MiB

def mark(ok):
    return "✓" if ok else "✗"

print()
print("| cold, one process (`/usr/bin/time`, median of 3) | wall | peak | target |")
print("|---|---:|---:|---|")
for name, title, seconds, mib in [
        ("expand10k", "`expand -o FILE`, 10,000 latches (30,001 nodes)", 0.35, 50e6 / 2**20),
        ("validate10k", "`validate`, 10,000 latches", 0.3, None),
        ("expand100k", "`expand -o FILE`, 100,000 latches (300,001 nodes)", 3.0, 400e6 / 2**20),
        ("validate100k", "`validate`, 100,000 latches", None, None),
        ("abtm1expand10k", "`expand -o FILE`, 10,000 instances of ABTM-1's own latch template, the file ABTM-1 "
         "loads (`gen_big_trees.py abtm1-latches`, 70,001 nodes)", 0.5, 80e6 / 2**20)]:
    target = []
    if seconds is not None:
        target.append(f"<= {seconds:g} s {mark(wall[name] <= seconds)}")
    if mib is not None:
        target.append(f"<= {mib * 2**20 / 1e6:.0f} MB {mark(peak[name] <= mib)}")
    print(f"| {title} | {wall[name]:.2f} s | {peak[name]:.0f} MiB | {', '.join(target)} |")
tick = (wall["dense20001"] - wall["dense1"]) / 20000 * 1e6
print(f"| `run --format jsonl`, dense 1,024-leaf tree (`gen_dense_tree.py dense 1024`), a tick | {tick:.0f} µs "
      f"| {peak['dense20001']:.0f} MiB | <= 15 µs {mark(tick <= 15)} |")
PY
