#!/usr/bin/env python3
"""Checks a `lockstep bench` results.json: every configuration started, and every (configuration,
workload) pair at the first thread count has positive, finite medians of draw, readback and
render+readback, p10 <= median <= p90, and the derived floor ratio where a floor was measured."""
import json, math, sys

r = json.load(open(sys.argv[1]))
errors = []
configs = {c["config"] for c in r["configs"]}
for c in r["configs"]:
    if "error" in c:
        errors.append(f"{c['config']}: did not start: {c['error']}")
t0 = r["threads"][0]
got = {(x["config"], x["workload"]): x for x in r["results"] if x["threads"] == t0}
for c in sorted(configs):
    for w in r["workloads"]:
        x = got.get((c, w["name"]))
        if x is None:
            errors.append(f"{c} / {w['name']}: no result"); continue
        if "error" in x:
            errors.append(f"{c} / {w['name']}: {x['error']}"); continue
        for k in ("draw", "read", "render_read"):
            s = x[k]
            n = r.get("model_reps", r["reps"]) if w["group"] in ("model", "raster") else r["reps"]
            if not (math.isfinite(s["median"]) and s["median"] > 0 and s["p10"] <= s["median"] <= s["p90"] and s["n"] == n):
                errors.append(f"{c} / {w['name']}: bad {k} {s}")
        if w["group"] not in ("floor",) and "floor_ratio" not in x.get("derived", {}) and any(v["name"] == f"floor/{w['width']}x{w['height']}" for v in r["workloads"]):
            errors.append(f"{c} / {w['name']}: no floor ratio")
# Every model has its repetitions kept and a paired VK/GL ratio inside its own interval.
for w in r["workloads"]:
    if w["group"] != "model":
        continue
    x = got.get(("vk", w["name"]))
    if x and "error" not in x and len(x.get("draw_samples", [])) != r.get("model_reps", r["reps"]):
        errors.append(f"vk / {w['name']}: {len(x.get('draw_samples', []))} draw samples, expected {r.get('model_reps')}")
    p = [q for q in r.get("paired_ratios", []) if q["workload"] == w["name"] and q["vk_over"] == "osmesa-model" and q["metric"] == "draw" and q["threads"] == t0]
    if len(p) != 1 or not (0 < p[0]["lo95"] <= p[0]["median"] <= p[0]["hi95"]):
        errors.append(f"{w['name']}: no paired VK/GL ratio, or one outside its interval: {p}")
if len(configs) < 14:
    errors.append(f"only {len(configs)} configurations: {sorted(configs)}")
if not any(g["vk_over"] == "osmesa-model" for g in r.get("geomeans", [])):
    errors.append("no VK/GL geomean")
if errors:
    print("\n".join(errors)); sys.exit(1)
print(f"{len(configs)} configurations x {len(r['workloads'])} workloads: all measured")
