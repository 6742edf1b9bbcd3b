// core/models/m16_gas_stove.cpp — variant 16: a gas stove whose oven door opens.
//
// Hierarchy (dependent objects indented):
//   floor, wall
//   stove body -> cooktop -> burners (base -> cap, flames, grate), pot -> lid -> knob
//     control panel -> knobs (turn with their flame setting), clock display
//     oven interior -> rack -> pie, oven flame, oven lamp
//     oven door (turns about its bottom hinge) -> glass, handle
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

constexpr float kW = 0.6f, kD = 0.6f, kH = 0.85f;
constexpr double kCycle = 10.0;

double doorOpening(const EvalContext& c) {
    const double v = c.control("door");
    return v >= 0.0 ? std::min(v, 1.0) : anim::easedPingPong(c.time, 0.0, 1.0, kCycle);
}

// A crown of small flame tongues around a burner of radius r (y = 0 at their base).
Mesh flameRing(float r, int n) {
    Mesh m;
    for (int i = 0; i < n; i++) {
        Mesh f = cone(0.007f, 0.0f, 0.03f, 6, false, true);
        transform(f, R(360.0f * i / n, {0, 1, 0}) * T(r, 0, 0) * R(-35, {0, 0, 1}));
        append(m, f);
    }
    return m;
}

// Flame height for a setting (0 = off: the flames sink out of sight into the burner).
Ops flameOps(double level, double t, double phase) {
    if (level < 0.03) return {Op::translate(0, -0.03, 0), Op::scale(1, 0.1, 1)};
    const double flicker = 1.0 + 0.12 * std::sin(2.0 * 3.14159265358979 * (t * 3.1 + phase));
    return {Op::scale(0.8 + 0.3 * level, (0.3 + 0.9 * level) * flicker, 0.8 + 0.3 * level)};
}

}  // namespace

Scene gasStove() {
    Scene s;
    s.name = "gas-stove";
    s.description = "A gas stove with lit burners whose oven door swings down to show the oven (manual variant 16)";
    s.clearColor = {0.8f, 0.8f, 0.78f, 1.0f};
    s.camera.fovy = 40.0;
    s.camera.zNear = 0.2;
    s.camera.zFar = 10.0;
    s.camera.eye = {-0.95, 1.5, 1.75};
    s.camera.center = {0.02, 0.5, 0.08};

    s.lights = keyAndFill({-0.5f, 1.0f, 0.8f}, {0.72f, 0.72f, 0.7f}, {0.7f, 0.7f, 0.7f},  // key: direction, diffuse, specular
                          {1.2f, 1.6f, 1.5f}, {0.3f, 0.3f, 0.32f}, {0.3f, 0.3f, 0.3f});  // fill: position, diffuse, specular

    s.controls = {
        {"door", "oven door opening 0..1 (negative: automatic)", "", -1.0, 1.0, -1.0, 0.5, "Down", "Up"},
        {"burner", "front-left burner flame", "", 0.0, 1.0, 0.7, 0.5, "Left", "Right"},
        {"oven", "oven flame", "", 0.0, 1.0, 0.6, 0.5, "PageDown", "PageUp"},
    };
    s.duration = kCycle;

    const Material floorMat = mat({0.55f, 0.55f, 0.58f}, {0.3f, 0.3f, 0.3f}, 40.0f);
    const Material wallMat = mat({0.85f, 0.8f, 0.7f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material enamel = mat({0.92f, 0.92f, 0.9f}, {0.8f, 0.8f, 0.8f}, 80.0f);
    const Material doorEnamel = mat({0.9f, 0.9f, 0.88f}, {0.8f, 0.8f, 0.8f}, 80.0f);
    const Material steel = mat({0.6f, 0.61f, 0.63f}, {0.95f, 0.95f, 0.95f}, 100.0f, 0.5f);
    const Material panelMat = mat({0.2f, 0.2f, 0.22f}, {0.6f, 0.6f, 0.6f}, 60.0f);
    const Material knobMat = mat({0.1f, 0.1f, 0.1f}, {0.6f, 0.6f, 0.6f}, 70.0f);
    const Material knobMark = mat({0.9f, 0.3f, 0.1f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material clock = mat({0.05f, 0.2f, 0.1f}, {0.3f, 0.3f, 0.3f}, 40.0f, 0.5f, 1.0f, {0.1f, 0.85f, 0.3f});
    const Material cavity = mat({0.12f, 0.13f, 0.16f}, {0.4f, 0.4f, 0.45f}, 40.0f);
    const Material rackMat = mat({0.7f, 0.7f, 0.72f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f);
    const Material pieMat = mat({0.85f, 0.6f, 0.3f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material dishMat = mat({0.6f, 0.2f, 0.12f}, {0.5f, 0.5f, 0.5f}, 50.0f);
    const Material ovenLamp = mat({1.0f, 0.9f, 0.6f}, {0.2f, 0.2f, 0.2f}, 10.0f, 0.5f, 1.0f, {1.0f, 0.85f, 0.5f});
    const Material flame = mat({0.2f, 0.4f, 1.0f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.3f, 0.75f, {0.25f, 0.45f, 1.0f});
    const Material ovenFlame = mat({0.3f, 0.45f, 1.0f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.3f, 0.7f, {0.3f, 0.5f, 1.0f});
    const Material burnerBase = mat({0.25f, 0.25f, 0.26f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material capMat = mat({0.06f, 0.06f, 0.06f}, {0.7f, 0.7f, 0.7f}, 80.0f);
    const Material grateMat = mat({0.12f, 0.12f, 0.12f}, {0.35f, 0.35f, 0.35f}, 20.0f);
    const Material glass = mat({0.08f, 0.08f, 0.1f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.5f, 0.35f);
    const Material handleMat = mat({0.75f, 0.76f, 0.78f}, {1.0f, 1.0f, 1.0f}, 120.0f, 0.4f);
    const Material potMat = mat({0.7f, 0.1f, 0.1f}, {0.8f, 0.8f, 0.8f}, 70.0f);
    const Material lidMat = mat({0.68f, 0.69f, 0.71f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.5f);

    s.root.name = "kitchen";
    s.root.add(part("floor", box({4.0f, 0.02f, 3.0f}), floorMat, {Op::translate(0, -0.01, 0.6)}));
    s.root.add(part("wall", box({4.0f, 2.5f, 0.04f}), wallMat, {Op::translate(0, 1.25, -kD / 2 - 0.03)}));

    // Body: sides, back, plinth, top deck and the frame round the oven opening.
    const float ox = 0.25f, oy0 = 0.17f, oy1 = 0.66f;  // oven opening
    Mesh body = moved(box({0.02f, kH - 0.02f, kD}), T(-kW / 2 + 0.01f, (kH - 0.02f) / 2, 0));
    append(body, moved(box({0.02f, kH - 0.02f, kD}), T(kW / 2 - 0.01f, (kH - 0.02f) / 2, 0)));
    append(body, moved(box({kW - 0.04f, kH - 0.02f, 0.02f}), T(0, (kH - 0.02f) / 2, -kD / 2 + 0.01f)));
    append(body, moved(box({kW - 0.04f, oy0 - 0.01f, kD - 0.02f}), T(0, (oy0 - 0.01f) / 2, 0.0f)));
    append(body, moved(box({kW - 0.04f, 0.03f, kD - 0.02f}), T(0, oy1 + 0.015f, 0.0f)));
    append(body, moved(box({kW - 0.04f, 0.12f, 0.02f}), T(0, oy1 + 0.09f, kD / 2 - 0.01f)));
    for (int sx = -1; sx <= 1; sx += 2) append(body, moved(box({kW / 2 - 0.02f - ox, oy1 - oy0, 0.02f}), T(sx * (ox + (kW / 2 - 0.02f - ox) / 2), (oy0 + oy1) / 2, kD / 2 - 0.01f)));
    Node& stove = s.root.add(part("stove-body", std::move(body), enamel, {}, Submission::DrawElements));

    // The oven: a dark enamel box behind the opening, a rack with a pie, the flame and a lamp.
    Mesh liner = moved(box({2 * ox, 0.01f, kD - 0.06f}), T(0, oy0 + 0.005f, 0));
    append(liner, moved(box({2 * ox, 0.01f, kD - 0.06f}), T(0, oy1 - 0.005f, 0)));
    for (int sx = -1; sx <= 1; sx += 2) append(liner, moved(box({0.01f, oy1 - oy0, kD - 0.06f}), T(sx * (ox - 0.005f), (oy0 + oy1) / 2, 0)));
    append(liner, moved(box({2 * ox, oy1 - oy0, 0.01f}), T(0, (oy0 + oy1) / 2, -kD / 2 + 0.035f)));
    Node& oven = stove.add(part("oven-interior", std::move(liner), cavity));
    Mesh rack;
    for (int i = 0; i < 9; i++) append(rack, moved(cylinder(0.003f, kD - 0.1f, 6, true, true), T(-ox + 0.03f + i * (2 * ox - 0.06f) / 8, 0, -(kD - 0.1f) / 2) * R(90, {1, 0, 0})));
    for (float z : {-0.24f, 0.0f, 0.24f}) append(rack, moved(cylinder(0.004f, 2 * ox - 0.02f, 6, true, true), T(-ox + 0.01f, 0.004f, z) * R(-90, {0, 0, 1})));
    Node& rackN = oven.add(part("rack", std::move(rack), rackMat, {Op::translate(0, 0.33, 0)}));
    Node& dish = rackN.add(part("pie-dish", revolve({{0.0f, 0.0f}, {0.12f, 0.0f}, {0.14f, 0.04f}, {0.15f, 0.045f}, {0.13f, 0.045f}, {0.0f, 0.045f}}, 28, false), dishMat, {Op::translate(0, 0.008, 0.02)}));
    dish.add(part("pie", revolve({{0.0f, 0.03f}, {0.13f, 0.03f}, {0.135f, 0.05f}, {0.1f, 0.06f}, {0.0f, 0.065f}}, 28, true), pieMat));
    Mesh tube = moved(cylinder(0.012f, 2 * ox - 0.08f, 10, true, true), T(-ox + 0.04f, 0, 0) * R(-90, {0, 0, 1}));
    Node& ovenBurner = oven.add(part("oven-burner", std::move(tube), burnerBase, {Op::translate(0, oy0 + 0.03, -0.05)}));
    {
        Mesh f;
        for (int i = 0; i < 14; i++) {
            for (int sz = -1; sz <= 1; sz += 2) {
                Mesh c = cone(0.006f, 0.0f, 0.035f, 6, false, true);
                transform(c, T(-ox + 0.06f + i * (2 * ox - 0.12f) / 13, 0.0f, sz * 0.012f) * R(sz * 40.0f, {1, 0, 0}));
                append(f, c);
            }
        }
        Node& fl = ovenBurner.add(part("oven-flame", std::move(f), ovenFlame));
        transparent(fl);
        fl.animate = [](const EvalContext& c) { return flameOps(c.control("oven"), c.time, 0.3); };
    }
    oven.add(part("oven-lamp", sphere(0.018f, 12, 6), ovenLamp, {Op::translate(ox - 0.03, oy1 - 0.04, -kD / 2 + 0.06)}));

    // Control panel with knobs; the oven knob and the front-left knob follow their controls.
    Node& panel = stove.add(part("control-panel", moved(box({kW - 0.02f, 0.1f, 0.03f}), glm::mat4(1.0f)), panelMat, {Op::translate(0, oy1 + 0.09, kD / 2 + 0.005)}, Submission::Immediate));
    panel.add(part("clock", box({0.09f, 0.035f, 0.006f}), clock, {Op::translate(0.0, 0.0, 0.016)}));
    const float knobX[5] = {-0.24f, -0.16f, 0.11f, 0.18f, 0.25f};
    const double fixedLevel[5] = {-1.0, 0.4, -2.0, 0.0, 0.9};  // -1: "burner" control, -2: "oven" control
    for (int i = 0; i < 5; i++) {
        Mesh k = moved(cylinder(0.022f, 0.025f, 20, true, true), R(90, {1, 0, 0}));
        Node knob = part("knob-" + std::to_string(i + 1), std::move(k), knobMat, {Op::translate(knobX[i], 0.0, 0.015)});
        const double lvl = fixedLevel[i];
        knob.animate = [lvl](const EvalContext& c) {
            const double l = lvl == -1.0 ? c.control("burner") : lvl == -2.0 ? c.control("oven") : lvl;
            return Ops{Op::rotate(-240.0 * l, 0, 0, 1)};
        };
        knob.add(part("knob-mark-" + std::to_string(i + 1), box({0.005f, 0.018f, 0.006f}), knobMark, {Op::translate(0, 0.01, 0.026)}));
        panel.add(std::move(knob));
    }

    // Cooktop with four burners (front-left one on the "burner" control) and a pot.
    Node& top = stove.add(part("cooktop", box({kW, 0.015f, kD}), steel, {Op::translate(0, kH - 0.0075, 0)}));
    const glm::vec2 pos[4] = {{-0.15f, 0.14f}, {-0.15f, -0.14f}, {0.15f, -0.14f}, {0.15f, 0.14f}};  // FL, BL, BR, FR
    const float rad[4] = {0.045f, 0.055f, 0.04f, 0.05f};
    const double level[4] = {-1.0, 0.4, 0.0, 0.9};
    for (int i = 0; i < 4; i++) {
        const std::string n = std::to_string(i + 1);
        Node base = part("burner-" + n, cylinder(rad[i] + 0.012f, 0.012f, 24, true, true), burnerBase, {Op::translate(pos[i].x, 0.0075, pos[i].y)});
        base.add(part("burner-cap-" + n, cylinder(rad[i] - 0.006f, 0.01f, 24, true, true), capMat, {Op::translate(0, 0.012, 0)}));
        Node& fl = base.add(part("flames-" + n, flameRing(rad[i], 18), flame, {Op::translate(0, 0.013, 0)}));
        transparent(fl);
        const double lvl = level[i];
        fl.animate = [lvl, i](const EvalContext& c) { return flameOps(lvl < 0 ? c.control("burner") : lvl, c.time, 0.37 * i); };
        Mesh grate = moved(torus(rad[i] + 0.045f, 0.005f, 28, 6), T(0, 0.04f, 0));
        for (int k = 0; k < 4; k++) append(grate, moved(box({0.05f, 0.01f, 0.008f}), R(45.0f + 90.0f * k, {0, 1, 0}) * T(rad[i] + 0.03f, 0.045f, 0)));
        for (int k = 0; k < 4; k++) append(grate, moved(cylinder(0.004f, 0.04f, 6, true, true), R(45.0f + 90.0f * k, {0, 1, 0}) * T(rad[i] + 0.045f, 0.0f, 0)));
        base.add(part("grate-" + n, std::move(grate), grateMat));
        top.add(std::move(base));
    }
    Node& pot = top.add(part("pot", revolve({{0.0f, 0.0f}, {0.09f, 0.0f}, {0.1f, 0.01f}, {0.1f, 0.12f}, {0.105f, 0.125f}, {0.095f, 0.125f}, {0.095f, 0.015f}, {0.0f, 0.015f}}, 32, false),
                             potMat, {Op::translate(pos[1].x, 0.058, pos[1].y)}));
    for (int sx = -1; sx <= 1; sx += 2) pot.add(part(sx < 0 ? "pot-handle-left" : "pot-handle-right", moved(box({0.04f, 0.012f, 0.03f}), T(sx * 0.12f, 0.1f, 0)), knobMat));
    Node& lid = pot.add(part("lid", revolve({{0.0f, 0.0f}, {0.1f, 0.0f}, {0.09f, 0.015f}, {0.02f, 0.03f}, {0.0f, 0.03f}}, 32, true), lidMat, {Op::translate(0, 0.124, 0)}));
    lid.animate = [](const EvalContext& c) {  // the lid rattles on the boiling pot
        return Ops{Op::translate(0, std::max(0.0, anim::oscillate(c.time, 0.004, 0.35)), 0), Op::rotate(anim::oscillate(c.time, 2.0, 0.7), 1, 0, 0)};
    };
    lid.add(part("lid-knob", sphere(0.012f, 12, 6), knobMat, {Op::translate(0, 0.035, 0)}));

    // Oven door: hinged along its bottom edge; a window frame round a glass pane, a handle bar.
    const float dw = 2 * ox + 0.04f, dh = oy1 - oy0 + 0.02f, dt = 0.03f;
    Mesh frame = moved(box({dw, 0.08f, dt}), T(0, 0.04f, dt / 2));
    append(frame, moved(box({dw, 0.12f, dt}), T(0, dh - 0.06f, dt / 2)));
    for (int sx = -1; sx <= 1; sx += 2) append(frame, moved(box({0.07f, dh - 0.2f, dt}), T(sx * (dw / 2 - 0.035f), 0.08f + (dh - 0.2f) / 2, dt / 2)));
    Node& door = stove.add(part("oven-door", std::move(frame), doorEnamel, {Op::translate(0, oy0 - 0.01, kD / 2)}));
    door.animate = [](const EvalContext& c) { return Ops{Op::rotate(88.0 * doorOpening(c), 1, 0, 0)}; };
    Node& pane = door.add(part("oven-glass", box({dw - 0.14f, dh - 0.2f, 0.006f}), glass, {Op::translate(0, 0.08 + (dh - 0.2) / 2, dt * 0.6)}));
    transparent(pane);
    Mesh bar = moved(cylinder(0.009f, dw - 0.08f, 14, true, true), T(-(dw - 0.08f) / 2, 0, 0.045f) * R(-90, {0, 0, 1}));
    for (int sx = -1; sx <= 1; sx += 2) append(bar, moved(cylinder(0.006f, 0.045f, 8, true, true), T(sx * (dw / 2 - 0.06f), 0, 0) * R(90, {1, 0, 0})));
    door.add(part("door-handle", std::move(bar), handleMat, {Op::translate(0, dh - 0.05, dt)}));
    return s;
}

}  // namespace lockstep::core::models
