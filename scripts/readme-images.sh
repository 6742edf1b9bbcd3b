#!/usr/bin/env bash
# Regenerates the pictures in docs/images/ from the built `lockstep` (run `make build` first).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${LOCKSTEP:-build/app/lockstep}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$tmp/xdg}; mkdir -p "$XDG_RUNTIME_DIR"
"$bin" render --size 320x320 --time 2 --out "$tmp/demo" >/dev/null
cp "$tmp/demo/side-by-side.png" docs/images/demo-side-by-side.png
echo "updated docs/images/demo-side-by-side.png"
