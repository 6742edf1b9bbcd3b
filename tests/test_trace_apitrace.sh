#!/usr/bin/env bash
# `lockstep trace` against apitrace: the desk fan's GL calls under EGL, captured by apitrace from
# the same process, must match Lockstep's own trace count for count per call name (calls the
# driver received: GLU calls count as what libGLU passed to GL, "glVertex4f x N" as N), and the
# matrices GL received beneath each GLU call must carry the values apitrace recorded.
# apitrace's calls after Lockstep's last traced call (the backend's destructor: glDelete*,
# eglMakeCurrent, eglDestroyContext) are not part of the traced frame and are left out.
# Exit 77 (skipped) when apitrace is not installed.
set -u
bin=$1; out=$2
if ! command -v apitrace >/dev/null 2>&1; then echo "SKIP: apitrace is not installed (apt-get install apitrace)"; exit 77; fi
rm -rf "$out"; mkdir -p "$out"
if ! apitrace trace --api egl -o "$out/fan.trace" "$bin" trace desk-fan --api gl --gl-driver egl --format json --out "$out/fan.json" >"$out/run.log" 2>&1; then
  echo "FAIL: the traced run failed"; sed 's/^/  | /' "$out/run.log"; exit 1
fi
apitrace dump --verbose --arg-names=no "$out/fan.trace" >"$out/fan.dump" 2>"$out/dump.log" || { echo "FAIL: apitrace dump"; cat "$out/dump.log"; exit 1; }
python3 - "$out/fan.json" "$out/fan.dump" <<'PY'
import json, re, sys
from collections import Counter
trace = json.load(open(sys.argv[1]))
gl = next(a for a in trace["apis"] if a["api"] == "gl")
ours = Counter({name: c["total"] for name, c in gl["counts"].items()})
calls = []  # (name, args) as apitrace recorded them
for line in open(sys.argv[2], errors="replace"):
    m = re.match(r"^(\d+) (\w+)\((.*)$", line)
    if m: calls.append((m.group(2), m.group(3)))
# Lockstep's trace ends with the readback's glGetError; what follows is the destructor.
total = sum(ours.values())
theirs = Counter(n for n, _ in calls[:total])
rest = Counter(n for n, _ in calls[total:])
bad = False
for name in sorted(set(ours) | set(theirs)):
    if ours[name] != theirs[name]:
        print(f"DIFF {name}: lockstep {ours[name]}, apitrace {theirs[name]}"); bad = True
allowed = {"glDeleteBuffers", "glDeleteTextures", "glDeleteFramebuffers", "glDeleteRenderbuffers", "eglGetCurrentContext", "eglMakeCurrent", "eglDestroyContext"}
if set(rest) - allowed:
    print("DIFF after the traced calls apitrace saw more than the destructor:", dict(rest)); bad = True
# The values GL received beneath the GLU calls (and every other matrix call), in order.
num = re.compile(r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
def values(text): return [float(x) for x in num.findall(text)]
checked = 0
for name in ("glMultMatrixd", "glMultMatrixf", "glTranslated", "glOrtho", "glFrustum"):
    mine = [c["text"][len(name):] for c in gl["calls"] if c["name"] == name]
    seen = [args for n, args in calls[:total] if n == name]
    for a, b in zip(mine, seen):
        va, vb = values(a), values(b.rsplit(")", 1)[0])
        tol = 1e-6 if name.endswith("f") else 1e-14  # apitrace prints floats to 7 significant digits, doubles to 16
        if len(va) != len(vb) or any(abs(x - y) > tol * max(1.0, abs(y)) for x, y in zip(va, vb)):
            print(f"DIFF {name} values: lockstep {a}\n                 apitrace ({b}"); bad = True
        checked += 1
received = sum(ours.values())
print(f"{'FAIL' if bad else 'ok  '} desk fan under EGL: {received} calls received by GL/EGL in Lockstep's trace, "
      f"{sum(theirs.values())} in apitrace's ({len(ours)} call names); {checked} matrix calls' values compared; "
      f"{sum(rest.values())} destructor calls after the frame left out")
sys.exit(1 if bad else 0)
PY
