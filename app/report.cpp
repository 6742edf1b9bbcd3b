// app/report.cpp
#include "app/report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace lockstep::app {

using Json = nlohmann::json;

namespace {

core::Status writeText(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) return core::Status::error(path + ": cannot create");
        out << text;
        if (!out.flush()) { std::remove(tmp.c_str()); return core::Status::error(path + ": write failed"); }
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
                {"message", r.message}, {"tolerance", r.tolerance}, {"toleranceSource", r.toleranceSource},
                {"maxChannelDiff", {r.maxChannelDiff[0], r.maxChannelDiff[1], r.maxChannelDiff[2], r.maxChannelDiff[3]}},
                {"colorPixelsDiffering", r.colorPixelsDiffering}, {"colorPixelsFailing", r.colorPixelsFailing},
                {"maxDepthDiff", r.maxDepthDiff}, {"depthPixelsDiffering", r.depthPixelsDiffering}, {"depthPixelsFailing", r.depthPixelsFailing},
                {"probeFailures", r.probeFailures}, {"glMs", r.glMs}, {"vkMs", r.vkMs}, {"images", r.images}};
}

core::Status fromJson(const Json& j, const std::string& file, CaseResult& r) {
    try {
        r.name = j.at("name");
        r.section = j.at("section");
        r.file = j.value("file", "");
        r.description = j.value("description", "");
        r.status = j.at("status");
        r.message = j.value("message", "");
        r.tolerance = j.value("tolerance", "");
        r.toleranceSource = j.value("toleranceSource", "");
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
    std::ifstream in(path);
    if (!in) return core::Status::error(path + ": cannot open");
    Json j;
    try {
        j = Json::parse(in);
    } catch (const Json::parse_error& e) {
        return core::Status::error(path + ": not valid JSON at byte " + std::to_string(e.byte));
    }
    if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array()) return core::Status::error(path + ": not a Lockstep results.json (no \"cases\" array)");
    Results r;
    r.environment = j.value("environment", Json::object());
    for (const Json& c : j["cases"]) {
        CaseResult cr;
        LOCKSTEP_TRY(fromJson(c, path, cr));
        r.cases.push_back(std::move(cr));
    }
    out = std::move(r);
    return {};
}

std::map<std::string, SectionCount> countBySection(const std::vector<CaseResult>& cases) {
    std::map<std::string, SectionCount> m;
    for (const CaseResult& c : cases) {
        SectionCount& s = m[c.section];
        s.cases++;
        if (c.status == "exact") s.exact++;
        else if (c.status == "within") s.within++;
        else if (c.status == "known") s.known++;
        else s.failed++;
    }
    return m;
}

std::string summaryTable(const std::vector<CaseResult>& cases) {
    std::ostringstream os;
    char line[160];
    std::snprintf(line, sizeof line, "%-16s %6s %6s %7s %7s %7s\n", "section", "cases", "exact", "within", "known", "failed");
    os << line;
    SectionCount total;
    for (const auto& [name, s] : countBySection(cases)) {
        std::snprintf(line, sizeof line, "%-16s %6d %6d %7d %7d %7d\n", name.c_str(), s.cases, s.exact, s.within, s.known, s.failed);
        os << line;
        total.cases += s.cases; total.exact += s.exact; total.within += s.within; total.known += s.known; total.failed += s.failed;
    }
    std::snprintf(line, sizeof line, "%-16s %6d %6d %7d %7d %7d\n", "all", total.cases, total.exact, total.within, total.known, total.failed);
    os << line;
    return os.str();
}

core::Status writeReport(const Results& r, const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return core::Status::error(dir + ": cannot create folder (" + ec.message() + ")");
    LOCKSTEP_TRY(writeResultsJson(r, dir + "/results.json"));

    // JUnit XML: one testsuite per section.
    std::ostringstream ju;
    ju << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"lockstep conform\">\n";
    for (const auto& [section, count] : countBySection(r.cases)) {
        ju << "  <testsuite name=\"" << xml(section) << "\" tests=\"" << count.cases << "\" failures=\"" << count.failed << "\">\n";
        for (const CaseResult& c : r.cases) {
            if (c.section != section) continue;
            ju << "    <testcase classname=\"" << xml(section) << "\" name=\"" << xml(c.name) << "\" time=\"" << (c.glMs + c.vkMs) / 1000.0 << "\">";
            if (c.status == "failed" || c.status == "error")
                ju << "<failure message=\"" << xml(c.message) << "\">" << xml(c.tolerance) << "</failure>";
            else if (c.status == "known")
                ju << "<skipped message=\"" << xml(c.message) << "\"/>";
            ju << "</testcase>\n";
        }
        ju << "  </testsuite>\n";
    }
    ju << "</testsuites>\n";
    LOCKSTEP_TRY(writeText(dir + "/junit.xml", ju.str()));

    // A self-contained page: images inline, a filter, the environment.
    std::ostringstream h;
    h << R"HTML(<!doctype html><html><head><meta charset="utf-8"><title>Lockstep conformance</title><style>
body{font:14px system-ui,sans-serif;margin:1.5em;background:#fafafa;color:#222}
table{border-collapse:collapse}td,th{padding:3px 8px;border-bottom:1px solid #ddd;text-align:left;vertical-align:top}
.case{background:#fff;border:1px solid #ddd;border-radius:6px;margin:10px 0;padding:8px 12px}
.exact{border-left:6px solid #2a2}.within{border-left:6px solid #db2}.known{border-left:6px solid #a6c}.failed,.error{border-left:6px solid #d22}
.imgs img{image-rendering:pixelated;width:160px;border:1px solid #ccc;margin-right:6px;background:#888}
.imgs figure{display:inline-block;margin:0 6px 0 0}.imgs figcaption{font-size:11px;color:#666}
.nums{font-family:monospace;font-size:12px}.env{font-family:monospace;font-size:12px;white-space:pre-wrap}
.hidden{display:none}button{margin-right:6px}
</style></head><body><h1>Lockstep conformance report</h1>)HTML";
    h << "<h2>Summary</h2><table><tr><th>section</th><th>cases</th><th>exact</th><th>within tolerance</th><th>known failures</th><th>failed</th></tr>";
    SectionCount total;
    for (const auto& [name, s] : countBySection(r.cases)) {
        h << "<tr><td>" << html(name) << "</td><td>" << s.cases << "</td><td>" << s.exact << "</td><td>" << s.within << "</td><td>" << s.known << "</td><td>" << s.failed << "</td></tr>";
        total.cases += s.cases; total.exact += s.exact; total.within += s.within; total.known += s.known; total.failed += s.failed;
    }
    h << "<tr><th>all</th><th>" << total.cases << "</th><th>" << total.exact << "</th><th>" << total.within << "</th><th>" << total.known << "</th><th>" << total.failed << "</th></tr></table>";
    h << "<h2>Environment</h2><div class=\"env\">" << html(r.environment.dump(2)) << "</div>";
    h << R"HTML(<h2>Cases</h2><p><button onclick="show('all')">all</button><button onclick="show('bad')">failures only</button>
<button onclick="show('inexact')">not exact</button></p><div id="cases">)HTML";
    for (const CaseResult& c : r.cases) {
        h << "<div class=\"case " << html(c.status) << "\" data-status=\"" << html(c.status) << "\"><b>" << html(c.name) << "</b> — "
          << html(c.status) << " <span style=\"color:#666\">(" << html(c.file) << ")</span><br>" << html(c.description);
        h << "<div class=\"nums\">tolerance: " << html(c.tolerance) << " [" << html(c.toleranceSource) << "]<br>colour: " << c.colorPixelsDiffering
          << " px differ, " << c.colorPixelsFailing << " beyond tolerance, max diff R" << c.maxChannelDiff[0] << " G" << c.maxChannelDiff[1] << " B"
          << c.maxChannelDiff[2] << " A" << c.maxChannelDiff[3] << "<br>depth: " << c.depthPixelsDiffering << " px differ, " << c.depthPixelsFailing
          << " beyond tolerance, max diff " << c.maxDepthDiff << "<br>time: GL " << c.glMs << " ms, VK " << c.vkMs << " ms";
        if (!c.message.empty()) h << "<br><b>" << html(c.message) << "</b>";
        for (const std::string& p : c.probeFailures) h << "<br>probe: " << html(p);
        h << "</div><div class=\"imgs\">";
        for (const char* k : {"gl", "vk", "diff", "mask", "gl-depth", "vk-depth"}) {
            auto it = c.images.find(k);
            if (it == c.images.end()) continue;
            h << "<figure><img alt=\"" << k << "\" src=\"data:image/png;base64," << it->second << "\"><figcaption>" << k << "</figcaption></figure>";
        }
        h << "</div></div>\n";
    }
    h << R"HTML(</div><script>
function show(w){for(const d of document.querySelectorAll('.case')){const s=d.dataset.status;
d.classList.toggle('hidden', w==='bad' ? !(s==='failed'||s==='error'||s==='known') : w==='inexact' ? s==='exact' : false);}}
</script></body></html>)HTML";
    return writeText(dir + "/index.html", h.str());
}

}  // namespace lockstep::app
