#!/usr/bin/env bash
# `lockstep render --bisect`: on a frame where GL and Vulkan really disagree (the desk fan through
# the textbook shader, whose positions round differently from Mesa's program), the first divergent
# draw is named with its state and calls, printed and written whole to bisect.json; on a frame that
# agrees (the same fan through the exact shader) nothing is bisected and no bisect.json is left.
# Usage: test_render_bisect.sh LOCKSTEP_BINARY OUTPUT_DIR
set -u
bin=$1; out=$2
rm -rf "$out"; mkdir -p "$out"
fails=0; passes=0
ok() { echo "ok   $1"; passes=$((passes+1)); }
bad() { echo "FAIL $1"; [ -n "${2:-}" ] && [ -f "$2" ] && sed 's/^/  | /' "$2" | head -60; fails=$((fails+1)); }

# --- a frame that disagrees ---
timeout 300 "$bin" render desk-fan --size 64x64 --shader textbook --bisect --out "$out/differs" >"$out/differs.log" 2>&1; code=$?
[ "$code" -eq 1 ] && ok differs_exit || bad "differs_exit: exit $code, wanted 1" "$out/differs.log"
grep -qE "^bisect  draw [0-9]+ of 8, '[^']+', is the first after which the buffers differ" "$out/differs.log" && grep -q "GL calls for this draw" "$out/differs.log" &&
  grep -q "Vulkan commands for this draw" "$out/differs.log" && grep -q "wrote  $out/differs/bisect.json" "$out/differs.log" &&
  ok differs_printed || bad differs_printed "$out/differs.log"
if python3 - "$out/differs/bisect.json" "$out/differs.log" >"$out/differs.py.log" 2>&1 <<'PY'
import json, re, sys
b = json.load(open(sys.argv[1]))
log = open(sys.argv[2]).read()
assert b["draws"] == 8 and 0 <= b["draw"] < 8, b.get("draw")
assert b["colorPixelsFailing"] + b["depthPixelsFailing"] > 0, b
s = b["state"]
assert s["node"] == b["name"] and s["mode"].startswith("GL_") and "depthFunc" in s and "lighting" in s, s
assert any(c.startswith("gl") for c in b["glCalls"]) and any(c.startswith("vkCmdDraw") for c in b["vkCalls"]), (b["glCalls"][:5], b["vkCalls"][:5])
assert set(b["images"]) >= {"gl", "vk", "diff"}, list(b["images"])
# The printed draw is the one in the file.
m = re.search(r"^bisect  draw (\d+) of 8, '([^']+)'", log, re.M)
assert int(m.group(1)) == b["draw"] and m.group(2) == b["name"], (m.groups(), b["draw"], b["name"])
PY
then ok differs_bisect_json; else bad differs_bisect_json "$out/differs.py.log"; fi
ls "$out/differs" | grep -q tmp && bad differs_no_temp_files || ok differs_no_temp_files

# --- a frame that agrees: nothing to bisect, and an earlier run's bisect.json does not stay ---
cp -r "$out/differs" "$out/agrees"
timeout 300 "$bin" render desk-fan --size 64x64 --bisect --out "$out/agrees" >"$out/agrees.log" 2>&1; code=$?
[ "$code" -eq 0 ] && ok agrees_exit || bad "agrees_exit: exit $code, wanted 0" "$out/agrees.log"
grep -q "bisect  not run: the buffers agree bit for bit" "$out/agrees.log" && [ ! -e "$out/agrees/bisect.json" ] && ok agrees_no_bisect || bad agrees_no_bisect "$out/agrees.log"

# --- bad usage ---
timeout 60 "$bin" render desk-fan --size 32x32 --backend gl --bisect --out "$out/gl-only" >"$out/gl-only.log" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q -- "--bisect compares GL with Vulkan: it needs --backend both" "$out/gl-only.log" && ok bisect_needs_both || bad "bisect_needs_both: exit $code" "$out/gl-only.log"

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
