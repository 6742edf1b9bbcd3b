#!/usr/bin/env bash
# ctest `soak`: the short version of scripts/soak.sh (docs/robustness.md, "Soak"): each part is one
# process whose resident memory must stay flat after warm-up.
#   - `lockstep soak`: 600 frames of the desk fan on GL and Vulkan, compared exactly, RSS flat;
#     and the same with the test hook keeping 32 KiB per frame: the run must fail (exit 3, GROWS),
#     so the criterion is shown to catch a real growth;
#   - the viewer's loop (split: both backends, composited, presented) for 1000 frames at 128x128 under Xvfb;
#   - one conform worker rendering every 4th case of tests/cases 4 times over.
# Usage: test_soak.sh LOCKSTEP SOURCE_DIR OUT_DIR
set -u
bin=$1; src=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
fails=0
check() {  # check NAME EXPECTED_EXIT PATTERN COMMAND...
  local name=$1 want=$2 pat=$3; shift 3
  "$@" >"$out/$name.log" 2>&1; local rc=$?
  if [ $rc -ne "$want" ] || ! grep -qE -e "$pat" "$out/$name.log"; then
    echo "FAIL $name: exit $rc (want $want), output must match /$pat/:"; sed 's/^/  | /' "$out/$name.log"; fails=$((fails + 1))
  else
    echo "ok   $name: $(grep -E 'flat |GROWS|peak' "$out/$name.log" | tr '\n' ' ')"
  fi
}
check render 0 "^flat +RSS growth" "$bin" soak desk-fan --frames 600 --size 64x64 --backend both --sample 10 --max-growth 4
check render-hook 3 "^GROWS +RSS growth" env LOCKSTEP_SOAK_TEST_LEAK=32 "$bin" soak desk-fan --frames 600 --size 64x64 --backend both --sample 10 --max-growth 4
check bad-frames 2 "--frames 3: expected 8..1000000" "$bin" soak desk-fan --frames 3
if command -v Xvfb >/dev/null; then
  check viewer 0 "^flat +first vs last quarter" bash "$src/tests/test_viewer_xvfb.sh" python3 "$src/scripts/soak.py" viewer "$bin" --backend split --frames 1000 --size 128x128 --max-growth 4
else
  echo "skip viewer: Xvfb is not installed"
fi
check conform 0 "^flat +round 2 vs round 4" python3 "$src/scripts/soak.py" conform "$bin" --cases "$src/tests/cases" \
  --expectations "$src/tests/cases/expectations.json" --rounds 4 --every 4 --max-growth 4
[ $fails -eq 0 ] || { echo "$fails soak check(s) failed"; exit 1; }
echo "all soak checks passed"
