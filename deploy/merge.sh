#!/usr/bin/env bash
# Joins the shards' results into one report: LOCKSTEP_OUT/report/{index.html,results.json,junit.xml}.
# Exit 0 when every case passed (or failed as the baseline expects), 1 when any failed.
set -uo pipefail
bin=${LOCKSTEP_BIN:-build/app/lockstep}
out=${LOCKSTEP_OUT:-out/conform}
shopt -s nullglob
files=("$out"/shard-*/results.json)
[ ${#files[@]} -gt 0 ] || { echo "merge: no $out/shard-*/results.json" >&2; exit 2; }
exec "$bin" report --merge "${files[@]}" --out "$out/report"
