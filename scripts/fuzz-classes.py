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


def classify(doc):
    if "scene" in doc:
        return "model frame (not shrunk inline)"
    ns = nodes(doc)
    states = [n.get("state", {}) for n in ns]
    modes = [polygon_modes(s) for s in states]
    if any("GL_POINT" in m for m in modes):
        return "polygon-mode points at clip vertices"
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
