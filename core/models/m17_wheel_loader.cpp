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
#include "core/models/kit.h"

namespace lockstep::core::models {

namespace {

using namespace geometry;
using namespace kit;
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
