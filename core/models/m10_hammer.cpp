// core/models/m10_hammer.cpp — variant 10: a hammer hitting a nail.
//
// A claw hammer swings about the hand's pivot and drives a nail into a wooden block, a little
// deeper with every blow, until the head is flush; then a new nail is set. Hierarchy:
//   bench -> block -> nail, old nail
//   swing (pivot) -> handle -> grip, head -> face, claw
// The hammer's contact angle is solved from the nail head's current height, so the face always
// lands on the nail (the manual's constraint made exact).
#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/animation.h"
#include "core/geometry.h"
#include "core/models.h"
#include "core/models/basics.h"

namespace lockstep::core::models {

namespace {

using namespace geometry;
using namespace basics;

// Geometry shared by the drivers (metres). The pivot is the hand; the handle lies along +x.
constexpr double kPivotX = -0.32, kPivotY = 0.205, kL = 0.32, kFace = 0.058;  // face below the handle axis
constexpr double kBlockTop = 0.1;
constexpr double kP0 = 0.085, kP1 = 0.004;  // nail head top above the block: first and flush
constexpr int kStrikes = 6;                 // blows per nail; one more cycle shows it driven home

double smooth(double x) { x = std::clamp(x, 0.0, 1.0); return x * x * (3 - 2 * x); }

// Hammer angle (deg, + lifts) at which the face touches a nail head whose top is at height h.
double contactAngle(double h) {
    const double rr = std::sqrt(kL * kL + kFace * kFace), phi = std::atan2(kFace, kL);
    return (phi + std::asin(std::clamp((h - kPivotY) / rr, -1.0, 1.0))) * 180.0 / kPi;
}

struct Blow { double angle, protrusion; };

// Cycle of one blow, u in [0,1): raise 0..0.55, hold ..0.7, swing down ..0.85, drive ..0.9, rest.
Blow blowAt(double t, double tempo, double lift) {
    const double cycles = t * tempo;
    const int loop = kStrikes + 1;
    double c = std::fmod(cycles, double(loop));
    if (c < 0) c += loop;
    const int j = int(std::floor(c));
    const double u = c - j;
    const double step = (kP0 - kP1) / kStrikes;
    auto prot = [&](double done) { return kP0 - step * std::min(done, double(kStrikes)); };
    const double drive = std::clamp((u - 0.85) / 0.05, 0.0, 1.0);
    const double p = prot(j + drive);
    const double before = contactAngle(kBlockTop + prot(j)), after = contactAngle(kBlockTop + prot(j + 1.0));
    const double rest = contactAngle(kBlockTop + prot(double(j)));  // at the start of the cycle
    double a;
    if (u < 0.55) a = rest + (lift - rest) * smooth(u / 0.55);
    else if (u < 0.7) a = lift + 4.0 * std::sin(kPi * (u - 0.55) / 0.15);  // wind-up
    else if (u < 0.85) { const double k = (u - 0.7) / 0.15; a = lift + (before - lift) * k * k; }  // accelerating blow
    else if (u < 0.9) a = contactAngle(kBlockTop + p);
    else a = after;
    return {a, p};
}

}  // namespace

Scene hammer() {
    Scene s;
    s.name = "hammer";
    s.description = "A claw hammer driving a nail into a block, deeper with each blow (manual variant 10)";
    s.clearColor = {0.7f, 0.74f, 0.78f, 1.0f};
    s.camera.fovy = 34.0;
    s.camera.zNear = 0.1;
    s.camera.zFar = 10.0;
    s.camera.eye = {0.1, 0.58, 1.2};
    s.camera.center = {-0.13, 0.25, 0.0};

    s.lights = keyAndFill({-0.6f, 1.0f, 0.8f}, {0.8f, 0.78f, 0.74f}, {0.8f, 0.8f, 0.8f},  // key: direction, diffuse, specular
                          {0.8f, 0.6f, 0.6f}, {0.3f, 0.3f, 0.34f}, {0.3f, 0.3f, 0.3f});  // fill: position, diffuse, specular

    const double tempo0 = 0.8;
    s.controls = {
        {"lift", "how high the hammer is raised", "deg", 25.0, 85.0, 60.0, 20.0, "Down", "Up"},
        {"tempo", "blows per second", "1/s", 0.3, 2.0, tempo0, 0.5, "Left", "Right"},
    };
    s.duration = (kStrikes + 1) / tempo0;

    const Material benchWood = mat({0.55f, 0.38f, 0.22f}, {0.15f, 0.12f, 0.1f}, 10.0f);
    const Material blockWood = mat({0.8f, 0.62f, 0.38f}, {0.2f, 0.18f, 0.14f}, 12.0f);
    const Material nailSteel = mat({0.55f, 0.56f, 0.58f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f);
    const Material oldNail = mat({0.45f, 0.4f, 0.36f}, {0.5f, 0.5f, 0.5f}, 40.0f, 0.5f);
    const Material headSteel = mat({0.3f, 0.32f, 0.35f}, {0.9f, 0.9f, 0.95f}, 80.0f, 0.5f);
    const Material faceSteel = mat({0.7f, 0.72f, 0.75f}, {1.0f, 1.0f, 1.0f}, 120.0f, 0.4f);
    const Material clawSteel = mat({0.25f, 0.27f, 0.3f}, {0.8f, 0.8f, 0.85f}, 70.0f, 0.5f);
    const Material hickory = mat({0.85f, 0.66f, 0.4f}, {0.35f, 0.3f, 0.25f}, 25.0f);
    const Material gripRubber = mat({0.75f, 0.12f, 0.08f}, {0.25f, 0.2f, 0.2f}, 12.0f);

    s.root.name = "workshop";
    Mesh top = box({0.95f, 0.05f, 0.5f});
    append(top, moved(box({0.95f, 0.05f, 0.02f}), T(0, -0.05f, 0.24f)));  // apron
    Node& bench = s.root.add(part("bench", std::move(top), benchWood, {Op::translate(-0.15, -0.025, 0)}, Submission::DrawElements));

    Node& block = bench.add(part("block", box({0.26f, 0.1f, 0.16f}, Prim::Quads), blockWood, {Op::translate(0.15, 0.075, 0)}, Submission::Immediate));
    // Nail: origin at the underside of its head; the shank goes down into the block.
    Mesh nail = cylinder(0.012f, 0.004f, 24, true, true);
    append(nail, moved(cylinder(0.0035f, 0.11f, 12, false, true), T(0, -0.11f, 0)));
    append(nail, moved(cone(0.0f, 0.0035f, 0.012f, 12, false, true), T(0, -0.122f, 0)));
    Node& nailN = block.add(part("nail", std::move(nail), nailSteel));
    nailN.animate = [](const EvalContext& c) {
        const Blow b = blowAt(c.time, c.control("tempo"), c.control("lift"));
        return Ops{Op::translate(0, 0.05 + b.protrusion - 0.004, 0)};
    };
    block.add(part("old-nail", cylinder(0.011f, 0.003f, 20, true, true), oldNail, {Op::translate(-0.07, 0.05, 0.035)}));

    Node& swing = s.root.add(Node{});
    swing.name = "swing";
    swing.ops = {Op::translate(kPivotX, kPivotY, 0)};
    swing.animate = [](const EvalContext& c) {
        const Blow b = blowAt(c.time, c.control("tempo"), c.control("lift"));
        return Ops{Op::rotate(b.angle, 0, 0, 1)};
    };
    // Handle: a turned shaft along +x from the butt (behind the hand) into the head's eye.
    Mesh handle = revolve({{0.0f, 0.0f}, {0.015f, 0.0f}, {0.017f, 0.012f}, {0.0155f, 0.06f}, {0.0125f, 0.2f},
                           {0.0115f, 0.3f}, {0.012f, 0.38f}, {0.0f, 0.38f}},
                          24, true);
    transform(handle, T(-0.06f, 0, 0) * R(-90, {0, 0, 1}));
    transform(handle, glm::scale(glm::mat4(1.0f), {1.0f, 1.0f, 0.7f}));  // oval section
    Node& handleN = swing.add(part("handle", std::move(handle), hickory));
    Mesh grip = revolve({{0.0f, 0.0f}, {0.019f, 0.0f}, {0.0205f, 0.015f}, {0.019f, 0.1f}, {0.0165f, 0.15f}, {0.0f, 0.15f}}, 24, true);
    transform(grip, T(-0.065f, 0, 0) * R(-90, {0, 0, 1}));
    transform(grip, glm::scale(glm::mat4(1.0f), {1.0f, 1.0f, 0.72f}));
    handleN.add(part("grip", std::move(grip), gripRubber));

    // Head at the end of the handle: body around the eye, a polished face below, a claw above.
    Mesh body = cylinder(0.0165f, 0.075f, 28, true, true);
    transform(body, T(0, -0.047f, 0));
    append(body, moved(box({0.034f, 0.03f, 0.028f}), T(0, 0.0f, 0)));
    Node& head = handleN.add(part("head", std::move(body), headSteel, {Op::translate(kL, 0, 0)}));
    Mesh face = cone(0.0175f, 0.0155f, 0.011f, 28, true, true);
    transform(face, R(180, {1, 0, 0}));
    head.add(part("face", std::move(face), faceSteel, {Op::translate(0, -0.047, 0)}));
    std::vector<glm::vec2> outer, inner;
    const int n = 12;
    for (int i = 0; i <= n; i++) {
        const float a = glm::radians(70.0f * i / n), th = 0.014f * (1.0f - 0.8f * i / n);
        outer.push_back({-0.075f + (0.075f + th) * std::cos(a), 0.025f + (0.075f + th) * std::sin(a)});
        inner.push_back({-0.075f + (0.075f - th) * std::cos(a), 0.025f + (0.075f - th) * std::sin(a)});
    }
    std::vector<glm::vec2> clawOutline = inner;
    clawOutline.insert(clawOutline.end(), outer.rbegin(), outer.rend());
    Mesh claw = moved(extrude(clawOutline, 0.011f), T(0, 0, 0.0075f));
    append(claw, moved(extrude(clawOutline, 0.011f), T(0, 0, -0.0075f)));
    head.add(part("claw", std::move(claw), clawSteel));
    return s;
}

}  // namespace lockstep::core::models
