#!/usr/bin/env python3
"""Sorts the findings of a `lockstep fuzz` run into defect classes and prints when each class was
first found.

    scripts/fuzz-classes.py OUT_DIR        (the --out folder of a fuzz run: summary.json + cases)

A finding's class is read off its shrunk case (what is left after shrinking is what the
difference needs); the rules are the ones docs/agreement.md describes, first match wins.
"""
import json
import os
import sys


def nodes(doc):
    out = []
    stack = list(doc.get("nodes", []))
    while stack:
        n = stack.pop()
        out.append(n)
        stack.extend(n.get("children", []))
    return out


def polygon_modes(state):
    p = state.get("polygonMode")
    if p is None:
        return "GL_FILL", "GL_FILL"
    if isinstance(p, str):
        return p, p
    return p.get("front", "GL_FILL"), p.get("back", "GL_FILL")


def triangles(mesh):
    """The corner lists of an inline mesh's triangles (GL's decomposition; quads and polygons as fans)."""
    pos = mesh.get("positions", [])
    order = mesh.get("indices") or list(range(len(pos)))
    mode = mesh.get("mode", "GL_TRIANGLES")
    tris = []
    if mode == "GL_TRIANGLES":
        tris = [order[i:i + 3] for i in range(0, len(order) - 2, 3)]
    elif mode == "GL_TRIANGLE_STRIP":
        tris = [order[i:i + 3] for i in range(len(order) - 2)]
    elif mode in ("GL_TRIANGLE_FAN", "GL_POLYGON"):
        tris = [[order[0], order[i], order[i + 1]] for i in range(1, len(order) - 1)]
    elif mode == "GL_QUADS":
        for i in range(0, len(order) - 3, 4):
            q = order[i:i + 4]
            tris += [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
    elif mode == "GL_QUAD_STRIP":
        for i in range(0, len(order) - 3, 2):
            tris += [[order[i], order[i + 1], order[i + 3]], [order[i], order[i + 3], order[i + 2]]]
    return [[pos[k] if k < len(pos) else None for k in t] for t in tris]


def has_zero_area(mesh):
    """A triangle with two corners at one position (zero area whatever the arithmetic)."""
    for a, b, c in triangles(mesh):
        if a == b or b == c or a == c:
            return True
    return False


def classify(doc):
    if "scene" in doc:
        return "model frame (not shrunk inline)"
    ns = nodes(doc)
    states = [n.get("state", {}) for n in ns]
    modes = [polygon_modes(s) for s in states]
    unfilled = [m != ("GL_FILL", "GL_FILL") for m in modes]
    # By what the shrunk case still has, most specific first (docs/agreement-fuzzing.md).
    if any(u and "polygonOffset" in s for u, s in zip(unfilled, states)):
        return "polygon offset in a draw with an unfilled mode"
    if any(u and "mesh" in n and has_zero_area(n["mesh"]) for u, n in zip(unfilled, ns)):
        return "zero-area triangles in an unfilled draw"
    if any("GL_POINT" in m for m in modes):
        return "polygon-mode points (clipped or degenerate triangles)"
    if any(f != b for f, b in modes):
        return "front/back polygon modes: primitive order"
    if any("polygonOffset" in s for s in states):
        return "polygon offset enables"
    if "viewport" in doc and any(m != ("GL_FILL", "GL_FILL") and s.get("lineWidth", 1) > 1 for m, s in zip(modes, states)):
        return "wide polygon-mode lines past a sub-viewport"
    if "viewport" in doc and any(s.get("pointSize", 1) > 1 or s.get("lineWidth", 1) > 1 for s in states):
        return "wide points/lines past a sub-viewport"
    for n, s in zip(ns, states):
        c = s.get("color")
        if "texture" in n and c and not s.get("lighting", True) and any(v < 0 or v > 1 for v in c[:4]):
            return "current colour outside [0, 1] before texturing"
    if any(n.get("mesh", {}).get("mode") in ("GL_QUADS", "GL_QUAD_STRIP") or n.get("mesh", {}).get("builtin") == "box" for n in ns):
        return "GL_QUADS diagonal"
    lights = doc.get("lights", [])
    if any("attenuation" in l for l in lights):
        return "lighting ulp: attenuated light"
    if any("spotCutoff" in l for l in lights):
        return "lighting ulp: spot light"
    return "other"


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    out = sys.argv[1]
    try:
        summary = json.load(open(os.path.join(out, "summary.json")))
    except (OSError, ValueError) as e:
        print(f"fuzz-classes: {out}/summary.json: {e}", file=sys.stderr)
        return 2
    classes = {}
    for f in summary.get("findings", []):
        try:
            doc = json.load(open(f["file"]))
        except (OSError, ValueError):
            cls = "(case file missing)"
        else:
            cls = classify(doc)
        c = classes.setdefault(cls, {"count": 0, "first": None, "file": None})
        c["count"] += 1
        if c["first"] is None or f["atSeconds"] < c["first"]:
            c["first"], c["file"] = f["atSeconds"], f["file"]
    print(f"seed {summary.get('seed')}, {summary.get('jobs')} job(s), {summary.get('seconds', 0):.0f} s, "
          f"{summary.get('frames')} frames, {summary.get('disagreements')} disagreements "
          f"({len(summary.get('findings', []))} shrunk)")
    print("| class | first found after | findings | first case |")
    print("| --- | --- | --- | --- |")
    for cls, c in sorted(classes.items(), key=lambda kv: kv[1]["first"]):
        print(f"| {cls} | {c['first']:.0f} s | {c['count']} | `{os.path.basename(c['file'])}` |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
