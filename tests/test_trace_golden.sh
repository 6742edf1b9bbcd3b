#!/usr/bin/env bash
# Golden traces: `lockstep trace CASE --api gl|vk --format text` for two small cases on each backend
# (GL on OSMesa llvmpipe: trace_<case>.txt; Vulkan on lavapipe: trace_vk_<case>.txt), compared
# exactly with tests/golden/; any difference fails and is shown. Every call is in them: for GL (context creation, entry-point lookups, glGetString results, the FBO,
# texture uploads in the set-up; the frame by node; GLU calls with what GL received); for Vulkan
# the instance, device, layouts, shader modules, pipelines, buffers, images and staging uploads in
# the set-up, then the recorded frame by node, submission and readback (handles named in order).
# They depend on the GL implementation (Mesa 22.3.6 on Debian 12 here: glGetString's strings).
# ff.vert's constant 24 (FF_SPEC_FUSED_VIEWPORT) says whether the CPU has FMA, which decides how
# llvmpipe maps to the window; it is written as 24=F in both, so the goldens hold on either CPU.
# Regenerate after an intended change, then read the diff before committing:
#   bash tests/test_trace_golden.sh build/app/lockstep build/test-output/trace-golden . --regenerate
set -u
bin=$1; out=$2; src=$3; mode=${4:-}
cases="camera/lookat_manual textures/replace"
rm -rf "$out"; mkdir -p "$out"
cd "$src" || exit 2
fails=0
for api in gl vk; do
for c in $cases; do
  name=${c//\//_}; [ "$api" = vk ] && name=vk_$name
  if ! "$bin" trace "tests/cases/$c.json" --api $api --gl-driver osmesa --format text --out "$out/$name.txt" 2>"$out/$name.log"; then
    echo "FAIL $c: lockstep trace failed"; sed 's/^/  | /' "$out/$name.log"; fails=$((fails+1)); continue
  fi
  sed -i -E 's/ 24=[01]\]/ 24=F]/g' "$out/$name.txt"
  if [ "$mode" = "--regenerate" ]; then
    cp "$out/$name.txt" "tests/golden/trace_$name.txt"; echo "wrote tests/golden/trace_$name.txt"; continue
  fi
  if diff -u "tests/golden/trace_$name.txt" "$out/$name.txt" >"$out/$name.diff"; then
    echo "ok   $api $c ($(wc -l <"$out/$name.txt") lines)"
  else
    echo "FAIL $c: the trace differs from tests/golden/trace_$name.txt:"; head -80 "$out/$name.diff"; fails=$((fails+1))
  fi
done
done
[ "$fails" -eq 0 ] || { echo "$fails golden trace(s) differ; if the change is intended, regenerate (see the top of $0)"; exit 1; }
