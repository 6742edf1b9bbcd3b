// core/models/m05_robot_arm.cpp — variant 5: a robot arm with two joints (base -> waist -> upper arm -> forearm -> wrist -> fingers).
#include "core/models.h"
#include "core/models/parts.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/animation.h"
#include "core/geometry.h"

namespace lockstep::core::models {

namespace {
using namespace parts;

// A link's side outline: a stadium from (0,0) to (0,len) with round ends of radius r, tapering to
// rTop at the far end; counter-clockwise.
std::vector<glm::vec2> linkOutline(float len, float r, float rTop) {
    std::vector<glm::vec2> pts;
    const int n = 12;
    for (int i = 0; i <= n; i++) {  // bottom end: from angle pi to 2 pi
        const double a = kPi + kPi * i / n;
        pts.push_back({float(r * std::cos(a)), float(r * std::sin(a))});
    }
    for (int i = 0; i <= n; i++) {  // top end: 0 to pi
        const double a = kPi * i / n;
        pts.push_back({float(rTop * std::cos(a)), float(len + rTop * std::sin(a))});
    }
    return pts;
}
// A joint motor: a drum along z (centred on z = 0) with a chrome end cap on each side.
Mesh drum(float r, float w) { return moved(cylinder(r, w, 32, true, true), T(0, 0, w / 2) * R(-90, 1, 0, 0)); }

struct Pose {
    double waist, shoulder, elbow, wrist, grip;
};
// The working cycle: the arm swings between two stations, reaching down and up while the gripper
// opens and closes; the wrist keeps the gripper pointing down (it is slaved to the two joints).
Pose pose(const EvalContext& c) {
    const double t = c.time, P = 8.0;
    Pose p;
    p.waist = anim::oscillate(t, 40.0, P) + c.control("waist");
    p.shoulder = anim::oscillate(t, 18.0, P / 2, 0.1, 32.0) + c.control("shoulder");
    p.elbow = anim::oscillate(t, 22.0, P / 2, 0.35, 78.0) + c.control("elbow");
    p.wrist = 180.0 - p.shoulder - p.elbow;
    p.grip = c.control("grip") * (0.5 + 0.5 * std::sin(2.0 * kPi * t / (P / 2)));
    return p;
}

constexpr float kUpper = 0.8f, kFore = 0.68f;

}  // namespace

Scene robotArm() {
    Scene s;
    s.name = "robot-arm";
    s.description = "A robot arm with two joints (manual variant 5)";
    s.clearColor = {0.78f, 0.82f, 0.86f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.5;
    s.camera.zFar = 30.0;
    s.camera.eye = {-0.9, 2.3, 4.2};
    s.camera.center = {0.3, 1.0, 0.0};
    s.lights = {keyLight(), fillLight({3.0f, 3.0f, 2.0f})};
    s.controls = {
        {"waist", "turn of the arm about its base", "deg", -90.0, 90.0, 0.0, 30.0, "Left", "Right"},
        {"shoulder", "shoulder joint offset", "deg", -30.0, 30.0, 0.0, 15.0, "Down", "Up"},
        {"elbow", "elbow joint offset", "deg", -40.0, 40.0, 0.0, 15.0, "S", "W"},
        {"grip", "how wide the gripper opens", "", 0.0, 1.0, 1.0, 0.5, "A", "Q"},
    };
    s.duration = 8.0;

    const Material floorMat = mat({0.5f, 0.52f, 0.5f}, {0.15f, 0.15f, 0.15f}, 8.0f);
    const Material stripe = mat({0.9f, 0.75f, 0.1f}, {0.2f, 0.2f, 0.1f}, 10.0f);
    const Material baseMat = mat({0.22f, 0.23f, 0.26f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material orange = mat({0.95f, 0.45f, 0.08f}, {0.7f, 0.7f, 0.6f}, 60.0f);
    const Material orange2 = mat({0.9f, 0.4f, 0.06f}, {0.7f, 0.7f, 0.6f}, 60.0f);
    const Material orange3 = mat({0.92f, 0.5f, 0.12f}, {0.7f, 0.7f, 0.6f}, 60.0f);
    const Material motor = mat({0.15f, 0.15f, 0.17f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material motor2 = mat({0.17f, 0.16f, 0.17f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material chrome = mat({0.7f, 0.72f, 0.75f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.4f);
    const Material steel = mat({0.5f, 0.52f, 0.55f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f);
    const Material rubber = mat({0.08f, 0.08f, 0.09f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material cable = mat({0.1f, 0.1f, 0.12f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material beacon = glow({0.2f, 0.8f, 0.2f}, {0.1f, 0.8f, 0.15f});

    s.root.name = "robot-arm";
    Node& floor = s.root.add(part("floor", disk(0.0f, 9.0f, 48, false, Prim::TriangleFan), floorMat, {}, Submission::Immediate));
    floor.add(part("safety-ring", moved(disk(1.45f, 1.55f, 64), T(0, 0.002f, 0)), stripe));
    // Two stations the arm serves: a parts table on each side with a crate on it.
    Mesh tables;
    for (int side : {-1, 1}) {
        const float a = float(side * 0.75), x = 1.15f * std::cos(a), z = 1.15f * std::sin(a);
        add(tables, boxAt({0.5f, 0.04f, 0.5f}, {x, 0.5f, z}));
        for (float dx : {-0.2f, 0.2f})
            for (float dz : {-0.2f, 0.2f}) add(tables, boxAt({0.04f, 0.5f, 0.04f}, {x + dx, 0.25f, z + dz}));
    }
    Node& stations = floor.add(part("stations", std::move(tables), mat({0.3f, 0.32f, 0.36f}, {0.4f, 0.4f, 0.4f}, 30.0f)));
    Mesh crates = boxAt({0.16f, 0.16f, 0.16f}, {1.15f * std::cos(-0.75f), 0.6f, 1.15f * std::sin(-0.75f)});
    add(crates, boxAt({0.3f, 0.1f, 0.3f}, {1.15f * std::cos(0.75f), 0.57f, 1.15f * std::sin(0.75f)}));
    stations.add(part("crates", std::move(crates), mat({0.2f, 0.45f, 0.75f}, {0.3f, 0.3f, 0.3f}, 20.0f)));

    // Fixed base: a turned pedestal with a status lamp.
    const std::vector<glm::vec2> baseProfile = {{0.0f, 0.0f}, {0.42f, 0.0f}, {0.42f, 0.06f}, {0.3f, 0.1f}, {0.22f, 0.12f}, {0.22f, 0.3f}, {0.0f, 0.3f}};
    Node& base = floor.add(part("base", revolve(baseProfile, 48, true), baseMat, {}, Submission::DrawElements));
    base.add(part("status-lamp", moved(sphere(0.035f, 16, 8, true), T(0.3f, 0.1f, 0.25f)), beacon));

    // Waist: turns about the vertical axis; carries the shoulder yoke.
    Mesh turret = cylinder(0.25f, 0.12f, 40, true, true);
    for (float z : {-0.15f, 0.15f}) add(turret, moved(extrude(linkOutline(0.35f, 0.14f, 0.14f), 0.05f), T(0, 0.12f, z)));
    Node& waist = base.add(part("waist", std::move(turret), orange, {Op::translate(0, 0.3, 0)}));
    waist.animate = [](const EvalContext& c) { return Ops{Op::rotate(pose(c).waist, 0, 1, 0)}; };
    waist.add(part("shoulder-motor", moved(drum(0.13f, 0.42f), T(0, 0.47f, 0)), motor));

    // Upper arm: pivots at the shoulder (joint 1).
    Node& upper = waist.add(part("upper-arm", extrude(linkOutline(kUpper, 0.12f, 0.09f), 0.2f), orange2, {Op::translate(0, 0.47, 0)}));
    upper.animate = [](const EvalContext& c) { return Ops{Op::rotate(-pose(c).shoulder, 0, 0, 1)}; };
    upper.add(part("shoulder-cap", moved(cylinder(0.07f, 0.24f, 24, true, true), T(0, 0, 0.12f) * R(-90, 1, 0, 0)), chrome));
    upper.add(part("cable", moved(rod({0.0f, 0.15f, 0.0f}, {0.0f, kUpper - 0.15f, 0.0f}, 0.02f, 10), T(-0.12f, 0, 0.06f)), cable));
    upper.add(part("elbow-motor", moved(drum(0.1f, 0.3f), T(0, kUpper, 0)), motor2));

    // Forearm: pivots at the elbow (joint 2).
    Node& fore = upper.add(part("forearm", extrude(linkOutline(kFore, 0.085f, 0.06f), 0.14f), orange3, {Op::translate(0, kUpper, 0)}));
    fore.animate = [](const EvalContext& c) { return Ops{Op::rotate(-pose(c).elbow, 0, 0, 1)}; };
    fore.add(part("elbow-cap", moved(cylinder(0.05f, 0.34f, 24, true, true), T(0, 0, 0.17f) * R(-90, 1, 0, 0)), steel));

    // Wrist and gripper: the wrist keeps the tool pointing down; the fingers slide apart.
    Mesh wristMesh = drum(0.065f, 0.18f);
    add(wristMesh, moved(cylinder(0.05f, 0.1f, 24, true, true), T(0, 0.0f, 0)));
    Node& wrist = fore.add(part("wrist", std::move(wristMesh), motor, {Op::translate(0, kFore, 0)}));
    wrist.animate = [](const EvalContext& c) { return Ops{Op::rotate(-pose(c).wrist, 0, 0, 1)}; };
    Node& palm = wrist.add(part("palm", boxAt({0.2f, 0.05f, 0.1f}, {0, 0.125f, 0}), chrome));
    for (int side : {-1, 1}) {
        Mesh finger = boxAt({0.025f, 0.14f, 0.07f}, {0, 0.07f, 0});
        add(finger, boxAt({0.012f, 0.05f, 0.06f}, {-0.018f * side, 0.11f, 0}));  // pad
        Node& f = palm.add(part(side < 0 ? "finger-left" : "finger-right", std::move(finger), side < 0 ? rubber : mat({0.09f, 0.09f, 0.1f}, {0.3f, 0.3f, 0.3f}, 20.0f),
                                {Op::translate(0, 0.15, 0)}));
        f.animate = [side](const EvalContext& c) { return Ops{Op::translate(side * (0.03 + 0.05 * pose(c).grip), 0, 0)}; };
    }
    return s;
}

}  // namespace lockstep::core::models
