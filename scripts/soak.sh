#!/usr/bin/env bash
# scripts/soak.sh [BUILD_DIR] — the long soak (`make soak`; docs/robustness.md, "Soak"; ctest `soak`
# runs a short version): each part is one process whose resident memory must stay flat.
#   1. `lockstep soak`: 6000 frames of the desk fan (blades, oscillating head) at 256x256 on GL and
#      Vulkan in one process, compared exactly, RSS sampled every 25 frames;
#   2. the same on the animated glTF sample models of the shared test data when present
#      (3000 frames each);
#   3. the viewer's loop: `lockstep view desk-fan --backend split --frames 3000` under a private Xvfb
#      (GL and Vulkan offscreen, composited and presented), RSS sampled every 0.1 s;
#   4. one conform worker rendering all the cases of tests/cases 20 times over.
# Criteria and the numbers of the last run: docs/robustness.md. Exit 1 when any part grows or fails.
set -uo pipefail
cd "$(dirname "$0")/.."
b=${1:-build}
bin=$b/app/lockstep
testdata=${LOCKSTEP_TESTDATA:-$(pwd)/../shared/testdata}
status=0
run() { echo "== $*"; "$@" || status=1; }
run "$bin" soak desk-fan --frames 6000 --size 256x256 --backend both --sample 25
for m in BoxAnimated/BoxAnimated.gltf AnimatedTriangle/AnimatedTriangle.gltf; do
  [ -f "$testdata/gltf/$m" ] && run "$bin" soak "$testdata/gltf/$m" --frames 3000 --size 256x256 --backend both --sample 25
done
run bash tests/test_viewer_xvfb.sh python3 scripts/soak.py viewer "$bin" --model desk-fan --backend split --frames 3000
run python3 scripts/soak.py conform "$bin" --cases tests/cases --expectations tests/cases/expectations.json --rounds 20
echo "soak: $([ $status = 0 ] && echo flat || echo FAILED)"
exit $status
