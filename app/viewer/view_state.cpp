// app/viewer/view_state.cpp — the viewer's state and key bindings.
#include "app/viewer/view_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/math.h"

namespace lockstep::app::viewer {

const char* projectionName(Projection p) {
    switch (p) {
        case Projection::Perspective: return "perspective";
        case Projection::Ortho: return "ortho";
        case Projection::Zs: return "zs";
    }
    return "?";
}

namespace {

struct CamKey {
    const char* key;
    bool turn;         // turn (degrees) or move (distance)
    glm::dvec3 axis;   // turn axis, or move direction
    const char* what;
};
// Own axes; with Ctrl the same keys act about the world axes (right multiplication of [C]).
const CamKey kCamKeys[] = {
    {"J", true, {0, 1, 0}, "turn left (about y)"},     {"L", true, {0, -1, 0}, "turn right (about y)"},
    {"I", true, {1, 0, 0}, "turn up (about x)"},       {"K", true, {-1, 0, 0}, "turn down (about x)"},
    {"U", true, {0, 0, 1}, "roll left (about z)"},     {"O", true, {0, 0, -1}, "roll right (about z)"},
    {"Z", false, {0, 0, -1}, "move forward (along -z)"}, {"X", false, {0, 0, 1}, "move back (along +z)"},
    {"N", false, {-1, 0, 0}, "move left (along -x)"},  {"M", false, {1, 0, 0}, "move right (along +x)"},
    {"Y", false, {0, 1, 0}, "move up (along +y)"},     {"H", false, {0, -1, 0}, "move down (along -y)"},
};

bool sameOps(const core::Ops& a, const core::Ops& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); i++)
        if (a[i].kind != b[i].kind || a[i].v != b[i].v) return false;
    return true;
}

float eyeDepth(const core::Frame& f, const core::Draw& d) {  // as core::evaluate sorts blended draws
    core::Ops ops = f.view;
    for (const core::NodeXform& l : d.chain) ops.insert(ops.end(), l.ops.begin(), l.ops.end());
    return core::transformPoint(core::matrixOf(ops), {0, 0, 0, 1}).z;
}

void flip(std::optional<bool>& v, bool model) { v = !v.value_or(model); }

}  // namespace

const std::vector<Binding>& viewerBindings() {
    static const std::vector<Binding> b = [] {
        std::vector<Binding> r;
        for (const CamKey& k : kCamKeys) r.push_back({k.key, std::string("camera: ") + k.what + " of its own axes"});
        r.push_back({"Ctrl+<camera key>", "the same about / along the world axes ([C] <- [C] * inverse(T) instead of inverse(T) * [C])"});
        r.push_back({"Mouse drag", "orbit about the target (world axes through it)"});
        r.push_back({"Mouse wheel", "zoom (move along the camera's own z)"});
        r.push_back({"Home", "camera back to the model's gluLookAt"});
        r.push_back({"P", "projection: perspective -> ortho -> the manual's Zs perspective"});
        r.push_back({"Space", "play / pause the animation"});
        r.push_back({"Period", "step one frame (1/30 s)"});
        r.push_back({"Minus / Equal", "animation slower / faster"});
        r.push_back({"Backspace", "animation time back to 0"});
        r.push_back({"F2", "lighting on / off"});
        r.push_back({"1 .. 8", "light GL_LIGHT0 .. GL_LIGHT7 on / off"});
        r.push_back({"F3", "GL_LIGHT_MODEL_LOCAL_VIEWER on / off"});
        r.push_back({"F4", "GL_LIGHT_MODEL_TWO_SIDE on / off"});
        r.push_back({"F5", "glShadeModel GL_FLAT / GL_SMOOTH"});
        r.push_back({"F6", "GL_CULL_FACE (back faces) on / off"});
        r.push_back({"F7", "GL_NORMALIZE on / off"});
        r.push_back({"F8", "transparency (blending of the model's transparent objects) on / off"});
        r.push_back({"F9", "world lights specified after / before gluLookAt (fixed in the world / moving with the camera)"});
        r.push_back({"F12", "screenshot (lockstep-view-N.png in the current folder)"});
        r.push_back({"Escape", "quit"});
        return r;
    }();
    return b;
}

ViewState::ViewState(core::Scene scene) : scene_(std::move(scene)) {
    core::EvalContext ctx{0.0, &scene_.controls, &controls};
    const core::Camera cam = scene_.cameraDriver ? scene_.cameraDriver(scene_, ctx) : scene_.camera;
    // Start from the very matrix GL's gluLookAt gives (core's float math), held in double.
    const core::Mat4 m = core::matrixOf({core::Op::lookAt(cam.eye, cam.center, cam.up)});
    start_.set(glm::dmat4(m));
    target = cam.center;
    distance_ = std::max(1e-6, glm::length(cam.eye - cam.center));
    camera = start_;
}

ViewState::ViewState(const core::Frame& caseFrame, const std::string& name) : case_(caseFrame) {
    scene_.name = name;
    const core::Mat4 m = core::matrixOf(caseFrame.view);
    start_.set(glm::dmat4(m));
    target = glm::dvec3(0.0);  // the world origin: cases draw about it
    distance_ = std::max(0.5, glm::length(start_.eye()));
    camera = start_;
}

core::Frame ViewState::base(int width, int height) const {
    if (!case_) return core::evaluate(scene_, time, controls, width, height);
    core::Frame f = *case_;
    f.width = width;
    f.height = height;
    return f;
}

void ViewState::resetCamera() { camera = start_; }
double ViewState::moveStep() const { return distance_ / 20.0; }

double ViewState::control(const std::string& name) const {
    core::EvalContext ctx{time, &scene_.controls, &controls};
    return ctx.control(name);
}

bool ViewState::setControl(const std::string& name, double v) {
    for (const core::Control& c : scene_.controls)
        if (c.name == name) {
            controls[name] = c.clamp(v);
            return true;
        }
    return false;
}

bool ViewState::controlKey(const std::string& name, double dt) {
    bool any = false;
    for (const core::Control& c : scene_.controls) {
        const double sign = name == c.keyUp ? 1.0 : name == c.keyDown ? -1.0 : 0.0;
        if (sign == 0.0) continue;
        setControl(c.name, control(c.name) + sign * c.rate * dt);
        any = true;
    }
    return any;
}

bool ViewState::cameraKey(const std::string& name, double amount) {
    const bool world = name.rfind("Ctrl+", 0) == 0;
    const std::string k = world ? name.substr(5) : name;
    for (const CamKey& c : kCamKeys) {
        if (k != c.key) continue;
        const Frame3 about = world ? Frame3::World : Frame3::Own;
        if (c.turn) camera.turn(about, kTurnStep * amount, c.axis);
        else camera.move(about, c.axis * (moveStep() * amount));
        return true;
    }
    return false;
}

bool ViewState::hold(const std::string& name, double dt) {
    if (controlKey(name, dt)) return true;
    return cameraKey(name, dt / kStep);  // a held camera key: one step per 1/30 s
}

bool ViewState::key(const std::string& name) {
    if (controlKey(name, kStep) || cameraKey(name, 1.0)) return true;
    const core::Draw* first = nullptr;
    const core::Frame f0 = base(16, 16);
    if (!f0.draws.empty()) first = &f0.draws.front();
    const core::RenderState def;
    const core::RenderState& s = first ? first->state : def;
    if (name == "Home") resetCamera();
    else if (name == "P") projection = Projection((int(projection) + 1) % 3);
    else if (name == "Space") playing = !playing;
    else if (name == "Period") { const bool p = playing; playing = true; advance(kStep); playing = p; }
    else if (name == "Minus") speed = std::max(1.0 / 16, speed / 2);
    else if (name == "Equal") speed = std::min(16.0, speed * 2);
    else if (name == "Backspace") time = 0.0;
    else if (name == "F2") flip(lighting, s.lighting);
    else if (name == "F3") flip(localViewer, scene_.lightModel.localViewer);
    else if (name == "F4") flip(twoSide, scene_.lightModel.twoSide);
    else if (name == "F5") flip(flat, s.shadeModel == core::ShadeModel::Flat);
    else if (name == "F6") flip(cull, s.cull != core::CullMode::None);
    else if (name == "F7") flip(normalize, s.normalize);
    else if (name == "F8") flip(transparency, true);
    else if (name == "F9") lightBeforeLookAt = !lightBeforeLookAt;
    else if (name.size() == 1 && name[0] >= '1' && name[0] <= '8') {
        const std::size_t i = std::size_t(name[0] - '1');
        flip(lightOn[i], i < scene_.lights.size() && scene_.lights[i].enabled);
    } else return false;
    return true;
}

std::vector<Binding> ViewState::bindings() const {
    std::vector<Binding> r;
    for (const core::Control& c : scene_.controls) {
        if (!c.keyDown.empty()) r.push_back({c.keyDown, c.name + " down (" + c.description + ")"});
        if (!c.keyUp.empty()) r.push_back({c.keyUp, c.name + " up (" + c.description + ")"});
    }
    const auto& v = viewerBindings();
    r.insert(r.end(), v.begin(), v.end());
    return r;
}

core::Frame ViewState::frame(int width, int height) const {
    core::Frame f = base(width, height);
    const core::Ops lookAtView = f.view;

    // --- projection ---
    const double a = double(width) / double(height);
    const core::Camera& cam = scene_.camera;
    const double tanHalf = std::tan(cam.fovy * 3.14159265358979323846 / 360.0);
    if (case_) {
        // the case's own projection
    } else if (projection == Projection::Ortho) {
        const double h = tanHalf * distance_;
        f.projection = {core::Op::ortho(-h * a, h * a, -h, h, cam.zNear, cam.zFar)};
    } else if (projection == Projection::Zs) {
        const double zs = distance_, h = tanHalf * zs / 2.0;
        f.projection = {core::Op::ortho(-h * a, h * a, -h, h, 0.0, zs),
                        core::Op::multMatrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1.0 / zs, 0, 0, 0, 1})};
    }

    // --- camera [C] and the lights fixed in the world ---
    f.view = {core::Op::loadMatrix(camera.array())};
    for (std::size_t i = 0; i < f.lights.size(); i++) {
        core::Light& l = f.lights[i];
        const bool world = case_ ? !l.modelview.empty() && sameOps(l.modelview, lookAtView)
                                 : i < scene_.lights.size() && scene_.lights[i].modelview.empty() && sameOps(l.modelview, lookAtView);
        if (world)
            l.modelview = lightBeforeLookAt ? core::Ops{} : f.view;
        if (lightOn[i]) l.enabled = *lightOn[i];
    }
    if (localViewer) f.lightModel.localViewer = *localViewer;
    if (twoSide) f.lightModel.twoSide = *twoSide;

    // --- render state toggles ---
    for (core::Draw& d : f.draws) {
        core::RenderState& s = d.state;
        if (lighting) s.lighting = *lighting;
        if (flat) s.shadeModel = *flat ? core::ShadeModel::Flat : core::ShadeModel::Smooth;
        if (cull) s.cull = *cull ? core::CullMode::Back : core::CullMode::None;
        if (normalize) s.normalize = *normalize;
        if (transparency && !*transparency && s.blend) {
            s.blend = false;
            s.depthMask = true;
        }
    }
    // --- tutor edits ---
    for (const std::string& node : swapTranslateRotate)
        for (core::Draw& d : f.draws) {
            if (d.chain.empty() || d.chain.back().node != node) continue;
            core::Ops& ops = d.chain.back().ops;
            auto t = std::find_if(ops.begin(), ops.end(), [](const core::Op& o) { return o.kind == core::OpKind::Translate; });
            auto r = std::find_if(ops.begin(), ops.end(), [](const core::Op& o) { return o.kind == core::OpKind::Rotate; });
            if (t != ops.end() && r != ops.end()) std::iter_swap(t, r);
        }
    for (const OpEdit& e : opEdits)
        for (core::Draw& d : f.draws)
            for (core::NodeXform& l : d.chain)  // the node's level, in every draw below it
                if (l.node == e.node && std::size_t(e.op) < l.ops.size()) l.ops[std::size_t(e.op)].v[std::size_t(e.arg)] = e.value;
    for (const MaterialEdit& e : materialEdits)
        for (core::Draw& d : f.draws) {
            if (d.name != e.node) continue;
            if (e.pname == "shininess") d.front.shininess = float(e.value);
            else if (e.pname == "ambient") d.front.ambient[e.component] = float(e.value);
            else if (e.pname == "diffuse") d.front.diffuse[e.component] = float(e.value);
            else if (e.pname == "specular") d.front.specular[e.component] = float(e.value);
            else if (e.pname == "emission") d.front.emission[e.component] = float(e.value);
        }
    for (const LightEdit& e : lightEdits) {
        core::Light& l = f.lights[std::size_t(e.light)];
        if (e.pname == "position") l.position[e.component] = float(e.value);
        else if (e.pname == "ambient") l.ambient[e.component] = float(e.value);
        else if (e.pname == "diffuse") l.diffuse[e.component] = float(e.value);
        else if (e.pname == "specular") l.specular[e.component] = float(e.value);
        else if (e.pname == "spot_direction") l.spotDirection[e.component] = float(e.value);
    }

    // Blended draws are last (core::evaluate); sort them again for this camera.
    auto firstBlended = std::stable_partition(f.draws.begin(), f.draws.end(), [](const core::Draw& d) { return !d.state.blend; });
    std::vector<std::pair<float, core::Draw>> blended;
    for (auto it = firstBlended; it != f.draws.end(); ++it) blended.emplace_back(eyeDepth(f, *it), std::move(*it));
    f.draws.erase(firstBlended, f.draws.end());
    std::stable_sort(blended.begin(), blended.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto& b : blended) f.draws.push_back(std::move(b.second));
    return f;
}

core::Status ViewState::dragOp(const std::string& node, int op, int arg, double value) {
    const core::Frame f = base(16, 16);
    for (const core::Draw& d : f.draws)
        for (const core::NodeXform& l : d.chain) {
            if (l.node != node) continue;
            if (op < 0 || std::size_t(op) >= l.ops.size())
                return core::Status::error("drag: node '" + node + "' has " + std::to_string(l.ops.size()) + " call(s) of its own");
            const core::Op& o = l.ops[std::size_t(op)];
            if (arg < 0 || arg >= core::opArgCount(o.kind))
                return core::Status::error("drag: " + core::describe(o) + " has " + std::to_string(core::opArgCount(o.kind)) + " argument(s)");
            for (OpEdit& e : opEdits)
                if (e.node == node && e.op == op && e.arg == arg) return e.value = value, core::Status{};
            opEdits.push_back({node, op, arg, value});
            return {};
        }
    return core::Status::error("drag: no node '" + node + "' in the frame of " + scene_.name);
}

core::Status ViewState::dragMaterial(const std::string& node, const std::string& pname, int component, double value) {
    if (pname != "ambient" && pname != "diffuse" && pname != "specular" && pname != "emission" && pname != "shininess")
        return core::Status::error("drag: material '" + pname + "': expected ambient, diffuse, specular, emission or shininess");
    if (component < 0 || component > (pname == "shininess" ? 0 : 3)) return core::Status::error("drag: material " + pname + ": component out of range");
    const core::Frame f = base(16, 16);
    if (std::none_of(f.draws.begin(), f.draws.end(), [&](const core::Draw& d) { return d.name == node; }))
        return core::Status::error("drag: no drawn node '" + node + "' in " + scene_.name);
    for (MaterialEdit& e : materialEdits)
        if (e.node == node && e.pname == pname && e.component == component) return e.value = value, core::Status{};
    materialEdits.push_back({node, pname, component, value});
    return {};
}

core::Status ViewState::dragLight(int light, const std::string& pname, int component, double value) {
    if (light < 0 || light > 7) return core::Status::error("drag: light " + std::to_string(light) + ": expected 0..7");
    if (pname != "position" && pname != "ambient" && pname != "diffuse" && pname != "specular" && pname != "spot_direction")
        return core::Status::error("drag: light '" + pname + "': expected position, ambient, diffuse, specular or spot_direction");
    if (component < 0 || component > (pname == "spot_direction" ? 2 : 3)) return core::Status::error("drag: light " + pname + ": component out of range");
    for (LightEdit& e : lightEdits)
        if (e.light == light && e.pname == pname && e.component == component) return e.value = value, core::Status{};
    lightEdits.push_back({light, pname, component, value});
    return {};
}

void ViewState::toggleSwap(const std::string& node) {
    auto it = std::find(swapTranslateRotate.begin(), swapTranslateRotate.end(), node);
    if (it == swapTranslateRotate.end()) swapTranslateRotate.push_back(node);
    else swapTranslateRotate.erase(it);
}

std::string ViewState::status() const {
    char b[256];
    std::snprintf(b, sizeof b, "%s  t=%.2fs %s x%g  %s", scene_.name.c_str(), time, playing ? "playing" : "paused", speed,
                  projectionName(projection));
    std::string s = b;
    for (const core::Control& c : scene_.controls) {
        std::snprintf(b, sizeof b, "  %s=%.3g", c.name.c_str(), control(c.name));
        s += b;
    }
    return s;
}

}  // namespace lockstep::app::viewer
