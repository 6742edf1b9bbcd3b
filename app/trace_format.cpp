// app/trace_format.cpp — text, JSON and HTML views of recorded API calls (see trace_format.h).
#include "app/trace_format.h"

#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

namespace lockstep::app {

namespace {

const char* phaseName(core::TracePhase p) { return p == core::TracePhase::Setup ? "setup" : "frame"; }

bool startsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

// True for calls that did not reach the driver as such: those followed by depth-1 calls, and
// GLU calls (libGLU is a library over GL; an early-returning gluPerspective sends nothing).
std::vector<bool> wrappers(const core::Trace& t) {
    std::vector<bool> w(t.calls.size(), false);
    for (std::size_t i = 0; i < t.calls.size(); i++) {
        const core::TraceCall& c = t.calls[i];
        if (c.depth != 0) continue;
        w[i] = startsWith(c.name, "glu") || (i + 1 < t.calls.size() && t.calls[i + 1].depth > 0);
    }
    return w;
}

std::string truncated(const std::string& s, std::size_t max) {
    if (s.size() <= max) return s;
    return s.substr(0, max) + "... (" + std::to_string(s.size()) + " chars)";
}

// A row of a phase: the calls of one node, or frame-level calls before / after the nodes.
struct Row {
    std::string key;    // node label, or a frame-level key
    std::string title;  // how the row is headed
};

std::string rowKey(const core::Trace& t, int node, const std::string& lastNode, std::string& title) {
    if (node >= 0 && std::size_t(node) < t.nodes.size()) {
        title = "node '" + t.nodes[std::size_t(node)] + "'";
        return "n:" + t.nodes[std::size_t(node)];
    }
    if (lastNode.empty()) {
        title = "frame-level";
        return "f:";
    }
    title = "frame-level, after node '" + lastNode + "'";
    return "f:" + lastNode;
}

// Calls of `phase`, grouped per row key in order of first use (indices into t.calls).
struct Grouped {
    std::vector<Row> rows;
    std::map<std::string, std::vector<std::size_t>> calls;
};

void group(const core::Trace& t, core::TracePhase phase, Grouped& g) {
    std::string last;
    for (std::size_t i = 0; i < t.calls.size(); i++) {
        const core::TraceCall& c = t.calls[i];
        if (c.phase != phase) continue;
        std::string title;
        const std::string key = rowKey(t, c.node, last, title);
        if (c.node >= 0 && std::size_t(c.node) < t.nodes.size()) last = t.nodes[std::size_t(c.node)];
        auto it = g.calls.find(key);
        if (it == g.calls.end()) {
            g.rows.push_back(Row{key, title});
            it = g.calls.emplace(key, std::vector<std::size_t>{}).first;
        }
        it->second.push_back(i);
    }
}

struct Summary {
    long setup = 0, frame = 0, redundant = 0, received = 0;
};

Summary summarise(const core::Trace& t) {
    Summary s;
    const std::vector<bool> w = wrappers(t);
    for (std::size_t i = 0; i < t.calls.size(); i++) {
        const core::TraceCall& c = t.calls[i];
        (c.phase == core::TracePhase::Setup ? s.setup : s.frame) += 1;
        if (c.redundant) s.redundant++;
        if (!w[i]) s.received += c.repeat;
    }
    return s;
}

std::string deviceLine(const TracedApi& a) {
    return a.device.driver + " | " + a.device.renderer + " | " + a.device.api;
}

std::string htmlEscape(const std::string& s) {
    std::string o;
    o.reserve(s.size());
    for (char ch : s) {
        switch (ch) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        default: o += ch;
        }
    }
    return o;
}

}  // namespace

std::map<std::string, CallCount> receivedCounts(const core::Trace& t) {
    std::map<std::string, CallCount> out;
    const std::vector<bool> w = wrappers(t);
    for (std::size_t i = 0; i < t.calls.size(); i++) {
        if (w[i]) continue;
        const core::TraceCall& c = t.calls[i];
        (c.phase == core::TracePhase::Setup ? out[c.name].setup : out[c.name].frame) += c.repeat;
    }
    return out;
}

std::map<std::string, CallCount> wrapperCounts(const core::Trace& t) {
    std::map<std::string, CallCount> out;
    const std::vector<bool> w = wrappers(t);
    for (std::size_t i = 0; i < t.calls.size(); i++) {
        if (!w[i]) continue;
        const core::TraceCall& c = t.calls[i];
        (c.phase == core::TracePhase::Setup ? out[c.name].setup : out[c.name].frame) += c.repeat;
    }
    return out;
}

bool isStateCall(const std::string& n) {
    static const std::set<std::string> gl = {
        "glEnable", "glDisable", "glDepthFunc", "glDepthMask", "glCullFace", "glFrontFace", "glShadeModel", "glBlendFunc",
        "glAlphaFunc", "glPointSize", "glLineWidth", "glPolygonMode", "glPolygonOffset", "glMaterialfv", "glMaterialf",
        "glLightfv", "glLightf", "glLightModelfv", "glLightModeli", "glTexEnvi", "glTexParameteri", "glBindTexture",
        "glBindBuffer", "glBindFramebuffer", "glBindFramebufferEXT", "glBindRenderbuffer", "glBindRenderbufferEXT",
        "glMatrixMode", "glViewport", "glDepthRange", "glClearColor", "glClearDepth", "glColor4fv", "glNormal3f",
        "glTexCoord2f", "glPixelStorei", "glEnableClientState", "glDisableClientState"};
    return gl.count(n) > 0 || startsWith(n, "vkCmdBind") || startsWith(n, "vkCmdSet") || n == "vkCmdPushConstants";
}

bool isDrawCall(const std::string& n) {
    return n == "glBegin" || n == "glEnd" || n == "glDrawArrays" || n == "glDrawElements" || startsWith(n, "vkCmdDraw");
}

std::string formatTraceText(const TraceReport& r) {
    std::string o;
    char b[256];
    std::snprintf(b, sizeof b, "lockstep trace  %s (%s), t = %.3f s, %dx%d, %zu draws\n", r.scene.c_str(), r.source.c_str(), r.time,
                  r.width, r.height, r.draws);
    o += b;
    for (const TracedApi& a : r.apis) {
        const core::Trace& t = *a.trace;
        const Summary s = summarise(t);
        o += "\n=== " + a.title + "  " + deviceLine(a) + "\n";
        std::snprintf(b, sizeof b, "    %zu entries (%ld set-up, %ld frame), %ld calls received by the driver, %ld redundant state calls\n",
                      t.calls.size(), s.setup, s.frame, s.received, s.redundant);
        o += b;
        for (core::TracePhase phase : {core::TracePhase::Setup, core::TracePhase::Frame}) {
            o += std::string("\n--- ") + (phase == core::TracePhase::Setup ? "set-up" : "frame") + " ---\n";
            Grouped g;
            group(t, phase, g);
            if (g.rows.empty()) o += "  (none)\n";
            for (const Row& row : g.rows) {
                o += "  [" + row.title + "]\n";
                for (std::size_t i : g.calls[row.key]) {
                    const core::TraceCall& c = t.calls[i];
                    std::snprintf(b, sizeof b, "  %6zu  ", i + 1);
                    o += b;
                    o += c.depth > 0 ? "  -> " : "";
                    o += c.text;
                    if (!c.result.empty()) o += " = " + truncated(c.result, 80);
                    if (c.redundant) o += "  [redundant]";
                    o += "\n";
                }
            }
        }
        o += "\n--- calls per name (received by the driver: set-up, frame, total) ---\n";
        for (const auto& [name, n] : receivedCounts(t)) {
            std::snprintf(b, sizeof b, "  %7ld %7ld %7ld  %s\n", n.setup, n.frame, n.total(), name.c_str());
            o += b;
        }
        const auto w = wrapperCounts(t);
        if (!w.empty()) {
            o += "  issued, not received as such (the calls beneath them are counted above):\n";
            for (const auto& [name, n] : w) {
                std::snprintf(b, sizeof b, "  %7ld %7ld %7ld  %s\n", n.setup, n.frame, n.total(), name.c_str());
                o += b;
            }
        }
    }
    return o;
}

std::string formatTraceJson(const TraceReport& r) {
    using Json = nlohmann::ordered_json;
    Json apis = Json::array();
    for (const TracedApi& a : r.apis) {
        const core::Trace& t = *a.trace;
        const std::vector<bool> w = wrappers(t);
        Json calls = Json::array();
        for (std::size_t i = 0; i < t.calls.size(); i++) {
            const core::TraceCall& c = t.calls[i];
            calls.push_back(Json{{"index", i + 1}, {"text", c.text}, {"name", c.name}, {"result", c.result}, {"phase", phaseName(c.phase)},
                                 {"node", c.node}, {"depth", c.depth}, {"redundant", c.redundant}, {"repeat", c.repeat},
                                 {"received", !w[i]}, {"state", isStateCall(c.name)}});
        }
        auto counts = [](const std::map<std::string, CallCount>& m) {
            Json o = Json::object();
            for (const auto& [name, n] : m) o[name] = Json{{"setup", n.setup}, {"frame", n.frame}, {"total", n.total()}};
            return o;
        };
        const Summary s = summarise(t);
        apis.push_back(Json{{"api", a.api},
                            {"device", {{"driver", a.device.driver}, {"renderer", a.device.renderer}, {"api", a.device.api}}},
                            {"entries", t.calls.size()},
                            {"received", s.received},
                            {"redundant", s.redundant},
                            {"nodes", t.nodes},
                            {"counts", counts(receivedCounts(t))},
                            {"issuedNotReceived", counts(wrapperCounts(t))},
                            {"calls", calls}});
    }
    Json out{{"scene", r.scene}, {"source", r.source}, {"time", r.time}, {"width", r.width}, {"height", r.height}, {"draws", r.draws}, {"apis", apis}};
    return out.dump(1) + "\n";
}

std::string formatTraceHtml(const TraceReport& r) {
    std::string o;
    char b[512];
    o += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>lockstep trace " + htmlEscape(r.scene) + "</title>\n";
    o += R"(<style>
body{font:13px/1.35 system-ui,sans-serif;margin:1.5em;color:#222}
h1{font-size:1.3em} h2{font-size:1.1em;margin-top:1.6em;border-bottom:2px solid #888}
table.t{border-collapse:collapse;width:100%;table-layout:fixed}
table.t td,table.t th{border:1px solid #ccc;vertical-align:top;padding:3px 6px}
table.t th{background:#eee;text-align:left}
td.node{background:#f6f6f6;font-weight:600;width:12em;word-break:break-word}
.c{font:12px/1.3 ui-monospace,monospace;white-space:pre-wrap;word-break:break-all;padding:0 2px}
.c .i{color:#999;display:inline-block;min-width:3.5em}
.c .res{color:#06c}
.s{background:#fff3c4}
.d{font-weight:700}
.r{background:#eee;color:#888;text-decoration:line-through}
.tag{font:10px sans-serif;background:#c33;color:#fff;border-radius:3px;padding:0 4px;margin-left:6px;text-decoration:none;display:inline-block}
.k{padding-left:2.5em;color:#555;border-left:3px solid #6a6}
.k::before{content:"\21B3  GL received ";font:10px sans-serif;color:#6a6}
.counts{display:flex;gap:2em;flex-wrap:wrap}
.counts table{border-collapse:collapse} .counts td,.counts th{border:1px solid #ccc;padding:1px 6px;text-align:right}
.counts td.n{text-align:left;font-family:ui-monospace,monospace}
.legend span{margin-right:1.2em;padding:0 4px}
</style></head><body>
)";
    std::snprintf(b, sizeof b, "<h1>lockstep trace: %s</h1>\n<p>%s, t = %.3f s, %dx%d, %zu draws. ", htmlEscape(r.scene).c_str(),
                  htmlEscape(r.source).c_str(), r.time, r.width, r.height, r.draws);
    o += b;
    o += "Every call each backend made, in order, grouped by phase and scene node.</p>\n<p class=\"legend\">"
         "<span class=\"s\">state change</span><span class=\"r\">redundant state (already current in this frame)</span>"
         "<span class=\"d\">draw</span><span class=\"k\">what GL received beneath a GLU call</span></p>\n";
    for (const TracedApi& a : r.apis) {
        const Summary s = summarise(*a.trace);
        std::snprintf(b, sizeof b, "<p><b>%s</b>: %s &mdash; %zu entries (%ld set-up, %ld frame), %ld calls received, %ld redundant.</p>\n",
                      htmlEscape(a.title).c_str(), htmlEscape(deviceLine(a)).c_str(), a.trace->calls.size(), s.setup, s.frame, s.received,
                      s.redundant);
        o += b;
    }

    auto callHtml = [&](const core::Trace& t, std::size_t i) {
        const core::TraceCall& c = t.calls[i];
        std::string cls = "c";
        if (c.depth > 0) cls += " k";
        if (isStateCall(c.name)) cls += " s";
        if (isDrawCall(c.name)) cls += " d";
        if (c.redundant) cls += " r";
        std::string h = "<div class=\"" + cls + "\"><span class=\"i\">" + std::to_string(i + 1) + "</span>" + htmlEscape(c.text);
        if (!c.result.empty())
            h += "<span class=\"res\" title=\"" + htmlEscape(c.result) + "\"> = " + htmlEscape(truncated(c.result, 100)) + "</span>";
        if (c.redundant) h += "<span class=\"tag\">redundant</span>";
        return h + "</div>\n";
    };

    for (core::TracePhase phase : {core::TracePhase::Setup, core::TracePhase::Frame}) {
        o += std::string(phase == core::TracePhase::Setup ? "<h2 id=\"setup\">" : "<h2 id=\"frame\">") +
             (phase == core::TracePhase::Setup ? "Set-up (context, device, pipelines, uploads, anything kept across frames)"
                                                                      : "The frame") + "</h2>\n";
        std::vector<Grouped> g(r.apis.size());
        std::vector<Row> rows;
        std::set<std::string> seen;
        for (std::size_t k = 0; k < r.apis.size(); k++) {
            group(*r.apis[k].trace, phase, g[k]);
            for (const Row& row : g[k].rows)
                if (seen.insert(row.key).second) rows.push_back(row);
        }
        o += "<table class=\"t\"><tr><th class=\"node\">node</th>";
        for (const TracedApi& a : r.apis) o += "<th>" + htmlEscape(a.title) + "</th>";
        o += "</tr>\n";
        for (const Row& row : rows) {
            o += "<tr><td class=\"node\">" + htmlEscape(row.title) + "</td>";
            for (std::size_t k = 0; k < r.apis.size(); k++) {
                o += "<td>";
                auto it = g[k].calls.find(row.key);
                if (it != g[k].calls.end())
                    for (std::size_t i : it->second) o += callHtml(*r.apis[k].trace, i);
                o += "</td>";
            }
            o += "</tr>\n";
        }
        if (rows.empty()) o += "<tr><td colspan=\"" + std::to_string(r.apis.size() + 1) + "\">(no calls)</td></tr>\n";
        o += "</table>\n";
    }

    o += "<h2 id=\"counts\">Calls per kind (received by the driver)</h2>\n<div class=\"counts\">\n";
    for (const TracedApi& a : r.apis) {
        o += "<table><tr><th colspan=\"4\">" + htmlEscape(a.title) + "</th></tr><tr><th>call</th><th>set-up</th><th>frame</th><th>total</th></tr>\n";
        auto rowsOf = [&](const std::map<std::string, CallCount>& m) {
            for (const auto& [name, n] : m) {
                std::snprintf(b, sizeof b, "<tr><td class=\"n\">%s</td><td>%ld</td><td>%ld</td><td>%ld</td></tr>\n", htmlEscape(name).c_str(), n.setup,
                              n.frame, n.total());
                o += b;
            }
        };
        rowsOf(receivedCounts(*a.trace));
        const auto w = wrapperCounts(*a.trace);
        if (!w.empty()) {
            o += "<tr><th colspan=\"4\">issued, not received as such</th></tr>\n";
            rowsOf(w);
        }
        o += "</table>\n";
    }
    o += "</div>\n</body></html>\n";
    return o;
}

}  // namespace lockstep::app
