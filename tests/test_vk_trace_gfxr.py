#!/usr/bin/env python3
"""The Vulkan trace is complete: `lockstep render desk-fan --backend vk --trace` is run under
GFXReconstruct's capture layer (Debian's gfxreconstruct), and every Vulkan call the capture holds
must be in vk-calls.txt as often, name by name.

Two kinds of call are compared differently, for reasons that are not Lockstep's:
  - vkEnumerate* and vkGetPhysicalDevice*: the loader and the capture layer make some of these
    themselves (the capture has more), and GFXReconstruct does not record vkEnumerateInstanceVersion
    or vkEnumerateDeviceExtensionProperties (the trace has more). They are listed, not compared.
  - teardown (vkDestroy*, vkFreeMemory and the vkDeviceWaitIdle before them): vk-calls.txt is
    written before the backend is destroyed, so the capture has them and the trace does not.
Skips (exit 77) when gfxreconstruct is not installed.
Usage: test_vk_trace_gfxr.py LOCKSTEP OUTDIR
"""
import collections, json, os, re, shutil, subprocess, sys

lockstep, out = sys.argv[1], sys.argv[2]
layer = "/usr/share/vulkan/explicit_layer.d/VkLayer_gfxreconstruct.json"
if not shutil.which("gfxrecon-convert") or not os.path.exists(layer):
    print("SKIP: gfxreconstruct is not installed (apt-get install gfxreconstruct)")
    sys.exit(77)
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
cap = os.path.join(out, "desk-fan.gfxr")
env = dict(os.environ, VK_INSTANCE_LAYERS="VK_LAYER_LUNARG_gfxreconstruct", GFXRECON_CAPTURE_FILE=cap,
           GFXRECON_CAPTURE_FILE_TIMESTAMP="false", GFXRECON_LOG_LEVEL="warning")
subprocess.run([lockstep, "render", "desk-fan", "--backend", "vk", "--trace", "--out", os.path.join(out, "render")], env=env, check=True,
               stdout=subprocess.DEVNULL)
subprocess.run(["gfxrecon-convert", "--output", os.path.join(out, "desk-fan.jsonl"), cap], check=True, stdout=subprocess.DEVNULL)

captured = collections.Counter()
for line in open(os.path.join(out, "desk-fan.jsonl")):
    f = json.loads(line).get("vkFunc")
    if f:
        captured[f["name"]] += 1
traced = collections.Counter()
for line in open(os.path.join(out, "render", "vk-calls.txt")):
    m = re.match(r"\s*\d+\s+(vk\w+)\(", line)
    if not m:
        print(f"FAIL: vk-calls.txt line not a call: {line!r}")
        sys.exit(1)
    traced[m.group(1)] += 1

def loader_level(n): return n.startswith("vkEnumerate") or n.startswith("vkGetPhysicalDevice")
def teardown(n): return n.startswith("vkDestroy") or n == "vkFreeMemory"

failures = []
for name in sorted(set(captured) | set(traced)):
    c, t = captured[name], traced[name]
    if loader_level(name):
        print(f"  (not compared) {name}: capture {c}, trace {t}")
    elif teardown(name):
        if t > c: failures.append(f"{name}: trace {t} > capture {c}")
    elif name == "vkDeviceWaitIdle":
        if c != t + 1: failures.append(f"{name}: capture {c}, trace {t} (expected trace + 1 for the teardown)")
    elif c != t:
        failures.append(f"{name}: capture {c}, trace {t}")
compared = sum(v for k, v in captured.items() if not loader_level(k) and not teardown(k))
print(f"capture: {sum(captured.values())} calls; trace: {sum(traced.values())} calls; "
      f"{compared} captured set-up and frame calls compared name by name")
if failures:
    print("FAIL: the Vulkan trace differs from GFXReconstruct's capture:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("PASS: every set-up and frame call GFXReconstruct captured is in vk-calls.txt, as often")
