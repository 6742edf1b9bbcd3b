#!/usr/bin/env bash
# `make bench`: profiles one heavy model with perf (when perf is installed; scripts/perf-profile.sh),
# then runs the full `lockstep bench` (every configuration, model and sweep; LP_NUM_THREADS 2, 1, 0)
# and regenerates docs/performance.md and docs/images/perf-*.png from that one run.
# Usage: scripts/bench.sh [BUILD_DIR] [DOC.md]   (extra options for lockstep bench: BENCH_ARGS)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
doc=${2:-docs/performance.md}
bin=$build/app/lockstep
[ -x "$bin" ] || { echo "bench.sh: $bin not found: run 'make build' first" >&2; exit 2; }
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$PWD/$build/xdg-runtime}; mkdir -p "$XDG_RUNTIME_DIR"; chmod 700 "$XDG_RUNTIME_DIR"
if command -v perf >/dev/null; then
  ./scripts/perf-profile.sh "$build" bench/perf-profile.md
else
  echo "bench.sh: perf not installed (scripts/install-deps.sh --perf): keeping bench/perf-profile.md as it is" >&2
fi
# shellcheck disable=SC2086
"$bin" bench --threads 2,1,0 --out out/bench --doc "$doc" --profile bench/perf-profile.md ${BENCH_ARGS:-}
