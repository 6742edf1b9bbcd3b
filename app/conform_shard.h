// app/conform_shard.h — which shard this process runs, from an option or a CI engine's variables.
//
//   --shard I/N   0-based, explicit (a GitHub Actions matrix: --shard ${{ matrix.shard }}/N)
//   --shard gitlab   CI_NODE_INDEX (1-based) of CI_NODE_TOTAL (GitLab `parallel:`)
//   --shard k8s      JOB_COMPLETION_INDEX (0-based, Kubernetes Indexed Job) of --shard-total N or
//                    LOCKSTEP_SHARD_TOTAL (the Job's spec.completions, passed in by the manifest)
//   --shard auto     whichever of the two engines' variables is set
// Case k (in sorted file order) belongs to shard k mod N: neighbours, which are the same kind of
// case and take about as long, go to different shards, so the shards take about equal time.
#pragma once
#include <functional>
#include <string>

namespace lockstep::app {

struct Shard {
    int index = 0, count = 1;  // 0-based
    std::string source;        // "--shard 1/3", "GitLab CI_NODE_INDEX=2 CI_NODE_TOTAL=3", ...
};

// `env` looks up a variable (nullptr when unset); `total` is --shard-total (0 = not given).
// An empty spec is "not sharded" (0 of 1). Returns false with `error` for people.
bool resolveShard(const std::string& spec, int total, const std::function<const char*(const char*)>& env, Shard& out, std::string& error);

}  // namespace lockstep::app
