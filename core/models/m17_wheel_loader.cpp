// core/models/m17_wheel_loader.cpp — a steerable (articulated) wheel loader: rear frame -> front frame -> boom -> bucket.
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

constexpr double kDur = 12.0;  // one work cycle: drive in, lift and dump, back out
constexpr double kHalfBase = 1.5;  // hinge to either axle (equal: both axles track the same circle)

// Articulated steering: the rear axle moves along the rear frame's heading, the heading turns at
// v tan(phi/2) / L. The drive speed is odd about mid-cycle and the steering even, so the reverse
// leg retraces the forward one and the cycle closes.
struct Drive {
    double x = 0, z = 0, heading = 0, phi = 0, dist = 0;
};
double steerAt(const EvalContext& c, double u) {
    const double auto_ = 22.0 * std::sin(2.0 * kPi * std::min(u, 1.0 - u));
    return std::clamp(c.control("steer") + auto_, -40.0, 40.0);
}
Drive drive(const EvalContext& c) {
    double u = std::fmod(c.time / kDur, 1.0);
    if (u < 0) u += 1.0;
    const int steps = 1 + int(u * 600.0);
    const double du = u / steps;
    Drive d;
    d.x = -2.5;
    d.z = 1.5;
    for (int i = 0; i < steps; i++) {
        const double um = (i + 0.5) * du;
        const double v = c.control("speed") * std::sin(2.0 * kPi * um);
        const double phi = steerAt(c, um) * kPi / 180.0;
        const double dt = du * kDur;
        d.heading += v * std::tan(phi / 2.0) / kHalfBase * dt;
        d.x += v * std::cos(d.heading) * dt;
        d.z -= v * std::sin(d.heading) * dt;
        d.dist += v * dt;
    }
    d.phi = steerAt(c, u);
    return d;
}
double cycle(double t) {
    double u = std::fmod(t / kDur, 1.0);
    return u < 0 ? u + 1.0 : u;
}
double boomAngle(const EvalContext& c) {
    return std::clamp(anim::easedPingPong(c.time, -30.0, 42.0, kDur) + c.control("boom"), -38.0, 50.0);
}

}  // namespace

Scene wheelLoader() {
    Scene s;
    s.name = "wheel-loader";
    s.description = "A steerable wheel loader: articulated frame, lifting boom and tipping bucket (manual variant 17)";
    s.clearColor = {0.72f, 0.82f, 0.92f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 80.0;
    s.camera.eye = {13.5, 9.5, 10.5};
    s.camera.center = {1.4, 1.6, -0.4};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 12.0f);
    s.duration = kDur;
    s.controls = {
        {"steer", "articulation angle added to the driver's", "deg", -30.0, 30.0, 0.0, 20.0, "Right", "Left"},
        {"speed", "peak drive speed", "m/s", 0.0, 2.0, 0.8, 0.5, "Down", "Up"},
        {"boom", "boom lift offset", "deg", -15.0, 25.0, 0.0, 15.0, "A", "Q"},
        {"bucket", "bucket curl offset", "deg", -40.0, 40.0, 0.0, 25.0, "S", "W"},
    };

    const Material paintRear = mat({0.93f, 0.68f, 0.08f}, {0.6f, 0.6f, 0.5f}, 50.0f);
    const Material paintFront = mat({0.95f, 0.72f, 0.1f}, {0.6f, 0.6f, 0.5f}, 50.0f);
    const Material paintBoom = mat({0.88f, 0.62f, 0.06f}, {0.55f, 0.55f, 0.45f}, 45.0f);
    const Material steel = mat({0.3f, 0.3f, 0.32f}, {0.6f, 0.6f, 0.6f}, 60.0f);
    const Material rubber = mat({0.07f, 0.07f, 0.07f}, {0.15f, 0.15f, 0.15f}, 8.0f);
    const Material rimMat = mat({0.85f, 0.62f, 0.1f}, {0.5f, 0.5f, 0.4f}, 40.0f);
    const Material black = mat({0.1f, 0.1f, 0.11f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material chrome = mat({0.7f, 0.72f, 0.75f}, {0.95f, 0.95f, 0.95f}, 100.0f, 0.4f);
    const Material glass = glassMat({0.35f, 0.5f, 0.6f}, 0.4f);
    const Material dirt = mat({0.55f, 0.45f, 0.32f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material counterweight = mat({0.2f, 0.2f, 0.22f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material ramMat = mat({0.82f, 0.84f, 0.86f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.4f);
    const Material lamp = glow({0.9f, 0.9f, 0.8f}, {0.9f, 0.85f, 0.6f});

    s.root.name = "site";
    s.root.add(part("ground", boxAt({-16, -0.1f, -16}, {16, 0, 16}), dirt));

    // Rear frame: engine, cab, counterweight, rear wheels. Its origin is the articulation hinge.
    Mesh chassis = boxAt({-3.0f, 0.6f, -0.6f}, {-0.1f, 1.3f, 0.6f});
    append(chassis, extrude({{-3.15f, 1.3f}, {-1.25f, 1.3f}, {-1.25f, 2.25f}, {-2.95f, 2.15f}, {-3.15f, 1.95f}}, 1.2f));
    for (float zs : {-1.0f, 1.0f}) append(chassis, boxAt({-2.45f, 1.62f, zs * 0.62f - 0.02f}, {-0.55f, 1.72f, zs * 1.35f}));
    Node rear = part("rear_frame", std::move(chassis), paintRear);
    rear.animate = [](const EvalContext& c) {
        const Drive d = drive(c);
        return Ops{Op::translate(d.x, 0, d.z), Op::rotate(d.heading * 180.0 / kPi, 0, 1, 0), Op::translate(kHalfBase, 0, 0)};
    };
    rear.submission = Submission::DrawElements;
    rear.add(part("counterweight", extrude({{-3.45f, 0.5f}, {-2.95f, 0.5f}, {-2.95f, 1.65f}, {-3.3f, 1.6f}, {-3.45f, 1.35f}}, 1.5f), counterweight));
    rear.add(part("exhaust", joined({rod({-2.55f, 2.1f, 0.35f}, {-2.55f, 2.95f, 0.35f}, 0.07f, 16),
                                     rod({-2.55f, 2.95f, 0.35f}, {-2.55f, 3.05f, 0.35f}, 0.07f, 16, 0.1f)}), chrome));
    // Cab: a black frame (pillars, floor, roof) with a glass box inside.
    Mesh cabFrame = boxAt({-1.3f, 1.3f, -0.65f}, {0.05f, 1.45f, 0.65f});
    for (float x : {-1.25f, 0.0f})
        for (float z : {-0.6f, 0.6f}) append(cabFrame, boxAt({x - 0.05f, 1.45f, z - 0.05f}, {x + 0.05f, 3.05f, z + 0.05f}));
    append(cabFrame, boxAt({-1.4f, 3.05f, -0.75f}, {0.15f, 3.17f, 0.75f}));
    Node& cab = rear.add(part("cab", std::move(cabFrame), black));
    Node cabGlass = part("cab_glass", box({1.22f, 1.58f, 1.18f}, Prim::Quads), glass, {Op::translate(-0.625, 2.25, 0)});
    cab.add(std::move(transparent(cabGlass)));
    cab.add(part("beacon", moved(sphere(0.09f, 12, 6), T(-0.6f, 3.24f, 0)), lamp));
    for (int i = 0; i < 2; i++) {
        const float z = i == 0 ? -1.0f : 1.0f;
        rear.add(wheelZ(i == 0 ? "wheel_rl" : "wheel_rr", 0.8f, 0.45f, 0.55f, rubber, rimMat, {Op::translate(-kHalfBase, 0.8, z)}));
        rear.children.back().animate = [](const EvalContext& c) {
            return Ops{Op::rotate(std::fmod(anim::rollAngle(drive(c).dist, 0.8), 360.0), 0, 0, 1)};
        };
    }

    // Front frame: pivots about the hinge's vertical axis; carries the front wheels, boom and bucket.
    Mesh ff = boxAt({0.15f, 0.65f, -0.5f}, {2.2f, 1.25f, 0.5f});
    for (float z : {-0.5f, 0.5f}) append(ff, moved(extrude({{0.2f, 1.2f}, {1.1f, 1.2f}, {0.85f, 2.35f}, {0.35f, 2.35f}}, 0.12f), T(0, 0, z)));
    for (float zs : {-1.0f, 1.0f}) append(ff, boxAt({0.75f, 1.62f, zs * 0.62f - 0.02f}, {2.25f, 1.7f, zs * 1.35f}));
    Node front = part("front_frame", std::move(ff), paintFront);
    front.animate = [](const EvalContext& c) { return Ops{Op::rotate(drive(c).phi, 0, 1, 0)}; };
    front.add(part("hinge", rod({0, 0.55f, 0}, {0, 1.35f, 0}, 0.22f, 20), steel, {}, Submission::Immediate));
    for (int i = 0; i < 2; i++) {
        const float z = i == 0 ? -1.0f : 1.0f;
        front.add(wheelZ(i == 0 ? "wheel_fl" : "wheel_fr", 0.8f, 0.45f, 0.55f, rubber, rimMat, {Op::translate(kHalfBase, 0.8, z)}));
        front.children.back().animate = [](const EvalContext& c) {
            return Ops{Op::rotate(std::fmod(anim::rollAngle(drive(c).dist, 0.8), 360.0), 0, 0, 1)};
        };
    }
    // Lift ram: the barrel pivots on the frame and points at the boom's cross tube; the rod slides out.
    Node ram = part("lift_ram", rod({0, 0, 0}, {1.1f, 0, 0}, 0.11f, 16), black, {Op::translate(1.25, 1.05, 0)});
    ram.animate = [](const EvalContext& c) {
        const double a = boomAngle(c) * kPi / 180.0;
        const double ax = 0.6 + 1.3 * std::cos(a) - 1.25, ay = 2.1 + 1.3 * std::sin(a) - 1.05;
        return Ops{Op::rotate(std::atan2(ay, ax) * 180.0 / kPi, 0, 0, 1)};
    };
    Node ramRod = part("lift_ram_rod", rod({0, 0, 0}, {1.0f, 0, 0}, 0.06f, 12), ramMat);
    ramRod.animate = [](const EvalContext& c) {
        const double a = boomAngle(c) * kPi / 180.0;
        const double ax = 0.6 + 1.3 * std::cos(a) - 1.25, ay = 2.1 + 1.3 * std::sin(a) - 1.05;
        return Ops{Op::translate(std::hypot(ax, ay) - 1.0, 0, 0)};
    };
    ram.add(std::move(ramRod));
    front.add(std::move(ram));

    // Boom: two bent arms joined by cross tubes, pivoting on the tower.
    Mesh arms;
    const std::vector<glm::vec2> arm = {{-0.15f, -0.15f}, {1.4f, -0.22f}, {3.05f, -0.12f}, {3.05f, 0.12f}, {1.4f, 0.2f}, {-0.15f, 0.15f}};
    for (float z : {-0.62f, 0.62f}) append(arms, moved(extrude(arm, 0.14f), T(0, 0, z)));
    append(arms, rod({1.3f, 0, -0.62f}, {1.3f, 0, 0.62f}, 0.12f, 16));
    append(arms, rod({0, 0, -0.72f}, {0, 0, 0.72f}, 0.1f, 16));
    Node boom = part("boom", std::move(arms), paintBoom, {Op::translate(0.6, 2.1, 0)});
    boom.animate = [](const EvalContext& c) { return Ops{Op::rotate(boomAngle(c), 0, 0, 1)}; };
    // Bucket: a C-shaped shell hanging on the boom tips; it stays level, curls and dumps at the top.
    const std::vector<glm::vec2> shell = {{0.05f, 0.65f}, {-0.15f, 0.25f}, {-0.1f, -0.2f}, {0.25f, -0.4f}, {1.3f, -0.42f}, {1.42f, -0.36f},
                                          {1.25f, -0.31f}, {0.32f, -0.3f}, {0.05f, -0.14f}, {-0.03f, 0.22f}, {0.16f, 0.6f}};
    Mesh bucketMesh = extrude(shell, 2.5f);
    for (float z : {-1.25f, 1.25f}) append(bucketMesh, moved(extrude({{0.05f, 0.62f}, {-0.12f, 0.2f}, {0.0f, -0.3f}, {1.3f, -0.4f}, {1.0f, 0.0f}}, 0.06f), T(0, 0, z)));
    Node bucket = part("bucket", std::move(bucketMesh), steel, {Op::translate(3.0, 0, 0)}, Submission::DrawArrays);
    bucket.animate = [](const EvalContext& c) {
        const double u = cycle(c.time);
        const double dump = -55.0 * std::max(0.0, 1.0 - std::abs(u - 0.5) / 0.09);
        const double curl = u > 0.12 && u < 0.88 ? 12.0 : 0.0;
        return Ops{Op::rotate(-boomAngle(c) + dump + curl + c.control("bucket"), 0, 0, 1)};
    };
    boom.add(std::move(bucket));
    front.add(std::move(boom));
    rear.add(std::move(front));
    s.root.add(std::move(rear));
    return s;
}

}  // namespace lockstep::core::models
