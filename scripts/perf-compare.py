#!/usr/bin/env python3
"""Sorts the samples of `perf record -g` runs into where the time goes in Mesa, side by side.

    scripts/perf-compare.py LABEL=perf.data[@CONFIG] [LABEL=perf.data[@CONFIG] ...]
    scripts/perf-compare.py --top perf.data[@CONFIG]      (one run's top shared objects and functions)

Needs Mesa with symbols (scripts/build-mesa-symbols.sh): each sample is filed by the function it
was taken in; a sample in LLVM-generated code ([JIT], no symbols) is filed by the first named
function below it on the stack: lp_rast_shade_* calls the fragment shader (with its depth test,
blend and colour write), the draw module's llvm_pipeline_* calls the vertex shader (with fetch,
clip test and viewport). Prints a Markdown table: samples per group and run (all runs of one table
are meant to have the same repetitions of the same frames at the same sampling rate, so samples
compare like time), then the largest differences by function between the first two runs.
perf.data@CONFIG takes the samples of one configuration from a run of several (scripts/perf-profile.sh
records the configurations interleaved in one run, so that the machine's drifts reach all alike).
"""
import collections
import os
import subprocess
import sys

GROUPS = [  # (group, test on (symbol, dso)); the first that matches
    ("fragment shader (JIT)", lambda s, d: s == "@jit-fs"),
    ("vertex shader (JIT)", lambda s, d: s == "@jit-vs"),
    ("other JIT", lambda s, d: s.startswith("@jit")),
    ("rasteriser: depth/colour clears", lambda s, d: s.startswith(("lp_rast_clear", "util_fill", "util_format_z24"))),
    ("rasteriser: triangles, quads, tiles", lambda s, d: s.startswith(("lp_rast", "rasterize_", "lp_linear"))),
    ("set-up and binning", lambda s, d: s.startswith(("lp_setup", "lp_scene", "do_triangle", "triangle_", "lp_bin", "setup_", "try_setup"))),
    ("draw module (C)", lambda s, d: s.startswith(("draw_", "vsplit_", "fetch_", "emit", "llvm_pipeline", "llvm_middle", "pipeline_", "vcache", "clip_", "cull_", "unfilled_", "do_clip"))),
    ("lavapipe command processing", lambda s, d: s.startswith(("lvp_", "handle_", "vk_", "emit_state", "emit_compute"))),
    ("GL API, st/mesa, vbo", lambda s, d: s.startswith(("_mesa_", "st_", "vbo_", "_glapi", "gl", "_save_", "_hw_", "_tnl", "util_") ) and "OSMesa" in d),
    ("shader compile (NIR, LLVM, validation)", lambda s, d: s.startswith(("nir_", "validate_", "set_", "gallivm", "lp_build", "LLVM", "llvm::")) or "LLVM" in d),
    ("llvmpipe other", lambda s, d: s.startswith(("llvmpipe_", "lp_"))),
    ("Lockstep", lambda s, d: "lockstep" in d),
    ("libc (memcpy, malloc, ...)", lambda s, d: "libc" in d),
    ("kernel (page faults, wake-ups)", lambda s, d: "kernel" in d),
    ("zink", lambda s, d: "zink" in d),  # zink_dri.so: zink and its st/mesa
]


def samples_by_process(path):
    """Yields (pid, tid, thread name, stack) per sample; the stack as [(symbol, dso)], innermost first."""
    out = subprocess.run(["perf", "script", "-i", path, "-F", "comm,pid,tid,ip,sym,dso"], capture_output=True, text=True,
                         check=True).stdout
    head, cur = None, []
    for line in out.splitlines() + [""]:
        if line and not line[0].isspace():  # "comm pid/tid"
            if head and cur:
                yield head + (cur,)
            name, ids = line.rsplit(None, 1)
            pid, tid = ids.split("/")
            head, cur = (int(pid), int(tid), name.strip()), []
            continue
        line = line.strip()
        if not line:
            continue
        parts = line.split(None, 1)
        rest = parts[1] if len(parts) > 1 else ""
        dso = rest[rest.rfind("(") + 1:-1] if rest.endswith(")") else ""
        sym = (rest[:rest.rfind("(")] if rest.endswith(")") else rest).strip().split("+0x")[0]
        cur.append((sym, dso))
    if head and cur:
        yield head + (cur,)


def frames(path):
    """Yields each sample's stack. PATH@CONFIG keeps only the samples of the `lockstep bench` child
    of that configuration (its main thread carries the configuration's name: cmd_bench.cpp)."""
    path, _, config = path.partition("@")
    samples = list(samples_by_process(path))
    if config:
        pids = {pid for pid, tid, name, _ in samples if pid == tid and name == config}
        if not pids:
            sys.exit(f"perf-compare.py: no process named '{config}' in {path}")
        samples = [s for s in samples if s[0] in pids]
    for _, _, _, stack in samples:
        yield stack


def classify(stack):
    sym, dso = stack[0]
    if "JIT" in dso or dso.startswith("/tmp/perf-") or (sym in ("[unknown]", "") and not dso):
        parent = next((s for s, d in stack[1:] if not ("JIT" in d or d.startswith("/tmp/perf-")) and s not in ("[unknown]", "")), "")
        if parent.startswith("lp_rast_shade"):
            return "@jit-fs", "[JIT] fragment"
        if parent.startswith(("llvm_pipeline", "llvm_middle", "draw_")):
            return "@jit-vs", "[JIT] vertex"
        return "@jit", "[JIT] other"
    return sym, dso


def group(sym, dso):
    for name, test in GROUPS:
        if test(sym, dso):
            return name
    return "other"


def top(path, n=15, limit=0.3):
    """Prints the run's samples by shared object (>= 1 %) and by named function (top n, >= limit %), as
    `perf report --no-children` would for that run alone."""
    dsos, syms, total = collections.Counter(), collections.Counter(), 0
    for stack in frames(path):
        sym, dso = stack[0]
        dsos[os.path.basename(dso) if dso else "[unknown]"] += 1
        if sym not in ("[unknown]", "") and not ("JIT" in dso or dso.startswith("/tmp/perf-")):
            syms[(os.path.basename(dso), sym)] += 1
        total += 1
    print("By shared object:\n\n```")
    for d, c in dsos.most_common():
        if 100.0 * c / total >= 1.0:
            print(f"{100.0 * c / total:9.2f}%  {'[JIT]' if d.startswith('perf-') else d}")
    print("```\n\nBy function, the named ones:\n\n```")
    for (d, f), c in syms.most_common(n):
        if 100.0 * c / total >= limit:
            print(f"{100.0 * c / total:9.2f}%  {d:<22} {f}"[:150])
    print("```")


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--top":
        top(sys.argv[2])
        return
    runs = [a.split("=", 1) for a in sys.argv[1:]]
    if not runs or any(len(r) != 2 for r in runs):
        sys.exit(__doc__)
    groups, syms, totals = [], [], []
    for label, path in runs:
        g, f = collections.Counter(), collections.Counter()
        n = 0
        for stack in frames(path):
            sym, dso = classify(stack)
            g[group(sym, dso)] += 1
            f[sym if not sym.startswith("@jit") else dso] += 1
            n += 1
        groups.append(g)
        syms.append(f)
        totals.append(n)
    names = [n for n, _ in GROUPS] + ["other"]
    print("| where | " + " | ".join(f"`{l}`" for l, _ in runs) + (" | difference |" if len(runs) >= 2 else ""))
    print("| --- | " + " | ".join("---:" for _ in runs) + (" | ---: |" if len(runs) >= 2 else ""))
    for name in names:
        if not any(g[name] for g in groups):
            continue
        cells = [f"{g[name]} ({100.0 * g[name] / max(t, 1):.1f} %)" for g, t in zip(groups, totals)]
        diff = f" | {groups[1][name] - groups[0][name]:+d}" if len(runs) >= 2 else ""
        print(f"| {name} | " + " | ".join(cells) + diff + " |")
    print("| **all samples** | " + " | ".join(f"**{t}**" for t in totals) + (f" | **{totals[1] - totals[0]:+d}** |" if len(runs) >= 2 else ""))
    if len(runs) >= 2:
        a, b = syms[0], syms[1]
        delta = sorted(set(a) | set(b), key=lambda k: -abs(b[k] - a[k]))[:10]
        print()
        print(f"Largest differences by function, `{runs[1][0]}` − `{runs[0][0]}` (samples): " +
              ", ".join(f"`{k}` {b[k] - a[k]:+d}" for k in delta if b[k] != a[k]) + ".")


if __name__ == "__main__":
    main()
