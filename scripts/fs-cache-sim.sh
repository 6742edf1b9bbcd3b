#!/usr/bin/env bash
# Where do the fragment shader's reads come from? The bench's frames of one model under valgrind's
# cache simulation (callgrind --cache-sim=yes, with this machine's L1 caches and a core's L2 as the
# last level, from /sys), LP_NUM_THREADS=0 so that each frame's raster work runs in one thread, in
# the same order every time: the counts are the same from run to run, unlike the perf samples.
# Three configurations: osmesa-model (llvmpipe GL), vk+clear-apart (the render pass's clear
# rasterised as a scene of its own, as backend_vk did with raster threads before kFirstShare) and
# vk+clear-with-draws (the clear in the draws' scene, as backend_vk does; backend_vk::ClearScene).
# At LP_NUM_THREADS=0 backend_vk does not cut frames: both Vulkan ones are one submission. Per
# frame, for the fragment shading
# (llvmpipe's lp_rast_shade_* with the JIT code they call) and the clears (lp_rast_clear_*):
# instructions, L1 data read misses, L2 read misses and L2 write misses
# (scripts/callgrind-groups.py).
# Needs Mesa with symbols (scripts/build-mesa-symbols.sh PREFIX) so that llvmpipe's functions have
# names, and valgrind (Debian package valgrind). About a minute per configuration, two at a time.
# Usage: scripts/fs-cache-sim.sh PREFIX [MODEL] [BUILD]   (default refrigerator, build; REPS=N frames
# measured after 2 warm-up frames, default 4)
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(realpath "${1:?usage: scripts/fs-cache-sim.sh MESA_PREFIX [MODEL] [BUILD]}")
model=${2:-refrigerator} build=${3:-build} reps=${REPS:-4} warmup=2
lib=$prefix/lib/x86_64-linux-gnu icd=$prefix/share/vulkan/icd.d/lvp_icd.x86_64.json
[ -f "$lib/libOSMesa.so.8" ] && [ -f "$icd" ] || { echo "fs-cache-sim.sh: no Mesa in $prefix" >&2; exit 2; }
[ -x "$build/app/lockstep" ] || { echo "fs-cache-sim.sh: $build/app/lockstep not found: run 'make build' first" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "fs-cache-sim.sh: valgrind not found: apt-get install valgrind" >&2; exit 2; }
cache() {  # cache INDEX: SIZE,WAYS,LINE of /sys's cache INDEX of cpu0, for valgrind
  local d=/sys/devices/system/cpu/cpu0/cache/index$1 kb
  kb=$(sed 's/K$//' "$d/size")
  echo "$((kb * 1024)),$(cat "$d/ways_of_associativity"),$(cat "$d/coherency_line_size")"
}
i1=$(cache 1) d1=$(cache 0) l2=$(cache 2)
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$PWD/$build/xdg-runtime}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
run() {  # run CONFIG: the bench's frames of the model on CONFIG under callgrind
  mkdir -p "$tmp/$1"
  LD_LIBRARY_PATH=$lib VK_ICD_FILENAMES=$icd LP_NUM_THREADS=0 MESA_SHADER_CACHE_DISABLE=true \
    LOCKSTEP_BENCH_SELF=$PWD/$build/app/lockstep \
    valgrind --tool=callgrind --trace-children=yes --cache-sim=yes --I1="$i1" --D1="$d1" --LL="$l2" \
      --callgrind-out-file="$tmp/$1/callgrind.%p" \
      "$build/app/lockstep" bench --threads 0 --configs "$1" --workloads "model/$model" --model-reps "$reps" \
      --warmup "$warmup" --processes 1 --timeout 3000 --no-plots --out "$tmp/$1/bench" >"$tmp/$1.log" 2>&1 \
    || { echo "fs-cache-sim.sh: $1 failed:" >&2; grep -v '^==' "$tmp/$1.log" >&2; exit 1; }
}
configs="osmesa-model vk+clear-apart vk+clear-with-draws"
pids=()
for c in $configs; do run "$c" & pids+=($!); done
for p in "${pids[@]}"; do wait "$p" || exit 1; done
frames=$((reps + warmup))
echo "$model, $frames frames (LP_NUM_THREADS=0; L1d $d1, L2 $l2 as SIZE,WAYS,LINE), per frame:"
echo
echo "| configuration | shading: instructions | L1 read misses | L2 read misses | L2 write misses | clears: instructions | L2 read misses | L2 write misses |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for c in $configs; do
  # the child's profile: the one whose command is `bench --child CONFIG`
  f=$(grep -l -- "--child $c\$" "$tmp/$c"/callgrind.* | head -1)
  [ -n "$f" ] || { echo "fs-cache-sim.sh: no profile of the $c child" >&2; exit 1; }
  python3 scripts/callgrind-groups.py "$f" shade='^lp_rast_shade_' clear='^lp_rast_clear_' >"$tmp/$c.groups"
  awk -v c="$c" -v n="$frames" '
    NR == 1 { for (i = 2; i <= NF; i++) col[$i] = i; next }
    { for (e in col) v[$1, e] = $(col[e]) / n }
    END {
      if (!(("shade", "DLmr") in v)) { print "fs-cache-sim.sh: the profile has no cache events" > "/dev/stderr"; exit 1 }
      printf "| `%s` | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f |\n", c, v["shade","Ir"], v["shade","D1mr"], v["shade","DLmr"],
        v["shade","DLmw"], v["clear","Ir"], v["clear","DLmr"], v["clear","DLmw"] }' "$tmp/$c.groups"
done
