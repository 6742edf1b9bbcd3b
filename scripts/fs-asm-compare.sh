#!/usr/bin/env bash
# Is the fragment work the same on both backends? For one model frame, through OSMesa (backend_gl)
# and through lavapipe (backend_vk):
#   1. the machine code of every fragment-shader variant llvmpipe compiles (GALLIVM_DEBUG=asm), with
#      the absolute addresses of constants masked, one copy of each distinct variant, diffed;
#   2. llvmpipe's rasteriser counters for the frame (LP_DEBUG=counters: triangles, 64x64 / 16x16 /
#      4x4 blocks fully and partly covered, i.e. how often the fragment code runs), diffed. They are
#      read with LP_NUM_THREADS=0: the counters are plain integers that the raster threads update
#      without atomics, so with threads they drift from run to run.
# Needs a Mesa that reads GALLIVM_DEBUG and LP_DEBUG, i.e. one built with DEBUG defined:
# MESA_DEFINE_DEBUG=1 scripts/build-mesa-symbols.sh PREFIX (as scripts/fs-variant-keys.sh).
# Usage: scripts/fs-asm-compare.sh PREFIX [MODEL] [BUILD]   (default dump-truck, build)
# Exit status: 0 when both are the same, 1 when either differs, 2 on a usage or set-up error.
# FS_ASM_TMP=DIR keeps the dumps and the split variants there instead of a temporary folder.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(realpath "${1:?usage: scripts/fs-asm-compare.sh MESA_PREFIX [MODEL] [BUILD]}")
model=${2:-dump-truck} build=${3:-build}
lib=$prefix/lib/x86_64-linux-gnu icd=$prefix/share/vulkan/icd.d/lvp_icd.x86_64.json
[ -f "$lib/libOSMesa.so.8" ] && [ -f "$icd" ] || { echo "fs-asm-compare.sh: no Mesa in $prefix" >&2; exit 2; }
[ -x "$build/app/lockstep" ] || { echo "fs-asm-compare.sh: $build/app/lockstep not found: run 'make build' first" >&2; exit 2; }
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$PWD/$build/xdg-runtime}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
tmp=${FS_ASM_TMP:-$(mktemp -d)}; [ -n "${FS_ASM_TMP:-}" ] || trap 'rm -rf "$tmp"' EXIT; mkdir -p "$tmp"
run() {  # run BACKEND LOG ENV...: one render of the model on that backend under the debug Mesa
  local backend=$1 log=$2; shift 2
  env LD_LIBRARY_PATH="$lib" VK_ICD_FILENAMES="$icd" MESA_SHADER_CACHE_DISABLE=true "$@" \
    "$build/app/lockstep" render "$model" --backend "$backend" --out "$tmp/out-$backend" >"$log" 2>&1 \
    || { echo "fs-asm-compare.sh: rendering $model on $backend failed:" >&2; cat "$log" >&2; exit 2; }
}
status=0
for b in gl vk; do run $b "$tmp/$b.asm" GALLIVM_DEBUG=asm; done
grep -q '^fs_variant' "$tmp/gl.asm" || { echo "fs-asm-compare.sh: no machine code printed: is $prefix built with DEBUG defined?" >&2; exit 2; }
# One file per fragment variant: from its "fs_variant_...:" label to the next label, the offset
# column dropped and 64-bit immediates (addresses of the variant's constants) masked.
split_fs() {
  awk -v dir="$tmp/$1" 'BEGIN { system("mkdir -p " dir) }
    /^[A-Za-z_][A-Za-z_0-9]*:$/ { f = ($0 ~ /^fs_variant/) ? sprintf("%s/%03d.s", dir, ++n) : ""; next }
    /^[^ ]/ { f = "" }
    f != "" { sub(/^ *[0-9]+:[ \t]*/, ""); print > f }' "$tmp/$1.asm"
  sed -E -i 's/\$-?[0-9]{9,}/$ADDR/g; s/0x[0-9a-f]{9,}/ADDR/g' "$tmp/$1"/*.s
  for f in "$tmp/$1"/*.s; do echo "$(md5sum <"$f" | cut -c1-12) $(wc -l <"$f") instructions"; done | sort -u
}
split_fs gl >"$tmp/gl.variants"; split_fs vk >"$tmp/vk.variants"
echo "== fragment-shader variants of $model: distinct machine code (hash, length) after masking addresses"
echo "-- backend_gl (OSMesa, llvmpipe): $(ls "$tmp/gl" | wc -l) compiled"; cat "$tmp/gl.variants"
echo "-- backend_vk (lavapipe): $(ls "$tmp/vk" | wc -l) compiled"; cat "$tmp/vk.variants"
if diff -q "$tmp/gl.variants" "$tmp/vk.variants" >/dev/null; then echo "(the same machine code on both)"
else echo "(they differ)"; status=1; fi
for b in gl vk; do run $b "$tmp/$b.counters" LP_DEBUG=counters LP_NUM_THREADS=0; grep '^llvmpipe: ' "$tmp/$b.counters" | grep -v 'compile' >"$tmp/$b.c"; done
echo "== llvmpipe's rasteriser counters for the frame (LP_NUM_THREADS=0), GL vs VK"
cat "$tmp/gl.c"
if diff "$tmp/gl.c" "$tmp/vk.c"; then echo "(the same on both)"; else status=1; fi
exit $status
