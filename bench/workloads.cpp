// bench/workloads.cpp — the scenes of `lockstep bench` (see workloads.h for the names).
#include "bench/workloads.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "core/geometry.h"
#include "core/models.h"

namespace lockstep::bench {
namespace {

using core::Node;
using core::Op;
using core::Scene;
using core::Status;

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string part;
    while (std::getline(in, part, sep)) out.push_back(part);
    return out;
}

bool parseInt(const std::string& s, long& v) {
    if (s.empty() || s.size() > 9) return false;
    for (char c : s) if (c < '0' || c > '9') return false;
    v = std::stol(s);
    return true;
}

bool parseSize(const std::string& s, int& w, int& h) {
    const auto p = split(s, 'x');
    long a = 0, b = 0;
    if (p.size() != 2 || !parseInt(p[0], a) || !parseInt(p[1], b) || a < 1 || b < 1 || a > 8192 || b > 8192) return false;
    w = int(a), h = int(b);
    return true;
}

// The camera of every synthetic scene: the default one (eye at z = 5, fovy 35) sees a square of
// half-side 5 tan(17.5 deg) = 1.576 around the origin at z = 0.
constexpr double kHalf = 1.576;

core::Light pointLight(glm::vec3 at, glm::vec4 diffuse) {
    core::Light l;
    l.enabled = true;
    l.ambient = {0.05f, 0.05f, 0.05f, 1.0f};
    l.diffuse = diffuse;
    l.specular = {0.5f, 0.5f, 0.5f, 1.0f};
    l.position = {at.x, at.y, at.z, 1.0f};
    l.linearAttenuation = 0.05f;
    return l;
}

core::Light sun() {
    core::Light l = core::gl0();
    l.position = {0.3f, 0.5f, 1.0f, 0.0f};
    return l;
}

core::Material material(glm::vec4 diffuse) {
    core::Material m;
    m.ambient = {diffuse.r * 0.3f, diffuse.g * 0.3f, diffuse.b * 0.3f, 1.0f};
    m.diffuse = diffuse;
    m.specular = {0.3f, 0.3f, 0.3f, 1.0f};
    m.shininess = 32.0f;
    return m;
}

// N separate triangles with legs of `legPx` pixels (at 512x512), facing the camera.
Scene triangles(long n, double legPx) {
    Scene s;
    s.name = "tris";
    s.lights = {sun()};
    const double leg = legPx * (2 * kHalf) / kSize;
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> pos(-kHalf + leg, kHalf - leg), depth(-0.5, 0.5);
    core::Mesh m;
    m.name = "triangles";
    m.mode = core::Prim::Triangles;
    m.positions.reserve(std::size_t(n) * 3);
    m.normals.assign(std::size_t(n) * 3, glm::vec3(0, 0, 1));
    for (long i = 0; i < n; ++i) {
        const float x = float(pos(rng)), y = float(pos(rng)), z = float(depth(rng));
        m.positions.push_back({x, y, z, 1});
        m.positions.push_back({x + float(leg), y, z, 1});
        m.positions.push_back({x, y + float(leg), z, 1});
    }
    Node tri;
    tri.name = "triangles";
    tri.mesh = core::finish(std::move(m));
    tri.front = tri.back = material({0.8f, 0.5f, 0.2f, 1.0f});
    s.root.name = "root";
    s.root.add(std::move(tri));
    return s;
}

// N boxes of 12 triangles on a grid that fills the view, one node (and one draw) each.
Scene nodes(long n) {
    Scene s;
    s.name = "nodes";
    s.lights = {sun()};
    const long side = long(std::ceil(std::sqrt(double(n))));
    const double cell = 2 * kHalf / double(side);
    auto mesh = core::finish(core::geometry::box(glm::vec3(float(cell * 0.7))));
    s.root.name = "root";
    s.root.children.reserve(std::size_t(n));
    for (long i = 0; i < n; ++i) {
        Node b;
        b.name = "box" + std::to_string(i);
        b.ops = {Op::translate(-kHalf + cell * (double(i % side) + 0.5), -kHalf + cell * (double(i / side) + 0.5), 0),
                 Op::rotate(30, 1, 1, 0)};
        b.mesh = mesh;
        b.front = b.back = material({0.3f + 0.5f * float(i % 7) / 7, 0.6f, 0.3f, 1.0f});
        s.root.children.push_back(std::move(b));
    }
    return s;
}

// 64 spheres (8x8) lit by `lights` positional lights.
Scene lightsScene(long lights) {
    Scene s;
    s.name = "lights";
    for (long i = 0; i < lights; ++i) {
        const double a = 2 * M_PI * double(i) / 8;
        s.lights.push_back(pointLight({float(2 * std::cos(a)), float(2 * std::sin(a)), 2.0f},
                                      {0.3f + 0.1f * float(i % 3), 0.3f, 0.4f - 0.05f * float(i % 4), 1.0f}));
    }
    auto mesh = core::finish(core::geometry::sphere(float(kHalf / 8 * 0.9), 16, 16));
    s.root.name = "root";
    for (int i = 0; i < 64; ++i) {
        Node b;
        b.name = "sphere" + std::to_string(i);
        b.ops = {Op::translate(-kHalf + kHalf / 4 * (i % 8 + 0.5), -kHalf + kHalf / 4 * (i / 8 + 0.5), 0)};
        b.mesh = mesh;
        b.front = b.back = material({0.7f, 0.7f, 0.7f, 1.0f});
        s.root.add(std::move(b));
    }
    return s;
}

// `layers` quads covering the whole view, back to front (each passes the depth test).
Scene fill(const std::string& kind, long layers) {
    Scene s;
    s.name = "fill";
    s.lights = {sun()};
    core::Mesh q;
    q.name = "quad";
    q.mode = core::Prim::Triangles;
    const float h = float(kHalf * 1.2);
    q.positions = {{-h, -h, 0, 1}, {h, -h, 0, 1}, {h, h, 0, 1}, {-h, -h, 0, 1}, {h, h, 0, 1}, {-h, h, 0, 1}};
    q.normals.assign(6, glm::vec3(0, 0, 1));
    auto mesh = core::finish(std::move(q));
    s.root.name = "root";
    for (long i = 0; i < layers; ++i) {
        Node n;
        n.name = "layer" + std::to_string(i);
        n.ops = {Op::translate(0, 0, -0.5 + 0.01 * double(i))};
        n.mesh = mesh;
        n.front = n.back = material({0.2f + 0.04f * float(i), 0.5f, 0.8f, kind == "opaque" ? 1.0f : 0.5f});
        if (kind == "blend") n.state.blend = true;
        if (kind == "alpha") {
            n.state.alphaTest = true;
            n.state.alphaFunc = core::CompareFunc::Greater;
            n.state.alphaRef = 0.25f;
        }
        s.root.add(std::move(n));
    }
    return s;
}

double triangleCount(core::Prim mode, std::size_t n) {
    using core::Prim;
    switch (mode) {
        case Prim::Triangles: return double(n / 3);
        case Prim::TriangleStrip: case Prim::TriangleFan: case Prim::Polygon: return n >= 3 ? double(n - 2) : 0;
        case Prim::Quads: return double(n / 4 * 2);
        case Prim::QuadStrip: return n >= 4 ? double((n - 2) / 2 * 2) : 0;
        default: return 0;
    }
}

}  // namespace

core::Frame Workload::evaluate() const {
    if (!scene) return fixed;
    return core::evaluate(*scene, time, {}, info.width, info.height);
}

FrameCounts countFrame(const core::Frame& f) {
    FrameCounts c;
    c.pixels = double(f.width) * f.height;
    c.draws = double(f.draws.size());
    for (const core::Draw& d : f.draws)
        if (d.mesh) c.triangles += triangleCount(d.mesh->mode, d.mesh->vertexCount());
    return c;
}

core::Frame rasterBound(const core::Frame& f) {
    core::Frame r;
    r.width = f.width, r.height = f.height;
    r.viewport = f.viewport;
    r.depthNear = f.depthNear, r.depthFar = f.depthFar;
    r.clearColor = f.clearColor, r.clearDepth = f.clearDepth;
    r.projection = f.projection;  // view stays identity: the triangles are in eye space
    core::Mesh all;
    all.name = "raster-bound";
    all.mode = core::Prim::Triangles;
    for (const core::Draw& d : f.draws) {
        if (!d.mesh || triangleCount(d.mesh->mode, d.mesh->vertexCount()) == 0) continue;
        core::Mesh t;
        t.mode = core::Prim::Triangles;
        core::geometry::append(t, *d.mesh);  // GL's decomposition of strips, fans, quads, polygons
        core::geometry::transform(t, core::drawMatrices(f, d).modelview);
        t.normals.clear(), t.colors.clear(), t.texcoords.clear();
        if (!t.indices.empty()) {  // flatten so that `all` stays a plain triangle list
            std::vector<glm::vec4> p;
            p.reserve(t.indices.size());
            for (std::uint32_t i : t.indices) p.push_back(t.positions[i]);
            t.positions = std::move(p);
            t.indices.clear();
        }
        all.positions.insert(all.positions.end(), t.positions.begin(), t.positions.end());
    }
    core::Draw d;
    d.name = "raster-bound";
    d.mesh = core::finish(std::move(all));
    d.state.lighting = false;
    d.state.color = {0.8f, 0.8f, 0.8f, 1.0f};
    r.draws.push_back(std::move(d));
    return r;
}

Status buildWorkload(const std::string& name, Workload& out) {
    const auto p = split(name, '/');
    const std::string bad = "lockstep bench: workload '" + name + "': ";
    out = Workload{};
    out.info.name = name;
    out.info.group = p.empty() ? "" : p[0];
    long n = 0;
    if (p.size() >= 2 && p[0] == "raster") {
        Workload inner;
        LOCKSTEP_TRY(buildWorkload(name.substr(7), inner));
        out.info = inner.info;
        out.info.name = name;
        out.info.group = "raster";
        out.fixed = rasterBound(inner.evaluate());
        return {};
    }
    if (p.size() == 2 && p[0] == "model") {
        const core::ModelInfo* m = core::findModel(p[1]);
        if (!m) return Status::error(bad + "no built-in model '" + p[1] + "' (see `lockstep list`)");
        out.scene = std::make_unique<Scene>(m->build());
        out.info.series = "model";
        out.info.x = m->variant;
        return {};
    }
    if (p.size() == 2 && (p[0] == "floor" || p[0] == "res")) {
        if (!parseSize(p[1], out.info.width, out.info.height)) return Status::error(bad + "size '" + p[1] + "' is not WxH (1..8192)");
        out.info.series = p[0];
        out.info.x = double(out.info.width) * out.info.height;
        if (p[0] == "floor") {
            out.scene = std::make_unique<Scene>();
        } else {
            out.scene = std::make_unique<Scene>(core::findModel("dump-truck")->build());
        }
        return {};
    }
    if (p.size() == 3 && p[0] == "tris") {
        double leg = p[1] == "small" ? 4 : p[1] == "medium" ? 16 : p[1] == "large" ? 64 : 0;
        if (leg == 0) return Status::error(bad + "triangle size '" + p[1] + "' is not small, medium or large");
        if (!parseInt(p[2], n) || n < 1 || n > 4000000) return Status::error(bad + "count '" + p[2] + "' is not 1..4000000");
        out.scene = std::make_unique<Scene>(triangles(n, leg));
        out.info.series = "tris/" + p[1];
        out.info.x = double(n);
        return {};
    }
    if (p.size() == 2 && p[0] == "nodes") {
        if (!parseInt(p[1], n) || n < 1 || n > 1000000) return Status::error(bad + "count '" + p[1] + "' is not 1..1000000");
        out.scene = std::make_unique<Scene>(nodes(n));
        out.info.series = "nodes";
        out.info.x = double(n);
        return {};
    }
    if (p.size() == 2 && p[0] == "lights") {
        if (!parseInt(p[1], n) || n > 8) return Status::error(bad + "light count '" + p[1] + "' is not 0..8");
        out.scene = std::make_unique<Scene>(lightsScene(n));
        out.info.series = "lights";
        out.info.x = double(n);
        return {};
    }
    if (p.size() == 3 && p[0] == "fill") {
        if (p[1] != "opaque" && p[1] != "blend" && p[1] != "alpha") return Status::error(bad + "fill kind '" + p[1] + "' is not opaque, blend or alpha");
        if (!parseInt(p[2], n) || n < 1 || n > 64) return Status::error(bad + "layer count '" + p[2] + "' is not 1..64");
        out.scene = std::make_unique<Scene>(fill(p[1], n));
        out.info.series = "fill/" + p[1];
        out.info.x = double(n);
        return {};
    }
    return Status::error(bad + "unknown (expected model/NAME, floor/WxH, tris/SIZE/N, nodes/N, res/WxH, lights/N, fill/KIND/N or raster/...)");
}

std::vector<std::string> sweepGroups() { return {"model", "floor", "tris", "nodes", "res", "lights", "fill", "raster"}; }

std::vector<std::string> defaultWorkloads(bool quick) {
    std::vector<std::string> w;
    if (quick) {
        return {"model/desk-fan", "floor/512x512", "raster/model/desk-fan", "tris/small/1000", "nodes/10", "res/128x128",
                "lights/2", "fill/blend/2"};
    }
    const std::vector<std::string> sizes = {"128x128", "256x256", "512x512", "1024x1024", "1920x1080"};
    w.push_back("floor/1x1");
    for (const auto& s : sizes) w.push_back("floor/" + s);
    for (const core::ModelInfo& m : core::builtinModels()) w.push_back("model/" + m.name);
    for (const core::ModelInfo& m : core::builtinModels()) w.push_back("raster/model/" + m.name);
    // Triangle counts 1k .. 1M; medium and large stop earlier (a 1M-triangle frame of 2,048-px²
    // triangles is 2 Gpixel of fill, seconds per repetition on 2 cores).
    for (long n : {1000L, 4000L, 16000L, 64000L, 256000L, 1000000L}) w.push_back("tris/small/" + std::to_string(n));
    for (long n : {1000L, 4000L, 16000L, 64000L, 256000L}) w.push_back("tris/medium/" + std::to_string(n));
    for (long n : {1000L, 4000L, 16000L, 64000L}) w.push_back("tris/large/" + std::to_string(n));
    for (long n : {1000L, 16000L, 256000L}) w.push_back("raster/tris/small/" + std::to_string(n));
    for (long n : {10L, 100L, 1000L, 10000L, 30000L}) w.push_back("nodes/" + std::to_string(n));
    for (const auto& s : sizes) w.push_back("res/" + s);
    for (long n : {0L, 1L, 2L, 4L, 8L}) w.push_back("lights/" + std::to_string(n));
    for (const char* k : {"opaque", "blend", "alpha"})
        for (long n : {1L, 2L, 4L, 8L, 16L}) w.push_back(std::string("fill/") + k + "/" + std::to_string(n));
    return w;
}

}  // namespace lockstep::bench
