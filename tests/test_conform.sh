#!/usr/bin/env bash
# `lockstep conform` as a conformance tester meets it: empty and malformed selections, bad JSON
# inputs, every status transition, retries, timeouts, interrupts, baselines, shards and merging.
# Usage: test_conform.sh LOCKSTEP_BINARY OUTPUT_DIR SOURCE_DIR
set -u
bin=$1; out=$2; src=$3
rm -rf "$out"; mkdir -p "$out"
fails=0; passes=0
ok() { echo "ok   $1"; passes=$((passes+1)); }
bad() { echo "FAIL $1"; [ -n "${2:-}" ] && [ -f "$2" ] && sed 's/^/  | /' "$2" | head -40; fails=$((fails+1)); }
check() {  # check NAME EXPECTED_EXIT GREP_PATTERN -- ARGS...   (10-minute guard against a hang)
  local name=$1 want=$2 pattern=$3; shift 4
  local log="$out/$name.log"
  timeout 600 "$bin" "$@" >"$log" 2>&1; local got=$?
  if [ "$got" -ne "$want" ]; then bad "$name: exit $got, wanted $want" "$log"; return 1; fi
  if [ -n "$pattern" ] && ! grep -qE -- "$pattern" "$log"; then bad "$name: output lacks /$pattern/" "$log"; return 1; fi
  ok "$name"
}
# py NAME 'python asserting on results' FILE...: the script gets the parsed files as r[0], r[1], ...
py() {
  local name=$1 code=$2; shift 2
  if python3 - "$@" >"$out/$name.py.log" 2>&1 <<PYEOF
import json, sys
r = [json.load(open(f)) for f in sys.argv[1:]]
st = [{c["name"]: c for c in x.get("cases", [])} for x in r]
$code
PYEOF
  then ok "$name"; else bad "$name" "$out/$name.py.log"; fi
}

# A small selection of real cases (4 files, about a second to render).
cases=$out/cases
mkdir -p "$cases/buffers"
for f in clear_yellow cull_back depth_func_less cull_none; do cp "$src/tests/cases/buffers/$f.json" "$cases/buffers/"; done

# --- empty and missing selections: never a green run ---
mkdir -p "$out/empty"
check empty_folder 2 "no case files .* found in .*empty" -- conform "$out/empty"
check missing_folder 2 "nowhere: file not found" -- conform "$out/nowhere"

# --- a malformed case and a duplicate name are reported; the rest still runs; the report is written ---
mal=$out/malformed; mkdir -p "$mal/buffers"; cp "$cases"/buffers/*.json "$mal/buffers/"
printf '{"name": "buffers/broken", "size": [32, 32], "clear": {"color": [1, 1, 0' > "$mal/buffers/broken.json"
cp "$cases/buffers/cull_none.json" "$mal/buffers/zz_copy_of_cull_none.json"
check malformed_runs_the_rest 1 "Crash" -- conform --report "$out/malformed-report" "$mal"
py malformed_report 'c = r[0]["cases"]
assert len(c) == 6, len(c)
crash = [x for x in c if x["status"] == "Crash"]
assert len(crash) == 2, [x["name"] for x in crash]
assert any("broken.json" in x["message"] and "cannot be read" in x["message"] for x in crash), crash
assert any("duplicate case name" in x["message"] and "buffers/cull_none" in x["message"] for x in crash), crash
assert sum(x["status"] == "Pass" for x in c) == 4' "$out/malformed-report/results.json"
[ -s "$out/malformed-report/index.html" ] && [ -s "$out/malformed-report/junit.xml" ] && ok malformed_report_files || bad malformed_report_files
check lint_malformed 2 "broken.json" -- lint "$mal"

# --- JSON inputs that must not hang or abort: overflow, a pipe, a folder, a symlink loop ---
printf '{"lockstep-baseline": 1, "configurations": [{"expected": [{"case": "x", "status": "Fail", "why": 1e999}]}]}' > "$out/overflow-baseline.json"
check baseline_overflow 2 "overflow-baseline.json:1:[0-9]+: not valid JSON \(number overflow" -- conform --baseline "$out/overflow-baseline.json" "$cases"
printf '[{"case": "buffers/cull_back", "driver": "*", "tolerance": {"channelLsb": 1e999}, "measured": "m", "why": "w"}]' > "$out/overflow-expectations.json"
check expectations_overflow 2 "overflow-expectations.json:1:[0-9]+: not valid JSON \(number overflow" -- conform --expectations "$out/overflow-expectations.json" "$cases"
printf '{"environment": {}, "cases": [{"name": "a", "section": "s", "status": "Pass", "maxDepthDiff": 1e999}]}' > "$out/overflow-results.json"
check results_overflow 2 "overflow-results.json:1:[0-9]+: not valid JSON" -- report --merge "$out/overflow-results.json" --out "$out/x"
mkfifo "$out/fifo.json"
check baseline_fifo 2 "fifo.json: not a regular file" -- conform --baseline "$out/fifo.json" "$cases"
check expectations_fifo 2 "fifo.json: not a regular file" -- conform --expectations "$out/fifo.json" "$cases"
check results_fifo 2 "fifo.json: not a regular file" -- report --merge "$out/fifo.json" --out "$out/x"
check results_folder 2 "empty: is a folder" -- report --merge "$out/empty" --out "$out/x"
loop=$out/loop; mkdir -p "$loop"; cp "$cases/buffers/cull_none.json" "$loop/"; ln -s b.json "$loop/a.json"; ln -s a.json "$loop/b.json"
check symlink_loop 2 "loop/(a|b)\.json: symbolic link loop" -- conform "$loop"
check case_fifo 2 "fifo.json: is a named pipe \(FIFO\), not a regular file" -- conform "$out/fifo.json"
check case_symlink_loop 2 "loop/a.json: symbolic link loop \(Too many levels of symbolic links\)" -- conform "$loop/a.json"
check suite_fifo 2 "fifo.json: not a regular file" -- conform --suite "$out/fifo.json"

# --- every status: Pass, Fail, ExpectedFail, UnexpectedPass, Flake, Skip, Crash, Timeout ---
st=$out/statuses; mkdir -p "$st/buffers"
for f in clear_yellow cull_back depth_func_less cull_none cull_front depth_func_never depth_func_always depth_func_equal depth_mask_off; do cp "$src/tests/cases/buffers/$f.json" "$st/buffers/"; done
cat > "$out/baseline.json" <<'JSON'
{"lockstep-baseline": 1,
 "configurations": [
  {"match": {"gl-driver": "osmesa"},
   "expected": [
    {"case": "buffers/cull_back", "status": "Fail", "why": "a known failure (forced by the test hook)"},
    {"case": "buffers/cull_none", "status": "Fail", "why": "listed as failing, but it passes"},
    {"case": "buffers/depth_func_less", "status": "Skip", "why": "not run in this configuration"},
    {"case": "buffers/depth_mask_off", "status": "Flake", "why": "listed as flaky: fails every time here, not held against the run"}]},
  {"match": {"gl-driver": "egl"},
   "expected": [{"case": "buffers/clear_yellow", "status": "Skip", "why": "another configuration: must not apply"}]}]}
JSON
export LOCKSTEP_CONFORM_TEST_HOOK="fail:buffers/cull_back,fail:buffers/cull_front,fail-once:buffers/depth_func_never,crash:buffers/depth_func_always,hang:buffers/depth_func_equal,fail:buffers/depth_mask_off"
check statuses 1 "UnexpectedPass" -- conform --jobs 2 --retries 1 --timeout 3 --baseline "$out/baseline.json" --results "$out/statuses.json" "$st"
py status_transitions 'c = st[0]
want = {"buffers/clear_yellow": "Pass", "buffers/cull_back": "ExpectedFail", "buffers/cull_none": "UnexpectedPass",
        "buffers/depth_func_less": "Skip", "buffers/cull_front": "Fail", "buffers/depth_func_never": "Flake",
        "buffers/depth_func_always": "Crash", "buffers/depth_func_equal": "Timeout", "buffers/depth_mask_off": "Flake"}
got = {k: v["status"] for k, v in c.items()}
assert got == want, got
att = {k: [a["outcome"] for a in v["attempts"]] for k, v in c.items()}
assert att["buffers/depth_func_never"] == ["fail", "pass"], att
assert att["buffers/cull_front"] == ["fail", "fail"], att          # retried once, failed again
assert att["buffers/cull_back"] == ["fail"], att                   # an expected failure runs once
assert att["buffers/depth_func_less"] == [], att                   # skipped: not run
assert att["buffers/depth_func_always"] == ["crash", "crash"], att
assert att["buffers/depth_func_equal"] == ["timeout", "timeout"], att
assert "signal 6" in c["buffers/depth_func_always"]["message"], c["buffers/depth_func_always"]["message"]
assert "--timeout" in c["buffers/depth_func_equal"]["message"]
assert c["buffers/cull_back"]["expectedSource"].endswith("configurations[0].expected[0]")
assert r[0]["environment"]["configuration"]["gl-driver"] == "osmesa"
assert "shard" not in r[0]["environment"]' "$out/statuses.json"
# --update-baseline writes what the run saw; with it the same run is green.
check update_baseline 1 "baseline: wrote" -- conform --retries 1 --timeout 3 --baseline "$out/baseline.json" --update-baseline "$out/updated.json" "$st"
py updated_baseline 'b = r[0]["configurations"]
assert len(b) == 2, b                                               # the egl one kept; the osmesa one this run used is replaced
mine = {e["case"]: e["status"] for e in b[-1]["expected"]}
assert mine == {"buffers/cull_back": "Fail", "buffers/depth_func_less": "Skip", "buffers/cull_front": "Fail", "buffers/depth_func_never": "Flake",
                "buffers/depth_func_always": "Crash", "buffers/depth_func_equal": "Timeout", "buffers/depth_mask_off": "Flake"}, mine
assert b[-1]["match"]["gl-driver"] == "osmesa" and b[-1]["match"]["mesa"] != "unknown"' "$out/updated.json"
check with_updated_baseline 0 "" -- conform --retries 1 --timeout 3 --baseline "$out/updated.json" --results "$out/statuses2.json" "$st"
py updated_statuses 'got = {k: v["status"] for k, v in st[0].items()}
assert got["buffers/cull_front"] == "ExpectedFail" and got["buffers/depth_func_always"] == "ExpectedFail" and got["buffers/depth_func_equal"] == "ExpectedFail", got' "$out/statuses2.json"
# A baseline Fail that crashes is reported as the Crash it is.
echo '{"lockstep-baseline":1,"configurations":[{"expected":[{"case":"buffers/cull_none","status":"Fail","why":"w"}]}]}' > "$out/fail-baseline.json"
LOCKSTEP_CONFORM_TEST_HOOK="crash:buffers/cull_none" "$bin" conform --retries 0 --baseline "$out/fail-baseline.json" --results "$out/other-kind.json" "$cases" >"$out/other-kind.log" 2>&1
py expected_fail_other_kind 'c = st[0]["buffers/cull_none"]
assert c["status"] == "Crash" and "the baseline expects Fail, got Crash" in c["message"], (c["status"], c["message"])' "$out/other-kind.json"
# expectations.json "known-failure" entries act as a baseline Fail.
echo '[{"case": "buffers/cull_none", "status": "known-failure", "measured": "m", "why": "a known defect"}]' > "$out/known.json"
LOCKSTEP_CONFORM_TEST_HOOK="fail:buffers/cull_none" "$bin" conform --expectations "$out/known.json" --results "$out/known-fail.json" "$cases" >"$out/known-fail.log" 2>&1
LOCKSTEP_CONFORM_TEST_HOOK="fail:buffers/cull_none" "$bin" conform --expectations "$out/known.json" --update-baseline "$out/known-baseline.json" "$cases" >"$out/known-update.log" 2>&1
py known_failure_not_copied 'assert r[0]["configurations"][-1]["expected"] == [], r[0]' "$out/known-baseline.json"
"$bin" conform --expectations "$out/known.json" --results "$out/known-pass.json" "$cases" >"$out/known-pass.log" 2>&1
py known_failure_entries 'assert st[0]["buffers/cull_none"]["status"] == "ExpectedFail" and "a known defect" in st[0]["buffers/cull_none"]["message"]
assert st[1]["buffers/cull_none"]["status"] == "UnexpectedPass", st[1]["buffers/cull_none"]["status"]' "$out/known-fail.json" "$out/known-pass.json"
unset LOCKSTEP_CONFORM_TEST_HOOK
echo '{"lockstep-baseline":1,"configurations":[{"expected":[{"case":"a","status":"Broken","why":"w"}]}]}' > "$out/bad-status.json"
check baseline_bad_status 2 "bad-status.json: configurations\[0\].expected\[0\].status: 'Broken' is not one of" -- conform --baseline "$out/bad-status.json" "$cases"

# --- an interrupted run writes what it has, whole ---
cp "$out/updated.json" "$out/kept.json"
LOCKSTEP_CONFORM_TEST_HOOK="hang:buffers/clear_yellow" timeout 120 "$bin" conform --jobs 2 --timeout 100 --report "$out/interrupted" --update-baseline "$out/kept.json" "$cases" >"$out/interrupt.log" 2>&1 &
pid=$!
for i in $(seq 1 100); do grep -q "cases, 0 failed\|cull_none" "$out/interrupt.log" 2>/dev/null && break; sleep 0.2; done
sleep 3; kill -INT $pid; wait $pid; code=$?
if [ "$code" -eq 130 ] && grep -q "interrupted by SIGINT" "$out/interrupt.log"; then ok interrupt_exit; else bad "interrupt_exit: exit $code" "$out/interrupt.log"; fi
py interrupt_results 'e = r[0]["environment"]
assert e["interrupted"] is True and e["interruptedBy"] == "SIGINT", e
names = [c["name"] for c in r[0]["cases"]]
assert "buffers/clear_yellow" not in names and len(names) == 3 and e["notRun"] == 1, (names, e["notRun"])' "$out/interrupted/results.json"
ls "$out/interrupted" | grep -q tmp && bad interrupt_no_temp_files || ok interrupt_no_temp_files
check merge_interrupted 1 "incomplete: SIGINT .* was interrupted \(1 cases did not run\)" -- report --merge "$out/interrupted/results.json" --out "$out/merged-interrupted"
grep -q "INTERRUPTED" "$out/merged-interrupted/index.html" && ok merge_keeps_interrupted || bad merge_keeps_interrupted
cmp -s "$out/kept.json" "$out/updated.json" && grep -q "update-baseline: not written" "$out/interrupt.log" && ok interrupt_keeps_baseline || bad interrupt_keeps_baseline "$out/interrupt.log"

LOCKSTEP_CONFORM_TEST_HOOK="hang:buffers/clear_yellow" timeout 120 "$bin" conform --timeout 100 --results "$out/term.json" "$cases" >"$out/term.log" 2>&1 &
pid=$!
sleep 4; kill -TERM $pid; wait $pid; code=$?
[ "$code" -eq 143 ] && python3 -c 'import json,sys; e=json.load(open(sys.argv[1]))["environment"]; assert e["interruptedBy"] == "SIGTERM"' "$out/term.json" &&
  ok interrupt_sigterm || bad "interrupt_sigterm: exit $code" "$out/term.log"

# --- shards: 1-based GitLab, 0-based Kubernetes and an explicit I/N give the same partition ---
for i in 0 1 2; do
  CI_NODE_INDEX=$((i+1)) CI_NODE_TOTAL=3 "$bin" conform --list --shard gitlab "$src/tests/cases" >"$out/gitlab-$i.txt" 2>&1
  JOB_COMPLETION_INDEX=$i "$bin" conform --list --shard k8s --shard-total 3 "$src/tests/cases" >"$out/k8s-$i.txt" 2>&1
  JOB_COMPLETION_INDEX=$i LOCKSTEP_SHARD_TOTAL=3 "$bin" conform --list --shard auto "$src/tests/cases" >"$out/auto-$i.txt" 2>&1
  "$bin" conform --list --shard $i/3 "$src/tests/cases" >"$out/explicit-$i.txt" 2>&1
  if cmp -s "$out/gitlab-$i.txt" "$out/explicit-$i.txt" && cmp -s "$out/k8s-$i.txt" "$out/explicit-$i.txt" && cmp -s "$out/auto-$i.txt" "$out/explicit-$i.txt" && [ -s "$out/explicit-$i.txt" ]; then
    ok "shard_conventions_$i"; else bad "shard_conventions_$i" "$out/gitlab-$i.txt"; fi
done
"$bin" conform --list "$src/tests/cases" >"$out/all.txt"
if [ "$(cat "$out"/explicit-*.txt | sort)" = "$(sort "$out/all.txt")" ] && [ "$(cat "$out"/explicit-*.txt | wc -l)" -eq "$(wc -l <"$out/all.txt")" ]; then
  ok shard_partition; else bad shard_partition; fi
check shard_gitlab_unset 2 "CI_NODE_INDEX and CI_NODE_TOTAL must both be set" -- conform --list --shard gitlab "$cases"
CI_NODE_INDEX=0 CI_NODE_TOTAL=3 "$bin" conform --list --shard gitlab "$cases" >"$out/g0.log" 2>&1; [ $? -eq 2 ] && grep -q "1-based" "$out/g0.log" && ok shard_gitlab_zero || bad shard_gitlab_zero "$out/g0.log"
JOB_COMPLETION_INDEX=0 "$bin" conform --list --shard k8s "$cases" >"$out/k0.log" 2>&1; [ $? -eq 2 ] && grep -q -- "--shard-total N or LOCKSTEP_SHARD_TOTAL" "$out/k0.log" && ok shard_k8s_total || bad shard_k8s_total "$out/k0.log"
check shard_bad 2 "expected I/N" -- conform --shard 3/3 "$cases"

# --- shards balanced by timings: a partition, deterministic, the CI conventions agree, more even than interleaving ---
# Skewed timings: every 4th case (in sorted order) is slow, so interleaving into 4 shards gives shard 0 all of them.
python3 - "$out/all.txt" "$out/timings.json" <<'PY'
import json, sys
names = [l.split("\t")[0] for l in open(sys.argv[1]) if l.strip()]
json.dump({"lockstep-timings": 1, "ms": {n: (900.0 if k % 4 == 0 else 20.0 + k % 7) for k, n in enumerate(names)}}, open(sys.argv[2], "w"))
PY
for i in 0 1 2 3; do
  "$bin" conform --list --shard $i/4 --shard-timings "$out/timings.json" "$src/tests/cases" >"$out/timed-$i.txt" 2>"$out/timed-$i.err"
  "$bin" conform --list --shard $i/4 --shard-timings "$out/timings.json" "$src/tests/cases" >"$out/timed-again-$i.txt" 2>/dev/null
  CI_NODE_INDEX=$((i+1)) CI_NODE_TOTAL=4 "$bin" conform --list --shard gitlab --shard-timings "$out/timings.json" "$src/tests/cases" >"$out/timed-gitlab-$i.txt" 2>/dev/null
  JOB_COMPLETION_INDEX=$i "$bin" conform --list --shard k8s --shard-total 4 --shard-timings "$out/timings.json" "$src/tests/cases" >"$out/timed-k8s-$i.txt" 2>/dev/null
  "$bin" conform --list --shard $i/4 "$src/tests/cases" >"$out/interleaved-$i.txt" 2>/dev/null
  if cmp -s "$out/timed-$i.txt" "$out/timed-again-$i.txt" && cmp -s "$out/timed-$i.txt" "$out/timed-gitlab-$i.txt" && cmp -s "$out/timed-$i.txt" "$out/timed-k8s-$i.txt" && [ -s "$out/timed-$i.txt" ]; then
    ok "shard_timings_conventions_$i"; else bad "shard_timings_conventions_$i" "$out/timed-$i.err"; fi
done
if python3 - "$out/timings.json" "$out/timed" "$out/interleaved" >"$out/shard_timings_balanced.py.log" 2>&1 <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["ms"]
def shards(prefix):
    return [[l.split("\t")[0] for l in open("%s-%d.txt" % (prefix, i)) if l.strip()] for i in range(4)]
timed, inter = shards(sys.argv[2]), shards(sys.argv[3])
every = sorted(n for s in timed for n in s)
assert every == sorted(t) and len(every) == len(set(every)), "not a partition"   # each case exactly once
load = lambda parts: [sum(t[n] for n in s) for s in parts]
lt, li = load(timed), load(inter)
print("timed", lt, "interleaved", li)
assert max(lt) < 0.8 * max(li), (lt, li)
assert max(lt) - min(lt) <= max(t.values()), lt                                  # within one case of each other
PY
then ok shard_timings_balanced; else bad shard_timings_balanced "$out/shard_timings_balanced.py.log"; fi
grep -q "shards by timings (ms): " "$out/timed-0.err" && ok shard_timings_loads_printed || bad shard_timings_loads_printed "$out/timed-0.err"
echo '{"lockstep-timings": 1, "ms": {"buffers/cull_back": "slow"}}' > "$out/bad-timings.json"
check shard_timings_bad 2 "bad-timings.json: ms.buffers/cull_back: expected a number of milliseconds" -- conform --list --shard 0/2 --shard-timings "$out/bad-timings.json" "$cases"
echo '{"lockstep-timings": 1, "ms": {"other/case": 5}}' > "$out/unrelated-timings.json"
check shard_timings_unrelated 0 "none of the 4 selected cases has a time" -- conform --list --shard 0/2 --shard-timings "$out/unrelated-timings.json" "$cases"

# --- the report: run block, anchors, probes (passing ones too), depth differences, first divergent draw ---
# softpipe's depth differs from lavapipe's by one D24 step on cull_front's second quad: a real difference to look at.
one=$out/one; mkdir -p "$one/buffers"; cp "$src/tests/cases/buffers/cull_front.json" "$src/tests/cases/buffers/clear_yellow.json" "$one/buffers/"
check bisect_softpipe 1 "Fail +buffers/cull_front: depth beyond tolerance" -- conform --gl-driver softpipe --bisect --report "$out/one-report" "$one"
py report_case_details 'c = st[0]["buffers/cull_front"]
b = c["bisect"]
assert b["draw"] == 1 and b["name"] == "cw" and b["draws"] == 2, b.get("draw")
assert "glCullFace(GL_FRONT)" in b["glCalls"] and any(x.startswith("vkCmdDraw") for x in b["vkCalls"]), (b["glCalls"], b["vkCalls"])
assert b["state"]["cull"] == "GL_FRONT" and "depth-diff" in b["images"]
w = c["worstDepth"]
assert len(w) == 8 and all(x["diff"] == abs(x["gl"] - x["vk"]) >= 1 for x in w), w
assert "depth-diff" in c["images"] and c["depthPixelsDiffering"] > 0
d = c["depthSteps"]   # softpipe truncates z to D24 where lavapipe rounds: every differing sample is one step lower on GL
assert d["pixels"] == c["depthPixelsDiffering"] == d["aLower"] and d["aHigher"] == 0 and d["maxSteps"] == 1 and d["bySteps"] == {"1": d["pixels"]}, d
assert st[0]["buffers/clear_yellow"]["depthSteps"] is None
p = st[0]["buffers/clear_yellow"]["probes"]
assert len(p) == 2 and all(x["glPass"] and x["vkPass"] for x in p), p             # passing probes are kept
assert p[0]["gl"] == [255, 255, 0, 255] and p[1]["expectedD24"] == 16777215, p
e = r[0]["environment"]
assert e["run"]["commit"] not in ("", "unknown") and "conform --gl-driver softpipe --bisect" in e["run"]["command"], e["run"]
assert e["run"]["date"].endswith("Z") and e["run"]["durationMs"] > 0 and c["wallMs"] > 0 and e["machine"]["cpus"] >= 1
assert e["gl"]["renderer"] == "softpipe" and "shard" not in e' "$out/one-report/results.json"
html=$out/one-report/index.html
grep -q 'id="case-buffers/cull_front"' "$html" && grep -q 'href="#case-buffers/cull_front"' "$html" && grep -q "first divergent draw: draw 1" "$html" &&
  grep -q "worst depth pixels" "$html" && grep -qE "depth in D24 steps:</b> [0-9]+ samples differ, [0-9]+ lower and 0 higher on GL, at most 1 step;" "$html" && grep -q "<th>commit</th>" "$html" && grep -q "case file</summary>" "$html" && ok report_html || bad report_html
check sharded_env 0 "" -- conform --shard 0/2 --results "$out/shard0.json" "$one"
check sharded_timed_env 0 "" -- conform --shard 1/2 --shard-timings "$out/statuses.json" --results "$out/shard1-timed.json" "$one"
py sharded_env_block 'assert r[0]["environment"]["shard"] == {"index": 0, "count": 2, "source": "--shard 0/2", "partition": "interleaved (case k in shard k mod N)"}, r[0]["environment"]["shard"]
p = r[1]["environment"]["shard"]["partition"]
assert p.startswith("balanced by the timings of ") and "statuses.json (2 of 2 cases timed" in p, p' "$out/shard0.json" "$out/shard1-timed.json"
check merge_missing_shard 1 "incomplete: shards 1 of 2 \(0-based\) are missing" -- report --merge "$out/shard0.json" --out "$out/merged-missing"
# History: what changed since the last run.
check history 1 "report:" -- report --merge "$out/statuses.json" --history "$out/statuses2.json" --out "$out/history-report"
grep -q "Since the last run" "$out/history-report/index.html" && grep -A3 'href="#case-buffers/cull_front">buffers/cull_front</a></td><td>ExpectedFail</td>' "$out/history-report/index.html" | grep -q ">Fail<" &&
  ok history_changes || bad history_changes

# --- a suite: several runs with their own environment, baseline and result prefix; the renderer check ---
mesa=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["environment"]["configuration"]["mesa"])' "$out/statuses.json")
cat > "$out/suite.json" <<JSON
{"lockstep-suite": 1, "cases": ["one"], "retries": 0,
 "runs": [
  {"name": "llvmpipe-t1", "gl-driver": "osmesa", "env": {"LP_NUM_THREADS": "1"}, "expect": {"renderer": "llvmpipe", "mesa": "$mesa"}},
  {"name": "llvmpipe-t2", "gl-driver": "osmesa", "env": {"LP_NUM_THREADS": "2"}, "expect": {"renderer": "llvmpipe", "mesa": "$mesa"}},
  {"name": "softpipe", "gl-driver": "softpipe", "baseline": "softpipe-baseline.json", "prefix": "sp", "expect": {"renderer": "softpipe"}},
  {"name": "wrong-mesa", "gl-driver": "osmesa", "expect": {"mesa": "0.0"}}]}
JSON
cat > "$out/softpipe-baseline.json" <<'JSON'
{"lockstep-baseline": 1, "configurations": [{"match": {"gl-driver": "softpipe"},
  "expected": [{"case": "buffers/cull_front", "status": "Fail", "why": "softpipe rounds depth one D24 step differently from lavapipe"}]}]}
JSON
check suite 3 "wrong-mesa +3 +did not run" -- conform --suite "$out/suite.json" --suite-out "$out/suite-out"
grep -q "renderer check: expected Mesa 0.0" "$out/suite.log" && ok suite_renderer_check || bad suite_renderer_check "$out/suite.log"
py suite_runs 'a, b, s, summary = r
assert a["environment"]["LP_NUM_THREADS"] == "1" and b["environment"]["LP_NUM_THREADS"] == "2", (a["environment"]["LP_NUM_THREADS"], b["environment"]["LP_NUM_THREADS"])
assert {c["status"] for c in a["cases"]} == {"Pass"} and a["environment"]["gl"]["renderer"].startswith("llvmpipe")
sp = {c["name"]: c["status"] for c in s["cases"]}
assert sp == {"buffers/cull_front": "ExpectedFail", "buffers/clear_yellow": "Pass"}, sp
assert s["environment"]["baseline"].endswith("softpipe-baseline.json")
assert [x["exit"] for x in summary["runs"]] == [0, 0, 0, 3], summary' "$out/suite-out/llvmpipe-t1/results.json" "$out/suite-out/llvmpipe-t2/results.json" "$out/suite-out/sp/results.json" "$out/suite-out/suite.json"
echo '{"lockstep-suite": 1, "runs": [{"name": "a b", "cases": ["x"]}]}' > "$out/bad-suite.json"
check suite_bad_name 2 "bad-suite.json: runs\[0\].name: missing or not a word" -- conform --suite "$out/bad-suite.json"
# Lockstep-VK variants: the same GL driver against the exact and the textbook shader, each with its own baseline and prefix.
vkc=$out/vk-variants/lighting; mkdir -p "$vkc"; cp "$src/tests/cases/lighting/spot_exponent_0.json" "$src/tests/cases/lighting/spot_cutoff_30.json" "$vkc/"
cat > "$out/vk-variants/textbook-baseline.json" <<'JSON'
{"lockstep-baseline": 1, "configurations": [{"match": {"gl-driver": "osmesa", "vk-shader": "textbook"},
  "expected": [{"case": "lighting/spot_exponent_0", "status": "Fail", "why": "a vertex on the spot cone's edge rounds inside the cone in the textbook shader"}]},
  {"match": {"vk-shader": "exact"}, "expected": [{"case": "lighting/spot_cutoff_30", "status": "Skip", "why": "applies to the exact run only"}]}]}
JSON
cat > "$out/vk-variants/suite.json" <<'JSON'
{"lockstep-suite": 1, "cases": ["lighting"], "retries": 0,
 "runs": [
  {"name": "vk-exact", "gl-driver": "osmesa", "baseline": "textbook-baseline.json", "prefix": "exact", "expect": {"renderer": "llvmpipe"}},
  {"name": "vk-textbook", "gl-driver": "osmesa", "vk-shader": "textbook", "baseline": "textbook-baseline.json", "prefix": "textbook", "expect": {"renderer": "llvmpipe"}}]}
JSON
check suite_vk_variants 0 "vk-textbook +0 +ExpectedFail 1  Pass 1" -- conform --suite "$out/vk-variants/suite.json" --suite-out "$out/vk-variants/out"
py suite_vk_variant_results 'e, t, summary = r
assert {c["name"]: c["status"] for c in e["cases"]} == {"lighting/spot_exponent_0": "Pass", "lighting/spot_cutoff_30": "Skip"}, [(c["name"], c["status"]) for c in e["cases"]]
assert {c["name"]: c["status"] for c in t["cases"]} == {"lighting/spot_exponent_0": "ExpectedFail", "lighting/spot_cutoff_30": "Pass"}, [(c["name"], c["status"]) for c in t["cases"]]
assert e["environment"]["vk"]["shader"] == "exact" and t["environment"]["vk"]["shader"] == "textbook"
assert t["environment"]["configuration"]["vk-shader"] == "textbook" and e["environment"]["configuration"]["vk-shader"] == "exact"
sp = {c["name"]: c for c in t["cases"]}["lighting/spot_exponent_0"]
assert sp["maxChannelDiff"][0] > 100 and "spot cone" in sp["message"], sp["message"]
assert [(x["name"], x["vk-shader"]) for x in summary["runs"]] == [("vk-exact", "exact"), ("vk-textbook", "textbook")], summary' \
  "$out/vk-variants/out/exact/results.json" "$out/vk-variants/out/textbook/results.json" "$out/vk-variants/out/suite.json"
echo '{"lockstep-suite": 1, "runs": [{"name": "a", "vk-shader": "fast", "cases": ["x"]}]}' > "$out/bad-vk-suite.json"
check suite_bad_vk_shader 2 'bad-vk-suite.json: runs\[0\].vk-shader: expected "exact"' -- conform --suite "$out/bad-vk-suite.json"

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
