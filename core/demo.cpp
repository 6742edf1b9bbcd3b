// core/demo.cpp — the desk fan: dependent objects (head -> rotor -> blades), a material per part.
//
// Eight draws, one per object: base, stand (pole, collar, ball joint), head (motor housing with
// vent ribs, bracket, tilt knob), guard (front ring with spokes and rings, rear cage), hub, three
// blades. The head yaws and tilts about the ball joint on top of the stand; everything on it
// follows.
#include "core/demo.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/geometry.h"
#include "core/models/parts.h"

namespace lockstep::core {

namespace {

using namespace geometry;
using namespace models::parts;  // mat, part, T, R, moved, rod

// A round wire from a to b (an uncapped rod).
Mesh wire(glm::vec3 a, glm::vec3 b, float r, int segments = 6) { return rod(a, b, r, segments, false); }
// A ring of wire in the xy plane (facing +z) at depth z.
Mesh ringXY(float radius, float tube, float z, int segments = 48) {
    return moved(torus(radius, tube, segments, 5, true), T(0, 0, z) * R(90, 1, 0, 0));
}

// A paddle-shaped blade outline in xy, along +x, counter-clockwise.
std::vector<glm::vec2> bladeOutline() {
    std::vector<glm::vec2> pts;
    pts.push_back({0.05f, -0.025f});
    const int n = 10;
    for (int i = 0; i <= n; i++) {  // rounded tip: a half-ellipse around x = 0.46
        const float a = float(-M_PI / 2 + M_PI * i / n);
        pts.push_back({0.40f + 0.08f * std::cos(a), 0.10f * std::sin(a) + 0.01f});
    }
    pts.push_back({0.05f, 0.025f});
    return pts;
}

constexpr float kHeadUp = 0.19f;  // motor axis above the tilt pivot (the ball joint)

// Motor housing (a turned, bullet-shaped shell along +z) with vent ribs round its rear half, the
// bracket down to the pivot and the tilt-lock knob through the ball joint.
Mesh headMesh() {
    const std::vector<glm::vec2> profile = {
        {0.0f, -0.31f}, {0.07f, -0.30f}, {0.12f, -0.275f}, {0.15f, -0.24f}, {0.165f, -0.20f}, {0.17f, -0.15f},
        {0.17f, 0.01f}, {0.15f, 0.065f}, {0.10f, 0.10f}, {0.05f, 0.115f}, {0.0f, 0.12f}};
    Mesh m = moved(revolve(profile, 40, true), T(0, kHeadUp, 0) * R(90, 1, 0, 0));  // y -> z
    for (int i = 0; i < 5; i++)  // vents: raised ribs
        append(m, moved(torus(0.17f, 0.009f, 32, 4, true), T(0, kHeadUp, -0.17f + 0.04f * i) * R(90, 1, 0, 0)));
    append(m, moved(torus(0.12f, 0.012f, 32, 6, true), T(0, kHeadUp, -0.275f) * R(90, 1, 0, 0)));  // rear vent ring
    Mesh bracket = box({0.07f, kHeadUp - 0.12f, 0.12f});
    append(m, moved(bracket, T(0, 0.05f + (kHeadUp - 0.12f) / 2, -0.06f)));
    append(m, moved(cylinder(0.025f, 0.17f, 16, true, true), T(0.085f, 0, 0) * R(90, 0, 0, 1)));  // knob axle along x
    append(m, moved(cylinder(0.04f, 0.03f, 20, true, true), T(0.115f, 0, 0) * R(90, 0, 0, 1)));   // knob
    append(m, moved(cylinder(0.04f, 0.03f, 20, true, true), T(-0.085f, 0, 0) * R(90, 0, 0, 1)));
    return m;
}

// Front ring with concentric rings and radial spokes, rear cage whose wires run back to the
// housing, and the rim wires joining them; blades turn inside it (z from 0.12 to 0.2).
Mesh guardMesh() {
    const float R0 = 0.56f, zf = 0.29f, zr = 0.06f;
    Mesh m = ringXY(R0, 0.013f, zf - 0.03f);
    append(m, ringXY(R0, 0.013f, zr));
    append(m, ringXY(0.42f, 0.006f, zf - 0.01f, 40));
    append(m, ringXY(0.26f, 0.006f, zf, 32));
    append(m, moved(cylinder(0.085f, 0.02f, 32, true, true), T(0, 0, zf) * R(90, 1, 0, 0)));  // centre badge
    const int spokes = 16;
    for (int i = 0; i < spokes; i++) {
        const float a = float(2.0 * M_PI * i / spokes), c = std::cos(a), s = std::sin(a);
        append(m, wire({0.08f * c, 0.08f * s, zf + 0.005f}, {0.42f * c, 0.42f * s, zf - 0.01f}, 0.005f));
        append(m, wire({0.42f * c, 0.42f * s, zf - 0.01f}, {R0 * c, R0 * s, zf - 0.03f}, 0.005f));
        append(m, wire({R0 * c, R0 * s, zf - 0.03f}, {R0 * c, R0 * s, zr}, 0.005f));            // rim
        append(m, wire({R0 * c, R0 * s, zr}, {0.18f * c, 0.18f * s, -0.06f}, 0.005f));           // rear cage
    }
    append(m, ringXY(0.35f, 0.006f, 0.02f, 40));
    return moved(m, T(0, kHeadUp, 0));
}

}  // namespace

Scene deskFan() {
    Scene s;
    s.name = "desk-fan";
    s.description = "A working desk fan that slowly turns about its vertical axis (manual variant 1)";
    s.clearColor = {0.82f, 0.86f, 0.90f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.5;
    s.camera.zFar = 20.0;
    s.camera.eye = {1.6, 2.0, 3.6};
    s.camera.center = {0.0, 0.9, 0.0};

    Light key = gl0();                       // directional, from the upper left front
    key.position = {-0.5f, 1.0f, 0.8f, 0.0f};
    key.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
    key.diffuse = {0.75f, 0.75f, 0.72f, 1.0f};
    key.specular = {0.6f, 0.6f, 0.6f, 1.0f};
    Light fill;                              // positional, warm, to the right
    fill.enabled = true;
    fill.position = {2.5f, 2.0f, 1.5f, 1.0f};
    fill.diffuse = {0.35f, 0.28f, 0.2f, 1.0f};
    fill.specular = {0.3f, 0.25f, 0.2f, 1.0f};
    s.lights = {key, fill};

    s.controls = {
        {"speed", "blade speed", "rpm", 0.0, 600.0, 90.0, 120.0, "Down", "Up"},
        {"sweep", "head oscillation amplitude", "deg", 0.0, 80.0, 40.0, 20.0, "Left", "Right"},
        {"tilt", "head tilt", "deg", -20.0, 30.0, 8.0, 10.0, "PageDown", "PageUp"},
    };
    s.duration = 8.0;

    const Material plastic = mat({0.16f, 0.17f, 0.2f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material chrome = mat({0.62f, 0.64f, 0.68f}, {0.95f, 0.95f, 0.95f}, 90.0f, 0.4f);
    const Material housing = mat({0.12f, 0.36f, 0.7f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material hubMat = mat({0.78f, 0.16f, 0.12f}, {0.6f, 0.6f, 0.6f}, 30.0f);
    const Material bladeMat = mat({0.92f, 0.9f, 0.84f}, {0.3f, 0.3f, 0.3f}, 12.0f);
    const Material guardMat = mat({0.5f, 0.5f, 0.52f}, {0.9f, 0.9f, 0.9f}, 70.0f, 0.5f);

    s.root.name = "fan";
    // Weighted base: a turned dome with a bevelled foot.
    const std::vector<glm::vec2> baseProfile = {{0.0f, 0.0f}, {0.48f, 0.0f}, {0.5f, 0.015f}, {0.5f, 0.04f}, {0.46f, 0.07f},
                                                {0.3f, 0.1f}, {0.1f, 0.12f}, {0.0f, 0.12f}};
    Node& base = s.root.add(part("base", revolve(baseProfile, 48, true), plastic));
    base.submission = Submission::Immediate;  // glBegin/glEnd, as the manual starts
    // The stand: pole, a collar at the top, and the ball joint the head pivots on.
    Mesh pole = cylinder(0.03f, 0.86f, 24, true, true);
    append(pole, moved(cylinder(0.06f, 0.05f, 24, true, true), T(0, -0.01f, 0)));  // foot collar
    append(pole, moved(cylinder(0.05f, 0.07f, 24, true, true), T(0, 0.82f, 0)));   // top collar
    append(pole, moved(sphere(0.055f, 24, 12, true), T(0, 0.95f, 0)));            // ball joint
    Node& stand = base.add(part("stand", std::move(pole), chrome, {Op::translate(0, 0.11, 0)}));
    stand.submission = Submission::DrawElements;

    // The head sweeps about the stand's vertical axis and tilts about the joint; everything on it follows.
    Node& head = stand.add(part("head", headMesh(), housing, {Op::translate(0, 0.95, 0)}));
    head.animate = [](const EvalContext& c) {
        const double yaw = c.control("sweep") * std::sin(2.0 * M_PI * c.time / 8.0);
        return Ops{Op::rotate(yaw, 0, 1, 0), Op::rotate(-c.control("tilt"), 1, 0, 0)};
    };

    Node& guard = head.add(part("guard", guardMesh(), guardMat));
    guard.submission = Submission::DrawArrays;

    Node& rotor = head.add(part("hub", moved(sphere(0.07f, 24, 12, true), glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.0f, 0.8f))),
                                hubMat, {Op::translate(0, kHeadUp, 0.16)}));
    rotor.animate = [](const EvalContext& c) {
        const double deg = std::fmod(c.control("speed") * 6.0 * c.time, 360.0);  // rpm -> deg/s
        return Ops{Op::rotate(deg, 0, 0, 1)};
    };
    for (int i = 0; i < 3; i++) {
        Node blade = part("blade" + std::to_string(i + 1), extrude(bladeOutline(), 0.012f), bladeMat,
                          {Op::rotate(120.0 * i, 0, 0, 1), Op::rotate(22.0, 1, 0, 0)});
        rotor.add(std::move(blade));
    }
    return s;
}

}  // namespace lockstep::core
