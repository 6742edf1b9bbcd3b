// app/conform_shard.cpp
#include "app/conform_shard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "app/conform_json.h"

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

std::vector<int> partitionCases(const std::vector<std::string>& names, const std::map<std::string, double>& timingsMs, int count,
                                std::vector<double>* loads) {
    std::vector<int> shard(names.size(), 0);
    if (loads) loads->clear();
    if (count < 1) count = 1;
    std::vector<double> known;
    for (const std::string& n : names)
        if (auto it = timingsMs.find(n); it != timingsMs.end()) known.push_back(it->second);
    if (known.empty()) {
        for (std::size_t k = 0; k < names.size(); k++) shard[k] = int(k % std::size_t(count));
        return shard;
    }
    std::sort(known.begin(), known.end());
    const std::size_t m = known.size();
    const double median = m % 2 ? known[m / 2] : 0.5 * (known[m / 2 - 1] + known[m / 2]);
    std::vector<double> t(names.size());
    for (std::size_t k = 0; k < names.size(); k++) {
        auto it = timingsMs.find(names[k]);
        t[k] = it != timingsMs.end() ? it->second : median;
    }
    std::vector<std::size_t> order(names.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return t[a] > t[b]; });
    std::vector<double> load(std::size_t(count), 0.0);
    for (std::size_t k : order) {
        const std::size_t least = std::size_t(std::min_element(load.begin(), load.end()) - load.begin());  // the first of equal loads
        shard[k] = int(least);
        load[least] += t[k];
    }
    if (loads) *loads = load;
    return shard;
}

bool loadTimings(const std::string& path, std::map<std::string, double>& out, std::string& error) {
    nlohmann::json j;
    if (core::Status s = readJsonFile(path, j, 256u << 20); !s) { error = s.message(); return false; }
    auto number = [](const nlohmann::json& v) { return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() >= 0; };
    if (j.is_object() && j.contains("lockstep-timings")) {
        if (j["lockstep-timings"] != 1) { error = path + ": lockstep-timings: not 1 (the format version)"; return false; }
        if (!j.contains("ms") || !j["ms"].is_object()) { error = path + ": ms: missing or not an object {CASE: milliseconds}"; return false; }
        for (auto it = j["ms"].begin(); it != j["ms"].end(); ++it) {
            if (!number(it.value())) { error = path + ": ms." + it.key() + ": expected a number of milliseconds >= 0"; return false; }
            out[it.key()] = it.value().get<double>();
        }
        return true;
    }
    if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array()) {
        error = path + ": expected a results.json ({\"cases\": [...]}, from --results or --report) or {\"lockstep-timings\": 1, \"ms\": {...}}";
        return false;
    }
    for (std::size_t i = 0; i < j["cases"].size(); i++) {
        const nlohmann::json& c = j["cases"][i];
        const std::string w = path + ": cases[" + std::to_string(i) + "]";
        if (!c.is_object() || !c.contains("name") || !c["name"].is_string()) { error = w + ".name: missing or not a string"; return false; }
        if (!c.contains("wallMs")) continue;  // a case that did not run (Skip) has no time to go by
        if (!number(c["wallMs"])) { error = w + ".wallMs: expected a number of milliseconds >= 0"; return false; }
        if (c.value("status", "") == "Skip") continue;
        out[c["name"].get<std::string>()] = c["wallMs"].get<double>();
    }
    return true;
}

}  // namespace lockstep::app
