// core/models/m15_apc.cpp — variant 15: a moving armoured personnel carrier with a rotating turret.
//
// An eight-wheeled APC drives round a dirt ring; its wheels roll with the distance each one
// travels, the two front axles steer (Ackermann) and the turret sweeps while the gun elevates.
// Hierarchy (dependent objects indented):
//   ground -> track ring
//   apc (hull; moves and turns) -> upper hull, headlights, hatches, exhaust, antenna
//     axle 1..4 wheels (tyre -> hub; front two axles steer)
//     turret (turns) -> cupola, mantlet (elevates) -> gun -> muzzle, coax gun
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

constexpr double kRadius = 5.0;          // circle driven by the middle of the rear axle pair
constexpr float kWheelR = 0.56f, kWheelW = 0.38f, kTrack = 1.22f;
constexpr float kAxles[4] = {-0.7f, 0.7f, 2.7f, 4.1f};  // x of the axles (origin between the rear pair)

Mesh tyre(float ri, float ro, float w) {
    const float c = w * 0.25f;
    Mesh m = revolve({{ri, -w / 2}, {ro - c, -w / 2}, {ro, -w / 2 + c}, {ro, w / 2 - c}, {ro - c, w / 2}, {ri, w / 2}}, 32, true);
    transform(m, R(90, {1, 0, 0}));
    for (int i = 0; i < 16; i++) {  // tread blocks
        Mesh b = box({0.05f, 0.09f, w * 0.8f});
        transform(b, R(22.5f * i, {0, 0, 1}) * T(ro, 0, 0));
        append(m, b);
    }
    return m;
}

Mesh hub(float ri, float w) {
    Mesh m = revolve({{0, -w * 0.3f}, {ri, -w * 0.3f}, {ri, w * 0.3f}, {ri * 0.6f, w * 0.38f}, {ri * 0.3f, w * 0.52f}, {0, w * 0.52f}}, 24, false);
    transform(m, R(90, {1, 0, 0}));
    for (int i = 0; i < 8; i++) append(m, moved(cylinder(ri * 0.06f, w * 0.1f, 6, true, true), R(45.0f * i, {0, 0, 1}) * T(ri * 0.75f, 0, w * 0.33f) * R(90, {1, 0, 0})));
    return m;
}

}  // namespace

Scene apc() {
    Scene s;
    s.name = "apc";
    s.description = "An eight-wheeled armoured personnel carrier driving round a ring while its turret sweeps (manual variant 15)";
    s.clearColor = {0.7f, 0.78f, 0.86f, 1.0f};
    s.camera.fovy = 42.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 80.0;
    s.camera.eye = {-11.0, 17.0, 16.5};
    s.camera.center = {0.0, 0.3, 0.0};

    s.lights = keyAndFill({-0.5f, 1.0f, 0.6f}, {0.82f, 0.8f, 0.74f}, {0.6f, 0.6f, 0.6f},  // key: direction, diffuse, specular
                          {10.0f, 6.0f, 6.0f}, {0.3f, 0.3f, 0.35f}, {0.2f, 0.2f, 0.2f});  // fill: position, diffuse, specular

    const double v0 = 2.4;
    s.controls = {
        {"speed", "driving speed", "m/s", 0.0, 6.0, v0, 1.5, "Down", "Up"},
        {"turret", "turret bearing offset", "deg", -180.0, 180.0, 0.0, 60.0, "Left", "Right"},
        {"elevation", "gun elevation", "deg", -5.0, 25.0, 6.0, 10.0, "PageDown", "PageUp"},
    };
    s.duration = 2.0 * kPi * kRadius / v0;

    const Material sand = mat({0.72f, 0.64f, 0.46f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material dirt = mat({0.5f, 0.4f, 0.28f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material armour = mat({0.33f, 0.38f, 0.2f}, {0.35f, 0.35f, 0.3f}, 25.0f);
    const Material armourUpper = mat({0.36f, 0.41f, 0.22f}, {0.35f, 0.35f, 0.3f}, 25.0f);
    const Material turretMat = mat({0.3f, 0.36f, 0.19f}, {0.4f, 0.4f, 0.35f}, 30.0f);
    const Material hatchMat = mat({0.27f, 0.32f, 0.17f}, {0.4f, 0.4f, 0.35f}, 30.0f);
    const Material gunSteel = mat({0.2f, 0.21f, 0.2f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material muzzle = mat({0.12f, 0.12f, 0.12f}, {0.8f, 0.8f, 0.8f}, 80.0f);
    const Material rubber = mat({0.08f, 0.08f, 0.08f}, {0.15f, 0.15f, 0.15f}, 8.0f, 0.8f);
    const Material hubMat = mat({0.28f, 0.32f, 0.18f}, {0.5f, 0.5f, 0.45f}, 40.0f);
    const Material lamp = mat({0.9f, 0.9f, 0.8f}, {1, 1, 1}, 100.0f, 0.5f, 1.0f, {0.9f, 0.9f, 0.7f});
    const Material exhaustMat = mat({0.25f, 0.2f, 0.17f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material antennaMat = mat({0.1f, 0.1f, 0.1f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material periscope = mat({0.15f, 0.25f, 0.3f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.5f);

    s.root.name = "range";
    Node& ground = s.root.add(part("ground", disk(0.0f, 14.0f, 64, false, Prim::TriangleFan), sand, {}, Submission::DrawArrays));
    ground.add(part("track", disk(float(kRadius) - 2.0f, float(kRadius) + 2.0f, 72), dirt, {Op::translate(0, 0.01, 0)}));

    // Hull, forward +x, right +z. Origin on the ground below the middle of the rear axle pair.
    const float hx = 1.7f;  // hull centre offset forwards
    std::vector<glm::vec2> lower = {{-3.75f, 0.5f}, {3.0f, 0.5f}, {3.95f, 1.15f}, {-3.9f, 1.15f}};
    std::vector<glm::vec2> upper = {{-3.9f, 1.15f}, {3.95f, 1.15f}, {2.7f, 1.92f}, {-3.3f, 2.0f}, {-3.95f, 1.5f}};
    for (auto& p : lower) p.x += hx;
    for (auto& p : upper) p.x += hx;
    Node& hull = s.root.add(part("apc", extrude(lower, 2.2f), armour));
    hull.animate = [](const EvalContext& c) {
        const double theta = c.control("speed") * c.time / kRadius * 180.0 / kPi;
        return Ops{Op::rotate(theta, 0, 1, 0), Op::translate(kRadius, 0, 0), Op::rotate(90, 0, 1, 0)};
    };
    Node& top = hull.add(part("upper-hull", extrude(upper, 2.9f), armourUpper, {}, Submission::DrawElements));
    {
        Mesh lights;
        for (int side = -1; side <= 1; side += 2) append(lights, moved(cylinder(0.09f, 0.08f, 14, true, true), T(hx + 3.55f, 1.55f, side * 1.05f) * R(-58, {0, 0, 1})));
        top.add(part("headlights", std::move(lights), lamp));
        Mesh hatches;
        for (float x : {-1.6f, -0.6f}) for (int side = -1; side <= 1; side += 2) append(hatches, moved(cylinder(0.32f, 0.05f, 20, true, true), T(hx + x, 1.98f, side * 0.8f)));
        append(hatches, moved(box({0.9f, 0.05f, 0.8f}), T(hx + 2.3f, 1.94f, -0.6f) * R(-3.5f, {0, 0, 1})));
        top.add(part("hatches", std::move(hatches), hatchMat));
        Mesh scopes;
        for (int i = 0; i < 4; i++) append(scopes, moved(box({0.1f, 0.08f, 0.22f}), T(hx + 2.55f, 1.96f, -1.0f + i * 0.45f) * R(-30, {0, 0, 1})));
        top.add(part("periscopes", std::move(scopes), periscope));
        Mesh exh = moved(box({0.9f, 0.25f, 0.35f}), T(hx - 3.3f, 1.75f, 1.25f));
        top.add(part("exhaust", std::move(exh), exhaustMat));
        Node& ant = top.add(part("antenna", cylinder(0.015f, 2.2f, 6, true, true), antennaMat, {Op::translate(hx - 2.6, 2.0, -1.2)}));
        ant.animate = [](const EvalContext& c) {
            return Ops{Op::rotate(anim::oscillate(c.time, 6.0, 1.1) - 4.0 * c.control("speed") / 6.0 * 3.0, 0, 0, 1)};
        };
    }

    // Wheels: right ones face +z, left ones are turned round; the front two axles steer.
    for (int a = 0; a < 4; a++) {
        for (int side = -1; side <= 1; side += 2) {
            const std::string name = std::string("wheel-") + std::to_string(a + 1) + (side < 0 ? "-left" : "-right");
            const double xa = kAxles[a], zoff = side * kTrack;
            Node w = part(name, tyre(kWheelR * 0.6f, kWheelR, kWheelW), rubber, {Op::translate(xa, kWheelR, zoff)});
            w.animate = [a, side, xa, zoff](const EvalContext& c) {
                Ops o;
                if (a >= 2) o.push_back(Op::rotate(std::atan2(xa, kRadius + zoff) * 180.0 / kPi, 0, 1, 0));
                if (side < 0) o.push_back(Op::rotate(180, 0, 1, 0));
                const double dist = c.control("speed") * c.time * std::hypot(kRadius + zoff, xa) / kRadius;
                const double roll = anim::rollAngle(dist, kWheelR);
                o.push_back(Op::rotate(side < 0 ? -roll : roll, 0, 0, 1));
                return o;
            };
            w.add(part(name + "-hub", hub(kWheelR * 0.6f, kWheelW), hubMat));
            hull.add(std::move(w));
        }
    }

    // Turret: a frustum on the roof, the mantlet and gun elevate inside it.
    Node& turret = hull.add(part("turret", cone(0.78f, 0.62f, 0.5f, 28, true, true), turretMat, {Op::translate(hx + 1.2, 1.95, 0)}));
    turret.animate = [](const EvalContext& c) {
        const double sweep = anim::oscillate(c.time, 70.0, 9.0);
        return Ops{Op::rotate(sweep + c.control("turret"), 0, 1, 0)};
    };
    turret.add(part("cupola", cylinder(0.28f, 0.12f, 16, true, true), hatchMat, {Op::translate(-0.25, 0.5, 0.2)}));
    Node& mantlet = turret.add(part("mantlet", moved(box({0.3f, 0.32f, 0.42f}), glm::mat4(1.0f)), gunSteel, {Op::translate(0.62, 0.26, 0)}));
    mantlet.animate = [](const EvalContext& c) {
        return Ops{Op::rotate(c.control("elevation") + anim::oscillate(c.time, 3.0, 4.5), 0, 0, 1)};
    };
    Node& gun = mantlet.add(part("gun", moved(cylinder(0.06f, 2.0f, 14, true, true), R(-90, {0, 0, 1})), gunSteel, {Op::translate(0.1, 0.04, -0.06)}));
    gun.add(part("muzzle", moved(cylinder(0.085f, 0.22f, 14, true, true), R(-90, {0, 0, 1})), muzzle, {Op::translate(1.9, 0, 0)}));
    mantlet.add(part("coax-gun", moved(cylinder(0.03f, 0.9f, 8, true, true), R(-90, {0, 0, 1})), muzzle, {Op::translate(0.1, -0.04, 0.12)}));
    return s;
}

}  // namespace lockstep::core::models
