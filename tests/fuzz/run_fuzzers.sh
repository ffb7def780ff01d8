#!/usr/bin/env bash
# Runs every libFuzzer target of a TREEPLATE_FUZZ=ON build for a while each, and exits 1 if any found a
# crash (a sanitizer report, a failed check, a leak, a timeout or running out of memory), printing the
# reproducer's path and its first 500 bytes.
#
#   tests/fuzz/run_fuzzers.sh BUILD_DIR [libFuzzer flags...]    e.g. -max_total_time=3600
#
# Flags given here come after the defaults (-max_total_time=60 -rss_limit_mb=2048 -timeout=10) and so
# win. FUZZ_TARGETS="fuzz_pipeline fuzz_samples" runs only those. Under BUILD_DIR/fuzz: seeds/ (made anew
# each run from the repository's YAML files and ../shared/examples, never stored in the repository),
# corpus/ (what the fuzzers found interesting; kept from run to run), crashes/, logs/.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
build="$(cd "${1:?usage: run_fuzzers.sh BUILD_DIR [libFuzzer flags...]}" && pwd)"
shift
targets=(${FUZZ_TARGETS:-fuzz_pipeline fuzz_expression fuzz_template_args fuzz_samples})
out="$build/fuzz"
mkdir -p "$out"/{seeds,corpus,crashes,logs}

export UBSAN_OPTIONS="print_stacktrace=1" # as ctest has it (tests/sanitizers.cmake)

# Seed corpora, written afresh: the YAML files this repository has and the shared ABTM examples.
yaml_files() {
  find "$repo/resources" "$repo/tests/data" -name '*.yaml'
  [ -d "$repo/../shared/examples" ] && find "$repo/../shared/examples" -name '*.yaml'
}
seed() { # seed TARGET NAME TEXT
  printf '%s' "$3" > "$out/seeds/$1/$2"
}
for t in "${targets[@]}"; do
  rm -rf "$out/seeds/$t"
  mkdir -p "$out/seeds/$t" "$out/corpus/$t" "$out/crashes/$t"
done
n=0
while IFS= read -r f; do
  n=$((n + 1))
  for t in fuzz_pipeline fuzz_samples; do
    [ -d "$out/seeds/$t" ] && cp "$f" "$out/seeds/$t/$n-$(basename "$f")"
  done
  # Every condition and action text written in block style, one per seed.
  if [ -d "$out/seeds/fuzz_expression" ]; then
    k=0
    grep -ohE '^\s+(S|F|R|expr|[A-Za-z_][A-Za-z0-9_]*): .*[=<>!&|+*/-].*$' "$f" |
      sed -E 's/^\s+[^:]+: //; s/^"(.*)"$/\1/' |
      head -n 40 | while IFS= read -r e; do k=$((k + 1)); seed fuzz_expression "$n-$k" "$e"; done
  fi
done < <(yaml_files)
if [ -d "$out/seeds/fuzz_expression" ]; then
  seed fuzz_expression basic '__STATE__a = SUCCESS & (x + 1.5e3 >= -y / 2 || !z)'
fi
if [ -d "$out/seeds/fuzz_template_args" ]; then
  seed fuzz_template_args plain $'example\nc\n1\na\nb'
  seed fuzz_template_args tilde $'ex\n~c\n$x + $name\n$K\n$V'
  seed fuzz_template_args empty $'\n\n\n'
fi
if [ -d "$out/seeds/fuzz_samples" ]; then
  seed fuzz_samples list $'- {x: 1}\n- {y: 2, z: 3}\n- {}\n'
  seed fuzz_samples map $'samples:\n  - x: 1\n    y: {a: [1, 2]}\n  - x: SUCCESS\n'
fi

status=0
stamp="$out/.run-start"
for t in "${targets[@]}"; do
  bin="$build/tests/fuzz/$t"
  if [ ! -x "$bin" ]; then
    echo "$t: not built ($bin); build the \`fuzzers\` target of a TREEPLATE_FUZZ=ON build" >&2
    status=1
    continue
  fi
  dict="$here/yaml.dict" # its `$name`, `~`, `t/` and keys serve template arguments too
  [ "$t" = fuzz_expression ] && dict="$here/expression.dict"
  touch "$stamp"
  start=$SECONDS
  "$bin" -max_total_time=60 -rss_limit_mb=2048 -timeout=10 -dict="$dict" -artifact_prefix="$out/crashes/$t/" \
    "$@" "$out/corpus/$t" "$out/seeds/$t" > "$out/logs/$t.log" 2>&1
  rc=$?
  found=$(find "$out/crashes/$t" -type f -newer "$stamp")
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$out/logs/$t.log" | tail -1 || true)
  echo "$t: exit $rc in $((SECONDS - start)) s; $done_line"
  if [ $rc -ne 0 ] || [ -n "$found" ]; then
    status=1
    echo "---- $t found a problem (log: $out/logs/$t.log):"
    grep -E 'ERROR:|runtime error|fuzz check failed|SUMMARY' "$out/logs/$t.log" | head -5
    for f in $found; do
      echo "reproducer: $f (run it: $bin $f)"
      head -c 500 "$f" | cat -v
      echo
    done
    echo "----"
  fi
done
exit $status
