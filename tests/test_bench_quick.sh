#!/usr/bin/env bash
# `lockstep bench --quick`: every configuration must produce numbers for every quick workload.
# Usage: test_bench_quick.sh LOCKSTEP OUTDIR
set -euo pipefail
bin=$1 out=$2
rm -rf "$out"; mkdir -p "$out"
# Two process rounds, so that the models' repetitions are shared out between fresh children.
"$bin" bench --quick --processes 2 --model-reps 4 --out "$out" >"$out/stdout.txt" 2>"$out/stderr.txt" || {
  echo "lockstep bench --quick failed (exit $?):"; cat "$out/stderr.txt"; exit 1; }
python3 "$(dirname "$0")/test_bench_check.py" "$out/results.json"
test -s "$out/results.md" || { echo "no results.md"; exit 1; }
ls "$out"/perf-*.png >/dev/null || { echo "no plots"; exit 1; }
# Bad input: exit 2 with a message naming the option.
set +e
"$bin" bench --quick --configs nope --out "$out/bad" 2>"$out/bad.txt"; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "configuration 'nope'" "$out/bad.txt" || { echo "bad --configs: exit $rc"; cat "$out/bad.txt"; exit 1; }
echo "bench.quick ok"
