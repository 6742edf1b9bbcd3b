#!/usr/bin/env bash
# How often llvmpipe stores its fragment state into the scene while one model frame is drawn,
# through OSMesa (backend_gl) and through lavapipe (backend_vk), against the number of draws it
# was given. Each store is 33 KB compared and 33 KB copied (struct lp_rast_state, Mesa 22.3's
# try_update_scene_state in lp_setup.c); llvmpipe makes one whenever fragment state was set,
# even to the same values (docs/design-notes.md, "The fragment stage's constants in a set of their own").
# Counted with gdb breakpoints on a Mesa with symbols (scripts/build-mesa-symbols.sh PREFIX):
# lp_scene_add_frag_shader_reference runs once per store, llvmpipe_draw_vbo once per draw.
# LP_NUM_THREADS=0 keeps the run in as few threads as each driver allows.
# Usage: scripts/lp-state-stores.sh PREFIX [MODEL ...]   (default: dump-truck; BUILD=build)
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(realpath "${1:?usage: scripts/lp-state-stores.sh MESA_PREFIX [MODEL ...]}"); shift
[ $# -gt 0 ] || set -- dump-truck
build=${BUILD:-build}
lib=$prefix/lib/x86_64-linux-gnu icd=$prefix/share/vulkan/icd.d/lvp_icd.x86_64.json
[ -f "$lib/libOSMesa.so.8" ] && [ -f "$icd" ] || { echo "lp-state-stores.sh: no Mesa in $prefix" >&2; exit 2; }
[ -x "$build/app/lockstep" ] || { echo "lp-state-stores.sh: $build/app/lockstep not found: run 'make build' first" >&2; exit 2; }
command -v gdb >/dev/null || { echo "lp-state-stores.sh: gdb not found (apt-get install gdb)" >&2; exit 2; }
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$PWD/$build/xdg-runtime}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# hits BACKEND MODEL: "stores draws" for one render of the model.
hits() {
  env LD_LIBRARY_PATH="$lib" VK_ICD_FILENAMES="$icd" LP_NUM_THREADS=0 MESA_SHADER_CACHE_DISABLE=true \
    gdb -batch -nx -ex 'set breakpoint pending on' -ex 'set pagination off' \
      -ex 'break lp_scene_add_frag_shader_reference' -ex 'break llvmpipe_draw_vbo' \
      -ex 'ignore 1 100000000' -ex 'ignore 2 100000000' -ex run -ex 'info breakpoints' \
      --args "$build/app/lockstep" render "$2" --backend "$1" --out "$tmp/out" >"$tmp/gdb.log" 2>&1 || true
  local s d
  # `info breakpoints`: "N breakpoint keep y ADDR in FUNCTION at FILE:LINE", then "breakpoint already hit K times".
  s=$(awk '$1 == "1" && $2 == "breakpoint" {f=1; next} $1 ~ /^[0-9]+$/ {f=0} f && /already hit/ {print $4; exit}' "$tmp/gdb.log")
  d=$(awk '$1 == "2" && $2 == "breakpoint" {f=1; next} $1 ~ /^[0-9]+$/ {f=0} f && /already hit/ {print $4; exit}' "$tmp/gdb.log")
  [ -n "$s" ] && [ -n "$d" ] || { echo "lp-state-stores.sh: no breakpoint counts for $2 on $1 (is $prefix built with symbols?):" >&2; tail -20 "$tmp/gdb.log" >&2; exit 2; }
  echo "$s $d"
}
echo "| model | backend_gl: fragment-state stores / draws | backend_vk: fragment-state stores / draws |"
echo "| --- | ---: | ---: |"
for m in "$@"; do
  read -r gs gd < <(hits gl "$m"); read -r vs vd < <(hits vk "$m")
  echo "| $m | $gs / $gd | $vs / $vd |"
done
