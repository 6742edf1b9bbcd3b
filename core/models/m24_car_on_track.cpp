// core/models/m24_car_on_track.cpp — a car driving round a circular track: body -> steering knuckles -> front wheels; rear wheels roll.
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


constexpr double kTrackR = 7.0;    // centre line of the road
constexpr double kWheelBase = 2.6;
constexpr double kWheelR = 0.33;
constexpr double kDur = 10.0;      // one lap at the default speed

struct Drive {
    double angle = 0, radius = kTrackR, dist = 0, steer = 0;
};
Drive drive(const EvalContext& c) {
    Drive d;
    d.radius = kTrackR + c.control("lane");
    d.dist = c.control("speed") * c.time;
    d.angle = d.dist / d.radius;  // radians round the centre, counter-clockwise seen from above
    d.steer = std::atan(kWheelBase / d.radius) * 180.0 / kPi;  // the front wheels follow the curve
    return d;
}

}  // namespace

Scene carOnTrack() {
    Scene s;
    s.name = "car-on-track";
    s.description = "A car driving around a circular track, wheels rolling and front wheels steering (manual variant 24)";
    s.clearColor = {0.62f, 0.76f, 0.92f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 100.0;
    s.camera.eye = {14.0, 13.0, 20.5};
    s.camera.center = {0.0, -0.8, 0.8};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 18.0f);
    s.duration = kDur;
    const double lapSpeed = 2.0 * kPi * kTrackR / kDur;
    s.controls = {
        {"speed", "driving speed", "m/s", 0.0, 12.0, lapSpeed, 2.0, "Down", "Up"},
        {"lane", "distance from the centre line (+ outwards)", "m", -1.2, 1.2, 0.0, 0.6, "Left", "Right"},
    };

    const Material grass = mat({0.35f, 0.58f, 0.25f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material infield = mat({0.4f, 0.63f, 0.28f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material asphalt = mat({0.25f, 0.25f, 0.27f}, {0.15f, 0.15f, 0.15f}, 10.0f, 0.7f);
    const Material paint = mat({0.95f, 0.95f, 0.9f}, {0.2f, 0.2f, 0.2f}, 10.0f, 0.7f);
    const Material kerbRed = mat({0.85f, 0.12f, 0.1f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material kerbWhite = mat({0.92f, 0.92f, 0.92f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material checkerBlack = mat({0.05f, 0.05f, 0.05f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material trunk = mat({0.4f, 0.26f, 0.14f}, {0.05f, 0.05f, 0.05f}, 4.0f);
    const Material leaves = mat({0.16f, 0.42f, 0.18f}, {0.1f, 0.1f, 0.1f}, 8.0f);
    const Material carPaint = mat({0.1f, 0.3f, 0.8f}, {1.0f, 1.0f, 1.0f}, 100.0f);
    const Material glass = glassMat({0.15f, 0.2f, 0.28f}, 0.55f);
    const Material rubber = mat({0.06f, 0.06f, 0.06f}, {0.15f, 0.15f, 0.15f}, 8.0f);
    const Material alloy = mat({0.75f, 0.76f, 0.8f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.5f);
    const Material headlight = glow({1.0f, 1.0f, 0.9f}, {1.0f, 0.95f, 0.75f});
    const Material taillight = glow({0.8f, 0.05f, 0.05f}, {0.7f, 0.05f, 0.05f});
    const Material bumperMat = mat({0.1f, 0.1f, 0.11f}, {0.5f, 0.5f, 0.5f}, 40.0f);

    s.root.name = "circuit";
    Node ground = part("grass", disk(kTrackR + 2.2f, 14.0f, 64), grass, {Op::translate(0, -0.02, 0)});
    ground.add(part("infield", disk(0.0f, float(kTrackR) - 2.2f, 64, false, Prim::TriangleFan), infield, {}, Submission::Immediate));
    Node road = part("road", disk(float(kTrackR) - 2.0f, float(kTrackR) + 2.0f, 96), asphalt, {}, Submission::DrawElements);
    Mesh lines;
    const int dashes = 36;
    for (int i = 0; i < dashes; i++) {
        const float a0 = float(2 * kPi * i / dashes), a1 = a0 + float(2 * kPi / dashes * 0.5);
        Mesh seg;
        seg.mode = Prim::Triangles;
        const int k = 4;
        for (int j = 0; j < k; j++) {
            const float b0 = a0 + (a1 - a0) * j / k, b1 = a0 + (a1 - a0) * (j + 1) / k;
            const float r0 = float(kTrackR) - 0.08f, r1 = float(kTrackR) + 0.08f;
            const glm::vec3 p[4] = {{r0 * std::cos(b0), 0, -r0 * std::sin(b0)}, {r1 * std::cos(b0), 0, -r1 * std::sin(b0)},
                                    {r1 * std::cos(b1), 0, -r1 * std::sin(b1)}, {r0 * std::cos(b1), 0, -r0 * std::sin(b1)}};
            for (int t : {0, 1, 2, 0, 2, 3}) {
                seg.positions.push_back(glm::vec4(p[t], 1.0f));
                seg.normals.push_back({0, 1, 0});
            }
        }
        append(lines, seg);
    }
    for (float r : {float(kTrackR) - 1.85f, float(kTrackR) + 1.85f}) append(lines, disk(r - 0.06f, r + 0.06f, 96));
    road.add(part("lane_markings", std::move(lines), paint, {Op::translate(0, 0.01, 0)}));
    // Kerbs: alternating red and white blocks along both edges.
    Mesh red, white;
    const int blocks = 48;
    for (int i = 0; i < blocks; i++) {
        for (float r : {float(kTrackR) - 2.15f, float(kTrackR) + 2.15f}) {
            const float a = float(2 * kPi * (i + 0.5) / blocks);
            const float len = r * float(2 * kPi / blocks);
            Mesh b = moved(box({0.3f, 0.08f, len * 1.01f}), T(r * std::cos(a), 0.04f, -r * std::sin(a)) * R(glm::degrees(a), kY));
            append(i % 2 == 0 ? red : white, b);
        }
    }
    road.add(part("kerb_red", std::move(red), kerbRed));
    road.add(part("kerb_white", std::move(white), kerbWhite));
    // Start line: a chequered band across the road at angle 0.
    Mesh blackSq, whiteSq;
    for (int i = 0; i < 16; i++)
        for (int j = 0; j < 2; j++)
            append((i + j) % 2 == 0 ? blackSq : whiteSq, boxAt({float(kTrackR) - 2.0f + 0.25f * i, 0.0f, -0.5f + 0.25f * j}, {float(kTrackR) - 1.75f + 0.25f * i, 0.02f, -0.25f + 0.25f * j}));
    road.add(part("start_black", std::move(blackSq), checkerBlack, {Op::translate(0, 0.005, 0.25)}));
    road.add(part("start_white", std::move(whiteSq), paint, {Op::translate(0, 0.004, 0.25)}));
    road.children.back().front.specular = glm::vec4(0.3f, 0.3f, 0.3f, 1.0f);
    ground.add(std::move(road));
    // Trees round the outside and in the infield.
    Mesh trunks, crowns;
    const glm::vec2 trees[] = {{-11, -4.2f}, {-10, 5}, {-3.4f, -11}, {5, -10.6f}, {10.6f, -4.2f}, {-7.2f, -9.4f}, {0.8f, -11.5f}, {11.5f, 0.8f}};
    for (glm::vec2 t : trees) {
        append(trunks, moved(cylinder(0.18f, 1.2f, 10), T(t.x, 0, t.y)));
        append(crowns, moved(cone(1.0f, 0.0f, 2.6f, 14), T(t.x, 1.0f, t.y)));
        append(crowns, moved(cone(0.75f, 0.0f, 2.0f, 14), T(t.x, 2.2f, t.y)));
    }
    ground.add(part("tree_trunks", std::move(trunks), trunk));
    ground.add(part("tree_crowns", std::move(crowns), leaves));
    s.root.add(std::move(ground));

    // The car faces +x; it is placed on the circle and turned to the tangent.
    std::vector<glm::vec2> side = {{-2.1f, 0.22f}};
    for (double cx : {-kWheelBase / 2 + 0.05, kWheelBase / 2 + 0.05})  // wheel arches
        for (int i = 0; i <= 8; i++) {
            const double a = kPi - kPi * i / 8;
            side.push_back({float(cx + 0.42 * std::cos(a)), float(kWheelR + 0.42 * std::sin(a) - (i == 0 || i == 8 ? 0.11 : 0.0))});
        }
    for (glm::vec2 p : {glm::vec2(2.05f, 0.22f), glm::vec2(2.15f, 0.45f), glm::vec2(2.1f, 0.68f), glm::vec2(0.9f, 0.8f), glm::vec2(-1.2f, 0.82f),
                        glm::vec2(-2.1f, 0.78f), glm::vec2(-2.18f, 0.5f)})
        side.push_back(p);
    Node car = part("car_body", extrude(side, 1.72f), carPaint, {}, Submission::DrawElements);
    car.animate = [](const EvalContext& c) {
        const Drive d = drive(c);
        return Ops{Op::translate(d.radius * std::cos(d.angle), 0, -d.radius * std::sin(d.angle)), Op::rotate(d.angle * 180.0 / kPi + 90.0, 0, 1, 0)};
    };
    Node cabin = part("cabin", extrude({{-1.5f, 0.8f}, {0.85f, 0.8f}, {0.15f, 1.3f}, {-1.15f, 1.32f}, {-1.65f, 0.82f}}, 1.5f), glass);
    car.add(std::move(transparent(cabin)));
    car.add(part("roof", boxAt({-1.12f, 1.3f, -0.66f}, {0.12f, 1.36f, 0.66f}), carPaint));
    car.children.back().front.diffuse = glm::vec4(0.08f, 0.26f, 0.72f, 1.0f);
    car.add(part("bumpers", joined({boxAt({2.0f, 0.2f, -0.88f}, {2.22f, 0.42f, 0.88f}), boxAt({-2.22f, 0.2f, -0.88f}, {-2.05f, 0.42f, 0.88f})}), bumperMat));
    Mesh heads, tails;
    for (float z : {-0.6f, 0.6f}) {
        append(heads, moved(box({0.06f, 0.14f, 0.36f}), T(2.13f, 0.58f, z)));
        append(tails, moved(box({0.06f, 0.12f, 0.32f}), T(-2.16f, 0.62f, z)));
    }
    car.add(part("headlights", std::move(heads), headlight, {}, Submission::Immediate));
    car.add(part("taillights", std::move(tails), taillight, {}, Submission::Immediate));
    for (int i = 0; i < 4; i++) {
        const bool front = i < 2;
        const double x = front ? kWheelBase / 2 + 0.05 : -kWheelBase / 2 + 0.05;
        const double z = i % 2 == 0 ? -0.78 : 0.78;
        const std::string name = std::string(front ? "wheel_f" : "wheel_r") + (i % 2 == 0 ? "l" : "r");
        Node wheel = wheelZ(name, float(kWheelR), 0.21f, 0.24f, rubber, alloy, {}, Submission::BufferObject);
        wheel.animate = [](const EvalContext& c) { return Ops{Op::rotate(std::fmod(anim::rollAngle(drive(c).dist, kWheelR), 360.0), 0, 0, 1)}; };
        if (front) {
            Node knuckle = group(name + "_knuckle", {Op::translate(x, kWheelR, z)});
            knuckle.animate = [](const EvalContext& c) { return Ops{Op::rotate(drive(c).steer, 0, 1, 0)}; };
            knuckle.add(std::move(wheel));
            car.add(std::move(knuckle));
        } else {
            wheel.ops = {Op::translate(x, kWheelR, z)};
            car.add(std::move(wheel));
        }
    }
    s.root.add(std::move(car));
    return s;
}

}  // namespace lockstep::core::models
