#!/usr/bin/env python3
"""deploy/ as CI engines read it: the Kubernetes manifests and the GitHub Actions workflow are
well-formed YAML, shard the suite 0..N-1 the way Lockstep counts, and run deploy/run-shard.sh and
deploy/merge.sh. Then this test runs those very commands, with the variables each engine sets, as
N separate shard processes on a few cases, merges them, and checks that the merged results equal
those of a single run.   Usage: test_deploy.py LOCKSTEP_BINARY OUTPUT_DIR SOURCE_DIR"""
import json, os, shutil, subprocess, sys

import yaml

bin_, out, src = sys.argv[1:4]
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
failures = []


def check(name, cond, detail=""):
    print(("ok   " if cond else "FAIL ") + name + ("" if cond else ": " + str(detail)))
    if not cond:
        failures.append(name)


def load_all(path):
    with open(os.path.join(src, path)) as f:
        return [d for d in yaml.safe_load_all(f) if d is not None]


# --- the Kubernetes Indexed Job and the merge Job ---
docs = load_all("deploy/k8s/conform-job.yaml")
job = next(d for d in docs if d.get("kind") == "Job")
check("k8s_kinds", sorted(d["kind"] for d in docs) == ["Job", "PersistentVolumeClaim"], [d.get("kind") for d in docs])
spec = job["spec"]
n_k8s = spec["completions"]
shard_c = spec["template"]["spec"]["containers"][0]
env_k8s = {e["name"]: e["value"] for e in shard_c["env"]}
check("k8s_indexed", spec.get("completionMode") == "Indexed", spec.get("completionMode"))
check("k8s_total_is_completions", env_k8s.get("LOCKSTEP_SHARD_TOTAL") == str(n_k8s) and env_k8s.get("LOCKSTEP_SHARD") == "k8s", env_k8s)
check("k8s_restart_never", spec["template"]["spec"].get("restartPolicy") == "Never")
check("k8s_command", shard_c["command"] == ["deploy/run-shard.sh"], shard_c["command"])
merge_job = load_all("deploy/k8s/merge-job.yaml")[0]
merge_c = merge_job["spec"]["template"]["spec"]["containers"][0]
check("k8s_merge_command", merge_c["command"] == ["deploy/merge.sh"], merge_c["command"])
check("k8s_same_volume", merge_job["spec"]["template"]["spec"]["volumes"] == spec["template"]["spec"]["volumes"])
check("k8s_same_out", {e["name"]: e["value"] for e in merge_c["env"]}.get("LOCKSTEP_OUT") == env_k8s.get("LOCKSTEP_OUT"))

# --- the GitHub Actions workflow ---
wf = load_all("deploy/github/conformance.yml")[0]
shard_job, merge_wf = wf["jobs"]["shard"], wf["jobs"]["merge"]
matrix = shard_job["strategy"]["matrix"]["shard"]
run_step = next(s for s in shard_job["steps"] if s.get("name") == "Run shard")
merge_step = next(s for s in merge_wf["steps"] if s.get("name") == "Merge")
n_gh = len(matrix)
check("gh_matrix", matrix == list(range(n_gh)), matrix)
check("gh_shard_env", run_step["env"]["LOCKSTEP_SHARD"] == "${{ matrix.shard }}/%d" % n_gh, run_step["env"])
check("gh_run_command", run_step["run"] == "deploy/run-shard.sh", run_step["run"])
check("gh_merge_command", merge_step["run"] == "deploy/merge.sh", merge_step["run"])
check("gh_merge_needs_shards", merge_wf["needs"] == "shard")
check("gh_same_out", merge_step["env"]["LOCKSTEP_OUT"] == run_step["env"]["LOCKSTEP_OUT"])
uploads = [s for s in merge_wf["steps"] if str(s.get("uses", "")).startswith("actions/upload-artifact")]
check("gh_report_artifact", uploads and uploads[0]["with"]["path"] == merge_step["env"]["LOCKSTEP_OUT"] + "/report", uploads)

# --- the GitLab CI jobs ---
gl = load_all("deploy/gitlab/conformance.gitlab-ci.yml")[0]
n_gl = gl["conform"]["parallel"]
check("gitlab_shard_command", gl["conform"]["script"][-1] == "deploy/run-shard.sh" and "LOCKSTEP_SHARD" not in gl["conform"].get("variables", {}), gl["conform"]["script"])
check("gitlab_merge_command", gl["report"]["script"][-1] == "deploy/merge.sh" and gl["report"]["needs"] == ["conform"], gl["report"]["script"])
check("gitlab_same_out", gl["report"]["variables"]["LOCKSTEP_OUT"] == gl["conform"]["variables"]["LOCKSTEP_OUT"])
check("gitlab_build_like_github", [s["run"] for s in shard_job["steps"] if s.get("name") == "Build"] == [gl["conform"]["script"][1]])

# --- the Dockerfile: Debian 12, builds lockstep, runs a shard ---
docker = open(os.path.join(src, "deploy/Dockerfile")).read()
check("docker_debian12", "\nFROM debian:12\n" in docker)
check("docker_builds", "cmake --build build" in docker and "scripts/install-deps.sh" in docker)
check("docker_entrypoint", 'ENTRYPOINT ["deploy/run-shard.sh"]' in docker)

# --- run the commands as the engines would, on a few cases, and compare with one run ---
cases = os.path.join(out, "cases", "buffers")
os.makedirs(cases)
for f in ["clear_yellow", "cull_back", "cull_front", "cull_none", "depth_func_less", "depth_func_never", "depth_mask_off"]:
    shutil.copy(os.path.join(src, "tests/cases/buffers", f + ".json"), cases)
base_env = dict(os.environ, LOCKSTEP_BIN=bin_, LOCKSTEP_CASES=os.path.dirname(cases), LOCKSTEP_JOBS="1")
for v in ["CI_NODE_INDEX", "CI_NODE_TOTAL", "JOB_COMPLETION_INDEX", "LOCKSTEP_SHARD_TOTAL", "LOCKSTEP_CONFORM_TEST_HOOK"]:
    base_env.pop(v, None)


def run(cmd, env, name):
    p = subprocess.run([os.path.join(src, cmd[0])] + cmd[1:], cwd=src, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    with open(os.path.join(out, name + ".log"), "w") as f:
        f.write(p.stdout)
    return p.returncode


single = os.path.join(out, "single.json")
subprocess.run([bin_, "conform", "--quiet", "--results", single, os.path.dirname(cases)], check=False, timeout=600)
want = {c["name"]: c for c in json.load(open(single))["cases"]}
check("single_run", len(want) == 7, len(want))


def same_as_single(merged_path, name):
    got = {c["name"]: c for c in json.load(open(merged_path))["cases"]}
    keys = ["status", "match", "colorPixelsDiffering", "depthPixelsDiffering", "maxChannelDiff", "maxDepthDiff", "tolerance", "probes"]
    diff = [n for n in set(got) | set(want) if n not in got or n not in want or any(got[n][k] != want[n][k] for k in keys)]
    check(name, not diff, diff)


k8s_out = os.path.join(out, "k8s")
codes = [run(shard_c["command"], dict(base_env, **dict(env_k8s, JOB_COMPLETION_INDEX=str(i), LOCKSTEP_OUT=k8s_out)), "k8s-%d" % i) for i in range(n_k8s)]
check("k8s_shards_ran", codes == [0] * n_k8s, codes)
shards = sorted(os.listdir(k8s_out))
check("k8s_shard_folders", shards == ["shard-%d" % i for i in range(n_k8s)], shards)
code = run(merge_c["command"], dict(base_env, LOCKSTEP_OUT=k8s_out), "k8s-merge")
check("k8s_merge_ran", code == 0, code)
same_as_single(os.path.join(k8s_out, "report", "results.json"), "k8s_merged_equals_single_run")

gh_out = os.path.join(out, "github")
codes = []
for i in matrix:
    env = dict(base_env, **{k: v.replace("${{ matrix.shard }}", str(i)) for k, v in run_step["env"].items()})
    env["LOCKSTEP_OUT"] = gh_out
    codes.append(run([run_step["run"]], env, "gh-%d" % i))
check("gh_shards_ran", codes == [0] * n_gh, codes)
code = run([merge_step["run"]], dict(base_env, LOCKSTEP_OUT=gh_out), "gh-merge")
check("gh_merge_ran", code == 0, code)
same_as_single(os.path.join(gh_out, "report", "results.json"), "gh_merged_equals_single_run")
gl_out = os.path.join(out, "gitlab")
codes = [run([gl["conform"]["script"][-1]], dict(base_env, CI_NODE_INDEX=str(i + 1), CI_NODE_TOTAL=str(n_gl), LOCKSTEP_OUT=gl_out), "gitlab-%d" % i) for i in range(n_gl)]
check("gitlab_shards_ran", codes == [0] * n_gl, codes)
code = run([gl["report"]["script"][-1]], dict(base_env, LOCKSTEP_OUT=gl_out), "gitlab-merge")
check("gitlab_merge_ran", code == 0, code)
same_as_single(os.path.join(gl_out, "report", "results.json"), "gitlab_merged_equals_single_run")
for i in range(n_gl):  # GitLab's 1-based node i+1 ran the cases of Kubernetes' 0-based index i
    a = sorted(c["name"] for c in json.load(open(os.path.join(gl_out, "shard-%d" % i, "results.json")))["cases"])
    b = sorted(c["name"] for c in json.load(open(os.path.join(k8s_out, "shard-%d" % i, "results.json")))["cases"])
    check("gitlab_node_%d_is_k8s_index_%d" % (i + 1, i), a == b and a, (a, b))

# The same shards balanced by the single run's timings (LOCKSTEP_TIMINGS): still each case once, same results.
gt_out = os.path.join(out, "github-timed")
codes = []
for i in matrix:
    env = dict(base_env, **{k: v.replace("${{ matrix.shard }}", str(i)) for k, v in run_step["env"].items()})
    env.update(LOCKSTEP_OUT=gt_out, LOCKSTEP_TIMINGS=single)
    codes.append(run([run_step["run"]], env, "gh-timed-%d" % i))
check("gh_timed_shards_ran", codes == [0] * n_gh, codes)
parts = [json.load(open(os.path.join(gt_out, "shard-%d" % i, "results.json")))["environment"]["shard"]["partition"] for i in matrix]
check("gh_timed_partition", all(p.startswith("balanced by the timings of " + single) for p in parts), parts)
code = run([merge_step["run"]], dict(base_env, LOCKSTEP_OUT=gt_out), "gh-timed-merge")
check("gh_timed_merge_ran", code == 0, code)
same_as_single(os.path.join(gt_out, "report", "results.json"), "gh_timed_merged_equals_single_run")

merged_env = json.load(open(os.path.join(gh_out, "report", "results.json")))["environment"]
check("merged_names_shards", len(merged_env.get("shards", [])) == n_gh and "shard" not in merged_env, merged_env.get("shards"))

# --- deploy/suite.json's baselines: measured reasons that hold ---
suite = json.load(open(os.path.join(src, "deploy/suite.json")))
textbook = [r for r in suite["runs"] if r.get("vk-shader") == "textbook"]
check("suite_textbook_run", len(textbook) == 1 and textbook[0]["gl-driver"] == "osmesa" and textbook[0].get("baseline"), textbook)
for r in suite["runs"]:
    b = json.load(open(os.path.join(src, "deploy", r["baseline"])))
    es = [e for c in b["configurations"] for e in c["expected"]]
    placeholders = [e["case"] for e in es if "seen on" in e["why"] or "measured:" not in e["why"] or "Why:" not in e["why"]]
    check("baseline_reasons_measured_" + r["name"], es and not placeholders, placeholders[:5])


def entries_of(baseline, **match):
    b = json.load(open(os.path.join(src, "deploy", baseline)))
    return {e["case"]: e["why"] for c in b["configurations"] if all(c["match"].get(k) == v for k, v in match.items()) for e in c["expected"]}


def holds(name, args, baseline, listed, passing, **match):
    """The listed cases fail as the baseline says, with the numbers its reasons give; the others pass."""
    why = entries_of(baseline, **match)
    files = [os.path.join(src, "tests/cases", n + ".json") for n in listed + passing]
    res = os.path.join(out, name + ".json")
    code = subprocess.run([bin_, "conform", "--quiet", "--retries", "0", "--baseline", os.path.join(src, "deploy", baseline), "--results", res] + args + files,
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=600).returncode
    got = {c["name"]: c for c in json.load(open(res))["cases"]}
    bad = [n for n in listed if got[n]["status"] != "ExpectedFail"] + [n for n in passing if got[n]["status"] != "Pass"]
    for n in listed:  # the reason's numbers are this run's
        c = got[n]
        if c["colorPixelsDiffering"] and "colour: %d px differ" % c["colorPixelsDiffering"] not in why[n]:
            bad.append(n + ": colour count not in the reason")
        if (c.get("depthSteps") or {}).get("pixels") and "depth: %d px differ" % c["depthSteps"]["pixels"] not in why[n]:
            bad.append(n + ": depth count not in the reason")
    check(name, code == 0 and not bad and all(n in why for n in listed), (code, bad))


holds("textbook_baseline_holds", ["--shader", "textbook"], textbook[0]["baseline"], ["lighting/spot_exponent_0", "buffers/cull_back_box"],
      ["buffers/clear_yellow", "lighting/spot_cutoff_30"], **{"vk-shader": "textbook"})
holds("softpipe_baseline_holds", ["--gl-driver", "softpipe"], "baselines/mesa-22.3.6.json", ["buffers/cull_front", "primitives/lines_width_3", "transparency/blend_over_opaque"],
      ["buffers/clear_yellow"], **{"gl-driver": "softpipe"})
holds("zink_baseline_holds", ["--gl-driver", "zink"], "baselines/mesa-22.3.6.json", ["buffers/clear_depth_value", "primitives/submit_immediate_quads"],
      ["buffers/clear_yellow"], **{"gl-driver": "zink"})

print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
