#!/usr/bin/env python3
"""`lockstep bench` children and perf's control fifos (LOCKSTEP_PERF_CONTROL, app/cmd_bench.cpp).

This script plays perf's part (`perf record --control fifo:CTL,ACK -D -1`): it reads the commands,
answers each with perf 6.1's "ack\\n\\0", and notes which process was rendering by the child's name
(/proc/PID/comm of every `lockstep` child whose events it would enable). Checks:
  - every timed draw() is bracketed: enable, disable, enable, disable ..., and nothing else;
  - warm-up repetitions are not profiled: 2 configurations x 3 repetitions = 6 windows, with 2 warm-up
    repetitions each not among them;
  - each child names itself after its configuration (scripts/perf-frames.py tells them apart by it);
  - the run's results are whole (no error);
  - a malformed LOCKSTEP_PERF_CONTROL, or fifos no perf reads, is a clear error of the child, not a hang.
Usage: test_bench_perf_control.py LOCKSTEP OUT_DIR
"""
import json
import os
import subprocess
import sys
import threading

lockstep, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
ctl, ack = os.path.join(out, "ctl"), os.path.join(out, "ack")
for f in (ctl, ack):
    if os.path.exists(f):
        os.unlink(f)
    os.mkfifo(f)
errors = []
commands = []


parent = [None]  # the pid of the `lockstep bench` this script runs (other benches may run beside it)


def children_names():
    names = set()
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                argv = f.read().split(b"\0")
            if ppid == parent[0] and b"--child" in argv:
                with open(f"/proc/{pid}/comm") as f:
                    names.add((argv[argv.index(b"--child") + 1].decode(), f.read().strip()))
        except OSError:
            pass
    return names


def fake_perf(stop):
    c = os.open(ctl, os.O_RDWR)  # as perf does: no writer needed to open it
    a = os.open(ack, os.O_RDWR)
    buf = b""
    while not stop.is_set():
        chunk = os.read(c, 64)
        if not chunk:
            break
        buf += chunk
        while b"\n" in buf:
            line, buf = buf.split(b"\n", 1)
            cmd = line.decode()
            if cmd == "quit-test":
                return
            commands.append(cmd)
            if cmd == "enable":
                names.update(children_names())
            os.write(a, b"ack\n\0")


names = set()
stop = threading.Event()
t = threading.Thread(target=fake_perf, args=(stop,), daemon=True)
t.start()
env = dict(os.environ, LOCKSTEP_PERF_CONTROL=f"{ctl},{ack}")
proc = subprocess.Popen([lockstep, "bench", "--workloads", "model/hammer", "--configs", "osmesa-model,vk", "--threads", "2",
                         "--model-reps", "3", "--warmup", "2", "--processes", "1", "--no-plots", "--out", out],
                        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
parent[0] = proc.pid
stdout, stderr = proc.communicate(timeout=300)
run = subprocess.CompletedProcess(proc.args, proc.returncode, stdout, stderr)
with open(ctl, "w") as f:
    f.write("quit-test\n")
t.join(10)
if run.returncode != 0:
    errors.append(f"lockstep bench exited {run.returncode}: {run.stderr[-2000:]}")
if commands != ["enable", "disable"] * 6:
    errors.append(f"expected 6 enable/disable pairs (2 configurations x 3 timed repetitions), got {commands}")
for config, comm in sorted(names):
    if comm != config[:15]:
        errors.append(f"the child of {config} is named '{comm}'")
if {c for c, _ in names} != {"osmesa-model", "vk"}:
    errors.append(f"children seen while profiling: {sorted(names)}")
r = json.load(open(os.path.join(out, "results.json")))
for x in r["results"]:
    if "error" in x or x["draw"]["n"] != 3:
        errors.append(f"{x['config']} / {x['workload']}: {x.get('error', x['draw'])}")

# A malformed variable: the child says what is wrong and the run reports it.
bad = subprocess.run([lockstep, "bench", "--workloads", "model/hammer", "--configs", "vk", "--threads", "2", "--model-reps", "1",
                      "--warmup", "0", "--processes", "1", "--no-plots", "--out", os.path.join(out, "bad")],
                     env=dict(os.environ, LOCKSTEP_PERF_CONTROL="no-comma"), capture_output=True, text=True, timeout=120)
said = bad.stdout + bad.stderr
if bad.returncode == 0 or "LOCKSTEP_PERF_CONTROL must be CTL_FIFO,ACK_FIFO" not in said:
    errors.append(f"malformed LOCKSTEP_PERF_CONTROL: exit {bad.returncode}, said: {said[-1500:]}")

# Fifos nobody reads (no perf): an error at once, not a hang.
lonely_ctl, lonely_ack = os.path.join(out, "lonely-ctl"), os.path.join(out, "lonely-ack")
for f in (lonely_ctl, lonely_ack):
    if os.path.exists(f):
        os.unlink(f)
    os.mkfifo(f)
lonely = subprocess.run([lockstep, "bench", "--workloads", "model/hammer", "--configs", "vk", "--threads", "2", "--model-reps", "1",
                         "--warmup", "0", "--processes", "1", "--no-plots", "--timeout", "60", "--out", os.path.join(out, "lonely")],
                        env=dict(os.environ, LOCKSTEP_PERF_CONTROL=f"{lonely_ctl},{lonely_ack}"), capture_output=True, text=True,
                        timeout=120)
said = lonely.stdout + lonely.stderr
if lonely.returncode == 0 or "is perf record --control reading it?" not in said:
    errors.append(f"fifos nobody reads: exit {lonely.returncode}, said: {said[-1500:]}")

if errors:
    print("\n".join(errors))
    sys.exit(1)
print(f"perf control: {len(commands) // 2} profiled draws, children {sorted(names)}; malformed variable and unread fifos reported")
