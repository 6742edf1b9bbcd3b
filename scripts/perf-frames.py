#!/usr/bin/env python3
"""Splits render-only profiles of interleaved configurations into where each frame's CPU time goes.

    scripts/perf-frames.py --draws N [--freq HZ] [--json OUT] MODEL=perf.data [MODEL=perf.data ...]

Each perf.data is one `perf record -g -D -1 --control ...` of one `lockstep bench` run whose children
(one per configuration, named after it: cmd_bench.cpp) drew one model N times each, perf's events
enabled only inside draw() (LOCKSTEP_PERF_CONTROL). The repetitions of the configurations go
round-robin, so drifts of the machine's speed reach all of them alike. A sample is filed by the
process it was taken in (its main thread's name = the configuration) and, as scripts/perf-compare.py
does, by function group. Samples / (HZ * N) = CPU seconds per frame, summed over all threads.

The groups fall into three parts:
  raster  the same llvmpipe code on the same triangles in every configuration: vertex, set-up and
          fragment (JIT), binning, rasterisation, llvmpipe's other functions
  clears  the depth and colour clears (GL clears depth with a mask that keeps the stencil bits)
  own     what only that stack runs: GL API / st/mesa / vbo, lavapipe's command processing, zink,
          Lockstep, libc, the kernel (wake-ups), anything else
and "at best" divides VK's raster + clears by the other configuration's whole frame: the ratio VK
would have with nothing of its own. Prints one Markdown table; --json writes the numbers.
"""
import argparse
import collections
import importlib.util
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("perf_compare", os.path.join(HERE, "perf-compare.py"))
pc = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(pc)

RASTER = {"fragment shader (JIT)", "vertex shader (JIT)", "other JIT", "rasteriser: triangles, quads, tiles",
          "set-up and binning", "draw module (C)", "llvmpipe other"}
CLEARS = {"rasteriser: depth/colour clears"}


def part(group_name):
    if group_name in RASTER:
        return "raster"
    if group_name in CLEARS:
        return "clears"
    return "own"


def profile(path, draws, freq):
    """{config: {"raster": ms, "clears": ms, "own": ms, "total": ms, "groups": {group: ms}}} per frame."""
    names, counts = {}, collections.defaultdict(collections.Counter)
    for pid, tid, name, stack in pc.samples_by_process(path):
        if pid == tid:
            names[pid] = name
        sym, dso = pc.classify(stack)
        counts[pid][pc.group(sym, dso)] += 1
    per = 1000.0 / (freq * draws)  # ms of CPU per sample per frame
    out = {}
    for pid, c in counts.items():
        cfg = names.get(pid)
        if not cfg or cfg in ("lockstep", "exe"):  # the parent, or a child that never named itself
            continue
        r = {"raster": 0.0, "clears": 0.0, "own": 0.0, "groups": {}}
        for g, n in c.items():
            r[part(g)] += n * per
            r["groups"][g] = n * per
        r["total"] = r["raster"] + r["clears"] + r["own"]
        r["samples"] = sum(c.values())
        out[cfg] = r
    return out


def why(results, a):
    """Per model, where VK's CPU time per frame differs from GL's, and what keeps it above 0.8x zink."""
    fs = "fragment shader (JIT)"
    rows = [(m, r) for m, r in results.items() if all(c in r for c in (a.gl, "vk", a.zink))]
    if not rows:
        return
    print()
    print("Per model, **what makes the difference** (CPU ms per frame). Against GL: VK minus GL in the fragment JIT group "
          "(the same machine code on both, scripts/fs-asm-compare.sh; VK's second submission is a scene of its own, "
          "so there that code reads its tiles back from L3, scripts/fs-cache-sim.sh), in the rest of the shared raster work, in the clears "
          "and in what only each stack runs. Against zink: the room 0.8x of zink's frame leaves beside VK's raster work "
          "and clears, and VK's own costs, which must fit in it; Lockstep's share of those is its own group.")
    print()
    print("| model | VK − GL | fragment JIT | rest of raster | clears | own | 0.8 × zink − VK raster − clears | VK own | of which Lockstep | 0.8x zink, in CPU time |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |")
    for m, r in rows:
        gl, vk, zk = r[a.gl], r["vk"], r[a.zink]
        d_fs = vk["groups"].get(fs, 0) - gl["groups"].get(fs, 0)
        d_raster = vk["raster"] - gl["raster"] - d_fs
        room = 0.8 * zk["total"] - vk["raster"] - vk["clears"]
        print(f"| {m} | {vk['total'] - gl['total']:+.2f} | {d_fs:+.2f} | {d_raster:+.2f} | {vk['clears'] - gl['clears']:+.2f} | "
              f"{vk['own'] - gl['own']:+.2f} | {room:+.2f} | {vk['own']:.2f} | {vk['groups'].get('Lockstep', 0):.2f} | "
              f"{verdict(room, vk['own'], vk['groups'].get('Lockstep', 0))} |")


def verdict(room, own, lockstep):
    if room < 0:
        return "out of reach: VK's raster work and clears alone are above it"
    if own <= room:
        return "met"
    if own - lockstep <= room:
        return f"within Lockstep's own {lockstep:.2f} ms: {own - room:.2f} ms over"
    return f"not by Lockstep's code alone: the rest of VK's own costs (kernel, libc, lavapipe, other libraries: {own - lockstep:.2f} ms) is above the room"



def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--draws", type=int, required=True, help="profiled draw() calls per configuration (the timed repetitions)")
    ap.add_argument("--freq", type=float, default=999.0, help="perf record -F")
    ap.add_argument("--json", help="also write the numbers here")
    ap.add_argument("--gl", default="osmesa-model")
    ap.add_argument("--zink", default="zink-model")
    ap.add_argument("--fastest", default="osmesa-de", help="a second GL configuration VK is compared with")
    ap.add_argument("runs", nargs="+", metavar="MODEL=perf.data")
    a = ap.parse_args()
    results = {}
    for arg in a.runs:
        if "=" not in arg:
            sys.exit(f"perf-frames.py: '{arg}' is not MODEL=perf.data")
        model, path = arg.split("=", 1)
        results[model] = profile(path, a.draws, a.freq)
        # The run's own results (perf-profile.sh: NAME.data beside NAME/results.json): the mean wall
        # time of the same draws, under perf.
        res = os.path.join(os.path.splitext(path)[0], "results.json")
        if os.path.exists(res):
            for x in json.load(open(res))["results"]:
                samples = x.get("draw_samples", [])
                if x["config"] in results[model] and samples:
                    results[model][x["config"]]["wall"] = sum(samples) / len(samples)
    cfgs = [a.gl, "vk", a.zink]
    print("| model | CPU ms per frame: GL / VK / zink | raster | clears | own | VK/GL | "
          f"VK/`{a.fastest}` | VK/zink | VK/GL at best | VK/zink at best |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")

    def trio(m, key):
        return " / ".join(f"{results[m][c][key]:.2f}" for c in cfgs)

    ratios = collections.defaultdict(list)
    for m, r in results.items():
        missing = [c for c in cfgs + [a.fastest] if c not in r]
        if missing:
            print(f"| {m} | no samples of {', '.join(missing)} | | | | | | | | |")
            continue
        gl, vk, zk, de = r[a.gl], r["vk"], r[a.zink], r[a.fastest]
        best = vk["raster"] + vk["clears"]
        for k, v in (("gl", vk["total"] / gl["total"]), ("de", vk["total"] / de["total"]), ("zink", vk["total"] / zk["total"]),
                     ("gl_best", best / gl["total"]), ("zink_best", best / zk["total"])):
            ratios[k].append(v)
        print(f"| {m} | {trio(m, 'total')} | {trio(m, 'raster')} | {trio(m, 'clears')} | {trio(m, 'own')} | "
              f"{vk['total'] / gl['total']:.2f}x | {vk['total'] / de['total']:.2f}x | {vk['total'] / zk['total']:.2f}x | "
              f"{best / gl['total']:.2f}x | {best / zk['total']:.2f}x |")
    if ratios["gl"]:
        g = {k: math.exp(sum(math.log(x) for x in v) / len(v)) for k, v in ratios.items()}
        print(f"| **geomean** ({len(ratios['gl'])} models) | | | | | **{g['gl']:.2f}x** | **{g['de']:.2f}x** | **{g['zink']:.2f}x** | "
              f"**{g['gl_best']:.2f}x** | **{g['zink_best']:.2f}x** |")
        print()
        print(f"VK/zink at best is above 0.80x on {sum(x > 0.8 for x in ratios['zink_best'])} of {len(ratios['zink_best'])} models; "
              f"VK/GL at best is above 1.00x on {sum(x > 1.0 for x in ratios['gl_best'])}.")
    # What "own" is made of, per configuration: the mean over the models, ms per frame.
    full = [r for r in results.values() if all(c in r for c in cfgs + [a.fastest])]
    if full:
        shown = [a.gl, a.fastest, "vk", a.zink]
        groups = sorted({g for r in full for c in shown for g in r[c]["groups"] if part(g) == "own"},
                        key=lambda g: -sum(r["vk"]["groups"].get(g, 0) + r[a.zink]["groups"].get(g, 0) for r in full))
        print()
        print(f"What **own** is made of: CPU ms per frame, the mean over the {len(full)} models.")
        print()
        print("| own | " + " | ".join(f"`{c}`" for c in shown) + " |")
        print("| --- | " + " | ".join("---:" for _ in shown) + " |")
        for g in groups:
            print(f"| {g} | " + " | ".join(f"{sum(r[c]['groups'].get(g, 0) for r in full) / len(full):.3f}" for c in shown) + " |")
        print("| **all own** | " + " | ".join(f"**{sum(r[c]['own'] for r in full) / len(full):.3f}**" for c in shown) + " |")
        if all("wall" in r[c] for r in full for c in shown):
            print()
            print(f"Wall time and CPU time of the same draws (mean over the repetitions, under perf), and the threads busy on average"
                  f" (CPU / wall; 2 cores), the mean over the {len(full)} models:")
            print()
            print("| | " + " | ".join(f"`{c}`" for c in shown) + " |")
            print("| --- | " + " | ".join("---:" for _ in shown) + " |")
            print("| wall ms per frame | " + " | ".join(f"{sum(r[c]['wall'] for r in full) / len(full):.2f}" for c in shown) + " |")
            print("| CPU ms per frame | " + " | ".join(f"{sum(r[c]['total'] for r in full) / len(full):.2f}" for c in shown) + " |")
            print("| threads busy | " + " | ".join(f"{sum(r[c]['total'] / r[c]['wall'] for r in full) / len(full):.2f}" for c in shown) + " |")
            w = [math.log(r["vk"]["wall"] / r[a.gl]["wall"]) for r in full]
            wd = [math.log(r["vk"]["wall"] / r[a.fastest]["wall"]) for r in full]
            wz = [math.log(r["vk"]["wall"] / r[a.zink]["wall"]) for r in full]
            print(f"| VK / this, wall (geomean) | {math.exp(sum(w) / len(w)):.2f}x | {math.exp(sum(wd) / len(wd)):.2f}x | – | "
                  f"{math.exp(sum(wz) / len(wz)):.2f}x |")
        print()
        print(f"And the raster part group by group (the same code in every configuration), mean over the models:")
        print()
        print("| raster | " + " | ".join(f"`{c}`" for c in shown) + " | VK / `" + a.gl + "` (geomean) |")
        print("| --- | " + " | ".join("---:" for _ in shown) + " | ---: |")
        for g in sorted(RASTER | CLEARS, key=lambda g: -sum(r["vk"]["groups"].get(g, 0) for r in full)):
            mean = [sum(r[c]["groups"].get(g, 0) for r in full) / len(full) for c in shown]
            logs = [math.log(r["vk"]["groups"][g] / r[a.gl]["groups"][g]) for r in full
                    if r["vk"]["groups"].get(g, 0) > 0 and r[a.gl]["groups"].get(g, 0) > 0]
            gm = f"{math.exp(sum(logs) / len(logs)):.2f}x" if logs else "–"
            print(f"| {g} | " + " | ".join(f"{m:.3f}" for m in mean) + f" | {gm} |")
        why(results, a)
    if a.json:
        tmp = a.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump({"draws": a.draws, "freq": a.freq, "models": results}, f, indent=1, sort_keys=True)
        os.replace(tmp, a.json)


if __name__ == "__main__":
    main()
