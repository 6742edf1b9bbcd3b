#!/usr/bin/env bash
# Runs one shard of the conformance suite; every engine (docker, Kubernetes, GitHub Actions,
# GitLab) runs exactly this. The shard comes from LOCKSTEP_SHARD (default "auto": GitLab's
# CI_NODE_INDEX/CI_NODE_TOTAL or Kubernetes' JOB_COMPLETION_INDEX with LOCKSTEP_SHARD_TOTAL), or
# an explicit I/N (a GitHub Actions matrix). Writes LOCKSTEP_OUT/shard-<index>/{results.json,index.html,junit.xml}.
# Exit 0 when the shard ran (failing cases included: `deploy/merge.sh` judges the whole run),
# 2 or 3 when it could not run (bad input, no driver).
set -uo pipefail
bin=${LOCKSTEP_BIN:-build/app/lockstep}
out=${LOCKSTEP_OUT:-out/conform}
cases=${LOCKSTEP_CASES:-tests/cases}
shard=${LOCKSTEP_SHARD:-auto}
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/xdg-lockstep}
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
if [ -n "${JOB_COMPLETION_INDEX:-}" ]; then tag=$JOB_COMPLETION_INDEX
elif [ -n "${CI_NODE_INDEX:-}" ]; then tag=$((CI_NODE_INDEX - 1))
else tag=${shard%%/*}
fi
mkdir -p "$out"
# LOCKSTEP_TIMINGS: an earlier results.json (e.g. the last merged report's); shards then take equal
# time (longest case first into the least-loaded shard). Absent on a first run: interleaved.
timings=()
if [ -n "${LOCKSTEP_TIMINGS:-}" ]; then
  if [ -f "$LOCKSTEP_TIMINGS" ]; then timings=(--shard-timings "$LOCKSTEP_TIMINGS")
  else echo "run-shard: LOCKSTEP_TIMINGS=$LOCKSTEP_TIMINGS does not exist; shards are interleaved" >&2
  fi
fi
# shellcheck disable=SC2086  # LOCKSTEP_ARGS and LOCKSTEP_CASES are word lists
"$bin" conform --shard "$shard" --jobs "${LOCKSTEP_JOBS:-2}" --retries "${LOCKSTEP_RETRIES:-1}" --quiet "${timings[@]}" \
  --report "$out/shard-$tag" ${LOCKSTEP_ARGS:-} $cases
code=$?
[ "$code" -eq 1 ] && code=0
exit "$code"
