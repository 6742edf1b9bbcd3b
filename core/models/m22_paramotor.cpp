// core/models/m22_paramotor.cpp — a flying paramotor: wing -> lines -> pilot -> motor frame -> propeller; clouds and fields stream past.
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
constexpr double kAirspeed = 9.0;  // m/s: how fast the scenery streams past
constexpr double kArcR = 5.6;      // radius of the wing's arc about the risers
constexpr int kCells = 14;

// Flight state: a gentle weave left and right with the bank that goes with it.
struct Flight {
    double z = 0, y = 0, yaw = 0, bank = 0, pitch = 0;
};
Flight flight(const EvalContext& c) {
    const double w = 2.0 * kPi / kDur;
    Flight f;
    f.z = 1.6 * std::sin(w * c.time) + 0.05 * c.control("bank");
    f.yaw = -12.0 * std::cos(w * c.time) - 0.3 * c.control("bank");
    f.bank = -18.0 * std::sin(w * c.time + 0.6) - c.control("bank");
    f.y = 0.5 * std::sin(2.0 * w * c.time) + 2.0 * (c.control("throttle") - 0.6);
    f.pitch = 6.0 * (c.control("throttle") - 0.6) + 2.0 * std::sin(2.0 * w * c.time + 1.0);
    return f;
}
std::vector<glm::vec2> airfoil(float chord, float thick) {
    std::vector<glm::vec2> up, lo;
    const int n = 10;
    for (int i = 0; i <= n; i++) {
        const float x = 1.0f - 0.5f * (1.0f - std::cos(float(kPi) * i / n)) * 1.0f;  // 1 .. 0 (trailing to leading)
        const float yt = 5.0f * thick * (0.2969f * std::sqrt(x) - 0.126f * x - 0.3516f * x * x + 0.2843f * x * x * x - 0.1015f * x * x * x * x);
        up.push_back({(0.5f - x) * chord, yt});
        lo.push_back({(0.5f - x) * chord, -0.6f * yt});
    }
    std::vector<glm::vec2> out;
    for (int i = n; i >= 0; i--) out.push_back(lo[n - i]);  // trailing edge -> leading edge along the bottom
    for (int i = n - 1; i >= 1; i--) out.push_back(up[i]);   // back along the top
    return out;
}

}  // namespace

Scene paramotor() {
    Scene s;
    s.name = "paramotor";
    s.description = "A flying paramotor (powered paraglider) with a spinning propeller (manual variant 22)";
    s.clearColor = {0.55f, 0.72f, 0.92f, 1.0f};
    s.camera.fovy = 40.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 200.0;
    s.camera.eye = {9.5, 5.0, 11.5};
    s.camera.center = {0.0, 2.7, 0.0};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 12.0f);
    s.duration = kDur;
    s.controls = {
        {"throttle", "engine throttle (climb and propeller speed)", "", 0.0, 1.0, 0.6, 0.3, "Down", "Up"},
        {"bank", "weight-shift turn", "deg", -25.0, 25.0, 0.0, 15.0, "Left", "Right"},
    };

    const Material wingA = mat({0.9f, 0.15f, 0.12f}, {0.5f, 0.5f, 0.5f}, 40.0f, 1.0f);
    const Material wingB = mat({0.98f, 0.85f, 0.2f}, {0.5f, 0.5f, 0.5f}, 40.0f, 1.0f);
    const Material lineMat = mat({0.25f, 0.25f, 0.28f}, {0.2f, 0.2f, 0.2f}, 10.0f, 0.8f);
    const Material jacket = mat({0.12f, 0.3f, 0.65f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material trousers = mat({0.18f, 0.18f, 0.2f}, {0.2f, 0.2f, 0.2f}, 12.0f);
    const Material skin = mat({0.85f, 0.65f, 0.5f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material helmet = mat({0.95f, 0.95f, 0.95f}, {0.9f, 0.9f, 0.9f}, 90.0f);
    const Material harness = mat({0.12f, 0.12f, 0.12f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material engine = mat({0.35f, 0.36f, 0.38f}, {0.8f, 0.8f, 0.8f}, 70.0f, 0.5f);
    const Material cageMat = mat({0.75f, 0.76f, 0.8f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.5f);
    const Material propMat = mat({0.45f, 0.28f, 0.14f}, {0.4f, 0.35f, 0.3f}, 40.0f);
    const Material hubMat = mat({0.8f, 0.1f, 0.1f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material cloudMat = mat({1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.9f);
    const Material fieldA = mat({0.42f, 0.6f, 0.26f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.8f);
    const Material fieldB = mat({0.7f, 0.64f, 0.3f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.8f);

    s.root.name = "sky";
    // Scenery: fields far below and clouds, streaming past at the airspeed (seamless: tiles of one period).
    Mesh fa, fb;
    for (int i = -10; i < 10; i++)
        for (int j = -12; j < 3; j++) {
            Mesh tile = groundGrid(i * 12.0f, i * 12.0f + 12.0f, j * 12.0f, j * 12.0f + 12.0f, 1);
            append((i + j + 100) % 2 == 0 ? fa : fb, tile);
        }
    Node fields = part("fields", std::move(fa), fieldA, {Op::translate(0, -30, 0)});
    fields.animate = [](const EvalContext& c) { return Ops{Op::translate(-std::fmod(kAirspeed * c.time, 24.0), 0, 0)}; };
    fields.add(part("fields_b", std::move(fb), fieldB, {Op::translate(0, 0.01, 0)}));
    s.root.add(std::move(fields));
    const struct { float x, y, z, s; } clouds[] = {{10, 7, -14, 1.6f}, {-20, 1, -22, 2.2f}, {35, -4, -10, 1.3f}, {-5, -8, -30, 2.8f}};
    for (int i = 0; i < 4; i++) {
        Mesh cl = joined({sphere(1.4f, 16, 8), moved(sphere(1.0f, 14, 7), T(1.5f, -0.3f, 0.2f)), moved(sphere(1.1f, 14, 7), T(-1.4f, -0.2f, -0.3f)),
                          moved(sphere(0.8f, 12, 6), T(0.4f, 0.8f, 0.5f))});
        Node cn = part("cloud" + std::to_string(i + 1), std::move(cl), cloudMat, {Op::translate(0, clouds[i].y, clouds[i].z), Op::scale(clouds[i].s, clouds[i].s * 0.7, clouds[i].s)});
        cn.front.ambient = glm::vec4(0.8f + 0.03f * i, 0.82f + 0.03f * i, 0.86f + 0.02f * i, 1.0f);  // each its own
        const float x0 = clouds[i].x;
        cn.animate = [x0](const EvalContext& c) { return Ops{Op::translate(45.0 - std::fmod(kAirspeed * c.time + 45.0 - x0, 90.0), 0, 0)}; };
        s.root.add(std::move(cn));
    }

    // The craft: the wing flies; the pilot hangs under it and swings; the propeller spins behind him.
    Node craft = group("paramotor");
    craft.animate = [](const EvalContext& c) {
        const Flight f = flight(c);
        return Ops{Op::translate(0, f.y, f.z), Op::rotate(f.yaw, 0, 1, 0), Op::translate(0, 1.05, 0), Op::rotate(f.bank, 1, 0, 0),
                   Op::rotate(f.pitch, 0, 0, 1), Op::translate(0, -1.05, 0)};
    };
    Mesh cellsA, cellsB, lines;
    const std::vector<glm::vec2> foil = airfoil(2.3f, 0.14f);
    const double span = 118.0;  // degrees of arc
    for (int i = 0; i < kCells; i++) {
        const double a0 = -span / 2 + span * i / kCells, a1 = a0 + span / kCells, am = (a0 + a1) / 2;
        const float width = float(kArcR * (a1 - a0) * kPi / 180.0) * 1.01f;
        Mesh cell = extrude(foil, width);
        transform(cell, T(0, 1.05f, 0) * R(float(-am), kX) * T(0.3f, float(kArcR), 0));
        append(i % 2 == 0 ? cellsA : cellsB, cell);
        // Two lines per cell, from the underside to the riser on its side.
        const float ca = float(std::cos(am * kPi / 180.0)), sa = float(std::sin(am * kPi / 180.0));
        const glm::vec3 riser(0.05f, 1.05f, am < 0 ? 0.22f : -0.22f);
        for (float x : {0.9f, -0.3f}) {
            const float r = float(kArcR) - 0.08f;
            append(lines, rod(riser, glm::vec3(x + 0.3f, 1.05f + r * ca, -r * sa), 0.012f, 4));
        }
    }
    Node wing = part("wing", std::move(cellsA), wingA);
    wing.add(part("wing_cells_b", std::move(cellsB), wingB));
    wing.add(part("lines", std::move(lines), lineMat));
    craft.add(std::move(wing));

    // Pilot, seated in the harness, holding the risers.
    Node pilot = part("pilot_torso", joined({rod({0, 0.2f, 0}, {-0.08f, 0.85f, 0}, 0.2f, 16), moved(sphere(0.2f, 16, 8), T(-0.08f, 0.85f, 0))}), jacket,
                      {}, Submission::DrawElements);
    pilot.animate = [](const EvalContext& c) {  // the pendulum lags the wing a little
        return Ops{Op::translate(0, 1.05, 0), Op::rotate(anim::oscillate(c.time, 4.0, kDur / 2, 0.1), 1, 0, 0), Op::translate(0, -1.05, 0)};
    };
    pilot.add(part("pilot_head", moved(sphere(0.12f, 14, 8), T(-0.05f, 1.12f, 0)), skin));
    pilot.add(part("helmet", moved(sphere(0.15f, 16, 8), T(-0.08f, 1.17f, 0) * S(1.0f, 0.85f, 1.0f)), helmet));
    pilot.add(part("legs", joined({rod({0, 0.22f, -0.12f}, {0.5f, 0.25f, -0.14f}, 0.08f, 10), rod({0, 0.22f, 0.12f}, {0.5f, 0.25f, 0.14f}, 0.08f, 10),
                                   rod({0.5f, 0.25f, -0.14f}, {0.62f, -0.2f, -0.15f}, 0.07f, 10), rod({0.5f, 0.25f, 0.14f}, {0.62f, -0.2f, 0.15f}, 0.07f, 10),
                                   boxAt({0.58f, -0.28f, -0.22f}, {0.78f, -0.2f, -0.08f}), boxAt({0.58f, -0.28f, 0.08f}, {0.78f, -0.2f, 0.22f})}), trousers));
    pilot.add(part("arms", joined({rod({-0.05f, 0.8f, -0.2f}, {0.1f, 0.65f, -0.28f}, 0.055f, 8), rod({0.1f, 0.65f, -0.28f}, {0.05f, 1.0f, -0.24f}, 0.05f, 8),
                                   rod({-0.05f, 0.8f, 0.2f}, {0.1f, 0.65f, 0.28f}, 0.055f, 8), rod({0.1f, 0.65f, 0.28f}, {0.05f, 1.0f, 0.24f}, 0.05f, 8)}), jacket));
    pilot.children.back().front.diffuse = glm::vec4(0.1f, 0.26f, 0.58f, 1.0f);  // sleeves: their own shade
    pilot.add(part("harness", joined({boxAt({-0.25f, 0.1f, -0.28f}, {0.35f, 0.22f, 0.28f}), boxAt({-0.3f, 0.2f, -0.26f}, {-0.18f, 0.9f, 0.26f})}), harness));

    // Motor frame on the pilot's back: engine, cage; the propeller spins inside the cage.
    Node motor = part("engine", joined({boxAt({-0.55f, 0.3f, -0.18f}, {-0.3f, 0.75f, 0.18f}), rod({-0.6f, 0.6f, 0}, {-0.72f, 0.6f, 0}, 0.09f, 16)}), engine);
    Mesh cage = moved(torus(0.72f, 0.022f, 48, 6), T(-0.78f, 0.6f, 0) * R(90, kZ));
    for (int k = 0; k < 4; k++) {
        const float a = float(kPi / 4 + kPi / 2 * k);
        append(cage, rod({-0.62f, 0.6f, 0}, {-0.78f, 0.6f + 0.72f * std::cos(a), 0.72f * std::sin(a)}, 0.015f, 6));
    }
    motor.add(part("cage", std::move(cage), cageMat));
    Node prop = part("propeller_hub", rod({-0.72f, 0, 0}, {-0.95f, 0, 0}, 0.07f, 16, 0.02f), hubMat, {Op::translate(0, 0.6, 0)}, Submission::Immediate);
    prop.animate = [](const EvalContext& c) {
        const double rpm = 300.0 + 2200.0 * c.control("throttle");
        return Ops{Op::rotate(std::fmod(rpm * 6.0 * c.time, 360.0), 1, 0, 0)};
    };
    Mesh blades;
    for (int b = 0; b < 2; b++) {
        Mesh blade = extrude({{0.03f, -0.06f}, {0.62f, -0.05f}, {0.66f, 0.0f}, {0.62f, 0.04f}, {0.03f, 0.06f}}, 0.025f);
        transform(blade, T(-0.8f, 0, 0) * R(180.0f * b, kX) * R(90, kZ) * R(15, kX));
        append(blades, blade);
    }
    prop.add(part("propeller_blades", std::move(blades), propMat));
    motor.add(std::move(prop));
    pilot.add(std::move(motor));
    craft.add(std::move(pilot));
    s.root.add(std::move(craft));
    return s;
}

}  // namespace lockstep::core::models
