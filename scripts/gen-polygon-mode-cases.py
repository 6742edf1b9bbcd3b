#!/usr/bin/env python3
"""Random case files of one class: glPolygonMode GL_LINE on at least one face (GL_FILL or GL_POINT
on the other) of polygons that reach outside the view volume, with smooth or flat colours outside
[0, 1], textures, lighting (two-sided too), culling, front face, polygon offset, blending and depth
functions, under a perspective, frustum or ortho projection.

  scripts/gen-polygon-mode-cases.py SEED COUNT OUT [--full-viewport]
  lockstep conform OUT --jobs 2

By default each case has a viewport smaller than its target (where GL draws wide edges past the
viewport's edge); --full-viewport gives every case the whole target. Deterministic per seed; the
cases are written whole, one JSON file each (docs/case-format.md). docs/agreement.md quotes runs.
"""
import json
import os
import random
import sys


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    if len(args) != 3:
        sys.exit(__doc__)
    seed, n, out = int(args[0]), int(args[1]), args[2]
    full = "--full-viewport" in sys.argv
    os.makedirs(out, exist_ok=True)
    R = random.Random(seed)

    def r(a, b):
        return round(R.uniform(a, b), 4)

    modes = ["GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]
    pm = ["GL_LINE", "GL_FILL", "GL_POINT"]
    for i in range(n):
        W, H = R.randint(9, 80), R.randint(9, 80)
        vw, vh = R.randint(1, W + 20), R.randint(1, H + 20)
        vx, vy = R.randint(-10, W - 1), R.randint(-10, H - 1)
        if vx <= 0 and vy <= 0 and vx + vw >= W and vy + vh >= H:
            vw = max(1, W // 2)
        if full:
            vx, vy, vw, vh = 0, 0, W, H
        proj = R.choice([[["gluPerspective", r(20, 90), r(0.5, 2), r(0.2, 2), r(5, 30)]],
                         [["glOrtho", -2, 2, -2, 2, r(-4, 0), r(1, 6)]],
                         [["glFrustum", r(-1, -0.2), r(0.2, 1), r(-1, -0.2), r(0.2, 1), r(0.3, 1.5), r(5, 20)]]])
        case = {"name": f"gen/l{seed}_{i}", "section": "gen", "size": [W, H], "viewport": [vx, vy, vw, vh],
                "clear": {"color": [0.1, 0.1, 0.2]}, "projection": proj,
                "view": [["gluLookAt", r(-2, 2), r(-2, 2), r(2, 6), r(-.5, .5), r(-.5, .5), r(-.5, .5), 0, 1, 0]], "nodes": []}
        lit = R.random() < 0.4
        if lit:
            case["lights"] = [{"position": [r(-1, 1), r(-1, 1), r(0.2, 1), R.choice([0, 1])]} for _ in range(R.randint(1, 3))]
            if R.random() < 0.5:
                case["lightModel"] = {"twoSide": True}
        for k in range(R.randint(1, 3)):
            mode = R.choice(modes)
            nv = {"GL_TRIANGLES": 3 * R.randint(1, 3), "GL_QUADS": 4 * R.randint(1, 2)}.get(mode, R.randint(3, 8))
            if mode == "GL_QUAD_STRIP":
                nv = 2 * R.randint(2, 4)
            s = R.choice([1.5, 3, 6])
            mesh = {"mode": mode, "positions": [[r(-s, s), r(-s, s), r(-s, s)] for _ in range(nv)]}
            if R.random() < 0.6:
                mesh["colors"] = [[r(-0.3, 1.3), r(0, 1), r(0, 1), r(0.3, 1)] for _ in range(nv)]
            if lit:
                mesh["normals"] = [[r(-1, 1), r(-1, 1), r(0.1, 1)] for _ in range(nv)]
            node = {"name": f"n{k}", "mesh": mesh, "ops": [["glRotated", r(0, 360), r(-1, 1), r(-1, 1), r(0.1, 1)]]}
            st = {"lighting": lit, "lineWidth": R.choice([1, 1, r(1, 6)])}
            f, b = R.choice(pm), R.choice(pm)
            if "GL_LINE" not in (f, b):
                f = "GL_LINE"
            st["polygonMode"] = {"front": f, "back": b}
            if R.random() < 0.3:
                st["shadeModel"] = "GL_FLAT"
            if R.random() < 0.3:
                st["cull"] = R.choice(["GL_FRONT", "GL_BACK"])
            if R.random() < 0.3:
                st["frontFace"] = "GL_CW"
            if R.random() < 0.3:
                st["polygonOffset"] = {"factor": r(-2, 2), "units": r(-4, 4), "fill": R.random() < .5, "line": R.random() < .5, "point": R.random() < .5}
            if R.random() < 0.2:
                st["blend"] = True
            if R.random() < 0.2:
                st["depthFunc"] = R.choice(["GL_LEQUAL", "GL_GREATER", "GL_ALWAYS"])
            if R.random() < 0.35:
                mesh["texcoords"] = [[r(-1, 3), r(-1, 3)] for _ in range(nv)]
                node["texture"] = {"checker": [R.randint(1, 4), R.randint(1, 4)], "colors": [[1, 0.3, 0.3, 1], [0.3, 0.5, 1, 1]],
                                   "minFilter": R.choice(["GL_NEAREST", "GL_LINEAR"]), "magFilter": R.choice(["GL_NEAREST", "GL_LINEAR"]),
                                   "env": R.choice(["GL_MODULATE", "GL_REPLACE", "GL_DECAL"])}
            if R.random() < 0.3:
                node["submission"] = R.choice(["immediate", "glDrawArrays", "glDrawElements"])
            node["state"] = st
            case["nodes"].append(node)
        path = os.path.join(out, f"l{seed}_{i}.json")
        with open(path + ".tmp", "w") as fh:
            json.dump(case, fh)
        os.replace(path + ".tmp", path)


if __name__ == "__main__":
    main()
