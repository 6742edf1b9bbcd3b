// app/report.cpp
#include "app/report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "app/conform_json.h"

namespace lockstep::app {

using Json = nlohmann::json;

namespace {

core::Status writeText(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) return core::Status::error(path + ": cannot create");
        out << text;
        if (!out.flush()) { out.close(); std::remove(tmp.c_str()); return core::Status::error(path + ": write failed"); }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) { std::remove(tmp.c_str()); return core::Status::error(path + ": cannot rename into place"); }
    return {};
}

std::string html(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '&': o += "&amp;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
        }
    }
    return o;
}

std::string xml(const std::string& s) { return html(s); }

std::string num(double v, const char* fmt = "%.3g") {
    char b[64];
    std::snprintf(b, sizeof b, fmt, v);
    return b;
}

std::string anchor(const std::string& name) { return "case-" + name; }

std::string legacyStatus(const std::string& s, std::string& match) {
    if (s == "exact" || s == "within") { match = s; return "Pass"; }
    if (s == "known") return "ExpectedFail";
    if (s == "failed") return "Fail";
    if (s == "error") return "Crash";
    return s;
}

std::string str(const Json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

std::string base64(const std::vector<std::uint8_t>& b) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string o;
    o.reserve((b.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < b.size(); i += 3) {
        const unsigned v = unsigned(b[i]) << 16 | (i + 1 < b.size() ? unsigned(b[i + 1]) << 8 : 0u) | (i + 2 < b.size() ? b[i + 2] : 0u);
        o += t[(v >> 18) & 63];
        o += t[(v >> 12) & 63];
        o += i + 1 < b.size() ? t[(v >> 6) & 63] : '=';
        o += i + 2 < b.size() ? t[v & 63] : '=';
    }
    return o;
}

Json toJson(const CaseResult& r) {
    return Json{{"name", r.name}, {"section", r.section}, {"file", r.file}, {"description", r.description}, {"status", r.status},
                {"match", r.match}, {"message", r.message}, {"tolerance", r.tolerance}, {"toleranceSource", r.toleranceSource},
                {"expected", r.expected}, {"expectedWhy", r.expectedWhy}, {"expectedSource", r.expectedSource},
                {"maxChannelDiff", {r.maxChannelDiff[0], r.maxChannelDiff[1], r.maxChannelDiff[2], r.maxChannelDiff[3]}},
                {"colorPixelsDiffering", r.colorPixelsDiffering}, {"colorPixelsFailing", r.colorPixelsFailing},
                {"maxDepthDiff", r.maxDepthDiff}, {"depthPixelsDiffering", r.depthPixelsDiffering}, {"depthPixelsFailing", r.depthPixelsFailing},
                {"probeFailures", r.probeFailures}, {"glMs", r.glMs}, {"vkMs", r.vkMs}, {"wallMs", r.wallMs}, {"attempts", r.attempts},
                {"probes", r.probes}, {"worstDepth", r.worstDepth}, {"depthSteps", r.depthSteps}, {"bisect", r.bisect}, {"caseJson", r.caseJson}, {"images", r.images}};
}

core::Status fromJson(const Json& j, const std::string& file, CaseResult& r) {
    try {
        if (!j.is_object()) throw std::runtime_error("expected an object");
        r.name = j.at("name");
        r.section = j.at("section");
        r.file = j.value("file", "");
        r.description = j.value("description", "");
        r.status = legacyStatus(j.at("status").get<std::string>(), r.match);
        if (std::find(allStatuses().begin(), allStatuses().end(), r.status) == allStatuses().end())
            throw std::runtime_error("status '" + r.status + "' of case '" + r.name + "' is not one of Pass, Fail, ExpectedFail, UnexpectedPass, Flake, Skip, Crash, Timeout");
        if (j.contains("match")) r.match = j.value("match", "");
        r.message = j.value("message", "");
        r.tolerance = j.value("tolerance", "");
        r.toleranceSource = j.value("toleranceSource", "");
        r.expected = j.value("expected", "");
        r.expectedWhy = j.value("expectedWhy", "");
        r.expectedSource = j.value("expectedSource", "");
        const auto& m = j.at("maxChannelDiff");
        for (int i = 0; i < 4; i++) r.maxChannelDiff[i] = m.at(i);
        r.colorPixelsDiffering = j.at("colorPixelsDiffering");
        r.colorPixelsFailing = j.at("colorPixelsFailing");
        r.maxDepthDiff = j.at("maxDepthDiff");
        r.depthPixelsDiffering = j.at("depthPixelsDiffering");
        r.depthPixelsFailing = j.at("depthPixelsFailing");
        r.probeFailures = j.value("probeFailures", std::vector<std::string>{});
        r.glMs = j.value("glMs", 0.0);
        r.vkMs = j.value("vkMs", 0.0);
        r.wallMs = j.value("wallMs", r.glMs + r.vkMs);
        r.attempts = j.value("attempts", Json::array());
        r.probes = j.value("probes", Json::array());
        r.worstDepth = j.value("worstDepth", Json::array());
        r.bisect = j.value("bisect", Json());
        r.depthSteps = j.value("depthSteps", Json());
        r.caseJson = j.value("caseJson", "");
        r.images = j.value("images", std::map<std::string, std::string>{});
    } catch (const std::exception& e) {
        return core::Status::error(file + ": a case result is malformed (" + e.what() + ")");
    }
    return {};
}

core::Status writeResultsJson(const Results& r, const std::string& path) {
    Json cases = Json::array();
    for (const CaseResult& c : r.cases) cases.push_back(toJson(c));
    return writeText(path, Json{{"environment", r.environment}, {"cases", cases}}.dump(1));
}

core::Status readResultsJson(const std::string& path, Results& out) {
    Json j;
    LOCKSTEP_TRY(readJsonFile(path, j));
    if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array()) return core::Status::error(path + ": not a Lockstep results.json (no \"cases\" array)");
    Results r;
    r.environment = j.value("environment", Json::object());
    if (!r.environment.is_object()) return core::Status::error(path + ": \"environment\" is not an object");
    for (std::size_t i = 0; i < j["cases"].size(); i++) {
        CaseResult cr;
        LOCKSTEP_TRY(fromJson(j["cases"][i], path + ": cases[" + std::to_string(i) + "]", cr));
        r.cases.push_back(std::move(cr));
    }
    out = std::move(r);
    return {};
}

HistoryRun historyOf(const Results& r, const std::string& file) {
    HistoryRun h;
    const Json run = r.environment.value("run", Json::object());
    h.label = str(run, "date");
    if (!str(run, "commit").empty()) h.label += " " + str(run, "commit");
    h.label += " (" + file + ")";
    for (const CaseResult& c : r.cases) h.status[c.name] = c.status;
    return h;
}

int SectionCount::failed() const {
    int n = 0;
    for (const auto& [s, k] : by) if (isFailureStatus(s)) n += k;
    return n;
}

std::map<std::string, SectionCount> countBySection(const std::vector<CaseResult>& cases) {
    std::map<std::string, SectionCount> m;
    for (const CaseResult& c : cases) {
        SectionCount& s = m[c.section];
        s.cases++;
        s.by[c.status]++;
        if (c.status == "Pass" && c.match == "exact") s.exact++;
        if (c.status == "Pass" && c.match == "within") s.within++;
    }
    return m;
}

std::string summaryTable(const std::vector<CaseResult>& cases) {
    std::ostringstream os;
    char line[256];
    const char* fmt = "%-14s %5s %5s %6s %6s %5s %5s %5s %5s %5s %5s %7s\n";
    std::snprintf(line, sizeof line, fmt, "section", "cases", "pass", "exact", "within", "xfail", "flake", "skip", "FAIL", "UPASS", "CRASH", "TIMEOUT");
    os << line;
    SectionCount total;
    auto row = [&](const std::string& name, const SectionCount& s) {
        auto n = [&](const char* k) { auto it = s.by.find(k); return std::to_string(it == s.by.end() ? 0 : it->second); };
        std::snprintf(line, sizeof line, fmt, name.c_str(), std::to_string(s.cases).c_str(), n("Pass").c_str(), std::to_string(s.exact).c_str(),
                      std::to_string(s.within).c_str(), n("ExpectedFail").c_str(), n("Flake").c_str(), n("Skip").c_str(), n("Fail").c_str(),
                      n("UnexpectedPass").c_str(), n("Crash").c_str(), n("Timeout").c_str());
        os << line;
    };
    for (const auto& [name, s] : countBySection(cases)) {
        row(name, s);
        total.cases += s.cases; total.exact += s.exact; total.within += s.within;
        for (const auto& [k, v] : s.by) total.by[k] += v;
    }
    row("all", total);
    return os.str();
}

namespace {

void imagesHtml(std::ostringstream& h, const std::map<std::string, std::string>& images, const std::string& prefix = "") {
    static const std::map<std::string, std::string> caption = {
        {"gl", "GL"}, {"vk", "Vulkan"}, {"diff", "colour |GL−VK| ×16"}, {"mask", "red: beyond tolerance"},
        {"gl-depth", "GL depth"}, {"vk-depth", "VK depth"}, {"depth-diff", "depth |GL−VK| in D24 steps (amplified, log)"}};
    h << "<div class=\"imgs\">";
    for (const char* k : {"gl", "vk", "diff", "mask", "gl-depth", "vk-depth", "depth-diff"}) {
        auto it = images.find(prefix + k);
        if (it == images.end() || it->second.empty()) continue;
        h << "<figure><img alt=\"" << k << "\" src=\"data:image/png;base64," << it->second << "\"><figcaption>" << html(caption.at(k)) << "</figcaption></figure>";
    }
    h << "</div>";
}

std::string rgba(const Json& v) {
    if (!v.is_array()) return "";
    std::string s;
    for (std::size_t i = 0; i < v.size(); i++) s += (i ? "," : "") + v[i].dump();
    return s;
}

void probesHtml(std::ostringstream& h, const Json& probes) {
    if (!probes.is_array() || probes.empty()) return;
    h << "<table class=\"small\"><tr><th>probe</th><th>at</th><th>expected</th><th>±</th><th>GL</th><th>VK</th></tr>";
    for (const Json& p : probes) {
        const bool pixel = p.value("kind", "") == "pixel";
        auto cell = [&](const char* side) {
            const bool ok = p.value(std::string(side) + "Pass", false);
            std::string v = pixel ? rgba(p.value(side, Json())) : p.value(side, Json()).dump();
            if (!pixel && p.contains(std::string(side) + "D24")) v += " (D24 " + p[std::string(side) + "D24"].dump() + ")";
            return "<td class=\"" + std::string(ok ? "ok" : "bad") + "\">" + html(v) + (ok ? " ✓" : " ✗") + "</td>";
        };
        std::string expected = pixel ? rgba(p.value("expected", Json())) : p.value("expected", Json()).dump();
        if (!pixel && p.contains("expectedD24")) expected += " (D24 " + p["expectedD24"].dump() + ")";
        h << "<tr><td>" << (pixel ? "pixel" : "depth") << "</td><td>(" << p.value("x", 0) << "," << p.value("y", 0) << ")</td><td>" << html(expected)
          << "</td><td>" << html(p.value("tolerance", Json()).dump()) << "</td>" << cell("gl") << cell("vk") << "</tr>";
    }
    h << "</table>";
}

}  // namespace

core::Status writeReport(const Results& r, const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return core::Status::error(dir + ": cannot create folder (" + ec.message() + ")");
    LOCKSTEP_TRY(writeResultsJson(r, dir + "/results.json"));

    // JUnit XML: one testsuite per section. ExpectedFail and Skip are <skipped>; Flake passes with a note.
    std::ostringstream ju;
    ju << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"lockstep conform\">\n";
    for (const auto& [section, count] : countBySection(r.cases)) {
        ju << "  <testsuite name=\"" << xml(section) << "\" tests=\"" << count.cases << "\" failures=\"" << count.failed() << "\">\n";
        for (const CaseResult& c : r.cases) {
            if (c.section != section) continue;
            ju << "    <testcase classname=\"" << xml(section) << "\" name=\"" << xml(c.name) << "\" time=\"" << c.wallMs / 1000.0 << "\">";
            if (isFailureStatus(c.status))
                ju << "<failure type=\"" << c.status << "\" message=\"" << xml(c.status + ": " + c.message) << "\">" << xml(c.tolerance) << "</failure>";
            else if (c.status == "ExpectedFail" || c.status == "Skip")
                ju << "<skipped message=\"" << xml(c.status + ": " + c.message) << "\"/>";
            else if (c.status == "Flake")
                ju << "<system-out>" << xml("Flake: " + c.message) << "</system-out>";
            ju << "</testcase>\n";
        }
        ju << "  </testsuite>\n";
    }
    ju << "</testsuites>\n";
    LOCKSTEP_TRY(writeText(dir + "/junit.xml", ju.str()));

    // A self-contained page: images inline; the essentials (run block, summary, the case table,
    // each case's section and anchor) are plain HTML; script only sorts and filters.
    const Json run = r.environment.value("run", Json::object());
    std::ostringstream h;
    h << R"HTML(<!doctype html><html><head><meta charset="utf-8"><title>Lockstep conformance</title><style>
body{font:14px system-ui,sans-serif;margin:1.5em;background:#fafafa;color:#222;max-width:1500px}
table{border-collapse:collapse}td,th{padding:2px 7px;border-bottom:1px solid #ddd;text-align:left;vertical-align:top}
table.small{font-size:12px;font-family:monospace;margin:4px 0}th{background:#eee}
.case{background:#fff;border:1px solid #ddd;border-radius:6px;margin:10px 0;padding:8px 12px}
.Pass{border-left:6px solid #2a2}.ExpectedFail,.Skip{border-left:6px solid #a6c}.Flake{border-left:6px solid #db2}
.Fail,.UnexpectedPass,.Crash,.Timeout{border-left:6px solid #d22}
td.st{font-weight:bold}td.Pass{color:#171}td.Fail,td.UnexpectedPass,td.Crash,td.Timeout{color:#c11}td.Flake{color:#a70}td.ExpectedFail,td.Skip{color:#848}
td.ok{color:#171}td.bad{color:#c11;font-weight:bold}
.imgs img{image-rendering:pixelated;width:160px;border:1px solid #ccc;margin-right:6px;background:#888}
.imgs figure{display:inline-block;margin:0 6px 0 0}.imgs figcaption{font-size:11px;color:#666;max-width:160px}
.nums{font-family:monospace;font-size:12px}.env{font-family:monospace;font-size:12px;white-space:pre-wrap}
pre{font-size:11px;background:#f4f4f4;padding:6px;max-height:300px;overflow:auto}
.hidden{display:none}button{margin-right:6px}a{color:#15c}
</style></head><body><h1>Lockstep conformance report</h1>)HTML";
    h << "<table class=\"small\">";
    auto kv = [&](const std::string& k, const std::string& v) { if (!v.empty()) h << "<tr><th>" << html(k) << "</th><td>" << html(v) << "</td></tr>"; };
    kv("date", str(run, "date"));
    kv("commit", str(run, "commit"));
    kv("command", str(run, "command"));
    if (run.contains("durationMs") && run["durationMs"].is_number()) kv("duration", num(run["durationMs"].get<double>() / 1000.0, "%.1f") + " s");
    if (r.environment.contains("shard")) kv("shard", r.environment["shard"].dump());
    if (r.environment.contains("shards")) kv("shards", std::to_string(r.environment["shards"].size()) + " merged results.json");
    if (r.environment.contains("configuration")) kv("configuration", r.environment["configuration"].dump());
    kv("baseline", str(r.environment, "baseline"));
    const Json gl = r.environment.value("gl", Json::object()), vk = r.environment.value("vk", Json::object());
    const Json mach = r.environment.value("machine", Json::object());
    if (!gl.empty()) kv("GL", str(gl, "renderer") + " — " + str(gl, "api") + " (" + str(gl, "driver") + ")");
    if (!vk.empty()) kv("Vulkan", str(vk, "renderer") + " — " + str(vk, "api") + " (" + str(vk, "driver") + ")");
    if (r.environment.contains("LP_NUM_THREADS")) kv("LP_NUM_THREADS", str(r.environment, "LP_NUM_THREADS"));
    if (!mach.empty())
        kv("machine", str(mach, "cpu") + ", " + mach.value("cpus", Json()).dump() + " CPUs, " + num(mach.value("memoryGiB", 0.0), "%.1f") + " GiB, " +
                          str(mach, "system") + ", host " + str(mach, "host"));
    if (r.environment.value("interrupted", false))
        kv("INTERRUPTED", "the run was stopped by " + str(r.environment, "interruptedBy") + "; " + std::to_string(r.environment.value("notRun", 0)) + " cases did not run");
    h << "</table>";

    // Summary by section and status.
    h << "<h2>Summary</h2><table><tr><th>section</th><th>cases</th><th>Pass (exact / within)</th>";
    for (std::size_t i = 1; i < allStatuses().size(); i++) h << "<th>" << allStatuses()[i] << "</th>";
    h << "</tr>";
    SectionCount total;
    auto srow = [&](const std::string& name, const SectionCount& s, const char* cell) {
        auto n = [&](const std::string& k) { auto it = s.by.find(k); return it == s.by.end() ? 0 : it->second; };
        h << "<tr><" << cell << ">" << html(name) << "</" << cell << "><" << cell << ">" << s.cases << "</" << cell << "><" << cell << ">" << n("Pass") << " ("
          << s.exact << " / " << s.within << ")</" << cell << ">";
        for (std::size_t i = 1; i < allStatuses().size(); i++) h << "<" << cell << ">" << n(allStatuses()[i]) << "</" << cell << ">";
        h << "</tr>";
    };
    for (const auto& [name, s] : countBySection(r.cases)) {
        srow(name, s, "td");
        total.cases += s.cases; total.exact += s.exact; total.within += s.within;
        for (const auto& [k, v] : s.by) total.by[k] += v;
    }
    srow("all", total, "th");
    h << "</table>";

    // History: what changed since the last run, then every case whose status ever changed.
    if (!r.history.empty()) {
        const HistoryRun& last = r.history.back();
        h << "<h2>Since the last run</h2><p class=\"nums\">last: " << html(last.label) << "</p><table class=\"small\"><tr><th>case</th><th>then</th><th>now</th></tr>";
        int changed = 0;
        std::set<std::string> now;
        for (const CaseResult& c : r.cases) {
            now.insert(c.name);
            auto it = last.status.find(c.name);
            const std::string then = it == last.status.end() ? "(new case)" : it->second;
            if (then == c.status) continue;
            changed++;
            h << "<tr><td><a href=\"#" << html(anchor(c.name)) << "\">" << html(c.name) << "</a></td><td>" << html(then) << "</td><td class=\"st " << c.status << "\">" << c.status << "</td></tr>";
        }
        for (const auto& [name, st] : last.status)
            if (!now.count(name)) { changed++; h << "<tr><td>" << html(name) << "</td><td>" << html(st) << "</td><td>(no longer run)</td></tr>"; }
        if (!changed) h << "<tr><td colspan=3>no case changed status</td></tr>";
        h << "</table>";
        h << "<h2>History</h2><table class=\"small\"><tr><th>case</th>";
        for (std::size_t i = 0; i < r.history.size(); i++) h << "<th title=\"" << html(r.history[i].label) << "\">run " << i + 1 << "</th>";
        h << "<th>this run</th></tr>";
        int rows = 0;
        for (const CaseResult& c : r.cases) {
            bool differs = false;
            for (const HistoryRun& hr : r.history) { auto it = hr.status.find(c.name); differs |= it == hr.status.end() || it->second != c.status; }
            if (!differs) continue;
            rows++;
            h << "<tr><td>" << html(c.name) << "</td>";
            for (const HistoryRun& hr : r.history) { auto it = hr.status.find(c.name); const std::string s = it == hr.status.end() ? "—" : it->second; h << "<td class=\"st " << s << "\">" << html(s) << "</td>"; }
            h << "<td class=\"st " << c.status << "\">" << c.status << "</td></tr>";
        }
        if (!rows) h << "<tr><td colspan=99>every case has had the same status in every run</td></tr>";
        h << "</table><p class=\"nums\">";
        for (std::size_t i = 0; i < r.history.size(); i++) h << "run " << i + 1 << ": " << html(r.history[i].label) << "<br>";
        h << "</p>";
    }

    // The compact table: every case, links to its section.
    h << "<h2>Cases</h2><p>Click a column heading to sort (needs JavaScript; the table reads without it). "
         "<button onclick=\"show('all')\">all</button><button onclick=\"show('bad')\">not Pass</button></p>"
         "<table id=\"tab\" class=\"small\"><thead><tr><th>status</th><th>case</th><th>section</th><th>max colour diff</th><th>colour px failing</th>"
         "<th>depth px differing</th><th>max depth diff</th><th>ms</th><th>attempts</th><th>message</th></tr></thead><tbody>";
    for (const CaseResult& c : r.cases) {
        const int md = std::max({c.maxChannelDiff[0], c.maxChannelDiff[1], c.maxChannelDiff[2], c.maxChannelDiff[3]});
        h << "<tr data-status=\"" << c.status << "\"><td class=\"st " << c.status << "\">" << c.status << (c.match.empty() ? "" : " (" + c.match + ")")
          << "</td><td><a href=\"#" << html(anchor(c.name)) << "\">" << html(c.name) << "</a></td><td>" << html(c.section) << "</td><td>" << md
          << "</td><td>" << c.colorPixelsFailing << "</td><td>" << c.depthPixelsDiffering << "</td><td>" << num(c.maxDepthDiff) << "</td><td>"
          << num(c.wallMs, "%.0f") << "</td><td>" << (c.attempts.is_array() ? c.attempts.size() : 0) << "</td><td>" << html(c.message.substr(0, 120))
          << (c.message.size() > 120 ? "…" : "") << "</td></tr>";
    }
    h << "</tbody></table>";

    h << "<h2>Each case</h2>";
    for (const CaseResult& c : r.cases) {
        h << "<div class=\"case " << c.status << "\" id=\"" << html(anchor(c.name)) << "\" data-status=\"" << c.status << "\"><b>" << html(c.name)
          << "</b> — <b>" << c.status << "</b>" << (c.match.empty() ? "" : " (" + c.match + ")") << " <a href=\"#" << html(anchor(c.name))
          << "\">#</a> <span style=\"color:#666\">(" << html(c.file) << ")</span><br>" << html(c.description);
        h << "<div class=\"nums\">tolerance: " << html(c.tolerance) << " [" << html(c.toleranceSource) << "]<br>colour: " << c.colorPixelsDiffering
          << " px differ, " << c.colorPixelsFailing << " beyond tolerance, max diff R" << c.maxChannelDiff[0] << " G" << c.maxChannelDiff[1] << " B"
          << c.maxChannelDiff[2] << " A" << c.maxChannelDiff[3] << "<br>depth: " << c.depthPixelsDiffering << " px differ, " << c.depthPixelsFailing
          << " beyond tolerance, max diff " << num(c.maxDepthDiff) << "<br>time: GL " << num(c.glMs) << " ms, VK " << num(c.vkMs) << " ms; all attempts "
          << num(c.wallMs, "%.0f") << " ms";
        if (!c.expected.empty()) h << "<br>baseline: " << html(c.expected) << " — " << html(c.expectedWhy) << " [" << html(c.expectedSource) << "]";
        if (!c.message.empty()) h << "<br><b>" << html(c.message) << "</b>";
        if (c.attempts.is_array() && c.attempts.size() > 1) {
            h << "<br>attempts:";
            for (std::size_t i = 0; i < c.attempts.size(); i++)
                h << " " << i + 1 << ". " << html(c.attempts[i].value("outcome", "?")) << " (" << num(c.attempts[i].value("ms", 0.0), "%.0f") << " ms)";
        }
        h << "</div>";
        imagesHtml(h, c.images);
        if (c.depthSteps.is_object()) {  // every differing depth sample, not only the worst
            h << "<div class=\"nums\"><b>depth in D24 steps:</b> " << c.depthSteps.value("pixels", 0) << " samples differ, "
              << c.depthSteps.value("aLower", 0) << " lower and " << c.depthSteps.value("aHigher", 0) << " higher on GL, at most "
              << c.depthSteps.value("maxSteps", 0) << (c.depthSteps.value("maxSteps", 0) == 1 ? " step;" : " steps;");
            const Json by = c.depthSteps.value("bySteps", Json::object());
            for (auto it = by.begin(); it != by.end(); ++it) h << " " << html(it.key()) << ": " << it.value().dump();
            h << "</div>";
        }
        if (c.worstDepth.is_array() && !c.worstDepth.empty()) {
            h << "<table class=\"small\"><tr><th>worst depth pixels (x,y)</th><th>GL D24</th><th>VK D24</th><th>difference</th></tr>";
            for (const Json& w : c.worstDepth)
                h << "<tr><td>(" << w.value("x", 0) << "," << w.value("y", 0) << ")</td><td>" << w.value("gl", 0) << "</td><td>" << w.value("vk", 0)
                  << "</td><td>" << w.value("diff", 0) << "</td></tr>";
            h << "</table>";
        }
        probesHtml(h, c.probes);
        if (c.bisect.is_object() && !c.bisect.contains("draw")) {
            h << "<div class=\"nums\"><b>bisect:</b> " << html(c.bisect.value("note", c.bisect.value("error", ""))) << "</div>";
        } else if (c.bisect.is_object()) {
            const Json& b = c.bisect;
            const int k = b.value("draw", -1);
            h << "<div class=\"nums\"><b>first divergent draw: draw " << k << " (\"" << html(b.value("name", "")) << "\", 0-based) of " << b.value("draws", 0)
              << "</b>: with draws 0.." << k << " the buffers are beyond tolerance (" << b.value("colorPixelsFailing", 0) << " colour px, max diff "
              << html(b.value("maxChannelDiff", Json()).dump()) << "; " << b.value("depthPixelsFailing", 0) << " depth px, max diff "
              << num(b.value("maxDepthDiff", 0.0)) << ")" << (k > 0 ? "; with draws 0.." + std::to_string(k - 1) + " they are within it" : "") << ".</div>";
            h << "<table class=\"small\"><tr><th>draw state (the Frame both backends were given)</th><th></th></tr>";
            const Json st = b.value("state", Json::object());
            for (auto it = st.begin(); it != st.end(); ++it) h << "<tr><td>" << html(it.key()) << "</td><td>" << html(it.value().dump()) << "</td></tr>";
            h << "</table>";
            if (b.contains("glCalls") || b.contains("vkCalls")) {
                h << "<table class=\"small\"><tr><th>GL calls for this draw (backend_gl trace)</th><th>Vulkan calls for this draw (backend_vk trace)</th></tr><tr>";
                for (const char* k : {"glCalls", "vkCalls"}) {
                    h << "<td><pre>";
                    for (const Json& line : b.value(k, Json::array())) h << html(line.is_string() ? line.get<std::string>() : line.dump()) << "\n";
                    h << "</pre></td>";
                }
                h << "</tr></table>";
            }
            std::map<std::string, std::string> bi;
            for (const char* k : {"gl", "vk", "diff", "depth-diff"}) if (b.contains("images") && b["images"].contains(k)) bi[k] = b["images"][k];
            imagesHtml(h, bi);
        }
        if (!c.caseJson.empty()) h << "<details><summary>case file</summary><pre>" << html(c.caseJson) << "</pre></details>";
        h << "</div>\n";
    }
    h << "<h2>Environment</h2><details><summary>everything the run recorded (results.json \"environment\")</summary><div class=\"env\">"
      << html(r.environment.dump(2)) << "</div></details>";
    h << R"HTML(<script>
function show(w){for(const d of document.querySelectorAll('.case, #tab tbody tr')){const s=d.dataset.status;d.classList.toggle('hidden', w==='bad' && s==='Pass');}}
document.querySelectorAll('#tab th').forEach((th,i)=>{th.style.cursor='pointer';th.onclick=()=>{const tb=document.querySelector('#tab tbody');
const rows=[...tb.rows];const dir=th.dataset.dir=th.dataset.dir==='1'?'-1':'1';const v=r=>r.cells[i].innerText;
rows.sort((a,b)=>{const x=parseFloat(v(a)),y=parseFloat(v(b));return (isNaN(x)||isNaN(y)?v(a).localeCompare(v(b)):x-y)*dir;});rows.forEach(r=>tb.appendChild(r));};});
</script></body></html>)HTML";
    return writeText(dir + "/index.html", h.str());
}

}  // namespace lockstep::app
