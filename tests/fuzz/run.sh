#!/usr/bin/env bash
# tests/fuzz/run.sh [SECONDS] — builds the libFuzzer harnesses (clang-14, ASan + UBSan) in
# build-fuzz/ and runs each reader's for SECONDS (default 60), seeded from the shared test data
# (LOCKSTEP_TESTDATA, default ../shared/testdata), the malformed corpus (tests/malformed) and the
# built-in models exported as glTF/GLB. New inputs go to build-fuzz/corpus/NAME; a crash, leak or
# timeout is saved as tests/fuzz/crashes/NAME-crash-... (replay it: build-fuzz/tests/fuzz/fuzz_NAME FILE).
# Prints each fuzzer's last status line (execs, coverage) to build-fuzz/fuzz-NAME.log.
set -euo pipefail
cd "$(dirname "$0")/../.."
secs=${1:-60}
b=build-fuzz
testdata=${LOCKSTEP_TESTDATA:-$(pwd)/../shared/testdata}
command -v clang++-14 >/dev/null || { echo "fuzz: clang++-14 missing (scripts/install-deps.sh --fuzz installs it)" >&2; exit 2; }
[ -f $b/CMakeCache.txt ] || cmake -S . -B $b -DLOCKSTEP_FUZZ=ON -DLOCKSTEP_TESTS=OFF -DLOCKSTEP_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 >/dev/null
cmake --build $b -j"${JOBS:-2}" --target fuzz_gltf fuzz_3ds fuzz_case
# Seeds: test data, the malformed corpus, the built-in models exported (when a lockstep build exists).
rm -rf $b/seeds; mkdir -p $b/seeds/gltf $b/seeds/3ds $b/seeds/case tests/fuzz/crashes
if [ -d "$testdata" ]; then
  find "$testdata/gltf" -name '*.gltf' -exec cp {} $b/seeds/gltf/ \; 2>/dev/null || true
  find "$testdata/3ds" -iname '*.3ds' -exec cp {} $b/seeds/3ds/ \; 2>/dev/null || true
fi
python3 tests/malformed/generate.py $b/seeds/malformed >/dev/null
find $b/seeds/malformed -maxdepth 1 -type f \( -name '*.gltf' -o -name '*.glb' \) -size -2M -exec cp {} $b/seeds/gltf/ \;
find $b/seeds/malformed -maxdepth 1 -type f -name '*.3ds' -exec cp {} $b/seeds/3ds/ \;
find $b/seeds/malformed -maxdepth 1 -type f -name '*.json' -size -1M -exec cp {} $b/seeds/case/ \;
cp tests/cases/*/*.json tests/cases/expectations.json $b/seeds/case/ 2>/dev/null || true
if [ -x build/app/lockstep ]; then
  for m in desk-fan $(build/app/lockstep list | awk 'NR % 5 == 0 {print $2}'); do
    build/app/lockstep export "$m" $b/seeds/gltf/"$m".glb >/dev/null 2>&1 || true
    build/app/lockstep export "$m" $b/seeds/gltf/"$m".gltf >/dev/null 2>&1 || true
  done
fi
# LeakSanitizer stays on for Lockstep's code; tests/fuzz/lsan.supp names the library leaks it ignores.
export LSAN_OPTIONS="suppressions=$(pwd)/tests/fuzz/lsan.supp:print_suppressions=0"
status=0
for name in gltf 3ds case; do
  mkdir -p $b/corpus/$name
  echo "fuzz_$name: ${secs}s, seeds $(ls $b/seeds/$name | wc -l)"
  # -rss_limit_mb: the harness's limits keep a legal file far below it; -timeout: a hang is a bug.
  # -report_slow_units=20: on 2 shared cores a unit can take 15 s of wall time and 1 s of CPU;
  # only the timeout's 20 s is saved (as NAME-timeout-...), not "slow units" that replay fast.
  $b/tests/fuzz/fuzz_$name $b/corpus/$name $b/seeds/$name -max_total_time="$secs" -timeout=20 -report_slow_units=20 -rss_limit_mb=2048 \
    -max_len=1048576 -print_final_stats=1 -artifact_prefix=tests/fuzz/crashes/$name- >$b/fuzz-$name.log 2>&1 || status=1
  grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|cov:" $b/fuzz-$name.log | tail -2
done
ls tests/fuzz/crashes | grep -v README || true
exit $status
