#!/usr/bin/env bash
# `lockstep explain CASE` on real cases: the manual's section, the GL calls backend_gl really made,
# the Vulkan mechanisms backend_vk uses for what the case's frame contains, the measured agreement;
# and bad input (a missing file, broken JSON, a bad key, a bad option) exits 2 naming the file.
# usage: test_explain.sh LOCKSTEP OUT_DIR SOURCE_DIR
set -u
bin=$1; out=$2; src=$3
rm -rf "$out"; mkdir -p "$out"
fails=0; passes=0
# run NAME EXPECTED_EXIT ARGS... : the output goes to $out/NAME.log
run() {
  local name=$1 want=$2; shift 2
  "$bin" "$@" >"$out/$name.log" 2>&1; local got=$?
  if [ "$got" -ne "$want" ]; then echo "FAIL $name: exit $got, wanted $want"; sed 's/^/  | /' "$out/$name.log" | head -60; fails=$((fails+1)); return 1; fi
  return 0
}
# has NAME PATTERN... : every extended regex occurs in $out/NAME.log
has() {
  local name=$1; shift
  local p ok=1
  for p in "$@"; do
    if ! grep -qE -- "$p" "$out/$name.log"; then echo "FAIL $name: output lacks /$p/"; ok=0; fi
  done
  if [ $ok = 1 ]; then echo "ok   $name"; passes=$((passes+1)); else fails=$((fails+1)); sed 's/^/  | /' "$out/$name.log" | head -80; fi
}
# lacks NAME PATTERN : the extended regex does not occur (a mechanism the case does not use)
lacks() {
  if grep -qE -- "$2" "$out/$1.log"; then echo "FAIL $1: output has /$2/ though the case does not use it"; fails=$((fails+1));
  else echo "ok   $1 (no /$2/)"; passes=$((passes+1)); fi
}

cases=$src/tests/cases

# Flat-shaded, unlit GL_QUADS with per-vertex colours: §3 (glShadeModel), provoking vertex LAST,
# llvmpipe's flat quad split, no lighting, no alpha test.
if run flat_quads 0 explain "$cases/shading/flat_quads.json"; then
  has flat_quads '^section  §3 Lighting and materials' '^also     §6 Drawing primitives — GL_QUADS' \
    '^  glShadeModel\(GL_FLAT\)' '^  glDisable\(GL_LIGHTING\)' 'gluOrtho2D\(0, 64, 0, 64\)' \
    'VK_EXT_provoking_vertex: VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT' 'Quad split  \[quads\]' '\(0,1,3\), \(1,2,3\)' \
    'VK_EXT_depth_clip_control' 'spec constant 18 kVertColor' \
    '^colour   pass: 0 pixel\(s\) differ' '^result   pass' 'probe    pixel \(37, 7\) expected \(0, 255, 0, 255\) \+-0: GL \(0, 255, 0, 255\) ok, VK \(0, 255, 0, 255\) ok'
  lacks flat_quads 'Alpha test'
  lacks flat_quads 'Per-vertex lighting'
fi

# Two-sided lighting: §3, the GL light model call, gl_FrontFacing and the back material.
if run two_side 0 explain "$cases/lighting/two_side_on.json"; then
  has two_side '^section  §3 Lighting and materials' '^also     §2 Coordinate systems, projections, viewport — projection glOrtho' \
    'glLightModeli\(GL_LIGHT_MODEL_TWO_SIDE, (1|GL_TRUE)\)' '^  glMaterialfv\(GL_BACK, GL_DIFFUSE' \
    'Two-sided lighting' 'gl_FrontFacing' 'FF_TWO_SIDE' 'Per-vertex lighting  \[quad\]' 'object space' \
    'vkCreateGraphicsPipelines' 'vkCmdDrawIndexed\(VkCommandBuffer#[0-9]+, 6, ' '^result   pass'
  lacks two_side 'VK_EXT_provoking_vertex'
fi

# The manual's two-pass alpha test: §6 (transparency), glAlphaFunc, the fragment shader's 8-bit
# compare + discard, blending and depth writes off in the second pass. Markdown output.
if run alpha_md 0 explain "$cases/transparency/two_pass_alpha_test.json" --format md; then
  has alpha_md '^# `transparency/two_pass_alpha_test`' '^- \*\*§6 Drawing primitives\*\*' \
    '^glAlphaFunc\(GL_EQUAL, 1\)' '^glAlphaFunc\(GL_LESS, 1\)' '^glBlendFunc\(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA\)' \
    '^\| Alpha test \(' 'roundEven\(clamp\(alpha\) \* 255\)' 'constant 31 \(kAlphaFunc\)' \
    '^\| Blending \(' 'VK_BLEND_FACTOR_SRC_ALPHA / VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA' 'depthWriteEnable FALSE' \
    '^- result: \*\*pass\*\*'
fi

# A case that only clears (§4): no draws, the render pass clear, exact.
if run clear 0 explain "$cases/buffers/clear_yellow.json"; then
  has clear '^section  §4 Buffers' '^  glClearColor\(1, 1, 0, 1\)' '^  glClear\(GL_COLOR_BUFFER_BIT \| GL_DEPTH_BUFFER_BIT\)' \
    'VkRenderPassBeginInfo.pClearValues' 'vkCmdBeginRenderPass\(' '^result   pass'
  lacks clear 'Per-vertex lighting'
fi

# A case name instead of a path, and the EGL driver.
if run by_name 0 explain primitives/lines_width_3 --gl-driver egl; then
  has by_name '^case     primitives/lines_width_3' 'egl \|' 'glLineWidth\(3\)' 'VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT' '^result   pass'
fi

# Bad input: exit 2, the message names the file and says what is wrong.
if run missing 2 explain "$out/no-such-case.json"; then has missing "no-such-case.json: no such case file"; fi
printf '{"name": "x/broken", "nodes": [' >"$out/broken.json"
if run broken 2 explain "$out/broken.json"; then has broken "broken.json"; fi
printf '{"name": "x/badkey", "nodes": [{"name": "n", "mesh": {"mode": "GL_TRIANGLES", "positions": [[0,0,0],[1,0,0],[0,1,0]]}, "state": {"cull": "back"}}]}' >"$out/badkey.json"
if run badkey 2 explain "$out/badkey.json"; then has badkey "badkey.json: nodes\[0\]\.state\.cull"; fi
if run folder 2 explain "$cases/lighting"; then has folder "is a folder"; fi
if run bad_format 2 explain "$cases/shading/flat_quads.json" --format html; then has bad_format "--format 'html'"; fi
if run bad_driver 2 explain "$cases/shading/flat_quads.json" --gl-driver dx12; then has bad_driver "--gl-driver 'dx12'"; fi
if run no_case 2 explain; then has no_case "CASE"; fi

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
