// app/report.h — conformance results: results.json, a self-contained HTML page, JUnit XML.
#pragma once
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/status.h"

namespace lockstep::app {

// One case's outcome as stored in results.json (images are base64 PNG strings).
struct CaseResult {
    std::string name, section, file, description;
    std::string status;          // "exact", "within", "known" (a listed defect), "failed", "error"
    std::string message;         // error text or the reasons it failed
    std::string tolerance;       // Tolerance::describe()
    std::string toleranceSource; // "case" or "expectations: <why>"
    int maxChannelDiff[4] = {0, 0, 0, 0};
    std::size_t colorPixelsDiffering = 0, colorPixelsFailing = 0;
    double maxDepthDiff = 0.0;
    std::size_t depthPixelsDiffering = 0, depthPixelsFailing = 0;
    std::vector<std::string> probeFailures;
    double glMs = 0.0, vkMs = 0.0;
    std::map<std::string, std::string> images;  // gl, vk, diff, mask, gl-depth, vk-depth
};

struct Results {
    nlohmann::json environment;  // renderer strings, versions, thread counts, shard
    std::vector<CaseResult> cases;
};

nlohmann::json toJson(const CaseResult& r);
core::Status fromJson(const nlohmann::json& j, const std::string& file, CaseResult& out);

core::Status writeResultsJson(const Results& r, const std::string& path);
core::Status readResultsJson(const std::string& path, Results& out);
// Writes index.html, results.json and junit.xml into `dir` (created if needed).
core::Status writeReport(const Results& r, const std::string& dir);

std::string base64(const std::vector<std::uint8_t>& bytes);

// Per-section counts for the summary table.
struct SectionCount { int cases = 0, exact = 0, within = 0, known = 0, failed = 0; };
std::map<std::string, SectionCount> countBySection(const std::vector<CaseResult>& cases);
std::string summaryTable(const std::vector<CaseResult>& cases);

}  // namespace lockstep::app
