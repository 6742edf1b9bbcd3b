// core/models/m14_wardrobe.cpp — variant 14: a wardrobe with opening doors and sliding drawers.
//
// Hierarchy (dependent objects indented):
//   floor, wall
//   carcass (sides, top, bottom, back, plinth) -> crown, shelf, rail -> garments (on hangers)
//     door-left / door-right (turn on their hinges) -> panels, handle; the right door's mirror
//     drawer-top / drawer-bottom (slide out) -> tray, knobs, contents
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

constexpr float kW = 1.6f, kH = 2.1f, kD = 0.6f, kT = 0.03f;  // outer size and board thickness
constexpr float kDoorBottom = 0.56f;
constexpr double kCycle = 12.0;

// A control in [-1, 1]: >= 0 sets the opening directly, negative lets the cycle (phase offset) run.
double opening(const EvalContext& c, const char* name, double shift) {
    const double v = c.control(name);
    return v >= 0.0 ? std::min(v, 1.0) : anim::easedPingPong(c.time - shift, 0.0, 1.0, kCycle);
}

}  // namespace

Scene wardrobe() {
    Scene s;
    s.name = "wardrobe";
    s.description = "A wooden wardrobe whose two doors swing open and two drawers slide out (manual variant 14)";
    s.clearColor = {0.85f, 0.82f, 0.78f, 1.0f};
    s.camera.fovy = 40.0;
    s.camera.zNear = 0.3;
    s.camera.zFar = 20.0;
    s.camera.eye = {-2.0, 2.15, 4.0};
    s.camera.center = {0.05, 1.05, 0.15};

    s.lights = keyAndFill({-0.5f, 0.9f, 1.0f}, {0.75f, 0.73f, 0.68f}, {0.6f, 0.6f, 0.6f},  // key: direction, diffuse, specular
                          {1.5f, 2.5f, 2.5f}, {0.35f, 0.33f, 0.3f}, {0.3f, 0.3f, 0.3f});  // fill: position, diffuse, specular

    s.controls = {
        {"door-left", "left door opening 0..1 (negative: automatic)", "", -1.0, 1.0, -1.0, 0.5, "Q", "A"},
        {"door-right", "right door opening 0..1 (negative: automatic)", "", -1.0, 1.0, -1.0, 0.5, "W", "S"},
        {"drawer-top", "top drawer pulled out 0..1 (negative: automatic)", "", -1.0, 1.0, -1.0, 0.5, "E", "D"},
        {"drawer-bottom", "bottom drawer pulled out 0..1 (negative: automatic)", "", -1.0, 1.0, -1.0, 0.5, "R", "F"},
    };
    s.duration = kCycle;

    const Material floorMat = mat({0.6f, 0.45f, 0.3f}, {0.25f, 0.22f, 0.2f}, 30.0f);
    const Material wallMat = mat({0.86f, 0.84f, 0.8f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material walnut = mat({0.42f, 0.26f, 0.15f}, {0.3f, 0.25f, 0.2f}, 30.0f);
    const Material walnutDark = mat({0.3f, 0.18f, 0.1f}, {0.3f, 0.25f, 0.2f}, 30.0f);
    const Material interior = mat({0.78f, 0.66f, 0.5f}, {0.1f, 0.1f, 0.1f}, 8.0f);
    const Material doorL = mat({0.5f, 0.32f, 0.18f}, {0.4f, 0.35f, 0.3f}, 40.0f);
    const Material doorR = mat({0.5f, 0.31f, 0.18f}, {0.4f, 0.35f, 0.3f}, 40.0f);
    const Material panelMat = mat({0.46f, 0.29f, 0.16f}, {0.45f, 0.4f, 0.35f}, 50.0f);
    const Material brass = mat({0.78f, 0.6f, 0.25f}, {0.95f, 0.85f, 0.6f}, 90.0f, 0.5f);
    const Material brass2 = mat({0.76f, 0.58f, 0.24f}, {0.95f, 0.85f, 0.6f}, 90.0f, 0.5f);
    const Material mirror = mat({0.6f, 0.68f, 0.72f}, {1.0f, 1.0f, 1.0f}, 128.0f, 0.5f);
    const Material drawerFront = mat({0.48f, 0.3f, 0.17f}, {0.4f, 0.35f, 0.3f}, 40.0f);
    const Material drawerFront2 = mat({0.47f, 0.3f, 0.17f}, {0.4f, 0.35f, 0.3f}, 40.0f);
    const Material tray = mat({0.8f, 0.7f, 0.52f}, {0.1f, 0.1f, 0.1f}, 8.0f);
    const Material chrome = mat({0.65f, 0.66f, 0.7f}, {1.0f, 1.0f, 1.0f}, 100.0f, 0.4f);
    const Material sweaterA = mat({0.2f, 0.35f, 0.7f}, {0.05f, 0.05f, 0.05f}, 4.0f);
    const Material sweaterB = mat({0.8f, 0.75f, 0.6f}, {0.05f, 0.05f, 0.05f}, 4.0f);
    const Material boxMat = mat({0.75f, 0.3f, 0.25f}, {0.1f, 0.1f, 0.1f}, 8.0f);
    const glm::vec3 clothes[] = {{0.75f, 0.15f, 0.15f}, {0.92f, 0.92f, 0.9f}, {0.2f, 0.5f, 0.3f}, {0.25f, 0.25f, 0.32f}, {0.85f, 0.65f, 0.2f}};

    s.root.name = "room";
    s.root.add(part("floor", box({6.0f, 0.04f, 4.0f}), floorMat, {Op::translate(0, -0.02, 0.8)}, Submission::DrawElements));
    s.root.add(part("wall", box({6.0f, 3.2f, 0.05f}), wallMat, {Op::translate(0, 1.6, -kD / 2 - 0.06)}));

    Mesh carcass = moved(box({kT, kH - 0.1f, kD}), T(-kW / 2 + kT / 2, 0.1f + (kH - 0.1f) / 2, 0));
    append(carcass, moved(box({kT, kH - 0.1f, kD}), T(kW / 2 - kT / 2, 0.1f + (kH - 0.1f) / 2, 0)));
    append(carcass, moved(box({kW, kT, kD}), T(0, kH - kT / 2, 0)));
    append(carcass, moved(box({kW - 2 * kT, 0.1f, kD - 0.04f}), T(0, 0.05f, -0.02f)));  // plinth
    Node& body = s.root.add(part("carcass", std::move(carcass), walnut));
    Mesh inside = moved(box({kW - 2 * kT, kH - 0.15f, 0.012f}), T(0, 0.1f + (kH - 0.15f) / 2, -kD / 2 + 0.006f));  // back
    append(inside, moved(box({kW - 2 * kT, kT, kD - 0.02f}), T(0, 0.1f + kT / 2, -0.01f)));                 // bottom
    append(inside, moved(box({kW - 2 * kT, kT, kD - 0.03f}), T(0, kDoorBottom - kT / 2, -0.015f)));        // above the drawers
    append(inside, moved(box({kW - 2 * kT, 0.02f, kD - 0.06f}), T(0, 1.78f, -0.03f)));                     // hat shelf
    body.add(part("interior", std::move(inside), interior));
    Mesh crown = moved(box({kW + 0.08f, 0.06f, kD + 0.05f}), T(0, kH + 0.03f, 0.01f));
    append(crown, moved(box({kW + 0.04f, 0.03f, kD + 0.03f}), T(0, kH + 0.075f, 0.0f)));
    body.add(part("crown", std::move(crown), walnutDark, {}, Submission::Immediate));
    body.add(part("hat-box", box({0.4f, 0.2f, 0.35f}), boxMat, {Op::translate(0.45, 1.9, -0.05)}));
    Node& rail = body.add(part("rail", moved(cylinder(0.012f, kW - 2 * kT, 12, true, true), T(-kW / 2 + kT, 1.66f, 0) * R(-90, {0, 0, 1})), chrome));
    for (int i = 0; i < 5; i++) {  // garments: hanger hook + shoulders + a garment body
        const float x = -0.6f + i * 0.26f + (i % 2) * 0.03f;
        const float len = 0.75f + 0.12f * float((i * 7) % 3);
        std::vector<glm::vec2> outline = {{-0.2f, -len}, {0.2f, -len}, {0.21f, -0.1f}, {0.05f, -0.02f}, {-0.05f, -0.02f}, {-0.21f, -0.1f}};
        Mesh g = moved(extrude(outline, 0.06f), R(90, {0, 1, 0}));
        append(g, moved(torus(0.025f, 0.004f, 10, 4), T(0, 0.0f, 0) * R(90, {0, 0, 1})));
        rail.add(part("garment-" + std::to_string(i + 1), std::move(g), mat(clothes[i], {0.08f, 0.08f, 0.08f}, 6.0f), {Op::translate(x, 1.66 - 0.015, 0)}));
    }

    // Doors, hinged at the outer edges, swinging out towards the room.
    const float dw = kW / 2 - 0.005f, dh = kH - kDoorBottom - kT - 0.01f, dt = 0.022f;
    for (int side = -1; side <= 1; side += 2) {  // -1 left: hinge at -kW/2, door along +x
        const std::string tag = side < 0 ? "left" : "right";
        Mesh panel = moved(box({dw, dh, dt}), T(-side * dw / 2, dh / 2, dt / 2));
        Node door = part("door-" + tag, std::move(panel), side < 0 ? doorL : doorR, {Op::translate(side * kW / 2, kDoorBottom + 0.005, kD / 2)});
        door.animate = [side](const EvalContext& c) {
            const double k = opening(c, side < 0 ? "door-left" : "door-right", side < 0 ? 0.0 : 1.5);
            return Ops{Op::rotate(side * 105.0 * k, 0, 1, 0)};
        };
        Mesh moulding;
        for (float y : {0.08f, dh - 0.08f}) append(moulding, moved(box({dw - 0.1f, 0.035f, 0.014f}), T(-side * dw / 2, y, dt + 0.007f)));
        for (float x : {0.05f, dw - 0.05f}) append(moulding, moved(box({0.035f, dh - 0.16f, 0.014f}), T(-side * x, dh / 2, dt + 0.007f)));
        door.add(part("door-frame-" + tag, std::move(moulding), panelMat));
        if (side > 0) {
            door.add(part("mirror", box({dw - 0.2f, dh - 0.3f, 0.006f}), mirror, {Op::translate(-dw / 2, dh / 2, dt + 0.003)}));
        } else {
            door.add(part("door-panel-" + tag, box({dw - 0.2f, dh - 0.3f, 0.01f}), panelMat, {Op::translate(dw / 2, dh / 2, dt + 0.005)}));
        }
        Mesh handle = moved(cylinder(0.011f, 0.22f, 12, true, true), T(0, -0.11f, 0.04f));
        append(handle, moved(cylinder(0.006f, 0.04f, 8, true, true), T(0, 0.09f, 0) * R(90, {1, 0, 0})));
        append(handle, moved(cylinder(0.006f, 0.04f, 8, true, true), T(0, -0.09f, 0) * R(90, {1, 0, 0})));
        door.add(part("handle-" + tag, std::move(handle), side < 0 ? brass : brass2, {Op::translate(-side * (dw - 0.05), dh * 0.45, dt)}));
        body.add(std::move(door));
    }

    // Two drawers under the doors, sliding out along +z.
    const float drH = (kDoorBottom - 0.1f - kT - 0.03f) / 2, drW = kW - 2 * kT - 0.01f;
    for (int i = 0; i < 2; i++) {
        const std::string tag = i == 0 ? "top" : "bottom";
        const float y = 0.1f + kT + 0.01f + (1 - i) * (drH + 0.01f);
        Mesh front = moved(box({drW, drH, 0.022f}), T(0, drH / 2, 0.011f));
        Node drawer = part("drawer-" + tag, std::move(front), i == 0 ? drawerFront : drawerFront2, {Op::translate(0, y, kD / 2)});
        drawer.animate = [i](const EvalContext& c) {
            const double k = opening(c, i == 0 ? "drawer-top" : "drawer-bottom", i == 0 ? 4.0 : 8.0);
            return Ops{Op::translate(0, 0, 0.42 * k)};
        };
        Mesh trayM = moved(box({drW - 0.04f, 0.012f, kD - 0.08f}), T(0, 0.02f, -(kD - 0.08f) / 2));
        for (int sx = -1; sx <= 1; sx += 2) append(trayM, moved(box({0.012f, drH - 0.04f, kD - 0.08f}), T(sx * (drW / 2 - 0.03f), drH / 2, -(kD - 0.08f) / 2)));
        append(trayM, moved(box({drW - 0.04f, drH - 0.04f, 0.012f}), T(0, drH / 2, -(kD - 0.08f))));
        Node& trayN = drawer.add(part("tray-" + tag, std::move(trayM), tray, {}, Submission::DrawElements));
        Mesh folded = moved(box({0.35f, 0.07f, 0.3f}), T(-0.35f, 0.065f, -0.25f));
        append(folded, moved(box({0.33f, 0.06f, 0.28f}), T(-0.34f, 0.13f, -0.26f)));
        append(folded, moved(box({0.35f, 0.07f, 0.3f}), T(0.3f, 0.065f, -0.28f)));
        trayN.add(part("contents-" + tag, std::move(folded), i == 0 ? sweaterA : sweaterB));
        Mesh knobs;
        for (float x : {-drW / 4, drW / 4}) {
            append(knobs, moved(sphere(0.02f, 12, 6), T(x, drH / 2, 0.05f)));
            append(knobs, moved(cylinder(0.007f, 0.03f, 8, true, true), T(x, drH / 2, 0.022f) * R(90, {1, 0, 0})));
        }
        drawer.add(part("knobs-" + tag, std::move(knobs), i == 0 ? brass : brass2));
        body.add(std::move(drawer));
    }
    return s;
}

}  // namespace lockstep::core::models
