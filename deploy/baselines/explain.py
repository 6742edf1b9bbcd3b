#!/usr/bin/env python3
"""Writes one configuration's entries of a baseline with measured reasons.

    deploy/baselines/explain.py LOCKSTEP BASELINE --gl-driver D [--shader exact|textbook] [--jobs N] [CASES]

Runs `lockstep conform` on CASES (default tests/cases) three times: as is, then the cases whose
colour differs again with an edge-aware tolerance and with a 1-LSB tolerance (depth ignored), so
that each difference is measured, not guessed: how many pixels, by how much, whether every
differing pixel has a matching neighbour within 1 px (an edge that moved), how the depths differ in
D24 steps (all pixels: lower, higher, largest step; `depthSteps` in results.json). Each case that
does not pass becomes an entry whose reason is its group's cause (below: only what was measured or
read in the driver's source; otherwise "not yet understood") followed by its own measurements.
Known failures of tests/cases/expectations.json stay there. The configurations of BASELINE that do
not match this run are kept; the one that does is replaced. Output is written whole or not at all.
"""
import argparse, json, os, re, subprocess, sys, tempfile

ap = argparse.ArgumentParser()
ap.add_argument("lockstep")
ap.add_argument("baseline")
ap.add_argument("cases", nargs="*", default=["tests/cases"])
ap.add_argument("--gl-driver", required=True)
ap.add_argument("--shader", default="exact")
ap.add_argument("--jobs", default="2")
a = ap.parse_args()
tmp = tempfile.mkdtemp(prefix="lockstep-explain-")


def conform(name, extra, cases):
    out = os.path.join(tmp, name + ".json")
    cmd = [a.lockstep, "conform", "--quiet", "--retries", "0", "--jobs", a.jobs, "--gl-driver", a.gl_driver, "--shader", a.shader, "--results", out] + extra + cases
    code = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True).returncode
    if code not in (0, 1):
        sys.exit("explain: %s exited %d" % (" ".join(cmd), code))
    return json.load(open(out))


plain = conform("plain", [], a.cases)
cases = {c["name"]: c for c in plain["cases"]}
failing = [c for c in plain["cases"] if c["status"] not in ("Pass",) and not c.get("expectedSource", "").endswith("known-failure")]
coloured = [c for c in failing if c.get("colorPixelsDiffering", 0)]
probe = {"edge": {"channelLsb": 0, "edgeAware": True, "depthAbs": 1.0}, "lsb1": {"channelLsb": 1, "depthAbs": 1.0}}
again = {}
for key, tol in probe.items():
    again[key] = {}
    if not coloured:
        continue
    ex = os.path.join(tmp, key + "-expectations.json")
    json.dump([{"case": c["name"], "driver": a.gl_driver, "tolerance": dict(tol, why="measuring"), "measured": "-", "why": "measuring"} for c in coloured], open(ex, "w"))
    again[key] = {c["name"]: c for c in conform(key, ["--expectations", ex], [c["file"] for c in coloured])["cases"]}

# --- causes: what was measured or read in the source, per driver and group ---
SOFTPIPE_TRUNC = ("softpipe truncates the fragment's z to D24 where lavapipe (and llvmpipe) round to nearest: its depth test converts "
                  "with (unsigned)(z * 16777215.0f) (sp_quad_depth_test.c, convert_quad_depth); a quad at z = 0.5 (8388607.5) is 8388607 "
                  "on softpipe and 8388608 on lavapipe and llvmpipe (buffers/cull_front)")
CAUSES = {
    "softpipe": {
        "depth-1-lower": SOFTPIPE_TRUNC + ". Colour is identical.",
        "depth-2-lower": SOFTPIPE_TRUNC + "; truncation alone is at most one step, so where it is two the interpolated z differs too "
                         "(not yet understood). Colour is identical.",
        "depth-mixed": "softpipe's depth differs from lavapipe's beyond what its truncating conversion (one step lower) explains: "
                       "higher, or more than one step; so the interpolated z itself differs (not yet understood: softpipe sets up "
                       "z's plane equation itself, sp_setup.c). Colour is identical.",
        "depth-far": "not yet understood: a few pixels' depths are far apart while colour is identical.",
        "colour-edges": "lines, points and polygon edges land up to 1 px away from lavapipe's: every pixel whose colour differs has a "
                        "pixel within 1 px that matches (the edge-aware compare passes), and the depth differences are those fragments "
                        "(a surface on one side, the clear on the other). softpipe rasterises with its own setup (sp_setup.c), not "
                        "the rasteriser lavapipe shares with llvmpipe; which coverage rule differs is not yet understood.",
        "colour-1lsb": "colour within 1 LSB (the 1-LSB compare passes); not yet understood beyond the values measured.",
        "colour-other": "not yet understood: pixels differ by more than 1 LSB with no matching pixel within 1 px.",
    },
    "zink": {
        "depth-1-higher": "zink computes the vertex positions through its own pipeline (Mesa's fixed-function vertex program as NIR, "
                          "then SPIR-V, compiled by lavapipe) instead of llvmpipe's; window z comes out one D24 step apart; which "
                          "instruction rounds differently is not yet understood. Colour is identical.",
        "depth-1-lower": "zink computes the vertex positions through its own pipeline (Mesa's fixed-function vertex program as NIR, "
                         "then SPIR-V, compiled by lavapipe) instead of llvmpipe's; window z comes out one D24 step apart; which "
                         "instruction rounds differently is not yet understood. Colour is identical.",
        "depth-2-lower": "zink computes the vertex positions through its own pipeline (Mesa's fixed-function vertex program as NIR, "
                         "then SPIR-V, compiled by lavapipe) instead of llvmpipe's; window z comes out up to two D24 steps apart; "
                         "which instruction rounds differently is not yet understood. Colour is identical.",
        "depth-mixed": "zink computes the vertex positions through its own pipeline (Mesa's fixed-function vertex program as NIR, "
                       "then SPIR-V, compiled by lavapipe) instead of llvmpipe's; window z comes out a few D24 steps apart (the "
                       "measurement says which way); which instruction rounds differently is not yet understood. Colour is identical.",
        "depth-far": "not yet understood: a few pixels' depths are far apart while colour is identical.",
        "colour-edges": "lines, points and polygon edges land up to 1 px away from Lockstep-VK's on the same lavapipe (the edge-aware "
                        "compare passes): zink translates GL's lines, points and polygon modes into Vulkan itself; "
                        "which rule differs is not yet understood.",
        "colour-1lsb": "colour within 1 LSB (the 1-LSB compare passes); not yet understood beyond the values measured.",
        "colour-other": "not yet understood: pixels differ by more than 1 LSB with no matching pixel within 1 px; zink draws GL's "
                        "lines, points, polygon modes and quads with its own Vulkan state and emulation.",
    },
    "textbook": {
        "depth-1-higher": "the textbook shader computes gl_Position = mvp * position without `precise` (the compiler may fuse and "
                          "reorder the multiply-adds) where ff.vert keeps Mesa's instruction order; window z rounds one D24 step apart. "
                          "Colour is identical.",
        "depth-1-lower": "the textbook shader computes gl_Position = mvp * position without `precise` (the compiler may fuse and "
                         "reorder the multiply-adds) where ff.vert keeps Mesa's instruction order; window z rounds one D24 step apart. "
                         "Colour is identical.",
        "depth-2-lower": "the textbook shader computes gl_Position = mvp * position without `precise` (the compiler may fuse and "
                         "reorder the multiply-adds) where ff.vert keeps Mesa's instruction order; window z rounds up to two D24 "
                         "steps apart. Colour is identical.",
        "depth-mixed": "the textbook shader computes gl_Position = mvp * position without `precise` (the compiler may fuse and "
                       "reorder the multiply-adds) where ff.vert keeps Mesa's instruction order; window z rounds a few D24 steps "
                       "apart (the measurement says which way). Colour is identical.",
        "depth-far": "not yet understood: a few pixels' depths are far apart.",
        "colour-edges": "edges land 1 px apart: the textbook shader's positions (mvp * position without `precise`) round differently, "
                        "so a pixel centre on an edge falls on the other side (the edge-aware compare passes).",
        "colour-1lsb": "the textbook shader's lighting (dot(), normalize(), pow() as written, no `precise`) rounds differently from "
                       "Mesa's program op for op: colour within 1 LSB.",
        "colour-other": "not yet understood beyond the values measured: the textbook shader's equations are Mesa's, so the "
                        "difference comes from how its arithmetic is ordered, fused and rounded.",
    },
}
# Case notes: facts measured or read for one case (or one kind) beyond its group.
NOTES = {
    "zink": {
        "lighting/nan_specular_clamps_to_one": "a NaN vertex colour (a specular power that overflows to infinity times a zero specular product): llvmpipe's draw module clamps it with SSE minps/maxps, max(min(a, 1), 0), which gives 1, and Lockstep-VK's ff.vert replays that (clampVertexColor); zink, which runs the colour clamp in its own shader on lavapipe, gives 0 (measured: "
                                               "GL 0,0,0 against Lockstep-VK 255,255,255 at the worst pixel).",
        "buffers/clear_depth": "zink hands glClearDepth's double to Vulkan as a float VkClearDepthStencilValue, which lavapipe packs "
                               "into D24 one code away from Mesa's GL lrint(z * 0xffffff) (float(0.3) packs one code higher; "
                               "Lockstep-VK clears with the float nearest GL's code, backend_vk/vk_backend.cpp d24ClearDepth).",
        "polygon/zero_area_triangles": "zink runs GL on lavapipe, whose draw module is given one polygon mode per pass and whose "
                                       "unfilled stage calls a zero-area triangle back-facing (inject_front_face_info: det > 0 is "
                                       "false), so zink draws such triangles with the back colour (and where zink's passes cull one "
                                       "facing, in the back mode); llvmpipe GL, and Lockstep-VK after core/ff/plan.cpp's zero-area "
                                       "pass, draw them in mode[det >= 0] with the front colour (measured: zink 46,5,5, the back "
                                       "material, against 79,208,101 at the worst pixel).",
        "polygon/point_mode_clip_": "zink runs GL on lavapipe, whose draw module clips glPolygonMode(GL_POINT) triangles against its "
                                    "guard band (point_tri_clip), so zink draws no point at the vertices a clip makes; Lockstep-VK "
                                    "replays llvmpipe's exact-volume clip and unfilled stage (shaders/ff_clip_points.geom) and draws "
                                    "them, as llvmpipe GL does (measured: at the worst pixel zink has the clear colour and Lockstep-VK "
                                    "a point; where zink's depth is the nearer one (the lit case's size-3 points), the likely cause, "
                                    "read from the source and not verified pixel by pixel, is the same guard band: zink keeps wide "
                                    "points whose centres are outside the view volume, which llvmpipe clips by their centre).",
    },
    "softpipe": {
        "lighting/nan_specular_clamps_to_one": "a NaN vertex colour (a specular power that overflows to infinity times a zero specular product): llvmpipe's draw module clamps it with SSE minps/maxps, max(min(a, 1), 0), which gives 1, and Lockstep-VK's ff.vert replays that (clampVertexColor); softpipe's vertex path gives 0 (measured: GL 0,0,0 against Lockstep-VK 255,255,255 "
                                               "at the worst pixel; where softpipe resolves the NaN was not traced in its source).",
        "polygon/point_mode_clip_vertices": "the same pixel (3, 61) and value (10,10,10 over the clear) as llvmpipe's known failure in "
                                            "tests/cases/expectations.json: Mesa's draw module, which softpipe shares with llvmpipe, clips "
                                            "point-mode triangles against the exact view volume and draws a point at a vertex the clip "
                                            "made; lavapipe clips against the guard band, so no such vertex lands in the window.",
    },
    "textbook": {
        "lighting/nan_specular_clamps_to_one": "a NaN vertex colour (a specular power that overflows to infinity times a zero specular product): llvmpipe's draw module clamps it with SSE minps/maxps, max(min(a, 1), 0), which gives 1, and Lockstep-VK's ff.vert replays that (clampVertexColor); the textbook shader clamps with GLSL's clamp(), which gives 0 (measured: GL "
                                               "255,255,255 against 0,0,0 at the worst pixel).",
        "lighting/spot_exponent": "a vertex of the plane lies on the spot cone's edge (cos angle = cos cutoff): one rounding of the "
                                  "textbook shader's dot(-VP, normalize(s)) puts it inside the cone where Mesa's program puts it outside, "
                                  "and the colour interpolated from it differs across the triangles that share it (docs/agreement.md).",
    },
}
QUADS = ("GL_QUADS: the quads' interiors differ, not only their edges (the edge-aware compare fails on {edge} px), as another split "
         "diagonal than llvmpipe's for this submission path would give; not yet verified.")


def group(c):
    steps = c.get("depthSteps") or {}
    if c.get("colorPixelsDiffering", 0) == 0:
        if not steps:
            return "colour-other"  # probes only
        if steps["maxSteps"] > 64:
            return "depth-far"
        side = "lower" if steps["aHigher"] == 0 else "higher" if steps["aLower"] == 0 else ""
        if side and steps["maxSteps"] <= 2:
            return "depth-%d-%s" % (steps["maxSteps"], side)
        return "depth-mixed"
    if again["lsb1"].get(c["name"], {}).get("colorPixelsFailing", 1) == 0:
        return "colour-1lsb"
    if again["edge"].get(c["name"], {}).get("colorPixelsFailing", 1) == 0:
        return "colour-edges"
    return "colour-other"


def measured(c):
    m = []
    if c.get("colorPixelsDiffering", 0):
        ch = c["maxChannelDiff"]
        m.append("colour: %d px differ, at most %d,%d,%d,%d LSB (R,G,B,A)" % (c["colorPixelsDiffering"], *ch))
        e = again["edge"].get(c["name"])
        if e is not None:
            m.append("%d px without a matching pixel within 1 px" % e["colorPixelsFailing"])
        w = re.search(r"worst pixel \(\d+, \d+\) from the top: GL [\d,]+, VK [\d,]+", c.get("message", ""))
        if w:
            m.append(w.group(0))
    steps = c.get("depthSteps") or {}
    if steps:
        by = ", ".join("%s step%s: %d" % (k, "" if k == "1" else "s", v) for k, v in sorted(steps["bySteps"].items(), key=lambda kv: int(kv[0].rstrip("+"))))
        m.append("depth: %d px differ (%s), %d lower and %d higher on %s" % (steps["pixels"], by, steps["aLower"], steps["aHigher"],
                                                                          "GL" if a.shader == "textbook" else a.gl_driver))
    if c.get("probeFailures"):
        m.append("%d probe(s) off: %s" % (len(c["probeFailures"]), "; ".join(c["probeFailures"][:2])))
    return "; ".join(m)


kind = "textbook" if a.shader == "textbook" else a.gl_driver
if kind not in CAUSES:
    sys.exit("explain: no causes written for GL driver '%s' (softpipe, zink, or --shader textbook)" % kind)
entries = []
counts = {}
for c in sorted(failing, key=lambda c: c["name"]):
    if c["status"] == "Crash" or c["status"] == "Timeout":
        entries.append({"case": c["name"], "status": c["status"], "why": "measured: " + c.get("message", "")[:300]})
        continue
    g = group(c)
    counts[g] = counts.get(g, 0) + 1
    cause = CAUSES[kind].get(g, CAUSES[kind]["depth-mixed"])  # e.g. depth-1-higher: no cause of its own
    for prefix, note in NOTES[kind].items():
        if c["name"].startswith(prefix):
            cause = note  # what was established for this case replaces its group's cause
    if "_quads" in c["name"] and c["name"].startswith("primitives/submit_") and g == "colour-other":
        cause = QUADS.format(edge=again["edge"][c["name"]]["colorPixelsFailing"])
    if g.startswith("colour") and (c.get("depthSteps") or {}).get("pixels"):
        cause += (" Depth: the samples 9 or more D24 steps apart are where one side drew another surface or none; smaller steps "
                  "are as in this configuration's depth-only entries.")
    entries.append({"case": c["name"], "status": "Fail", "why": "[%s] measured: %s. Why: %s" % (g, measured(c), cause)})

config = plain["environment"]["configuration"]
old = json.load(open(a.baseline)) if os.path.exists(a.baseline) else {"lockstep-baseline": 1, "configurations": []}
keep = [s for s in old["configurations"] if not all(config.get(k) == v or (k == "renderer" and v in config.get("renderer", "")) for k, v in s.get("match", {}).items())]
text = json.dumps({"lockstep-baseline": 1, "configurations": keep + [{"match": config, "expected": entries}]}, indent=2) + "\n"
with open(a.baseline + ".tmp", "w") as f:
    f.write(text)
os.replace(a.baseline + ".tmp", a.baseline)
print("%s: %d entries for %s (%s)" % (a.baseline, len(entries), json.dumps(config), ", ".join("%s %d" % kv for kv in sorted(counts.items()))))
