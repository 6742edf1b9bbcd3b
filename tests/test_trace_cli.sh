#!/usr/bin/env bash
# `lockstep trace` as a user meets it: the three formats on both backends, --out written whole,
# and bad input (exit 2 with a message naming what is wrong).
set -u
bin=$1; out=$2; src=$3
rm -rf "$out"; mkdir -p "$out"
fails=0; passes=0
ok() { echo "ok   $1"; passes=$((passes+1)); }
bad() { echo "FAIL $1"; [ -n "${2:-}" ] && sed 's/^/  | /' "$2" | head -20; fails=$((fails+1)); }
check() {  # check NAME EXPECTED_EXIT GREP_PATTERN -- ARGS...
  local name=$1 want=$2 pattern=$3; shift 4
  local log="$out/$name.log"
  "$bin" "$@" >"$log" 2>&1; local got=$?
  if [ "$got" -ne "$want" ]; then bad "$name: exit $got, wanted $want" "$log"; return; fi
  if [ -n "$pattern" ] && ! grep -qE -- "$pattern" "$log"; then bad "$name: output lacks /$pattern/" "$log"; return; fi
  ok "$name"
}
case=$src/tests/cases/primitives/submit_bufferObject_pyramid.json
# text: both APIs, set-up and frame, the node rows, counts
check text 0 "=== Vulkan" -- trace "$case"
for p in "=== OpenGL" "--- set-up ---" "--- frame ---" "\[node '" "glGenBuffers\(1, \{[0-9]+\}\) = [0-9]+" "calls per name" "glDrawElements"; do
  grep -qE -- "$p" "$out/text.log" && ok "text has /$p/" || bad "text lacks /$p/"
done
# json: every field of every call, both APIs
check json 0 "" -- trace "$case" --format json --out "$out/t.json"
python3 - "$out/t.json" <<'PY' && ok "json fields" || bad "json fields"
import json, sys
t = json.load(open(sys.argv[1]))
apis = {a["api"]: a for a in t["apis"]}
assert set(apis) == {"gl", "vk"}, apis.keys()
for a in apis.values():
    assert a["calls"], a["api"]
    for c in a["calls"]:
        assert set(c) >= {"text", "name", "result", "phase", "node", "depth", "redundant", "repeat"}, c
gl = apis["gl"]["calls"]
assert any(c["phase"] == "setup" for c in gl) and any(c["phase"] == "frame" for c in gl)
assert any(c["node"] >= 0 for c in gl) and apis["gl"]["nodes"]
assert any(c["name"] == "glGetError" and c["result"] == "GL_NO_ERROR" for c in gl)
assert apis["gl"]["counts"]["glDrawElements"]["total"] >= 1
PY
# a model with GLU calls: depth-1 calls beneath them, redundant state marked
check html 0 "wrote" -- trace desk-fan --size 64x64 --format html --out "$out/t.html"
if grep -q "<table" "$out/t.html" && grep -q "OpenGL" "$out/t.html" && grep -q "Vulkan" "$out/t.html" && grep -q 'class="c k' "$out/t.html" \
   && grep -q '>redundant<' "$out/t.html" && grep -q "gluPerspective" "$out/t.html" && ! grep -qiE "(src|href)=\"?(https?:|//)" "$out/t.html"; then
  ok "html: self-contained, both APIs, GLU calls with what GL received, redundant state marked"
else bad "html content"; fi
check gl_text 0 "-> glMultMatrixd" -- trace desk-fan --size 64x64 --api gl
grep -q "\[redundant\]" "$out/gl_text.log" && ok "text marks redundant state" || bad "text lacks [redundant]"
# bad input: exit 2, nothing written
check bad_model 2 "no-such-model" -- trace no-such-model --out "$out/none.txt"
check bad_format 2 "--format 'xml'" -- trace "$case" --format xml --out "$out/none.txt"
check bad_api 2 "--api 'dx12'" -- trace "$case" --api dx12 --out "$out/none.txt"
check bad_driver 2 "--gl-driver 'mesa9'" -- trace "$case" --gl-driver mesa9 --out "$out/none.txt"
check bad_size 2 "--size 'big'" -- trace desk-fan --size big --out "$out/none.txt"
printf '{"name": "x", "size": [8, 8], "nodes": [{"name": "a", "bogus": 1}]}' >"$out/broken.json"
check bad_case 2 "broken.json" -- trace "$out/broken.json" --out "$out/none.txt"
[ -e "$out/none.txt" ] && bad "a failed run left --out behind" || ok "nothing written on bad input"
check unwritable 4 "" -- trace "$case" --api gl --out "$out/no/such/dir/t.txt"
echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
