// core/models/m02_wheel_on_board.cpp — variant 2: a wheel rolling on a board that tilts to keep it on (stand -> board -> wheel -> tyre).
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

// The wheel's position along the board is x(t) = A sin(wt). To keep it there the board must
// accelerate it back towards the pivot: along the board a rolling wheel gets a = k g sin(theta),
// k = 1 / (1 + I / (m R^2)) (I = 2/3 m R^2 for this spoked wheel: k = 0.6), so the board tilts by
// theta = asin(A w^2 sin(wt) / (k g)) -- the end the wheel is heading to rises in time to stop it.
// The wheel rolls without slipping: its turn is rollAngle(x, R).
struct Motion {
    double x, theta;  // m along the board, deg about +z
};
Motion motion(const EvalContext& c) {
    const double A = c.control("travel"), P = c.control("period");
    const double w = 2.0 * kPi / P;
    const double x = A * std::sin(w * c.time);
    const double s = std::max(-1.0, std::min(1.0, A * w * w * std::sin(w * c.time) / (0.6 * 9.81)));
    return {x, std::asin(s) * 180.0 / kPi};
}

constexpr float kPivotY = 0.95f;   // axle height above the base plate's bottom
constexpr float kBoardTop = 0.095f;  // board's top face above the axle
constexpr float kWheelR = 0.25f;   // tyre outer radius

}  // namespace

Scene wheelOnBoard() {
    Scene s;
    s.name = "wheel-on-board";
    s.description = "A wheel rolling back and forth along a board; the board tilts so the wheel never rolls off (manual variant 2)";
    s.clearColor = {0.80f, 0.85f, 0.90f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.5;
    s.camera.zFar = 30.0;
    s.camera.eye = {-1.3, 2.3, 4.7};
    s.camera.center = {0.0, 0.72, 0.0};
    s.lights = {keyLight(), fillLight({3.0f, 2.5f, 2.0f})};
    s.controls = {
        {"travel", "amplitude of the wheel's run along the board", "m", 0.1, 0.85, 0.65, 0.2, "Left", "Right"},
        {"period", "time of one run there and back", "s", 2.5, 8.0, 4.0, 1.0, "Down", "Up"},
        {"turn", "turn of the whole stand on the floor", "deg", -60.0, 60.0, 0.0, 30.0, "PageDown", "PageUp"},
    };
    s.duration = 4.0;

    const Material floorMat = mat({0.55f, 0.52f, 0.48f}, {0.1f, 0.1f, 0.1f}, 5.0f);
    const Material plateMat = mat({0.22f, 0.24f, 0.27f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material frameMat = mat({0.15f, 0.35f, 0.62f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material steel = mat({0.65f, 0.67f, 0.7f}, {0.95f, 0.95f, 0.95f}, 100.0f, 0.4f);
    const Material wood = mat({0.72f, 0.50f, 0.28f}, {0.2f, 0.18f, 0.15f}, 10.0f);
    const Material bumper = mat({0.75f, 0.12f, 0.1f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material railMat = mat({0.45f, 0.46f, 0.48f}, {0.8f, 0.8f, 0.8f}, 80.0f, 0.5f);
    const Material bearingMat = mat({0.3f, 0.3f, 0.32f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material hubMat = mat({0.95f, 0.7f, 0.1f}, {0.6f, 0.6f, 0.5f}, 50.0f);
    const Material rubber = mat({0.07f, 0.07f, 0.08f}, {0.25f, 0.25f, 0.25f}, 15.0f);
    const Material rimMat = mat({0.8f, 0.8f, 0.82f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.4f);

    s.root.name = "wheel-on-board";
    Node& floor = s.root.add(part("floor", disk(0.0f, 9.0f, 48, false, Prim::TriangleFan), floorMat, {}, Submission::Immediate));

    // The stand: base plate, two A-frames, the axle. It turns on the floor as a whole.
    Node& stand = floor.add(part("stand", boxAt({1.1f, 0.08f, 0.8f}, {0, 0.04f, 0}), plateMat));
    stand.animate = [](const EvalContext& c) { return Ops{Op::rotate(c.control("turn"), 0, 1, 0)}; };
    Mesh frames;
    const std::vector<glm::vec2> aFrame = {{-0.28f, 0.08f}, {0.28f, 0.08f}, {0.05f, kPivotY + 0.05f}, {-0.05f, kPivotY + 0.05f}};
    for (float z : {-0.34f, 0.34f}) add(frames, moved(extrude(aFrame, 0.05f), T(0, 0, z)));
    add(frames, boxAt({0.5f, 0.06f, 0.05f}, {0, 0.35f, -0.34f}));  // cross braces
    add(frames, boxAt({0.5f, 0.06f, 0.05f}, {0, 0.35f, 0.34f}));
    Node& frame = stand.add(part("frames", std::move(frames), frameMat, {}, Submission::DrawElements));
    frame.add(part("axle", moved(cylinder(0.03f, 0.8f, 20, true, true), T(0, kPivotY, 0.4f) * R(-90, 1, 0, 0)), steel));

    // The board tilts about the axle; stops, rails, bearings and the wheel ride on it.
    Node& board = stand.add(part("board", boxAt({2.6f, 0.06f, 0.5f}, {0, 0.065f, 0}), wood, {Op::translate(0, kPivotY, 0)}));
    board.animate = [](const EvalContext& c) { return Ops{Op::rotate(motion(c).theta, 0, 0, 1)}; };
    Mesh stops;
    for (float x : {-1.27f, 1.27f}) add(stops, boxAt({0.06f, 0.14f, 0.5f}, {x, 0.095f + 0.07f, 0}));
    board.add(part("stops", std::move(stops), bumper, {}, Submission::DrawArrays));
    Mesh rails;
    for (float z : {-0.2f, 0.2f}) add(rails, boxAt({2.48f, 0.035f, 0.025f}, {0, kBoardTop + 0.0175f, z}));
    board.add(part("rails", std::move(rails), railMat, {}, Submission::ArrayElement));
    Mesh bearings;
    for (float z : {-0.27f, 0.27f}) add(bearings, moved(cylinder(0.065f, 0.07f, 24, true, true), T(0, 0, z + 0.035f) * R(-90, 1, 0, 0)));
    add(bearings, boxAt({0.16f, 0.04f, 0.5f}, {0, 0.02f, 0}));
    board.add(part("bearings", std::move(bearings), bearingMat));

    // The wheel: hub with spokes, rim, tyre. Its centre stays R above the board, it turns by rollAngle.
    Mesh hub = moved(cylinder(0.05f, 0.14f, 20, true, true), T(0, 0, 0.07f) * R(-90, 1, 0, 0));
    for (int i = 0; i < 6; i++) {
        const float a = float(2.0 * kPi * i / 6.0);
        add(hub, rod({0.04f * std::cos(a), 0.04f * std::sin(a), 0}, {0.17f * std::cos(a), 0.17f * std::sin(a), 0}, 0.012f, 8, false));
    }
    Node& wheel = board.add(part("wheel", std::move(hub), hubMat));
    wheel.animate = [](const EvalContext& c) {
        const Motion m = motion(c);
        return Ops{Op::translate(m.x, kBoardTop + kWheelR, 0), Op::rotate(anim::rollAngle(m.x, kWheelR), 0, 0, 1)};
    };
    wheel.add(part("rim", moved(torus(0.185f, 0.02f, 48, 8, true), R(90, 1, 0, 0)), rimMat));
    wheel.add(part("tyre", moved(torus(0.205f, 0.045f, 48, 16, true), R(90, 1, 0, 0)), rubber));
    // A valve stem so the roll is easy to follow.
    wheel.add(part("valve", rod({0, 0.15f, 0.02f}, {0, 0.19f, 0.02f}, 0.008f, 8), steel));
    return s;
}

}  // namespace lockstep::core::models
