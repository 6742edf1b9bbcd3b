#!/usr/bin/env bash
# The `lockstep` command as a user meets it: help, exit codes, messages, output files.
set -u
bin=$1; out=$2
source "$(dirname "$0")/cli_check.sh"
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
# Garbage numbers are refused by name; an out-of-range control is clamped with a warning and echoed.
check time_nan 2 "--time nan: expected a finite number of seconds" -- render --time nan --out "$out/x"
check time_inf 2 "--time inf: expected a finite number of seconds" -- render --time inf --out "$out/x"
check control_nan 2 "--control speed = nan: not a finite value \(expected a number in 0\.\." -- render --control speed=nan --out "$out/x"
check control_inf 2 "--control sweep = -inf: not a finite value" -- render --control sweep=-inf --out "$out/x"
check control_clamped 0 "warning: --control speed = 99999 is outside 0\.\.[0-9]+ rpm: clamped to [0-9]+" -- render --backend gl --size 16x16 --control speed=99999 --out "$out/clamp"
grep -qE "^controls speed = [0-9]+ rpm, sweep = [0-9.]+ deg \(initial\)" "$out/control_clamped.log" && echo "ok   controls_echoed" && passes=$((passes+1)) || { echo "FAIL controls_echoed"; sed 's/^/  | /' "$out/control_clamped.log"; fails=$((fails+1)); }
# Limits: a bad value is refused; a file over the memory budget names the limit.
check bad_max_memory 2 "--max-memory 'lots'" -- render --max-memory lots --out "$out/x"
check bad_limit 2 "unknown limit 'frobs'" -- render --limit frobs=3 --out "$out/x"
"$bin" export desk-fan "$out/fan.glb" >/dev/null 2>&1
check memory_limit 2 "past the memory limit of 64 KiB .*--max-memory" -- render "$out/fan.glb" --max-memory 64K --out "$out/x"
check fan_glb_ok 0 "wrote" -- render "$out/fan.glb" --backend gl --size 16x16 --out "$out/fanglb"
# A case, by name under tests/cases or by file: its own frame and size; --size/--time/--control refused.
check case_by_name 0 "scene  primitives/wide_points_past_the_viewport \(case .*tests/cases/primitives/wide_points_past_the_viewport.json\), [0-9]+x[0-9]+, 1 draws" -- render primitives/wide_points_past_the_viewport --out "$out/case"
check case_by_file 0 "colour: exact" -- render "$(dirname "$0")/cases/polygon/front_line_back_fill_in_order.json" --out "$out/case"
check case_with_size 2 "is a case file, one fixed frame with its own size: --size, --time and --control apply to models only" -- render primitives/wide_points_past_the_viewport --size 64x64 --out "$out/x"
check case_bad_file 2 "no_such_case.json" -- render "$out/no_such_case.json" --out "$out/x"
# Stale output: the files of an earlier run (and temporary files of a killed one) are removed, nothing else.
mkdir -p "$out/stale"; touch "$out/stale/vk.png" "$out/stale/side-by-side.png" "$out/stale/gl.png.tmp.4242" "$out/stale/notes.txt"
check stale 0 "clean  removed 3 files of an earlier run" -- render --backend gl --size 16x16 --out "$out/stale"
[ ! -e "$out/stale/vk.png" ] && [ ! -e "$out/stale/gl.png.tmp.4242" ] && [ -e "$out/stale/notes.txt" ] && [ -s "$out/stale/gl.png" ] &&
  echo "ok   stale_files" && passes=$((passes+1)) || { echo "FAIL stale_files"; ls -la "$out/stale"; fails=$((fails+1)); }
# Output errors exit 4 with the OS's reason (3 is a backend failure).
check out_not_dir 4 "--out '/dev/null/x': cannot create folder \(Not a directory\)" -- render --backend gl --size 16x16 --out /dev/null/x
mkdir -p "$out/blocked/gl.png"
check out_write_fails 4 "gl.png: cannot rename into place \(Is a directory\)" -- render --backend gl --size 16x16 --out "$out/blocked"
check export_write_fails 4 "cannot create .*\(No such file or directory\)" -- export desk-fan "$out/no/such/folder/x.glb"
check export_bad_name 2 "must end in .gltf or .glb" -- export desk-fan "$out/x.obj"
echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
