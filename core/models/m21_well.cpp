// core/models/m21_well.cpp — a working well: the windlass drum turns, the crank turns with it, the rope pays out and the bucket sinks.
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


constexpr double kDur = 10.0;
constexpr double kDrumR = 0.13;     // rope on the drum
constexpr double kDrumY = 1.75;     // axle height
constexpr double kRopeZ = 0.15;     // the rope leaves the drum on its front
constexpr double kBucketTop = 1.15; // bucket handle height when wound up

// How far the bucket has been let down: the windlass turns one way then back.
double lowered(const EvalContext& c) {
    const double u = loopPhase(c.time * c.control("speed"), kDur);
    return c.control("depth") * (0.5 - 0.5 * std::cos(2.0 * kPi * u));
}

}  // namespace

Scene well() {
    Scene s;
    s.name = "well";
    s.description = "A working well with a windlass: crank, drum, rope and bucket (manual variant 21)";
    s.clearColor = {0.72f, 0.83f, 0.94f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.5;
    s.camera.zFar = 40.0;
    s.camera.eye = {4.3, 3.9, 6.6};
    s.camera.center = {0.0, 1.45, 0.0};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 5.0f);
    s.duration = kDur;
    s.controls = {
        {"depth", "how far the bucket is let down", "m", 0.5, 2.6, 1.5, 0.5, "Up", "Down"},
        {"speed", "cranking speed", "x", 0.25, 2.0, 1.0, 0.5, "Left", "Right"},
    };

    const Material grass = mat({0.38f, 0.55f, 0.25f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material stone = mat({0.58f, 0.56f, 0.52f}, {0.15f, 0.15f, 0.15f}, 10.0f, 0.7f);
    const Material capStone = mat({0.68f, 0.66f, 0.62f}, {0.2f, 0.2f, 0.2f}, 12.0f, 0.7f);
    const Material wood = mat({0.5f, 0.33f, 0.17f}, {0.2f, 0.15f, 0.1f}, 12.0f);
    const Material drumWood = mat({0.62f, 0.45f, 0.25f}, {0.25f, 0.2f, 0.15f}, 14.0f);
    const Material shingles = mat({0.55f, 0.16f, 0.1f}, {0.2f, 0.15f, 0.15f}, 10.0f);
    const Material iron = mat({0.22f, 0.22f, 0.24f}, {0.7f, 0.7f, 0.7f}, 70.0f, 0.5f);
    const Material rope = mat({0.78f, 0.68f, 0.48f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material coil = mat({0.72f, 0.62f, 0.42f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material bucketWood = mat({0.6f, 0.4f, 0.2f}, {0.2f, 0.18f, 0.12f}, 16.0f);
    const Material bands = mat({0.35f, 0.35f, 0.38f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f);
    const Material shaftDark = mat({0.2f, 0.19f, 0.18f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    Material water = glassMat({0.25f, 0.5f, 0.7f}, 0.7f);

    s.root.name = "yard";
    s.root.add(part("ground", disk(0.78f, 6.0f, 64), grass));
    // Stone ring: a thick tube, its inner wall going down the shaft; a cap ring on top.
    Node ring = part("well_ring", revolve({{0.78f, -3.0f}, {0.78f, -3.0f}, {0.95f, -3.0f}, {0.95f, -3.0f}, {0.95f, 0.75f}, {0.95f, 0.75f},
                                           {0.78f, 0.75f}, {0.78f, 0.75f}, {0.78f, -3.0f}}, 40, true),
                     stone, {}, Submission::DrawElements);
    ring.add(part("ring_cap", torus(0.87f, 0.11f, 40, 10), capStone, {Op::translate(0, 0.78, 0)}));
    ring.add(part("shaft_floor", disk(0.0f, 0.8f, 24), shaftDark, {Op::translate(0, -2.9, 0)}));
    Node waterNode = part("water", disk(0.0f, 0.79f, 32, false, Prim::TriangleFan), water, {Op::translate(0, 0.25, 0)}, Submission::Immediate);
    ring.add(std::move(transparent(waterNode)));

    // Posts, cross beam and a gable roof.
    Mesh posts;
    for (float x : {-1.1f, 1.1f}) append(posts, boxAt({x - 0.08f, 0.0f, -0.08f}, {x + 0.08f, 2.55f, 0.08f}));
    append(posts, boxAt({-1.25f, 2.55f, -0.1f}, {1.25f, 2.68f, 0.1f}));
    Node frame = part("posts", std::move(posts), wood);
    Mesh roof = extrude({{-1.05f, 2.35f}, {0.0f, 3.05f}, {1.05f, 2.35f}, {1.05f, 2.47f}, {0.0f, 3.19f}, {-1.05f, 2.47f}}, 2.9f);
    transform(roof, R(90, kY));
    frame.add(part("roof", std::move(roof), shingles));
    frame.add(part("ridge", rod({-1.45f, 3.16f, 0}, {1.45f, 3.16f, 0}, 0.06f, 12), wood));

    // Windlass: the drum turns on its axle; the crank and the coil of rope turn with it.
    Node drum = part("drum", joined({rod({-1.02f, 0, 0}, {1.02f, 0, 0}, 0.11f, 20), rod({-1.2f, 0, 0}, {1.2f, 0, 0}, 0.03f, 10)}), drumWood,
                     {Op::translate(0, kDrumY, 0)});
    drum.animate = [](const EvalContext& c) { return Ops{Op::rotate(std::fmod(-lowered(c) / kDrumR * 180.0 / kPi, 360.0), 1, 0, 0)}; };
    drum.add(part("rope_coil", rod({-0.32f, 0, 0}, {0.32f, 0, 0}, float(kDrumR), 24), coil));
    drum.add(part("crank", joined({rod({1.2f, 0, 0}, {1.2f, 0.42f, 0}, 0.025f, 10), rod({1.2f, 0.42f, 0}, {1.45f, 0.42f, 0}, 0.028f, 10),
                                    moved(sphere(0.045f, 10, 6), T(1.2f, 0, 0))}), iron, {}, Submission::DrawArrays));
    frame.add(std::move(drum));

    // The rope hangs from the drum's front; the bucket hangs on it and sways a little.
    Node hanger = group("hanger", {Op::translate(0, kDrumY, kRopeZ)});
    hanger.animate = [](const EvalContext& c) { return Ops{Op::rotate(anim::oscillate(c.time, 2.0, 2.3), 1, 0, 0)}; };
    Node ropeNode = part("rope", moved(cylinder(0.014f, 1.0f, 8, false), T(0, -1.0f, 0)), rope);
    ropeNode.animate = [](const EvalContext& c) { return Ops{Op::scale(1, kDrumY - kBucketTop + lowered(c), 1)}; };
    hanger.add(std::move(ropeNode));
    Node bucket = part("bucket", revolve({{0.0f, -0.4f}, {0.15f, -0.4f}, {0.15f, -0.4f}, {0.19f, 0.0f}, {0.19f, 0.0f}, {0.17f, 0.0f}, {0.17f, 0.0f}, {0.13f, -0.36f}, {0.13f, -0.36f}, {0.0f, -0.36f}}, 28, true),
                       bucketWood, {Op::translate(0, kBucketTop - kDrumY - 0.19, 0)});
    bucket.animate = [](const EvalContext& c) { return Ops{Op::translate(0, -lowered(c), 0)}; };
    bucket.add(part("bucket_bands", joined({moved(torus(0.165f, 0.012f, 28, 6), T(0, -0.33f, 0)), moved(torus(0.187f, 0.012f, 28, 6), T(0, -0.06f, 0))}), bands));
    Mesh handle = torus(0.19f, 0.01f, 24, 6);
    transform(handle, R(90, kX));
    Node handleNode = part("bucket_handle", std::move(handle), iron, {});
    bucket.add(std::move(handleNode));
    hanger.add(std::move(bucket));
    frame.add(std::move(hanger));
    ring.add(std::move(frame));
    s.root.add(std::move(ring));
    return s;
}

}  // namespace lockstep::core::models
