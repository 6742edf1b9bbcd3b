#!/usr/bin/env python3
"""scripts/soak.py — long runs of one process whose resident memory must stay flat (docs/robustness.md, "Soak").

  soak.py viewer LOCKSTEP [--model M] [--backend gl|vk|split] [--frames N] [--size WxH] [--max-growth MIB]
      runs `LOCKSTEP view M --backend B --frames N --size WxH` (needs DISPLAY: run it under
      tests/test_viewer_xvfb.sh) and samples its VmRSS (/proc/PID/status) every 0.1 s.
      Warm-up: the first fifth of the run's samples (window, contexts, JIT). Criterion: the largest RSS of the last quarter of
      the samples after warm-up exceeds the largest RSS of the first quarter by at most MIB.
  soak.py conform LOCKSTEP --cases DIR --expectations FILE [--rounds R] [--every K] [--max-growth MIB]
      starts one conform worker (`LOCKSTEP conform --worker`, the process `lockstep conform` runs its
      cases in) and sends it every K-th case file of DIR, R times over, sampling its VmRSS after each
      case. Every answer must be a pass or a known failure. Warm-up: round 1 (pipelines, textures and
      the JIT's shaders are created once). Criterion: the largest RSS of the last round exceeds the
      largest RSS of round 2 by at most MIB (the same cases in the same order).
Prints the samples' summary and peak RSS (VmHWM, read just before the process exits); exit 0 when
flat, 1 when memory grows or a case fails, 2 on bad usage, 3 when the process fails.
"""
import argparse
import json
import os
import subprocess
import sys
import time


def status_kib(pid, name):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith(name + ":"):
                    return int(line.split()[1])
    except (FileNotFoundError, ProcessLookupError, IndexError, ValueError):
        return None
    return None


def mib(kib):
    return kib / 1024.0


def judge(label, first, last, limit, peak):
    growth = mib(last - first)
    flat = growth <= limit
    print(f"peak   RSS {mib(peak):.1f} MiB (VmHWM)")
    print(f"{'flat ' if flat else 'GROWS'}  {label}: RSS growth {growth:+.2f} MiB ({mib(first):.1f} -> {mib(last):.1f} MiB, limit {limit:.2f} MiB)")
    return flat


def viewer(a):
    cmd = [a.lockstep, "view", a.model, "--backend", a.backend, "--frames", str(a.frames), "--size", a.size]
    print("soak   " + " ".join(cmd), flush=True)
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
    samples, peak = [], 0
    while p.poll() is None:
        rss, hwm = status_kib(p.pid, "VmRSS"), status_kib(p.pid, "VmHWM")
        if rss is not None and rss > 0:
            samples.append((time.monotonic() - t0, rss))
            peak = max(peak, hwm or 0)
        time.sleep(0.1)
    secs = time.monotonic() - t0
    if p.returncode != 0:
        print(f"soak: `{' '.join(cmd)}` exited {p.returncode}", file=sys.stderr)
        return 3
    steady = samples[len(samples) // 5:]
    if len(steady) < 8:
        print(f"soak: only {len(samples)} samples in {secs:.1f} s: raise --frames", file=sys.stderr)
        return 2
    q = len(steady) // 4
    first, last = max(r for _, r in steady[:q]), max(r for _, r in steady[-q:])
    print(f"run    {a.frames} frames in {secs:.1f} s ({a.frames / secs:.0f} frames/s), {len(samples)} samples; "
          f"after warm-up {mib(steady[0][1]):.1f} MiB")
    return 0 if judge("first vs last quarter after warm-up", first, last, a.max_growth, peak) else 1


def conform(a):
    cases = sorted(os.path.join(root, f) for root, _, files in os.walk(a.cases) for f in files
                   if f.endswith(".json") and f != "expectations.json")[::a.every]
    if not cases:
        print(f"soak: no case files under {a.cases}", file=sys.stderr)
        return 2
    cmd = [a.lockstep, "conform", "--worker", "--gl-driver", a.gl_driver, "--expectations", a.expectations]
    print(f"soak   {len(cases)} cases x {a.rounds} rounds in one worker: " + " ".join(cmd), flush=True)
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)
    hello = json.loads(p.stdout.readline() or "{}")
    if hello.get("type") != "hello":
        print(f"soak: the worker did not start: {hello}", file=sys.stderr)
        return 3
    rounds, bad, peak = [], [], 0
    for r in range(a.rounds):
        rss_round = []
        for case in cases:
            p.stdin.write(f"RUN 0 {case}\n")
            line = p.stdout.readline()
            if not line:
                print(f"soak: the worker exited during {case} (round {r + 1})", file=sys.stderr)
                return 3
            ans = json.loads(line)
            if ans.get("type") != "result" or (ans.get("outcome") != "pass" and not ans.get("knownFailure")):
                bad.append(f"round {r + 1} {case}: {ans.get('outcome')} {ans.get('result', {}).get('message', ans.get('message', ''))}")
            rss_round.append(status_kib(p.pid, "VmRSS"))
            peak = max(peak, status_kib(p.pid, "VmHWM") or 0)
        rounds.append(max(rss_round))
        print(f"round  {r + 1}: {len(cases)} cases, max RSS {mib(rounds[-1]):.1f} MiB, {time.monotonic() - t0:.0f} s", flush=True)
    p.stdin.close()
    rc = p.wait()
    if rc != 0:
        print(f"soak: the worker exited {rc}", file=sys.stderr)
        return 3
    for b in bad:
        print("FAIL   " + b)
    print(f"run    {len(cases) * a.rounds} case renders in {time.monotonic() - t0:.1f} s, {len(bad)} failed")
    flat = judge(f"round 2 vs round {a.rounds}", rounds[1], rounds[-1], a.max_growth, peak)
    return 1 if bad or not flat else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="mode", required=True)
    v = sub.add_parser("viewer")
    v.add_argument("lockstep")
    v.add_argument("--model", default="desk-fan")
    v.add_argument("--backend", default="split")
    v.add_argument("--frames", type=int, default=3000)
    v.add_argument("--size", default="512x512")
    v.add_argument("--max-growth", type=float, default=4.0)
    c = sub.add_parser("conform")
    c.add_argument("lockstep")
    c.add_argument("--cases", required=True)
    c.add_argument("--expectations", required=True)
    c.add_argument("--gl-driver", default="osmesa")
    c.add_argument("--rounds", type=int, default=5)
    c.add_argument("--every", type=int, default=1)
    c.add_argument("--max-growth", type=float, default=4.0)
    a = ap.parse_args()
    if a.mode == "conform" and (a.rounds < 3 or a.every < 1):
        ap.error("--rounds must be >= 3 (round 1 is the warm-up) and --every >= 1")
    sys.exit(viewer(a) if a.mode == "viewer" else conform(a))


if __name__ == "__main__":
    main()
