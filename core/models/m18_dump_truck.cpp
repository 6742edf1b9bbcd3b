// core/models/m18_dump_truck.cpp — a dump truck that reverses to a pile, tips its body (telescopic ram, swinging tailgate) and drives off.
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

constexpr double kDur = 12.0;
constexpr double kPivotX = -3.45, kPivotY = 1.35;  // body hinge on the chassis
constexpr double kRamBaseX = 1.6, kRamBaseY = 1.2, kLugX = 5.2, kLugY = 0.8;  // ram base; lug on the body's front wall
constexpr int kStages = 5;  // telescopic stages inside the barrel
constexpr double kStageLen = 1.0;

double phase(double t) {
    double u = std::fmod(t / kDur, 1.0);
    return u < 0 ? u + 1.0 : u;
}
double smooth01(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}
// Distance reversed: back to the pile over the first 30 % of the cycle, parked while tipping, forward again over the last 30 %.
double distance(const EvalContext& c) {
    const double u = phase(c.time);
    const double k = u < 0.3 ? smooth01(u / 0.3) : (u < 0.7 ? 1.0 : 1.0 - smooth01((u - 0.7) / 0.3));
    return c.control("travel") * k;
}
// Body angle: raised while parked (35 % .. 65 % of the cycle), plus the driver's manual lift.
double tipAngle(const EvalContext& c) {
    const double u = phase(c.time);
    const double k = u < 0.32 || u > 0.68 ? 0.0 : std::sin(kPi * (u - 0.32) / 0.36);
    return std::min(48.0 * k * k + c.control("tip"), 50.0);
}
glm::dvec2 ramVector(const EvalContext& c) {
    const double a = tipAngle(c) * kPi / 180.0;
    return {kPivotX + kLugX * std::cos(a) - kLugY * std::sin(a) - kRamBaseX, kPivotY + kLugX * std::sin(a) + kLugY * std::cos(a) - kRamBaseY};
}
// How far each stage slides out of the one below it.
double stageExtension(const EvalContext& c) { return std::max(0.0, glm::length(ramVector(c)) - kStageLen) / kStages; }

}  // namespace

Scene dumpTruck() {
    Scene s;
    s.name = "dump-truck";
    s.description = "A moving dump truck whose body rises and lowers (manual variant 18)";
    s.clearColor = {0.74f, 0.83f, 0.93f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 80.0;
    s.camera.eye = {9.0, 7.5, 16.5};
    s.camera.center = {-1.6, 1.7, 0.0};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 14.0f);
    s.duration = kDur;
    s.controls = {
        {"travel", "distance reversed before tipping", "m", 0.0, 5.0, 4.0, 2.0, "Down", "Up"},
        {"tip", "extra body lift", "deg", 0.0, 50.0, 0.0, 20.0, "PageDown", "PageUp"},
    };

    const Material cabPaint = mat({0.78f, 0.12f, 0.1f}, {0.8f, 0.8f, 0.8f}, 70.0f);
    const Material bodyPaint = mat({0.95f, 0.62f, 0.1f}, {0.5f, 0.5f, 0.4f}, 40.0f);
    const Material gatePaint = mat({0.9f, 0.56f, 0.08f}, {0.5f, 0.5f, 0.4f}, 40.0f);
    const Material frameMat = mat({0.12f, 0.12f, 0.13f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material rubber = mat({0.06f, 0.06f, 0.06f}, {0.15f, 0.15f, 0.15f}, 8.0f);
    const Material rimMat = mat({0.75f, 0.76f, 0.78f}, {0.9f, 0.9f, 0.9f}, 80.0f, 0.5f);
    const Material windowMat = mat({0.1f, 0.16f, 0.22f}, {0.9f, 0.9f, 0.95f}, 110.0f, 0.8f);
    const Material chrome = mat({0.7f, 0.72f, 0.75f}, {0.95f, 0.95f, 0.95f}, 100.0f, 0.4f);
    const Material ramMat = mat({0.85f, 0.86f, 0.88f}, {1.0f, 1.0f, 1.0f}, 120.0f, 0.4f);
    const Material headlamp = glow({0.95f, 0.95f, 0.85f}, {0.95f, 0.92f, 0.7f});
    const Material asphalt = mat({0.36f, 0.37f, 0.38f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material sand = mat({0.82f, 0.7f, 0.45f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);

    s.root.name = "yard";
    s.root.add(part("ground", boxAt({-18, -0.1f, -14}, {16, 0, 12}), asphalt));
    s.root.add(part("sand_pile", cone(1.8f, 0.2f, 1.0f, 32), sand, {Op::translate(-9.4, 0, 0)}, Submission::Immediate));

    Node truck = group("truck", {Op::translate(1.0, 0, 0)});  // reverses to the tipping spot, then drives off
    truck.animate = [](const EvalContext& c) { return Ops{Op::translate(-distance(c), 0, 0)}; };

    // Chassis: two rails, cross members, mudguards, fuel tank, bumper.
    Mesh frame;
    for (float z : {-0.45f, 0.45f}) append(frame, boxAt({-3.7f, 0.85f, z - 0.09f}, {4.0f, 1.2f, z + 0.09f}));
    for (float x : {-3.0f, -1.0f, 1.0f, 3.0f}) append(frame, boxAt({x - 0.08f, 0.9f, -0.45f}, {x + 0.08f, 1.15f, 0.45f}));
    append(frame, boxAt({3.95f, 0.55f, -1.2f}, {4.15f, 0.9f, 1.2f}));
    for (float zs : {-1.0f, 1.0f}) append(frame, boxAt({-3.5f, 1.2f, zs * 0.55f}, {-0.9f, 1.3f, zs * 1.25f}));
    Node chassis = part("chassis", std::move(frame), frameMat, {}, Submission::DrawElements);
    chassis.add(part("fuel_tank", rod({1.0f, 0.75f, 0.9f}, {2.0f, 0.75f, 0.9f}, 0.3f, 20), chrome));

    // Cab: side profile extruded across the truck, windows proud of it, headlamps, exhaust stack.
    Node cab = part("cab", extrude({{2.1f, 1.2f}, {3.95f, 1.2f}, {4.0f, 2.05f}, {3.75f, 2.95f}, {3.55f, 3.05f}, {2.1f, 3.05f}}, 2.3f), cabPaint);
    Mesh win = boxAt({3.86f, 2.15f, -0.98f}, {3.96f, 2.8f, 0.98f});
    transform(win, T(3.9f, 2.47f, 0) * R(-12.0f, kZ) * T(-3.9f, -2.47f, 0));
    for (float zs : {-1.0f, 1.0f}) append(win, boxAt({2.85f, 2.15f, zs * 1.14f - 0.02f}, {3.55f, 2.8f, zs * 1.17f}));
    cab.add(part("windows", std::move(win), windowMat));
    Mesh lamps;
    for (float z : {-0.85f, 0.85f}) append(lamps, moved(cylinder(0.14f, 0.06f, 16), T(3.97f, 1.55f, z) * R(-90, kZ)));
    cab.add(part("headlamps", std::move(lamps), headlamp));
    cab.add(part("exhaust", rod({1.95f, 1.3f, 0.95f}, {1.95f, 3.5f, 0.95f}, 0.08f, 16), chrome, {}, Submission::DrawArrays));
    chassis.add(std::move(cab));

    // Wheels: one steer axle, two driven rear axles; all roll with the distance driven.
    const float wr = 0.55f;
    const struct { const char* name; float x, z; } wheels[] = {
        {"wheel_fl", 3.0f, -1.0f}, {"wheel_fr", 3.0f, 1.0f}, {"wheel_ml", -1.55f, -1.0f},
        {"wheel_mr", -1.55f, 1.0f}, {"wheel_rl", -2.8f, -1.0f}, {"wheel_rr", -2.8f, 1.0f}};
    for (const auto& w : wheels) {
        Node n = wheelZ(w.name, wr, 0.32f, 0.45f, rubber, rimMat, {Op::translate(w.x, wr, w.z)});
        n.animate = [wr](const EvalContext& c) { return Ops{Op::rotate(std::fmod(anim::rollAngle(-distance(c), wr), 360.0), 0, 0, 1)}; };
        chassis.add(std::move(n));
    }

    // Tipping body: hinged at the rear of the chassis; the tailgate hangs from its top edge.
    Mesh bodyMesh = boxAt({0.0f, 0.0f, -1.2f}, {5.3f, 0.12f, 1.2f});
    for (float zs : {-1.0f, 1.0f})
        append(bodyMesh, moved(extrude({{0.0f, 0.1f}, {5.3f, 0.1f}, {5.3f, 1.45f}, {0.6f, 1.45f}, {0.0f, 1.2f}}, 0.1f), T(0, 0, zs * 1.15f)));
    append(bodyMesh, boxAt({5.2f, 0.1f, -1.2f}, {5.32f, 1.7f, 1.2f}));
    append(bodyMesh, boxAt({5.2f, 1.6f, -1.2f}, {6.1f, 1.7f, 1.2f}));  // cab protector
    for (float x : {0.6f, 1.8f, 3.0f, 4.2f})
        for (float zs : {-1.0f, 1.0f}) append(bodyMesh, boxAt({x, 0.0f, zs * 1.2f}, {x + 0.1f, 1.45f, zs * 1.26f}));  // side ribs
    Node body = part("dump_body", std::move(bodyMesh), bodyPaint, {Op::translate(kPivotX, kPivotY, 0)});
    body.animate = [](const EvalContext& c) { return Ops{Op::rotate(tipAngle(c), 0, 0, 1)}; };
    Node gate = part("tailgate", joined({boxAt({-0.1f, -1.3f, -1.18f}, {0.0f, 0.0f, 1.18f}), rod({-0.05f, 0, -1.2f}, {-0.05f, 0, 1.2f}, 0.07f, 12)}),
                     gatePaint, {Op::translate(0.02, 1.42, 0)});
    gate.animate = [](const EvalContext& c) { return Ops{Op::rotate(-tipAngle(c), 0, 0, 1)}; };  // hangs plumb
    body.add(std::move(gate));
    chassis.add(std::move(body));

    // Hoist ram: the barrel pivots on the chassis, aims at the body's lug; the rod telescopes out.
    Node ram = part("hoist_ram", rod({0, 0, 0}, {float(kStageLen), 0, 0}, 0.17f, 16), frameMat, {Op::translate(kRamBaseX, kRamBaseY, 0)});
    ram.animate = [](const EvalContext& c) {
        const glm::dvec2 v = ramVector(c);
        return Ops{Op::rotate(std::atan2(v.y, v.x) * 180.0 / kPi, 0, 0, 1)};
    };
    Node* stage = &ram;
    for (int i = 0; i < kStages; i++) {
        Material m = ramMat;
        m.diffuse = glm::vec4(0.86f - 0.03f * i, 0.87f - 0.03f * i, 0.9f - 0.02f * i, 1.0f);  // each stage its own
        Node st = part("hoist_stage" + std::to_string(i + 1), rod({0, 0, 0}, {float(kStageLen), 0, 0}, 0.15f - 0.02f * i, 16), m);
        st.animate = [](const EvalContext& c) { return Ops{Op::translate(stageExtension(c), 0, 0)}; };
        stage = &stage->add(std::move(st));
    }
    chassis.add(std::move(ram));

    truck.add(std::move(chassis));
    s.root.add(std::move(truck));
    return s;
}

}  // namespace lockstep::core::models
