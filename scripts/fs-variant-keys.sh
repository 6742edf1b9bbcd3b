#!/usr/bin/env bash
# The fragment-shader variants llvmpipe builds for one model frame, through OSMesa (backend_gl) and
# through lavapipe (backend_vk): LP_DEBUG=fs prints each variant's key (formats, depth, blend,
# alpha, ...) and, when it is deleted, its count of LLVM IR instructions (the shader cache is turned
# off, as a variant loaded from it is not counted). Needs a Mesa that reads LP_DEBUG, i.e. one built with
# DEBUG defined: MESA_DEFINE_DEBUG=1 scripts/build-mesa-symbols.sh PREFIX.
# Prints the keys of each backend (with the NIR and addresses left out) and a diff of the two.
# Usage: scripts/fs-variant-keys.sh PREFIX [MODEL] [BUILD]   (default hut, build)
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(realpath "${1:?usage: scripts/fs-variant-keys.sh MESA_PREFIX [MODEL] [BUILD]}")
model=${2:-hut} build=${3:-build}
lib=$prefix/lib/x86_64-linux-gnu icd=$prefix/share/vulkan/icd.d/lvp_icd.x86_64.json
[ -f "$lib/libOSMesa.so.8" ] && [ -f "$icd" ] || { echo "fs-variant-keys.sh: no Mesa in $prefix" >&2; exit 2; }
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$PWD/$build/xdg-runtime}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
LD_LIBRARY_PATH=$lib MESA_SHADER_CACHE_DISABLE=true LP_DEBUG=fs "$build/app/lockstep" render "$model" --backend gl --out "$tmp/gl" >"$tmp/gl.log" 2>&1
VK_ICD_FILENAMES=$icd MESA_SHADER_CACHE_DISABLE=true LP_DEBUG=fs "$build/app/lockstep" render "$model" --backend vk --out "$tmp/vk" >"$tmp/vk.log" 2>&1
# The key lines follow "fs variant 0x...:" up to the blank line; the count line follows it.
# At the end llvmpipe prints, per variant it deletes, "inst N": that variant's IR instruction count.
keys() { awk '/^fs variant /{k=1; print "variant:"; next} k&&/^$/{k=0; next} k{print "  " $0} /del fs/{print "  " $0}' "$1"; }
keys "$tmp/gl.log" >"$tmp/gl.keys"; keys "$tmp/vk.log" >"$tmp/vk.keys"
grep -q "^variant:" "$tmp/gl.keys" || { echo "fs-variant-keys.sh: no variant keys printed: is $prefix built with DEBUG defined?" >&2; exit 2; }
echo "== backend_gl (OSMesa, llvmpipe), $model"; cat "$tmp/gl.keys"
echo "== backend_vk (lavapipe), $model"; cat "$tmp/vk.keys"
echo "== distinct keys, GL vs VK (sorted, duplicates removed)"
diff <(grep -v "del fs" "$tmp/gl.keys" | sort -u) <(grep -v "del fs" "$tmp/vk.keys" | sort -u) && echo "(the same set of key lines)"
