#!/usr/bin/env bash
# The newcomer path and the viewer's command line: version, unknown commands, view's usage
# errors (no window needed), info. Usage: test_viewer_cli.sh LOCKSTEP OUTDIR
set -u
bin=$1; out=$2
source "$(dirname "$0")/cli_check.sh"
check version 0 "^lockstep [0-9]+\.[0-9]+\.[0-9]+$" -- --version
check unknown_command 2 "unknown command 'xyz'" -- xyz
check unknown_command_lists 2 "commands: render, list" -- frobnicate
check view_help 0 "--backend" -- view --help
check view_keys 0 "sweep up \(head oscillation amplitude\)" -- view --keys
check view_keys_camera 0 "Ctrl\+<camera key>" -- view --keys
check view_bad_backend 2 "--backend 'dx12'" -- view --backend dx12
check view_bad_size 2 "--size 'huge'" -- view --size huge
check view_bad_model 2 "" -- view no-such-model
check view_bad_case 2 "nope.json" -- view "$out/nope.json"
printf '0 key J\n1 jump 3\n' >"$out/bad.txt"
check view_bad_script 2 "bad.txt:2: unknown command 'jump'" -- view --script "$out/bad.txt"
check view_missing_script 2 "cannot open the script" -- view --script "$out/none.txt"
check info_vulkan 0 "needs ok +VK_EXT_provoking_vertex" -- info --kind vulkan
check info_osmesa 0 "GL_RENDERER +llvmpipe" -- info --kind osmesa
check info_bad_kind 2 "--kind 'dx'" -- info --kind dx
check anim 0 "compare 0 of 4 frames differ" -- anim desk-fan --frames 4 --fps 10 --size 64x48 --backend both --out "$out/anim"
for i in 0 1 2 3; do [ -s "$out/anim/frame-000$i.png" ] || { echo "FAIL anim: frame-000$i.png missing"; fails=$((fails+1)); }; done
cmp -s "$out/anim/frame-0000.png" "$out/anim/frame-0003.png" && { echo "FAIL anim: the animation does not move"; fails=$((fails+1)); }
# With ffmpeg (Debian's ffmpeg) the clip is also encoded: an H.264 MP4 and a GIF with every frame.
if command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null; then
  for f in anim.mp4 anim.gif; do
    n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$out/anim/$f" 2>/dev/null)
    if [ "$n" = 4 ]; then passes=$((passes+1)); else echo "FAIL anim: $f has '${n:-no}' frames, not 4"; fails=$((fails+1)); fi
  done
  codec=$(ffprobe -v error -select_streams v:0 -show_entries stream=codec_name -of csv=p=0 "$out/anim/anim.mp4" 2>/dev/null)
  [ "$codec" = h264 ] || { echo "FAIL anim: anim.mp4 codec '$codec', not h264"; fails=$((fails+1)); }
else
  echo "note: ffmpeg is not installed, anim.mp4 and anim.gif not checked (apt-get install ffmpeg)"
fi
check anim_bad_fps 2 "--fps" -- anim --fps 0 --out "$out/anim2"
echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
