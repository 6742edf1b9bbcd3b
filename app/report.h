// app/report.h — conformance results: results.json, a self-contained HTML page, JUnit XML.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"

namespace lockstep::app {

// Final statuses of a case (deqp-runner's set, docs/conformance.md):
//   Pass, Fail, ExpectedFail (the baseline lists the failure), UnexpectedPass (the baseline lists a
//   failure, the case passes: update the baseline), Flake (failed, then passed on a re-run; or the
//   baseline lists it as flaky), Skip (the baseline says not to run it), Crash (no outcome: the
//   case file is malformed, a backend reported an error, or the worker process died), Timeout.
inline const std::vector<std::string>& allStatuses() {
    static const std::vector<std::string> s = {"Pass", "Fail", "ExpectedFail", "UnexpectedPass", "Flake", "Skip", "Crash", "Timeout"};
    return s;
}
// The statuses that make a run fail (exit 1).
inline bool isFailureStatus(const std::string& s) { return s == "Fail" || s == "UnexpectedPass" || s == "Crash" || s == "Timeout"; }

// One case's outcome as stored in results.json (images are base64 PNG strings).
struct CaseResult {
    std::string name, section, file, description;
    std::string status;          // one of allStatuses()
    std::string match;           // for a rendered comparison that passed: "exact" or "within" (tolerance)
    std::string message;         // error text or the reasons it failed
    std::string tolerance;       // Tolerance::describe()
    std::string toleranceSource; // "case" or "expectations: <why>"
    std::string expected, expectedWhy, expectedSource;  // the baseline's entry for this case, if any
    int maxChannelDiff[4] = {0, 0, 0, 0};
    std::size_t colorPixelsDiffering = 0, colorPixelsFailing = 0;
    double maxDepthDiff = 0.0;
    std::size_t depthPixelsDiffering = 0, depthPixelsFailing = 0;
    std::vector<std::string> probeFailures;
    double glMs = 0.0, vkMs = 0.0;  // render times of the attempt shown
    double wallMs = 0.0;            // all attempts, as the runner measured them (process start-up excluded)
    nlohmann::json attempts = nlohmann::json::array();    // [{outcome: pass|fail|crash|timeout, ms, message}]
    nlohmann::json probes = nlohmann::json::array();      // every probe, passing ones too, with expected and measured values
    nlohmann::json worstDepth = nlohmann::json::array();  // [{x, y, gl, vk, diff}] raw D24 values at the worst pixels
    nlohmann::json depthSteps;                             // null, or how the depths differ in D24 steps (bisect.h depthDiffPng; a = GL)
    nlohmann::json bisect;                                 // null, or the first draw whose buffers differ (--bisect)
    std::string caseJson;                                  // the case file's text
    std::map<std::string, std::string> images;  // gl, vk, diff, mask, gl-depth, vk-depth, depth-diff
};

// A previous run, for the history table of a report.
struct HistoryRun {
    std::string label;                          // "2026-12-17 12:00 v1.2-3-gabc (file)"
    std::map<std::string, std::string> status;  // case name -> status
};

struct Results {
    nlohmann::json environment;  // run (date, commit, command, duration), machine, drivers, shard when sharded
    std::vector<CaseResult> cases;
    std::vector<HistoryRun> history;  // older runs, oldest first (not stored in results.json)
};

nlohmann::json toJson(const CaseResult& r);
// Reads a case result; results.json of earlier versions (status exact/within/known/failed/error)
// are mapped to the statuses above.
core::Status fromJson(const nlohmann::json& j, const std::string& file, CaseResult& out);

core::Status writeResultsJson(const Results& r, const std::string& path);
core::Status readResultsJson(const std::string& path, Results& out);
// Writes index.html, results.json and junit.xml into `dir` (created if needed), each whole or not at all.
core::Status writeReport(const Results& r, const std::string& dir);
// A history entry from a results.json (label from its run block).
HistoryRun historyOf(const Results& r, const std::string& file);

std::string base64(const std::vector<std::uint8_t>& bytes);

// Per-section counts for the summary table.
struct SectionCount {
    int cases = 0, exact = 0, within = 0;
    std::map<std::string, int> by;  // status -> count
    int failed() const;             // isFailureStatus
};
std::map<std::string, SectionCount> countBySection(const std::vector<CaseResult>& cases);
std::string summaryTable(const std::vector<CaseResult>& cases);

}  // namespace lockstep::app
