// core/models/m25_radar.cpp — a working radar: building -> pedestal -> turntable -> yoke -> dish -> feed; the console's sweep turns with it.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/animation.h"
#include "core/geometry.h"
#include "core/models.h"

namespace lockstep::core::models {

namespace {

using namespace geometry;
constexpr double kPi = 3.14159265358979323846;

// --- local helpers (each model file keeps its own copy; no shared header) ---

[[maybe_unused]] Material mat(glm::vec3 diffuse, glm::vec3 specular, float shininess, float ambientScale = 0.6f) {
    Material m;
    m.ambient = glm::vec4(diffuse * ambientScale, 1.0f);
    m.diffuse = glm::vec4(diffuse, 1.0f);
    m.specular = glm::vec4(specular, 1.0f);
    m.shininess = shininess;
    return m;
}
[[maybe_unused]] Material glow(glm::vec3 diffuse, glm::vec3 emission) {
    Material m = mat(diffuse, {0.3f, 0.3f, 0.3f}, 20.0f, 0.3f);
    m.emission = glm::vec4(emission, 1.0f);
    return m;
}
[[maybe_unused]] Material glassMat(glm::vec3 tint, float alpha) {
    Material m = mat(tint, {0.9f, 0.9f, 0.9f}, 96.0f, 0.5f);
    m.ambient.a = alpha;
    m.diffuse.a = alpha;
    return m;
}

[[maybe_unused]] Node part(std::string name, Mesh mesh, const Material& m, Ops ops = {}, Submission sub = Submission::BufferObject) {
    Node n;
    n.name = std::move(name);
    n.mesh = finish(std::move(mesh));
    n.front = m;
    n.ops = std::move(ops);
    n.submission = sub;
    n.state.normalize = true;
    return n;
}
[[maybe_unused]] Node group(std::string name, Ops ops = {}) {
    Node n;
    n.name = std::move(name);
    n.ops = std::move(ops);
    return n;
}
[[maybe_unused]] Node& transparent(Node& n) {
    n.state.blend = true;
    n.state.depthMask = false;
    return n;
}

[[maybe_unused]] glm::mat4 T(float x, float y, float z) { return glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)); }
[[maybe_unused]] glm::mat4 R(float deg, glm::vec3 axis) { return glm::rotate(glm::mat4(1.0f), glm::radians(deg), axis); }
[[maybe_unused]] glm::mat4 S(float x, float y, float z) { return glm::scale(glm::mat4(1.0f), glm::vec3(x, y, z)); }
[[maybe_unused]] const glm::vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

[[maybe_unused]] Mesh moved(Mesh m, const glm::mat4& xf) {
    transform(m, xf);
    return m;
}
[[maybe_unused]] Mesh joined(std::initializer_list<Mesh> parts) {
    Mesh out;
    for (const Mesh& p : parts) append(out, p);
    return out;
}
// Box between two corners.
[[maybe_unused]] Mesh boxAt(glm::vec3 a, glm::vec3 b, Prim mode = Prim::Triangles) {
    const glm::vec3 lo = glm::min(a, b), hi = glm::max(a, b);
    return moved(box(hi - lo, mode), T((lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2));
}
// Cylinder (or cone when r1 != r0) from point a to point b.
[[maybe_unused]] Mesh rod(glm::vec3 a, glm::vec3 b, float r0, int seg, float r1 = -1.0f, bool smooth = true) {
    const glm::vec3 d = b - a;
    const float len = glm::length(d);
    Mesh m = r1 < 0 ? cylinder(r0, len, seg, true, smooth) : cone(r0, r1, len, seg, true, smooth);
    const glm::vec3 dir = d / len;
    const glm::vec3 axis = glm::cross(kY, dir);
    const float s = glm::length(axis), c = glm::dot(kY, dir);
    glm::mat4 rot(1.0f);
    if (s > 1e-6f) rot = glm::rotate(glm::mat4(1.0f), std::atan2(s, c), axis / s);
    else if (c < 0) rot = R(180.0f, kX);
    return moved(std::move(m), T(a.x, a.y, a.z) * rot);
}
// A tyre around the y axis, centred on y = 0: a rounded-rectangle section revolved.
[[maybe_unused]] Mesh tyreY(float outerR, float innerR, float width, int seg) {
    const float c = std::min(width * 0.3f, (outerR - innerR) * 0.45f);
    const float h = width / 2;
    std::vector<glm::vec2> p;
    p.push_back({innerR, -h});
    p.push_back({innerR, -h});
    for (int i = 0; i <= 5; i++) {
        const float a = float(-kPi / 2 + kPi / 2 * i / 5);
        p.push_back({outerR - c + c * std::cos(a), -h + c + c * std::sin(a)});
    }
    for (int i = 0; i <= 5; i++) {
        const float a = float(kPi / 2 * i / 5);
        p.push_back({outerR - c + c * std::cos(a), h - c + c * std::sin(a)});
    }
    p.push_back({innerR, h});
    p.push_back({innerR, h});
    p.push_back({innerR, -h});
    return revolve(p, seg, true);
}
// A wheel rim with a hub boss around y, centred on y = 0.
[[maybe_unused]] Mesh rimY(float r, float width, int seg) {
    Mesh m = moved(cylinder(r, width, seg, true, true), T(0, -width / 2, 0));
    append(m, moved(cone(r * 0.45f, r * 0.25f, width * 0.35f, seg / 2, true, true), T(0, width / 2, 0)));
    append(m, moved(cone(r * 0.45f, r * 0.25f, width * 0.35f, seg / 2, true, true), R(180, kX) * T(0, width / 2, 0)));
    return m;
}
// A wheel (tyre + dependent rim) whose axle is the z axis; the node named `name` is the tyre.
[[maybe_unused]] Node wheelZ(const std::string& name, float outerR, float innerR, float width, const Material& rubber,
            const Material& metal, Ops ops, Submission sub = Submission::BufferObject) {
    Node w = part(name, moved(tyreY(outerR, innerR, width, 36), R(90, kX)), rubber, std::move(ops), sub);
    w.add(part(name + "_rim", moved(rimY(innerR * 1.02f, width * 0.8f, 24), R(90, kX)), metal));
    return w;
}

// A flat ground in the xz plane at y = 0 facing up, n x n quads (GL_QUADS).
[[maybe_unused]] Mesh groundGrid(float x0, float x1, float z0, float z1, int n) {
    Mesh m;
    m.mode = Prim::Quads;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            const float xa = x0 + (x1 - x0) * i / n, xb = x0 + (x1 - x0) * (i + 1) / n;
            const float za = z0 + (z1 - z0) * j / n, zb = z0 + (z1 - z0) * (j + 1) / n;
            for (glm::vec2 p : {glm::vec2(xa, za), glm::vec2(xa, zb), glm::vec2(xb, zb), glm::vec2(xb, za)}) {
                m.positions.push_back({p.x, 0.0f, p.y, 1.0f});
                m.normals.push_back({0.0f, 1.0f, 0.0f});
            }
        }
    return m;
}
// Fraction of the loop at time t, in [0, 1).
[[maybe_unused]] double loopPhase(double t, double period) {
    double u = std::fmod(t / period, 1.0);
    return u < 0 ? u + 1.0 : u;
}
// Piecewise keyframes (u, value), u increasing from 0 to 1, eased (smoothstep) between keys.
[[maybe_unused]] double keyed(double u, const std::vector<std::pair<double, double>>& keys) {
    if (u <= keys.front().first) return keys.front().second;
    for (std::size_t i = 1; i < keys.size(); i++) {
        if (u <= keys[i].first) {
            const double k = (u - keys[i - 1].first) / (keys[i].first - keys[i - 1].first);
            return keys[i - 1].second + (keys[i].second - keys[i - 1].second) * k * k * (3.0 - 2.0 * k);
        }
    }
    return keys.back().second;
}

// A key light from the viewer's upper left front, a warm positional fill on the right, a cool rim.
[[maybe_unused]] std::vector<Light> lightsFor(glm::dvec3 eye, glm::dvec3 center, float fillDist) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(eye.x - center.x, 0.0, eye.z - center.z));
    const glm::dvec3 left = glm::cross(d, glm::dvec3(0, 1, 0));
    const glm::dvec3 k = glm::normalize(d * 1.0 + left * 0.75 + glm::dvec3(0, 1.3, 0));
    Light key = gl0();
    key.position = {float(k.x), float(k.y), float(k.z), 0.0f};
    key.ambient = {0.12f, 0.12f, 0.12f, 1.0f};
    key.diffuse = {0.8f, 0.78f, 0.74f, 1.0f};
    key.specular = {0.7f, 0.7f, 0.7f, 1.0f};
    Light fill;
    fill.enabled = true;
    const glm::dvec3 f = center + (d - left * 0.9 + glm::dvec3(0, 0.6, 0)) * double(fillDist);
    fill.position = {float(f.x), float(f.y), float(f.z), 1.0f};
    fill.diffuse = {0.32f, 0.28f, 0.24f, 1.0f};
    fill.specular = {0.25f, 0.22f, 0.2f, 1.0f};
    Light rim;
    rim.enabled = true;
    const glm::dvec3 r = glm::normalize(-d + glm::dvec3(0, 0.8, 0));
    rim.position = {float(r.x), float(r.y), float(r.z), 0.0f};
    rim.diffuse = {0.18f, 0.2f, 0.26f, 1.0f};
    return {key, fill, rim};
}


constexpr double kDur = 10.0;  // one revolution at the default rate

double azimuth(const EvalContext& c) { return std::fmod(c.control("rpm") * 6.0 * c.time, 360.0); }
double elevation(const EvalContext& c) { return c.control("elevation") + anim::oscillate(c.time, 6.0, kDur / 2); }

// A parabolic dish of radius r, depth from the focal length f, as a thin solid; axis +y, opening up.
Mesh dish(float r, float f, float thick) {
    std::vector<glm::vec2> p;
    const int n = 10;
    p.push_back({0.0f, -thick});
    for (int i = 1; i <= n; i++) {
        const float x = r * i / n;
        p.push_back({x, x * x / (4 * f) - thick});
    }
    p.push_back({r, r * r / (4 * f) - thick});
    p.push_back({r, r * r / (4 * f)});
    p.push_back({r, r * r / (4 * f)});
    for (int i = n - 1; i >= 0; i--) {
        const float x = r * i / n;
        p.push_back({x, x * x / (4 * f)});
    }
    return revolve(p, 40, true);
}

}  // namespace

Scene radar() {
    Scene s;
    s.name = "radar";
    s.description = "A working radar installation: the antenna turns and nods, the console's sweep follows it (manual variant 25)";
    s.clearColor = {0.6f, 0.74f, 0.9f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 80.0;
    s.camera.eye = {12.0, 8.5, 16.5};
    s.camera.center = {0.0, 2.8, 0.8};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 12.0f);
    s.duration = kDur;
    s.controls = {
        {"rpm", "antenna rotation rate", "rpm", 0.0, 20.0, 6.0, 3.0, "Down", "Up"},
        {"elevation", "antenna elevation", "deg", -10.0, 40.0, 12.0, 10.0, "PageDown", "PageUp"},
    };

    const Material ground = mat({0.48f, 0.56f, 0.36f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material pad = mat({0.62f, 0.62f, 0.6f}, {0.1f, 0.1f, 0.1f}, 8.0f, 0.7f);
    const Material wall = mat({0.82f, 0.8f, 0.74f}, {0.15f, 0.15f, 0.15f}, 10.0f, 0.7f);
    const Material roofMat = mat({0.35f, 0.36f, 0.38f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material doorMat = mat({0.3f, 0.4f, 0.32f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material pedestalMat = mat({0.5f, 0.52f, 0.55f}, {0.7f, 0.7f, 0.7f}, 60.0f, 0.5f);
    const Material turntableMat = mat({0.28f, 0.3f, 0.33f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material yokeMat = mat({0.62f, 0.64f, 0.68f}, {0.8f, 0.8f, 0.8f}, 80.0f, 0.5f);
    const Material dishMat = mat({0.92f, 0.92f, 0.94f}, {0.9f, 0.9f, 0.9f}, 60.0f, 0.55f);
    const Material strutMat = mat({0.55f, 0.56f, 0.6f}, {0.8f, 0.8f, 0.8f}, 70.0f, 0.5f);
    const Material hornMat = mat({0.85f, 0.55f, 0.15f}, {0.7f, 0.6f, 0.4f}, 60.0f);
    const Material consoleMat = mat({0.3f, 0.33f, 0.3f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material screenMat = glow({0.02f, 0.12f, 0.04f}, {0.02f, 0.16f, 0.05f});
    const Material sweepMat = glow({0.3f, 1.0f, 0.4f}, {0.3f, 1.0f, 0.35f});
    const Material ringMat = glow({0.1f, 0.5f, 0.15f}, {0.08f, 0.45f, 0.12f});
    const Material beacon = glow({1.0f, 0.15f, 0.1f}, {0.9f, 0.08f, 0.05f});
    const Material railMat = mat({0.8f, 0.7f, 0.1f}, {0.6f, 0.6f, 0.4f}, 40.0f);

    s.root.name = "site";
    Node site = part("ground", disk(0.0f, 11.0f, 64), ground);
    site.add(part("pad", boxAt({-3.6f, 0.0f, -3.0f}, {3.6f, 0.15f, 4.6f}), pad, {}, Submission::Immediate));

    // Equipment building with the pedestal on its roof.
    Node building = part("building", boxAt({-2.4f, 0.15f, -2.0f}, {2.4f, 2.8f, 2.0f}), wall, {}, Submission::DrawElements);
    building.add(part("roof", boxAt({-2.55f, 2.8f, -2.15f}, {2.55f, 3.0f, 2.15f}), roofMat));
    building.add(part("door", boxAt({0.6f, 0.15f, 2.0f}, {1.5f, 2.2f, 2.05f}), doorMat));
    Mesh rail;
    for (float x : {-2.4f, 2.4f}) append(rail, rod({x, 3.0f, -2.0f}, {x, 3.0f, 2.0f}, 0.03f, 6));
    for (float z : {-2.0f, 2.0f}) append(rail, rod({-2.4f, 3.0f, z}, {2.4f, 3.0f, z}, 0.03f, 6));
    Mesh railing;
    for (float x : {-2.4f, 2.4f})
        for (float z : {-2.0f, 2.0f}) append(railing, rod({x, 3.0f, z}, {x, 3.8f, z}, 0.035f, 6));
    append(railing, moved(rail, T(0, 0.8f, 0)));
    append(railing, moved(rail, T(0, 0.4f, 0)));
    building.add(part("railing", std::move(railing), railMat));

    Node pedestal = part("pedestal", joined({cylinder(0.75f, 1.2f, 32), moved(cylinder(0.9f, 0.12f, 32), T(0, 1.2f, 0))}), pedestalMat, {Op::translate(0, 3.0, 0)});
    // Turntable: turns in azimuth; yoke, dish, feed and beacon turn with it.
    Node turntable = part("turntable", cylinder(0.85f, 0.3f, 32), turntableMat, {Op::translate(0, 1.32, 0)});
    turntable.animate = [](const EvalContext& c) { return Ops{Op::rotate(azimuth(c), 0, 1, 0)}; };
    Mesh yoke = boxAt({-0.35f, 0.3f, -0.55f}, {0.35f, 0.5f, 0.55f});
    for (float z : {-1.0f, 1.0f}) append(yoke, moved(extrude({{-0.35f, 0.3f}, {0.35f, 0.3f}, {0.18f, 1.55f}, {-0.18f, 1.55f}}, 0.12f), T(0, 0, z * 0.6f)));
    append(yoke, rod({0, 1.35f, -0.72f}, {0, 1.35f, 0.72f}, 0.1f, 16));
    turntable.add(part("yoke", std::move(yoke), yokeMat));
    // Dish: tilts in elevation on the yoke's trunnions; the feed horn on its tripod follows.
    Node dishNode = part("dish", moved(dish(1.8f, 1.1f, 0.06f), T(0.35f, 0, 0) * R(-90, kZ) * T(0, 0, 0)), dishMat, {Op::translate(0, 1.35, 0)});
    dishNode.animate = [](const EvalContext& c) { return Ops{Op::rotate(elevation(c), 0, 0, 1)}; };
    Mesh struts;
    const float rimX = 0.35f + 1.8f * 1.8f / (4 * 1.1f), focus = 0.35f + 1.1f;
    for (int k = 0; k < 3; k++) {
        const float a = float(2 * kPi * k / 3 + kPi / 2);
        append(struts, rod({rimX - 0.02f, 1.7f * std::cos(a), 1.7f * std::sin(a)}, {focus, 0, 0}, 0.025f, 6));
    }
    append(struts, moved(cylinder(0.22f, 0.35f, 16), T(0.35f, 0, 0) * R(90, kZ)));  // back mount
    dishNode.add(part("feed_struts", std::move(struts), strutMat));
    dishNode.add(part("feed_horn", rod({focus + 0.1f, 0, 0}, {focus - 0.25f, 0, 0}, 0.08f, 12, 0.16f), hornMat, {}, Submission::DrawArrays));
    turntable.add(std::move(dishNode));
    turntable.add(part("beacon", moved(sphere(0.09f, 12, 6), T(0, 1.7f, 0.72f)), beacon));
    pedestal.add(std::move(turntable));
    building.add(std::move(pedestal));
    site.add(std::move(building));

    // Operator's console on the pad, facing the viewer; its sweep line turns with the antenna.
    Node console = part("console", extrude({{-0.45f, 0.0f}, {0.45f, 0.0f}, {0.45f, 0.8f}, {0.2f, 1.35f}, {-0.45f, 1.35f}}, 1.3f), consoleMat,
                        {Op::translate(-1.6, 0.15, 3.7), Op::rotate(-54, 0, 1, 0), Op::scale(1.25, 1.25, 1.25)});
    // The screen lies in the console's sloping face (normal along (0.9, 0.45) in its side profile).
    Node screen = part("screen", disk(0.0f, 0.42f, 40, false, Prim::TriangleFan), screenMat,
                       {Op::translate(0.34, 1.08, 0), Op::rotate(-63.4, 0, 0, 1)}, Submission::Immediate);
    screen.add(part("range_rings", joined({disk(0.2f, 0.215f, 40), disk(0.4f, 0.42f, 40)}), ringMat, {Op::translate(0, 0.004, 0)}));
    Node sweep = part("sweep", boxAt({0.0f, 0.0f, -0.012f}, {0.4f, 0.006f, 0.012f}), sweepMat, {Op::translate(0, 0.008, 0)});
    sweep.animate = [](const EvalContext& c) { return Ops{Op::rotate(azimuth(c), 0, 1, 0)}; };
    screen.add(std::move(sweep));
    console.add(std::move(screen));
    site.add(std::move(console));
    s.root.add(std::move(site));
    return s;
}

}  // namespace lockstep::core::models
