// app/conform_shard.h — which shard this process runs, from an option or a CI engine's variables.
//
//   --shard I/N   0-based, explicit (a GitHub Actions matrix: --shard ${{ matrix.shard }}/N)
//   --shard gitlab   CI_NODE_INDEX (1-based) of CI_NODE_TOTAL (GitLab `parallel:`)
//   --shard k8s      JOB_COMPLETION_INDEX (0-based, Kubernetes Indexed Job) of --shard-total N or
//                    LOCKSTEP_SHARD_TOTAL (the Job's spec.completions, passed in by the manifest)
//   --shard auto     whichever of the two engines' variables is set
// Without timings, case k (in sorted file order) belongs to shard k mod N: neighbours, which are the
// same kind of case and take about as long, go to different shards. With timings (--shard-timings:
// an earlier results.json), see partitionCases.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace lockstep::app {

struct Shard {
    int index = 0, count = 1;  // 0-based
    std::string source;        // "--shard 1/3", "GitLab CI_NODE_INDEX=2 CI_NODE_TOTAL=3", ...
};

// `env` looks up a variable (nullptr when unset); `total` is --shard-total (0 = not given).
// An empty spec is "not sharded" (0 of 1). Returns false with `error` for people.
bool resolveShard(const std::string& spec, int total, const std::function<const char*(const char*)>& env, Shard& out, std::string& error);

// The shard (0..count-1) of each case, the same in every shard process given the same inputs.
// With no timing for any of `names`: interleaved, case k in shard k mod count. Otherwise greedy
// longest-first: the cases sorted by time, longest first (equal times keep selection order), each
// into the shard with the least time so far (equal loads: the lowest index); a case without a
// timing counts as the median of the known ones. Every case is in exactly one shard. `loads`, if
// given, gets each shard's expected milliseconds (empty when interleaved).
std::vector<int> partitionCases(const std::vector<std::string>& names, const std::map<std::string, double>& timingsMs, int count,
                                std::vector<double>* loads = nullptr);

// Milliseconds per case name from an earlier results.json (each case's wallMs, all its attempts;
// several files: later ones override) or a timings file {"lockstep-timings": 1, "ms": {NAME: ms}}.
// Adds to `out`; false with `error` (file, place, reason) on a bad file.
bool loadTimings(const std::string& path, std::map<std::string, double>& out, std::string& error);

}  // namespace lockstep::app
