// core/scene.cpp — evaluation of a Scene into a Frame.
#include "core/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lockstep::core {

double EvalContext::control(const std::string& name) const {
    if (!controls) return 0.0;
    for (const Control& c : *controls) {
        if (c.name != name) continue;
        if (values) {
            auto it = values->find(name);
            if (it != values->end()) return c.clamp(it->second);
        }
        return c.initial;
    }
    return 0.0;
}

Status checkControls(const Scene& scene, ControlValues& values, std::vector<std::string>& warnings) {
    for (auto& [name, v] : values) {
        const Control* c = nullptr;
        for (const Control& k : scene.controls) if (k.name == name) c = &k;
        if (!c) {
            std::string names;
            for (const Control& k : scene.controls) names += (names.empty() ? "" : ", ") + k.name;
            return Status::error(name + ": " + scene.name + " has no such control (" + (names.empty() ? std::string("it has none") : "it has " + names) + ")");
        }
        char b[512];
        if (!std::isfinite(v)) {
            std::snprintf(b, sizeof b, "%s = %g: not a finite value (expected a number in %g..%g %s)", name.c_str(), v, c->min, c->max, c->unit.c_str());
            return Status::error(b);
        }
        const double k = c->clamp(v);
        if (k != v) {
            std::snprintf(b, sizeof b, "%s = %g is outside %g..%g %s: clamped to %g", name.c_str(), v, c->min, c->max, c->unit.c_str(), k);
            warnings.push_back(b);
            v = k;
        }
    }
    return {};
}

namespace {

Ops localOps(const Node& n, const EvalContext& ctx) {
    Ops ops = n.ops;
    if (n.animate) {
        Ops more = n.animate(ctx);
        ops.insert(ops.end(), more.begin(), more.end());
    }
    return ops;
}

void collect(const Node& n, const EvalContext& ctx, std::vector<NodeXform>& chain, std::vector<Draw>& out) {
    chain.push_back({n.name, localOps(n, ctx)});
    if (n.mesh) {
        Draw d;
        d.name = n.name;
        d.chain = chain;
        d.mesh = n.mesh;
        d.front = n.front;
        d.back = n.separateBack ? n.back : n.front;
        d.state = n.state;
        d.submission = n.submission;
        d.texture = n.texture;
        d.texEnv = n.texEnv;
        out.push_back(std::move(d));
    }
    for (const Node& c : n.children) collect(c, ctx, chain, out);
    chain.pop_back();
}

bool findChain(const Node& n, const std::string& name, const EvalContext& ctx, std::vector<NodeXform>& chain) {
    chain.push_back({n.name, localOps(n, ctx)});
    if (n.name == name) return true;
    for (const Node& c : n.children)
        if (findChain(c, name, ctx, chain)) return true;
    chain.pop_back();
    return false;
}

// Eye-space z of the draw's local origin (more negative = farther), for back-to-front sorting.
float eyeDepth(const Frame& f, const Draw& d) {
    Ops ops = f.view;
    for (const NodeXform& l : d.chain) ops.insert(ops.end(), l.ops.begin(), l.ops.end());
    return transformPoint(matrixOf(ops), {0, 0, 0, 1}).z;
}

}  // namespace

Frame evaluate(const Scene& scene, double time, const ControlValues& values, int width, int height) {
    EvalContext ctx{time, &scene.controls, &values};
    Frame f;
    f.width = width;
    f.height = height;
    f.clearColor = scene.clearColor;
    const Camera cam = scene.cameraDriver ? scene.cameraDriver(scene, ctx) : scene.camera;
    const double aspect = double(width) / double(height);
    constexpr double kPi = 3.14159265358979323846;
    const double fovy = cam.horizontalFov && aspect != 1.0 ? 2.0 * std::atan(std::tan(cam.fovy * kPi / 360.0) / aspect) * 180.0 / kPi : cam.fovy;
    f.projection = {Op::perspective(fovy, aspect, cam.zNear, cam.zFar)};
    f.view = {Op::lookAt(cam.eye, cam.center, cam.up)};
    f.lightModel = scene.lightModel;
    for (std::size_t i = 0; i < scene.lights.size() && i < f.lights.size(); i++) {
        f.lights[i] = scene.lights[i];
        if (f.lights[i].modelview.empty()) f.lights[i].modelview = f.view;
    }
    std::vector<NodeXform> chain;
    collect(scene.root, ctx, chain, f.draws);
    auto firstBlended = std::stable_partition(f.draws.begin(), f.draws.end(), [](const Draw& d) { return !d.state.blend; });
    std::vector<std::pair<float, Draw>> blended;
    for (auto it = firstBlended; it != f.draws.end(); ++it) blended.emplace_back(eyeDepth(f, *it), std::move(*it));
    f.draws.erase(firstBlended, f.draws.end());
    std::stable_sort(blended.begin(), blended.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& b : blended) f.draws.push_back(std::move(b.second));
    return f;
}

bool worldTransform(const Scene& scene, const std::string& node, double time, const ControlValues& values, Mat4& out) {
    EvalContext ctx{time, &scene.controls, &values};
    std::vector<NodeXform> chain;
    if (!findChain(scene.root, node, ctx, chain)) return false;
    Ops ops;
    for (const NodeXform& l : chain) ops.insert(ops.end(), l.ops.begin(), l.ops.end());
    out = matrixOf(ops);
    return true;
}

}  // namespace lockstep::core
