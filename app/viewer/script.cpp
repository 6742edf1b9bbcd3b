// app/viewer/script.cpp — parsing and replaying viewer scripts.
#include "app/viewer/script.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace lockstep::app::viewer {

using core::Status;

namespace {

bool number(const std::string& s, double& v) {
    try {
        std::size_t used = 0;
        v = std::stod(s, &used);
        return used == s.size();
    } catch (const std::exception&) {
        return false;
    }
}

glm::dvec3 axisOf(const std::string& a) {
    return a == "x" ? glm::dvec3(1, 0, 0) : a == "y" ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
}

struct VerbSpec {
    const char* verb;
    int args;
};
const VerbSpec kVerbs[] = {{"key", 1}, {"hold", 2}, {"control", 2}, {"time", 1}, {"play", 0}, {"pause", 0},
                           {"speed", 1}, {"turn", 3}, {"move", 3}, {"orbit", 2}, {"projection", 1},
                           {"screenshot", 1}, {"quit", 0}, {"drag", 5}, {"swap", 1}, {"resize", 2},
                           {"minimise", 0}, {"restore", 0}};

// Applies a drag line to `st` (also used to check it while parsing).
Status drag(const std::vector<std::string>& a, ViewState& st) {
    std::vector<double> n;
    for (std::size_t i = 2; i < a.size(); i++) {
        double v = 0;
        if (i == 2 && (a[0] == "material" || a[0] == "light")) continue;  // PNAME
        if (!number(a[i], v)) return Status::error("'" + a[i] + "' is not a number");
        n.push_back(v);
    }
    if (a[0] == "op") return st.dragOp(a[1], int(n[0]), int(n[1]), n[2]);
    if (a[0] == "material") return st.dragMaterial(a[1], a[2], int(n[0]), n[1]);
    if (a[0] == "light") {
        double i = 0;
        if (!number(a[1], i)) return Status::error("'" + a[1] + "' is not a light number");
        return st.dragLight(int(i), a[2], int(n[0]), n[1]);
    }
    return Status::error("drag '" + a[0] + "': expected op, material or light");
}

}  // namespace

Status parseScript(const std::string& text, const std::string& file, const core::Scene& scene, Script& out) {
    Script s;
    std::istringstream in(text);
    std::string raw;
    int lineNo = 0;
    while (std::getline(in, raw)) {
        lineNo++;
        if (const auto hash = raw.find('#'); hash != std::string::npos) raw.resize(hash);
        std::istringstream words(raw);
        std::vector<std::string> w;
        for (std::string x; words >> x;) w.push_back(x);
        if (w.empty()) continue;
        auto bad = [&](const std::string& why) {
            return Status::error(file + ":" + std::to_string(lineNo) + ": " + why);
        };
        double frame = 0;
        if (!number(w[0], frame) || frame < 0 || frame != double(int(frame)) || frame > 1e7)
            return bad("'" + w[0] + "' is not a frame number (a whole number >= 0 starts every line)");
        if (w.size() < 2) return bad("a frame number without a command");
        ScriptLine l{int(frame), lineNo, w[1], {w.begin() + 2, w.end()}};
        const VerbSpec* spec = nullptr;
        for (const VerbSpec& v : kVerbs) if (l.verb == v.verb) spec = &v;
        if (!spec)
            return bad("unknown command '" + l.verb + "' (key, hold, control, time, play, pause, speed, turn, move, orbit, projection, drag, swap, resize, screenshot, quit)");
        if (int(l.args.size()) != spec->args)
            return bad("'" + l.verb + "' takes " + std::to_string(spec->args) + " argument(s), got " + std::to_string(l.args.size()));
        double v = 0;
        const auto& a = l.args;
        if ((l.verb == "hold" || l.verb == "control") && !number(a[1], v)) return bad("'" + a[1] + "' is not a number");
        if ((l.verb == "time" || l.verb == "speed") && !number(a[0], v)) return bad("'" + a[0] + "' is not a number");
        if (l.verb == "control") {
            bool found = false;
            std::string names;
            for (const core::Control& c : scene.controls) {
                found = found || c.name == a[0];
                names += (names.empty() ? "" : ", ") + c.name;
            }
            if (!found) return bad("no control '" + a[0] + "' in " + scene.name + " (controls: " + (names.empty() ? "none" : names) + ")");
        }
        if (l.verb == "turn" || l.verb == "move") {
            if (a[0] != "own" && a[0] != "world") return bad("'" + a[0] + "': expected own or world");
            if (a[1] != "x" && a[1] != "y" && a[1] != "z") return bad("'" + a[1] + "': expected the axis x, y or z");
            if (!number(a[2], v)) return bad("'" + a[2] + "' is not a number");
        }
        if (l.verb == "orbit") {
            if (a[0] != "x" && a[0] != "y" && a[0] != "z") return bad("'" + a[0] + "': expected the axis x, y or z");
            if (!number(a[1], v)) return bad("'" + a[1] + "' is not a number");
        }
        if (l.verb == "resize")
            for (const std::string& x : a)
                if (!number(x, v) || v < 16 || v > 4096 || v != double(int(v))) return bad("resize '" + x + "': expected a whole number of pixels, 16..4096");
        if (l.verb == "projection" && a[0] != "perspective" && a[0] != "ortho" && a[0] != "zs")
            return bad("'" + a[0] + "': expected perspective, ortho or zs");
        if (l.verb == "drag") {
            ViewState probe(scene);
            if (Status d = drag(a, probe); !d) return bad(d.message());
        }
        if (l.verb == "swap") {
            const core::Frame f = core::evaluate(scene, 0.0, {}, 16, 16);
            bool found = false;
            for (const core::Draw& d : f.draws)
                for (const core::NodeXform& x : d.chain) found = found || x.node == a[0];
            if (!found) return bad("no node '" + a[0] + "' in " + scene.name);
        }
        if (l.verb == "key" || l.verb == "hold") {
            ViewState probe(scene);  // the key must mean something to the viewer
            const bool ok = l.verb == "key" ? probe.key(a[0]) : probe.hold(a[0], 0.0);
            if (!ok) return bad("key '" + a[0] + "' does nothing in the viewer (see `lockstep view --keys`)");
        }
        s.lines.push_back(std::move(l));
    }
    std::stable_sort(s.lines.begin(), s.lines.end(), [](const ScriptLine& x, const ScriptLine& y) { return x.frame < y.frame; });
    out = std::move(s);
    return {};
}

Status loadScript(const std::string& path, const core::Scene& scene, Script& out) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return Status::error(path + ": cannot open the script");
    std::ostringstream text;
    text << f.rdbuf();
    return parseScript(text.str(), path, scene, out);
}

Status applyFrame(const Script& s, int frame, ViewState& st, std::vector<std::string>& screenshots, bool& quit, WindowRequest* window) {
    for (const ScriptLine& l : s.lines) {
        if (l.frame != frame) continue;
        const auto& a = l.args;
        double v = 0;
        if (l.verb == "key") st.key(a[0]);
        else if (l.verb == "hold") { number(a[1], v); st.hold(a[0], v); }
        else if (l.verb == "control") { number(a[1], v); st.setControl(a[0], v); }
        else if (l.verb == "time") { number(a[0], v); st.time = v; }
        else if (l.verb == "play") st.playing = true;
        else if (l.verb == "pause") st.playing = false;
        else if (l.verb == "speed") { number(a[0], v); st.speed = v; }
        else if (l.verb == "turn") { number(a[2], v); st.camera.turn(a[0] == "own" ? Frame3::Own : Frame3::World, v, axisOf(a[1])); }
        else if (l.verb == "move") { number(a[2], v); st.camera.move(a[0] == "own" ? Frame3::Own : Frame3::World, axisOf(a[1]) * v); }
        else if (l.verb == "orbit") { number(a[1], v); st.camera.orbit(v, axisOf(a[0]), st.target); }
        else if (l.verb == "projection") st.projection = a[0] == "ortho" ? Projection::Ortho : a[0] == "zs" ? Projection::Zs : Projection::Perspective;
        else if (l.verb == "screenshot") screenshots.push_back(a[0]);
        else if (l.verb == "quit") quit = true;
        else if (l.verb == "drag") LOCKSTEP_TRY(drag(a, st));
        else if (l.verb == "swap") st.toggleSwap(a[0]);
        else if (l.verb == "resize" && window) { window->resizeW = std::stoi(a[0]); window->resizeH = std::stoi(a[1]); }
        else if (l.verb == "minimise" && window) window->minimise = true;
        else if (l.verb == "restore" && window) window->restore = true;
    }
    return {};
}

Status runScriptTo(const Script& s, int frame, ViewState& st) {
    std::vector<std::string> shots;
    bool quit = false;
    for (int k = 0; k <= frame; k++) {
        LOCKSTEP_TRY(applyFrame(s, k, st, shots, quit));
        if (k < frame) st.advance(ViewState::kStep);
    }
    return {};
}

}  // namespace lockstep::app::viewer
