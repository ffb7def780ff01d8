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
cmake --build "$build" --target bench_engine >&2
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
