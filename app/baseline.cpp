// app/baseline.cpp
#include "app/baseline.h"

#include <algorithm>
#include <regex>
#include <set>

#include "app/conform_json.h"

namespace lockstep::app {

using Json = nlohmann::json;

namespace {

const std::set<std::string> kMatchKeys = {"gl-driver", "mesa", "LP_NUM_THREADS", "renderer", "vk-shader"};
const std::set<std::string> kEntryStatuses = {"Fail", "Crash", "Timeout", "Flake", "Skip"};

std::string outcomeStatus(const std::string& outcome) {
    if (outcome == "pass") return "Pass";
    if (outcome == "fail") return "Fail";
    if (outcome == "crash") return "Crash";
    return "Timeout";
}

}  // namespace

Json Configuration::toJson() const {
    return Json{{"gl-driver", glDriver}, {"mesa", mesa}, {"LP_NUM_THREADS", threads}, {"renderer", renderer}, {"vk-shader", vkShader}};
}

std::string mesaVersionOf(const std::string& api) {
    static const std::regex re("Mesa ([0-9][0-9A-Za-z.\\-]*)");
    std::smatch m;
    return std::regex_search(api, m, re) ? m[1].str() : std::string("unknown");
}

Configuration configurationOf(const Json& env, const std::string& glDriver) {
    Configuration c;
    c.glDriver = glDriver;
    const Json gl = env.value("gl", Json::object());
    c.mesa = mesaVersionOf(gl.value("api", ""));
    c.renderer = gl.value("renderer", "");
    c.vkShader = env.value("vk", Json::object()).value("shader", "exact");
    c.threads = env.value("LP_NUM_THREADS", "(unset)");
    if (c.threads == "(unset)") c.threads = "unset";
    return c;
}

core::Status loadBaseline(const std::string& path, Baseline& out) {
    Json j;
    LOCKSTEP_TRY(readJsonFile(path, j, 64u << 20));
    auto bad = [&](const std::string& where, const std::string& why) { return core::Status::error(path + ": " + where + ": " + why); };
    if (!j.is_object()) return bad("top level", "expected an object {\"lockstep-baseline\": 1, \"configurations\": [...]}");
    for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "lockstep-baseline" && it.key() != "configurations") return bad(it.key(), "unknown key (expected lockstep-baseline, configurations)");
    if (!j.contains("lockstep-baseline") || j["lockstep-baseline"] != 1) return bad("lockstep-baseline", "missing or not 1 (the format version)");
    if (!j.contains("configurations") || !j["configurations"].is_array()) return bad("configurations", "missing or not an array");
    Baseline b;
    b.file = path;
    std::set<std::string> seen;
    for (std::size_t i = 0; i < j["configurations"].size(); i++) {
        const Json& cj = j["configurations"][i];
        const std::string where = "configurations[" + std::to_string(i) + "]";
        if (!cj.is_object()) return bad(where, "expected an object {match, expected}");
        for (auto it = cj.begin(); it != cj.end(); ++it)
            if (it.key() != "match" && it.key() != "expected") return bad(where + "." + it.key(), "unknown key (expected match, expected)");
        Baseline::Section s;
        if (cj.contains("match")) {
            if (!cj["match"].is_object()) return bad(where + ".match", "expected an object");
            for (auto it = cj["match"].begin(); it != cj["match"].end(); ++it) {
                if (!kMatchKeys.count(it.key())) return bad(where + ".match." + it.key(), "unknown key (expected gl-driver, mesa, LP_NUM_THREADS, renderer, vk-shader)");
                if (!it.value().is_string()) return bad(where + ".match." + it.key(), "expected a string");
            }
            s.match = cj["match"];
        }
        const Json list = cj.value("expected", Json::array());
        if (!list.is_array()) return bad(where + ".expected", "expected an array");
        for (std::size_t k = 0; k < list.size(); k++) {
            const std::string ew = where + ".expected[" + std::to_string(k) + "]";
            const Json& e = list[k];
            if (!e.is_object()) return bad(ew, "expected an object {case, status, why}");
            for (auto it = e.begin(); it != e.end(); ++it)
                if (it.key() != "case" && it.key() != "status" && it.key() != "why") return bad(ew + "." + it.key(), "unknown key (expected case, status, why)");
            for (const char* key : {"case", "status", "why"})
                if (!e.contains(key) || !e[key].is_string() || e[key].get<std::string>().empty()) return bad(ew + "." + key, "missing or not a non-empty string");
            BaselineEntry be{e["case"], e["status"], e["why"], path + ": " + ew};
            if (!kEntryStatuses.count(be.status)) return bad(ew + ".status", "'" + be.status + "' is not one of Fail, Crash, Timeout, Flake, Skip");
            s.entries.push_back(be);
        }
        b.sections.push_back(std::move(s));
    }
    out = std::move(b);
    return {};
}

bool matches(const Json& match, const Configuration& c) {
    for (auto it = match.begin(); it != match.end(); ++it) {
        const std::string v = it.value().get<std::string>();
        if (it.key() == "gl-driver" && v != c.glDriver) return false;
        if (it.key() == "mesa" && v != c.mesa) return false;
        if (it.key() == "LP_NUM_THREADS" && v != c.threads) return false;
        if (it.key() == "renderer" && c.renderer.find(v) == std::string::npos) return false;
        if (it.key() == "vk-shader" && v != c.vkShader) return false;
    }
    return true;
}

std::map<std::string, BaselineEntry> entriesFor(const Baseline& b, const Configuration& c) {
    std::map<std::string, BaselineEntry> m;
    for (const auto& s : b.sections)
        if (matches(s.match, c))
            for (const auto& e : s.entries) m[e.caseName] = e;
    return m;
}

core::Status writeBaseline(const std::string& path, const Baseline& old, const Configuration& c, const std::vector<CaseResult>& cases,
                           const std::string& date) {
    Json configs = Json::array();
    const Json mine = c.toJson();
    for (const auto& s : old.sections) {
        if (matches(s.match, c)) continue;  // what this run used is replaced by what it saw
        Json list = Json::array();
        for (const auto& e : s.entries) list.push_back(Json{{"case", e.caseName}, {"status", e.status}, {"why", e.why}});
        configs.push_back(Json{{"match", s.match}, {"expected", list}});
    }
    Json list = Json::array();
    for (const CaseResult& r : cases) {
        std::string status, why;
        if (r.status == "ExpectedFail" || r.status == "Skip") {
            if (r.expectedSource.size() >= 13 && r.expectedSource.compare(r.expectedSource.size() - 13, 13, "known-failure") == 0) continue;  // stays in expectations.json
            status = r.expected;
            why = r.expectedWhy;
        }
        else if (r.status == "Flake") { status = "Flake"; why = r.expected == "Flake" ? r.expectedWhy : "seen flaky on " + date + " (" + r.message + ")"; }
        else if (r.status == "Fail" || r.status == "Crash" || r.status == "Timeout") { status = r.status; why = "seen on " + date + ": " + r.message; }
        else continue;  // Pass, UnexpectedPass
        if (status.empty()) continue;
        if (why.size() > 400) why = why.substr(0, 400) + "…";
        list.push_back(Json{{"case", r.name}, {"status", status}, {"why", why}});
    }
    configs.push_back(Json{{"match", mine}, {"expected", list}});
    const std::string text = Json{{"lockstep-baseline", 1}, {"configurations", configs}}.dump(2) + "\n";
    const std::string tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) return core::Status::error(path + ": cannot create");
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    if (std::fclose(f) != 0 || !ok) { std::remove(tmp.c_str()); return core::Status::error(path + ": write failed"); }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) { std::remove(tmp.c_str()); return core::Status::error(path + ": cannot rename into place"); }
    return {};
}

std::string classify(const std::vector<std::string>& outcomes, const BaselineEntry* expected) {
    if (expected && expected->status == "Skip") return "Skip";
    if (outcomes.empty()) return "Crash";
    const bool anyPass = std::find(outcomes.begin(), outcomes.end(), "pass") != outcomes.end();
    if (expected && expected->status == "Flake") return outcomes.front() == "pass" ? "Pass" : "Flake";
    if (expected) {  // an expected Fail, Crash or Timeout
        if (outcomes.front() == "pass") return "UnexpectedPass";
        const std::string got = outcomeStatus(outcomes.front());
        return got == expected->status ? "ExpectedFail" : got;
    }
    if (outcomes.front() == "pass") return "Pass";
    return anyPass ? "Flake" : outcomeStatus(outcomes.front());
}

bool wantsRetry(const std::vector<std::string>& outcomes, const BaselineEntry* expected, int retries) {
    if (outcomes.empty()) return true;
    if (expected && expected->status != "Flake") return false;  // an expected failure runs once
    if (std::find(outcomes.begin(), outcomes.end(), "pass") != outcomes.end()) return false;
    return int(outcomes.size()) <= retries;
}

}  // namespace lockstep::app
