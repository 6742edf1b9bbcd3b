// app/conform_shard.cpp
#include "app/conform_shard.h"

#include <cstdio>

namespace lockstep::app {

namespace {

bool integer(const char* s, int& v) {
    if (!s) return false;
    int used = 0;
    return std::sscanf(s, "%d%n", &v, &used) == 1 && s[used] == '\0';
}

}  // namespace

bool resolveShard(const std::string& spec, int total, const std::function<const char*(const char*)>& env, Shard& out, std::string& error) {
    Shard s;
    if (spec.empty()) { out = s; return true; }
    std::string mode = spec;
    if (mode == "auto") {
        if (env("CI_NODE_INDEX") || env("CI_NODE_TOTAL")) mode = "gitlab";
        else if (env("JOB_COMPLETION_INDEX")) mode = "k8s";
        else { error = "--shard auto: neither GitLab's CI_NODE_INDEX/CI_NODE_TOTAL nor Kubernetes' JOB_COMPLETION_INDEX is set"; return false; }
    }
    if (mode == "gitlab") {
        int i = 0, n = 0;
        if (!integer(env("CI_NODE_INDEX"), i) || !integer(env("CI_NODE_TOTAL"), n)) {
            error = "--shard gitlab: CI_NODE_INDEX and CI_NODE_TOTAL must both be set to integers (GitLab sets them for a job with `parallel: N`)";
            return false;
        }
        if (n < 1 || i < 1 || i > n) { error = "--shard gitlab: CI_NODE_INDEX=" + std::to_string(i) + " is not in 1.." + std::to_string(n) + " (it is 1-based)"; return false; }
        s.index = i - 1;
        s.count = n;
        s.source = "GitLab CI_NODE_INDEX=" + std::to_string(i) + " CI_NODE_TOTAL=" + std::to_string(n);
    } else if (mode == "k8s") {
        int i = 0, n = total;
        if (!integer(env("JOB_COMPLETION_INDEX"), i)) { error = "--shard k8s: JOB_COMPLETION_INDEX is not set to an integer (a Kubernetes Indexed Job sets it)"; return false; }
        std::string from = "--shard-total";
        if (n == 0) {
            from = "LOCKSTEP_SHARD_TOTAL";
            if (!integer(env("LOCKSTEP_SHARD_TOTAL"), n)) { error = "--shard k8s: give the number of shards with --shard-total N or LOCKSTEP_SHARD_TOTAL (the Job's completions)"; return false; }
        }
        if (n < 1 || i < 0 || i >= n) { error = "--shard k8s: JOB_COMPLETION_INDEX=" + std::to_string(i) + " is not in 0.." + std::to_string(n - 1) + " (it is 0-based; " + from + "=" + std::to_string(n) + ")"; return false; }
        s.index = i;
        s.count = n;
        s.source = "Kubernetes JOB_COMPLETION_INDEX=" + std::to_string(i) + " of " + std::to_string(n) + " (" + from + ")";
    } else {
        int i = 0, n = 0, used = 0;
        if (std::sscanf(spec.c_str(), "%d/%d%n", &i, &n, &used) != 2 || used != int(spec.size()) || n < 1 || i < 0 || i >= n) {
            error = "--shard '" + spec + "': expected I/N with 0 <= I < N, or gitlab, k8s or auto";
            return false;
        }
        s.index = i;
        s.count = n;
        s.source = "--shard " + spec;
    }
    out = s;
    return true;
}

}  // namespace lockstep::app
