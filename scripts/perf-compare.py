#!/usr/bin/env python3
"""Sorts the samples of `perf record -g` runs into where the time goes in Mesa, side by side.

    scripts/perf-compare.py LABEL=perf.data [LABEL=perf.data ...]

Needs Mesa with symbols (scripts/build-mesa-symbols.sh): each sample is filed by the function it
was taken in; a sample in LLVM-generated code ([JIT], no symbols) is filed by the first named
function below it on the stack: lp_rast_shade_* calls the fragment shader (with its depth test,
blend and colour write), the draw module's llvm_pipeline_* calls the vertex shader (with fetch,
clip test and viewport). Prints a Markdown table: samples per group and run (all runs of one table
are meant to have the same repetitions of the same frames at the same sampling rate, so samples
compare like time), then the largest differences by function between the first two runs.
"""
import collections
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
    ("Lockstep (incl. readback conversion)", lambda s, d: "lockstep" in d),
    ("libc (memcpy, malloc, ...)", lambda s, d: "libc" in d),
    ("kernel (page faults, wake-ups)", lambda s, d: "kernel" in d),
]


def frames(path):
    """Yields each sample's stack as [(symbol, dso)], innermost first."""
    out = subprocess.run(["perf", "script", "-i", path, "-F", "ip,sym,dso"], capture_output=True, text=True, check=True).stdout
    cur = []
    for line in out.splitlines() + [""]:
        line = line.strip()
        if not line:
            if cur:
                yield cur
            cur = []
            continue
        parts = line.split(None, 1)
        rest = parts[1] if len(parts) > 1 else ""
        dso = rest[rest.rfind("(") + 1:-1] if rest.endswith(")") else ""
        sym = (rest[:rest.rfind("(")] if rest.endswith(")") else rest).strip().split("+0x")[0]
        cur.append((sym, dso))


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


def main():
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
