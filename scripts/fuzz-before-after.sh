#!/usr/bin/env bash
# The fuzzer on the code before and after the agreement fixes, with the same seed and budget:
# builds e1fc85e (the last tree before core/ff and the backend_vk re-cut) with backend_vk/, shaders/
# and core/ff_lighting.* as of 563d358 (the commit before the fixes; 5cd2db3 is the first commit
# with the fuzzer and none of the fixes), runs `lockstep fuzz` on it and on this tree's own build, and sorts both runs' findings into classes
# (scripts/fuzz-classes.py). Usage: scripts/fuzz-before-after.sh [SECONDS] [SEED]   (from the checkout)
set -euo pipefail
seconds=${1:-300}
seed=${2:-1}
top=$(git rev-parse --show-toplevel)
work=$(mktemp -d)
trap 'git -C "$top" worktree remove --force "$work/prefix" >/dev/null 2>&1 || true' EXIT
git -C "$top" worktree add --detach "$work/prefix" e1fc85e >/dev/null
git -C "$work/prefix" checkout 563d358 -- backend_vk shaders core/ff_lighting.h core/ff_lighting.cpp
cmake -S "$work/prefix" -B "$work/prefix/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOCKSTEP_TESTS=OFF -DLOCKSTEP_BENCH=OFF >/dev/null
cmake --build "$work/prefix/build" --target lockstep -j2 >/dev/null
cmake --build "$top/build" --target lockstep -j2 >/dev/null
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$work/xdg}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
for side in before after; do
  bin="$top/build/app/lockstep"; [ "$side" = before ] && bin="$work/prefix/build/app/lockstep"
  "$bin" fuzz --seconds "$seconds" --seed "$seed" --jobs 2 --out "$top/out/fuzz-$side" --shrink-seconds 8 --max-findings 100 --quiet >/dev/null || true
  echo "## $side the fixes"
  python3 "$top/scripts/fuzz-classes.py" "$top/out/fuzz-$side"
done
