#!/usr/bin/env bash
# The generators of tests/run_benchmarks.sh's inputs write what the benchmarks say they time: each kind, at a
# small size, validates with no error or warning and has the node count its comment gives (so a change to
# the loader or a generator cannot quietly turn a speed figure into the time of an error message).
# Usage: test_generators.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 src=$2
cli=$build/app/treeplate-cli
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

check() { # check GENERATOR KIND N NODES TEMPLATED
    local gen=$1 kind=$2 n=$3 nodes=$4 templated=$5 out
    python3 "$src/tests/$gen" "$kind" "$n" > "$tmp/$kind.yaml" || fail "$gen $kind $n: the generator failed"
    out=$("$cli" validate "$tmp/$kind.yaml" 2>&1) || fail "$gen $kind $n does not validate: $out"
    grep -q ": 0 errors, 0 warnings; $nodes nodes, $templated templated nodes$" <<< "$out" ||
        fail "$gen $kind $n: expected $nodes nodes ($templated templated), no error or warning; got: $out"
}
check gen_big_trees.py flat 5 6 0
check gen_big_trees.py latches 5 16 5                # root, and a latch's skipper and mask with its child
check gen_big_trees.py abtm1-latches 5 36 5          # root, and ABTM-1's 6 latch nodes with the child
check gen_dense_tree.py dense 8 15 0
check gen_dense_tree.py typical 8 15 0
echo "generators: ok"
