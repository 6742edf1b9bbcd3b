#!/usr/bin/env bash
# Golden traces: `lockstep trace CASE --api gl --format text` for two small cases on the GL backend
# (OSMesa, llvmpipe), compared exactly with tests/golden/*.txt; any difference fails and is shown.
# Every GL call is in them (context creation, entry-point lookups, glGetString results, the FBO,
# texture uploads in the set-up; the frame by node; GLU calls with what GL received).
# They depend on the GL implementation (Mesa 22.3.6 on Debian 12 here: glGetString's strings).
# Regenerate after an intended change, then read the diff before committing:
#   bash tests/test_trace_golden.sh build/app/lockstep build/test-output/trace-golden . --regenerate
set -u
bin=$1; out=$2; src=$3; mode=${4:-}
cases="camera/lookat_manual textures/replace"
rm -rf "$out"; mkdir -p "$out"
cd "$src" || exit 2
fails=0
for c in $cases; do
  name=${c//\//_}
  if ! "$bin" trace "tests/cases/$c.json" --api gl --gl-driver osmesa --format text --out "$out/$name.txt" 2>"$out/$name.log"; then
    echo "FAIL $c: lockstep trace failed"; sed 's/^/  | /' "$out/$name.log"; fails=$((fails+1)); continue
  fi
  if [ "$mode" = "--regenerate" ]; then
    cp "$out/$name.txt" "tests/golden/trace_$name.txt"; echo "wrote tests/golden/trace_$name.txt"; continue
  fi
  if diff -u "tests/golden/trace_$name.txt" "$out/$name.txt" >"$out/$name.diff"; then
    echo "ok   $c ($(wc -l <"$out/$name.txt") lines)"
  else
    echo "FAIL $c: the trace differs from tests/golden/trace_$name.txt:"; head -80 "$out/$name.diff"; fails=$((fails+1))
  fi
done
[ "$fails" -eq 0 ] || { echo "$fails golden trace(s) differ; if the change is intended, regenerate (see the top of $0)"; exit 1; }
