// app/baseline.h — what a configuration is expected to do: failures, flakes and skips, with reasons.
//
// A baseline file (docs/conformance.md):
//   {"lockstep-baseline": 1,
//    "configurations": [
//      {"match": {"gl-driver": "osmesa", "mesa": "22.3.6", "LP_NUM_THREADS": "2", "renderer": "llvmpipe", "vk-shader": "exact"},
//       "expected": [{"case": "lighting/x", "status": "Fail", "why": "..."}]}]}
// A configuration applies to a run when every key of its "match" equals the run's value
// ("renderer" is a substring of the GL renderer string; a key left out matches anything). Entries
// of later configurations override earlier ones for the same case. Statuses: Fail, Crash, Timeout
// (an expected failure of that kind), Flake (the outcome is not held against the run), Skip (not run).
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/report.h"
#include "core/status.h"

namespace lockstep::app {

struct Configuration {
    std::string glDriver, mesa, threads, renderer;  // threads: LP_NUM_THREADS or "unset"
    std::string vkShader = "exact";                 // the Lockstep-VK variant: exact or textbook (--shader)
    nlohmann::json toJson() const;                  // the "match" object that names exactly this configuration
};
// From a worker's environment block (see conform_pool.h; vk.shader names the variant) and the GL driver option.
Configuration configurationOf(const nlohmann::json& environment, const std::string& glDriver);
std::string mesaVersionOf(const std::string& glApiString);  // "OpenGL 2.1 Mesa 22.3.6" -> "22.3.6"

struct BaselineEntry {
    std::string caseName, status, why;
    std::string source;  // "FILE: configurations[i].expected[j]"
};

struct Baseline {
    std::string file;
    struct Section {
        nlohmann::json match = nlohmann::json::object();
        std::vector<BaselineEntry> entries;
    };
    std::vector<Section> sections;
};

core::Status loadBaseline(const std::string& path, Baseline& out);
bool matches(const nlohmann::json& match, const Configuration& c);
// The entries that apply to `c`, by case name.
std::map<std::string, BaselineEntry> entriesFor(const Baseline& b, const Configuration& c);

// Writes `path` (whole or not at all): the configurations of `old` that do not apply to `c` (those
// that do are what the run used, and are replaced), then `c`, exactly, with what the run saw: every case that did not pass cleanly becomes an
// entry (Fail, Crash, Timeout, Flake; ExpectedFail and Skip keep their entry and reason; an
// UnexpectedPass loses its entry).
core::Status writeBaseline(const std::string& path, const Baseline& old, const Configuration& c, const std::vector<CaseResult>& cases,
                           const std::string& date);

// The final status of a case from its attempts' outcomes (pass, fail, crash, timeout) and its
// baseline entry (nullptr: none). `message` explains it for people.
std::string classify(const std::vector<std::string>& outcomes, const BaselineEntry* expected);
// Whether a case with these outcomes so far gets another attempt (at most 1 + retries in all).
bool wantsRetry(const std::vector<std::string>& outcomes, const BaselineEntry* expected, int retries);

}  // namespace lockstep::app
