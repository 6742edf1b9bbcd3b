#!/usr/bin/env bash
# Profiles one heavy model with `perf` (Debian linux-perf) on llvmpipe GL and on Lockstep's Vulkan
# backend, and writes the top costs per backend as Markdown (included by
# `lockstep bench --doc` as the "Profile" section of docs/performance.md).
# Usage: scripts/perf-profile.sh [BUILD_DIR] [OUT.md] [MODEL] [REPS]
# With MESA_SYMBOLS=PREFIX (Mesa 22.3.6 with symbols, built by scripts/build-mesa-symbols.sh) the
# configurations run on that Mesa instead of Debian's stripped one, Mesa's functions are named, and
# a second section compares llvmpipe GL and Lockstep-VK function group by function group
# (scripts/perf-compare.py) on MODEL and on the models in COMPARE_MODELS (space-separated).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}; out=${2:-bench/perf-profile.md}; model=${3:-dump-truck}; reps=${4:-1000}
bin=$build/app/lockstep
[ -x "$bin" ] || { echo "perf-profile.sh: $bin not found: run 'make build' first" >&2; exit 2; }
command -v perf >/dev/null || { echo "perf-profile.sh: perf not found: scripts/install-deps.sh --perf" >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$tmp/xdg}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
threads=${LP_NUM_THREADS:-2}
mesa_note="Debian's Mesa has no symbols: its code shows above only as a shared object; JIT code has none"
if [ -n "${MESA_SYMBOLS:-}" ]; then
  lib=$MESA_SYMBOLS/lib/x86_64-linux-gnu icd=$MESA_SYMBOLS/share/vulkan/icd.d/lvp_icd.x86_64.json
  [ -f "$lib/libOSMesa.so.8" ] && [ -f "$icd" ] || { echo "perf-profile.sh: no Mesa in $MESA_SYMBOLS: scripts/build-mesa-symbols.sh $MESA_SYMBOLS" >&2; exit 2; }
  export LD_LIBRARY_PATH=$lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} VK_ICD_FILENAMES=$icd
  mesa_note="Mesa 22.3.6 built with symbols by scripts/build-mesa-symbols.sh; JIT code has none"
fi
{
  echo "Produced by \`scripts/perf-profile.sh $build $out $model $reps\` on $(date -u '+%Y-%m-%d %H:%M UTC'): \`perf record -F 999\`"
  echo "(all threads of the child process: the backend, the driver and its raster threads) while \`lockstep bench\` renders"
  echo "model/$model $reps times per configuration (draw + readback each), LP_NUM_THREADS=$threads; \`perf report --no-children\`,"
  echo "self time, by shared object and by named symbol (top 15, ≥ 0.3 %). \`[JIT] tid N\` is llvmpipe/lavapipe's LLVM-generated vertex, setup and fragment code."
  echo "The samples include the child's start-up (dynamic linking, LLVM compiling the shaders): the run is long so that they weigh little."
  [ -n "${MESA_SYMBOLS:-}" ] && echo "Mesa: 22.3.6 from Debian's source, built with symbols by \`scripts/build-mesa-symbols.sh\` (MESA_SYMBOLS=$MESA_SYMBOLS); it renders the same bits as Debian's build."
  echo
} >"$tmp/out.md"
for cfg in osmesa-model vk zink-model; do
  perf record -q -F 999 -o "$tmp/$cfg.data" -- "$bin" bench --threads "$threads" --configs "$cfg" --workloads "model/$model" \
    --reps "$reps" --warmup 3 --no-plots --out "$tmp/$cfg" >"$tmp/$cfg.log" 2>&1 || { echo "perf-profile.sh: $cfg failed:" >&2; cat "$tmp/$cfg.log" >&2; exit 1; }
  med=$(python3 -c "import json,sys; r=json.load(open('$tmp/$cfg/results.json')); x=r['results'][0]; print('%.2f ms draw, %.2f ms readback (medians, under perf)'%(x['draw']['median'],x['read']['median']))")
  {
    echo "### \`$cfg\`: $med"
    echo
    echo "By shared object:"
    echo
    echo '```'
    perf report -i "$tmp/$cfg.data" --no-children --sort dso --stdio --percent-limit 1 2>/dev/null | grep -v '^#' | grep -v '^$' | head -12
    echo '```'
    echo
    echo "By symbol, the named ones ($mesa_note):"
    echo
    echo '```'
    perf report -i "$tmp/$cfg.data" --no-children --sort dso,sym --stdio --percent-limit 0.3 2>/dev/null | grep -v '^#' | grep -v '^$' \
      | grep -v '\[\.\] 0x0000' | head -15 | cut -c1-150
    echo '```'
    echo
  } >>"$tmp/out.md"
done
if [ -n "${MESA_SYMBOLS:-}" ]; then
  {
    echo "### llvmpipe GL and Lockstep-VK, function group by function group"
    echo
    echo "The same \`lockstep bench\` children under \`perf record -g -F 999\`, $reps repetitions of each model (draw + readback), LP_NUM_THREADS=$threads;"
    echo "\`scripts/perf-compare.py\` files each sample by the function it was taken in, and a sample in LLVM-generated code by the"
    echo "function that called it (lp_rast_shade_* calls the fragment shader with its depth test and colour write; the draw module calls"
    echo "the vertex shader). Same repetitions at the same rate, so samples compare like time."
    echo
  } >>"$tmp/out.md"
  for m in $model ${COMPARE_MODELS:-}; do
    for cfg in osmesa-model vk; do
      perf record -q -g -F 999 -o "$tmp/cmp-$cfg.data" -- "$bin" bench --threads "$threads" --configs "$cfg" --workloads "model/$m" \
        --reps "$reps" --warmup 3 --no-plots --out "$tmp/cmp-$cfg" >"$tmp/cmp-$cfg.log" 2>&1 || { echo "perf-profile.sh: $cfg on $m failed:" >&2; cat "$tmp/cmp-$cfg.log" >&2; exit 1; }
    done
    {
      echo "#### model/$m"
      echo
      python3 scripts/perf-compare.py osmesa-model="$tmp/cmp-osmesa-model.data" vk="$tmp/cmp-vk.data"
      echo
    } >>"$tmp/out.md"
  done
fi
mkdir -p "$(dirname "$out")"
cp "$tmp/out.md" "$out.tmp" && mv "$out.tmp" "$out"
echo "wrote $out"
