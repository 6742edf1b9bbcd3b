#!/usr/bin/env bash
# Profiles the render (Backend::draw(): Lockstep's calls or recording, the driver, rasterisation to
# glFinish / the fence) of llvmpipe GL, Lockstep's Vulkan backend and zink with `perf` (Debian
# linux-perf), and writes what it finds as Markdown (included by `lockstep bench --doc` as the
# "Profile" section of docs/performance.md).
# Usage: scripts/perf-profile.sh [BUILD_DIR] [OUT.md] [MODEL] [REPS]
#
# How: one `perf record -g -D -1 --control fifo:...` per model around one `lockstep bench` run of
# the configurations interleaved (repetition by repetition, so the machine's drifts reach them all
# alike, --processes 1); LOCKSTEP_PERF_CONTROL makes each child enable perf's events just before
# draw() and disable them just after (app/cmd_bench.cpp), so no start-up, evaluate or readback is
# in the samples. The children name themselves after their configuration; the scripts tell the
# samples apart by process.
# Sections: the top costs per configuration on MODEL; with MESA_SYMBOLS=PREFIX (Mesa 22.3.6 with
# symbols, built by scripts/build-mesa-symbols.sh: the configurations run on it instead of Debian's
# stripped Mesa, and Mesa's functions are named) also GL and VK function group by function group
# on MODEL and the models in COMPARE_MODELS (scripts/perf-compare.py), and every model's frame split
# into the shared rasteriser work, the clears and what only each stack runs (scripts/perf-frames.py;
# ALL_MODELS=0 leaves that out; the same for the raster bounds of RASTER_MODELS).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}; out=${2:-bench/perf-profile.md}; model=${3:-dump-truck}; reps=${4:-600}
bin=$build/app/lockstep
[ -x "$bin" ] || { echo "perf-profile.sh: $bin not found: run 'make build' first" >&2; exit 2; }
command -v perf >/dev/null || { echo "perf-profile.sh: perf not found: scripts/install-deps.sh --perf" >&2; exit 2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$tmp/xdg}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
threads=${LP_NUM_THREADS:-2}
freq=999 warmup=3
configs=osmesa-model,osmesa-de,vk,zink-model
mesa_note="Debian's Mesa has no symbols: its code shows above only as a shared object; JIT code has none"
if [ -n "${MESA_SYMBOLS:-}" ]; then
  lib=$MESA_SYMBOLS/lib/x86_64-linux-gnu icd=$MESA_SYMBOLS/share/vulkan/icd.d/lvp_icd.x86_64.json
  [ -f "$lib/libOSMesa.so.8" ] && [ -f "$icd" ] || { echo "perf-profile.sh: no Mesa in $MESA_SYMBOLS: scripts/build-mesa-symbols.sh $MESA_SYMBOLS" >&2; exit 2; }
  export LD_LIBRARY_PATH=$lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH} VK_ICD_FILENAMES=$icd
  mesa_note="Mesa 22.3.6 built with symbols by scripts/build-mesa-symbols.sh; JIT code has none"
fi
mkfifo "$tmp/ctl" "$tmp/ack"

# record NAME WORKLOAD REPS: $tmp/NAME.data and $tmp/NAME/results.json, the configurations interleaved.
record() {
  LOCKSTEP_PERF_CONTROL=$tmp/ctl,$tmp/ack LP_NUM_THREADS=$threads perf record -q -g -F $freq -D -1 \
    --control "fifo:$tmp/ctl,$tmp/ack" -o "$tmp/$1.data" -- "$bin" bench --threads "$threads" --configs "$configs" \
    --workloads "$2" --model-reps "$3" --processes 1 --warmup $warmup --no-plots --out "$tmp/$1" >"$tmp/$1.log" 2>&1 \
    || { echo "perf-profile.sh: recording $2 failed:" >&2; cat "$tmp/$1.log" >&2; exit 1; }
}

record "$model" "model/$model" "$reps"
{
  echo "Produced by \`scripts/perf-profile.sh $build $out $model $reps\` on $(date -u '+%Y-%m-%d %H:%M UTC'), lockstep $(git rev-parse --short HEAD 2>/dev/null || echo '?'):"
  echo "\`perf record -g -F $freq\` around one \`lockstep bench\` run of \`$configs\` on model/$model, $reps repetitions after $warmup warm-up,"
  echo "the configurations interleaved repetition by repetition, LP_NUM_THREADS=$threads. **Render only**: each child enables perf's events"
  echo "just before \`Backend::draw()\` and disables them just after (\`LOCKSTEP_PERF_CONTROL\`), so start-up, evaluate and readback"
  echo "are not in the samples. All threads of a child count: the backend, the driver's threads (lavapipe's queue, zink's) and the"
  echo "raster threads. Self time (\`scripts/perf-compare.py --top\`): by shared object (≥ 1 %) and by named function (top 15, ≥ 0.3 %)."
  echo "\`[JIT]\` is llvmpipe/lavapipe's LLVM-generated vertex, setup and fragment code."
  [ -n "${MESA_SYMBOLS:-}" ] && echo "Mesa: 22.3.6 from Debian's source, built with symbols by \`scripts/build-mesa-symbols.sh\` (MESA_SYMBOLS=$MESA_SYMBOLS); it renders the same bits as Debian's build."
  echo
} >"$tmp/out.md"
for cfg in osmesa-model vk zink-model; do
  med=$(python3 -c "import json; r=json.load(open('$tmp/$model/results.json')); x=[x for x in r['results'] if x['config']=='$cfg'][0]; print('%.2f ms draw (median, under perf)'%x['draw']['median'])")
  {
    echo "### \`$cfg\`: $med"
    echo
    python3 scripts/perf-compare.py --top "$tmp/$model.data@$cfg"
    echo
    echo "($mesa_note.)"
    echo
  } >>"$tmp/out.md"
done
if [ -n "${MESA_SYMBOLS:-}" ]; then
  {
    echo "### llvmpipe GL and Lockstep-VK, function group by function group"
    echo
    echo "The same recordings, render only. \`scripts/perf-compare.py\` files each sample by the function it was taken in, and a sample"
    echo "in LLVM-generated code by the function that called it (lp_rast_shade_* calls the fragment shader with its depth test and"
    echo "colour write; the draw module calls the vertex shader). The configurations drew the same frames the same number of times"
    echo "at the same sampling rate, so samples compare like CPU time."
    echo
  } >>"$tmp/out.md"
  for m in $model ${COMPARE_MODELS:-}; do
    [ -f "$tmp/$m.data" ] || record "$m" "model/$m" "$reps"
    {
      echo "#### model/$m"
      echo
      python3 scripts/perf-compare.py osmesa-model="$tmp/$m.data@osmesa-model" vk="$tmp/$m.data@vk"
      echo
    } >>"$tmp/out.md"
  done
  if [ "${ALL_MODELS:-1}" != 0 ]; then
    all_reps=${ALL_REPS:-200}
    models=$("$bin" list 2>/dev/null | awk '$1 ~ /^[0-9]+$/ {print $2}')
    [ -n "$models" ] || { echo "perf-profile.sh: '$bin list' named no model" >&2; exit 1; }
    runs=()
    for m in $models; do
      record "all-$m" "model/$m" "$all_reps"
      runs+=("$m=$tmp/all-$m.data")
    done
    {
      echo "### Every model: the shared rasteriser work, the clears, and what only each stack runs"
      echo
      echo "One recording per model as above, $all_reps repetitions after $warmup warm-up, render only; \`scripts/perf-frames.py\` turns each"
      echo "configuration's samples into CPU milliseconds per frame (samples / ($freq Hz × draws), summed over all its threads) and"
      echo "sorts them into three parts: **raster**, the llvmpipe code every configuration runs on the same triangles (vertex, set-up"
      echo "and fragment JIT code, binning, rasterisation, llvmpipe's other functions); **clears**, the depth and colour clears;"
      echo "**own**, what only that stack runs (GL API / st/mesa / vbo, lavapipe's command processing, zink, Lockstep, libc, the"
      echo "kernel's wake-ups). **VK/zink at best** divides VK's raster + clears by zink's whole frame: the ratio a Vulkan program"
      echo "with no cost of its own would reach. Ratios here are of CPU time; the targets are on wall time (docs/performance.md's"
      echo "tables), where the two raster threads overlap."
      echo
      python3 scripts/perf-frames.py --draws $all_reps --freq $freq --json "$tmp/frames.json" "${runs[@]}"
      echo
    } >>"$tmp/out.md"
    [ -n "${FRAMES_JSON:-}" ] && cp "$tmp/frames.json" "$FRAMES_JSON"
    runs=()
    for m in ${RASTER_MODELS:-hut tractor dump-truck}; do
      record "raster-$m" "raster/model/$m" "$all_reps"
      runs+=("raster/$m=$tmp/raster-$m.data")
    done
    {
      echo "#### The raster bounds: one draw, lighting off, the colour from a uniform"
      echo
      echo "The same split for the raster bounds of some models (\`raster/model/NAME\`: the model's triangles in eye space, one draw,"
      echo "no lighting; the fragment shader stores one colour read from a uniform on every configuration). No per-draw state changes"
      echo "here, and the shader is as small as it gets."
      echo
      python3 scripts/perf-frames.py --draws $all_reps --freq $freq "${runs[@]}"
      echo
    } >>"$tmp/out.md"
  fi
fi
mkdir -p "$(dirname "$out")"
cp "$tmp/out.md" "$out.tmp" && mv "$out.tmp" "$out"
echo "wrote $out"
