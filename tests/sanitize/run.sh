#!/usr/bin/env bash
# tests/sanitize/run.sh [BUILD_DIR] — the whole ctest suite built with -fsanitize=address,undefined
# (`make test-sanitize`, run by .ci/run after `make test`; docs/robustness.md, "Sanitizers").
#
# Builds BUILD_DIR (default build-asan) with LOCKSTEP_SANITIZE=ON (-O0 -g1 -DNDEBUG: line tables for
# the reports' stacks, asserts as in the normal build; -O0 compiles in a third of -O2's time and the
# tests' time is the drivers', which are not instrumented), -fno-omit-frame-pointer, LOCKSTEP_BENCH=OFF,
# and runs every ctest entry but the few listed in
# tests/sanitize/excluded.txt (each with its reason). Zero sanitizer reports are required, by two
# independent means:
#   - every report makes the reporting process exit 86 at once (ASan, UBSan: halt_on_error; LSan at
#     exit), which no test expects, so the test fails;
#   - every report is also written to BUILD_DIR/sanitizer-reports/NAME.PID (log_path), and the run
#     fails if that folder is not empty at the end — also for a process whose exit code a test ignores.
# LeakSanitizer is on; tests/sanitize/lsan.supp suppresses the drivers' leaks only (by library or
# driver function, never by a Lockstep frame), each line explained.
set -euo pipefail
cd "$(dirname "$0")/../.."
b=${1:-build-asan}
jobs=${JOBS:-2}
here=$(pwd)/tests/sanitize
reports=$(pwd)/$b/sanitizer-reports
start=$(date +%s)

# Discovery (gtest_discover_tests runs the test binaries while building) is sanitized too.
common="halt_on_error=1:exitcode=86:log_path=$reports/report:print_suppressions=0"
export ASAN_OPTIONS="$common:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="$common:print_stacktrace=1"
mkdir -p "$reports"
rm -f "$reports"/report.*
rm -rf "$reports/tool-crashes"

[ -f "$b/CMakeCache.txt" ] || cmake -S . -B "$b" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O0 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O0 -g1 -DNDEBUG" -DLOCKSTEP_SANITIZE=ON -DLOCKSTEP_BENCH=OFF >/dev/null
cmake --build "$b" -j"$jobs"
built=$(date +%s)

# One regular expression of the excluded tests' names (tests/sanitize/excluded.txt: NAME  # reason).
exclude=$(sed -e 's/#.*//' -e 's/[[:space:]]//g' "$here/excluded.txt" | grep -v '^$' | sed 's/.*/^&$/' | paste -sd'|' || true)
echo "sanitize: excluded (tests/sanitize/excluded.txt): ${exclude:-none}"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(pwd)/$b/xdg-runtime}
mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
status=0
# SANITIZE_TESTS: a ctest -R regular expression, to run only some entries (by hand; CI runs all).
(cd "$b" && ctest --output-on-failure -j"$jobs" --timeout 600 ${exclude:+-E "$exclude"} ${SANITIZE_TESTS:+-R "$SANITIZE_TESTS"}) || status=1
# LeakSanitizer's own crash at exit ("Tracer caught signal 11": its stop-the-world tracer fails to
# read a stopped thread, in some processes that leave llvmpipe's threads behind; not a finding, and
# the same process crashes it every time) writes a report with no ERROR line and fails the test.
# Those tests run again with leak detection off, so ASan and UBSan still judge them; they are named,
# and their reports kept aside in tool-crashes/. Any other report, or a failure of the rerun, fails.
crashes=()
for f in "$reports"/report.*; do
  [ -e "$f" ] || continue
  if grep -q "LeakSanitizer has encountered a fatal error" "$f" && ! grep -qE "ERROR: |runtime error" "$f"; then crashes+=("$f"); fi
done
if [ "$status" -ne 0 ] && [ "${#crashes[@]}" -gt 0 ] && [ "${#crashes[@]}" -eq "$(find "$reports" -maxdepth 1 -name 'report.*' | wc -l)" ]; then
  mkdir -p "$reports/tool-crashes" && mv "${crashes[@]}" "$reports/tool-crashes/"
  echo "sanitize: LeakSanitizer crashed (its tracer, signal 11) in ${#crashes[@]} process(es); the failed tests again without leak detection:"
  status=0
  (cd "$b" && ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" ctest --output-on-failure --rerun-failed --timeout 600) || status=1
fi
done=$(date +%s)

n=$(find "$reports" -maxdepth 1 -name 'report.*' | wc -l)
if [ "$n" -gt 0 ]; then
  echo "sanitize: $n sanitizer report(s) in $reports:"
  for f in "$reports"/report.*; do [ -f "$f" ] && { echo "== $f"; head -60 "$f"; }; done
  status=1
fi
echo "sanitize: build $((built - start)) s, tests $((done - built)) s, $n sanitizer reports"
exit $status
