#!/usr/bin/env bash
# The `lockstep` command as a user meets it: help, exit codes, messages, output files.
set -u
bin=$1; out=$2
rm -rf "$out"; mkdir -p "$out"
fails=0; passes=0
check() {  # check NAME EXPECTED_EXIT GREP_PATTERN -- ARGS...
  local name=$1 want=$2 pattern=$3; shift 4
  local log="$out/$name.log"
  "$bin" "$@" >"$log" 2>&1; local got=$?
  if [ "$got" -ne "$want" ]; then echo "FAIL $name: exit $got, wanted $want"; sed 's/^/  | /' "$log"; fails=$((fails+1)); return; fi
  if [ -n "$pattern" ] && ! grep -qE -- "$pattern" "$log"; then echo "FAIL $name: output lacks /$pattern/"; sed 's/^/  | /' "$log"; fails=$((fails+1)); return; fi
  echo "ok   $name"; passes=$((passes+1))
}
check help 0 "render" -- --help
check render_help 0 "--backend" -- render --help
check no_command 2 "subcommand" --
check bad_size 2 "--size 'big'" -- render --size big --out "$out/x"
check bad_backend 2 "--backend 'dx12'" -- render --backend dx12 --out "$out/x"
check bad_driver 2 "--gl-driver 'mesa9'" -- render --gl-driver mesa9 --out "$out/x"
check bad_control 2 "speed, sweep, tilt" -- render --control nope=3 --out "$out/x"
check bad_control_value 2 "not a number" -- render --control speed=fast --out "$out/x"
check unknown_option 2 "" -- render --frobnicate
check gl_only 0 "wrote" -- render --backend gl --size 64x48 --out "$out/gl"
[ -s "$out/gl/gl.png" ] && [ ! -e "$out/gl/vk.png" ] && echo "ok   gl_only_files" && passes=$((passes+1)) || { echo "FAIL gl_only_files"; fails=$((fails+1)); }
check both 0 "colour: exact" -- render --size 128x96 --time 2.5 --control sweep=70 --out "$out/both"
for f in gl.png vk.png diff.png mask.png side-by-side.png gl-depth.png vk-depth.png; do
  [ -s "$out/both/$f" ] || { echo "FAIL both: $f missing"; fails=$((fails+1)); }
done
ls "$out/both" | grep -q '\.tmp\.' && { echo "FAIL both: temporary files left"; fails=$((fails+1)); }
check trace 0 "vk-calls.txt: [0-9]+ Vulkan calls" -- render --trace --size 64x64 --out "$out/trace"
# The manual's calls on the GL side, the explicit ones on the Vulkan side, one per line.
grep -q "gluPerspective(35, 1, " "$out/trace/gl-calls.txt" && grep -q "glRotated(" "$out/trace/gl-calls.txt" && grep -q "glPushMatrix()" "$out/trace/gl-calls.txt" &&
  grep -q "vkCreateGraphicsPipelines(" "$out/trace/vk-calls.txt" && grep -q "vkCmdDrawIndexed(" "$out/trace/vk-calls.txt" &&
  echo "ok   trace_files" && passes=$((passes+1)) || { echo "FAIL trace_files"; fails=$((fails+1)); }
echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
