// core/models/m03_computer_table.cpp — variant 3: a computer on a rotating table (pedestal -> turning top -> monitor, tower, keyboard, mouse).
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

constexpr float kTopY = 0.72f;  // table top surface at the lowest setting

// Keyboard keys: a 14 x 5 grid of key caps plus a space bar, as one GL_QUADS array.
Mesh keyCaps() {
    Mesh m;
    for (int r = 0; r < 5; r++)
        for (int c = 0; c < 14; c++) {
            if (r == 4 && c >= 4 && c < 10) continue;
            add(m, boxAt({0.026f, 0.01f, 0.026f}, {-0.2145f + 0.033f * c, 0.0f, -0.066f + 0.033f * r}));
        }
    add(m, boxAt({0.19f, 0.01f, 0.026f}, {-0.2145f + 0.033f * 6.5f, 0.0f, -0.066f + 0.033f * 4}));
    return m;
}

}  // namespace

Scene computerTable() {
    Scene s;
    s.name = "computer-table";
    s.description = "A computer on a rotating table (manual variant 3)";
    s.clearColor = {0.78f, 0.82f, 0.87f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.3;
    s.camera.zFar = 20.0;
    s.camera.eye = {-0.9, 1.85, 2.45};
    s.camera.center = {0.0, 0.72, 0.0};
    s.lights = {keyLight(), fillLight({2.0f, 2.2f, 1.8f})};
    s.controls = {
        {"spin", "turning speed of the table top", "deg/s", -90.0, 90.0, 20.0, 15.0, "Left", "Right"},
        {"lift", "height of the top on its gas column", "m", 0.0, 0.15, 0.0, 0.05, "PageDown", "PageUp"},
        {"tilt", "tilt of the monitor on its stand", "deg", -5.0, 20.0, 5.0, 5.0, "S", "W"},
    };
    s.duration = 18.0;  // one turn at the default speed

    const Material carpet = mat({0.42f, 0.36f, 0.32f}, {0.05f, 0.05f, 0.05f}, 4.0f);
    const Material baseMat = mat({0.18f, 0.18f, 0.2f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material chrome = mat({0.7f, 0.72f, 0.75f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.4f);
    const Material wood = mat({0.62f, 0.40f, 0.22f}, {0.3f, 0.25f, 0.2f}, 20.0f);
    const Material edgeMat = mat({0.25f, 0.15f, 0.08f}, {0.3f, 0.3f, 0.3f}, 30.0f);
    const Material caseMat = mat({0.12f, 0.12f, 0.14f}, {0.5f, 0.5f, 0.5f}, 50.0f);
    const Material bezel = mat({0.06f, 0.06f, 0.07f}, {0.4f, 0.4f, 0.4f}, 60.0f);
    const Material screen = glow({0.1f, 0.2f, 0.35f}, {0.15f, 0.35f, 0.6f});
    const Material towerMat = mat({0.75f, 0.76f, 0.78f}, {0.6f, 0.6f, 0.6f}, 40.0f);
    const Material bayMat = mat({0.2f, 0.2f, 0.22f}, {0.5f, 0.5f, 0.5f}, 30.0f);
    const Material led = glow({0.1f, 0.6f, 0.1f}, {0.1f, 0.9f, 0.2f});
    const Material kbMat = mat({0.85f, 0.85f, 0.82f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material keyMat = mat({0.3f, 0.3f, 0.33f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material padMat = mat({0.1f, 0.2f, 0.45f}, {0.1f, 0.1f, 0.1f}, 5.0f);
    const Material mouseMat = mat({0.8f, 0.1f, 0.1f}, {0.8f, 0.8f, 0.8f}, 80.0f);

    s.root.name = "computer-table";
    Node& floor = s.root.add(part("floor", moved(disk(0.0f, 1.6f, 48, false, Prim::TriangleFan), T(0, 0, 0)), carpet, {}, Submission::DrawArrays));

    // Pedestal: a five-star foot with castors around a fixed column sleeve.
    Mesh foot = cylinder(0.07f, 0.08f, 24, true, true);
    for (int i = 0; i < 5; i++) {
        const float a = float(2.0 * kPi * i / 5.0 + kPi / 10.0);
        const glm::vec3 tip(0.42f * std::cos(a), 0.05f, 0.42f * std::sin(a));
        add(foot, rod({0, 0.06f, 0}, tip, 0.025f, 10));
        add(foot, moved(sphere(0.03f, 12, 6, true), T(tip.x, 0.03f, tip.z)));
    }
    add(foot, moved(cylinder(0.045f, 0.45f, 24, true, true), T(0, 0.08f, 0)));
    Node& pedestal = floor.add(part("pedestal", std::move(foot), baseMat, {}, Submission::DrawElements));

    // The top: gas column, spider bracket and the round top; it rises with "lift" and turns.
    Node& top = pedestal.add(group("turntable"));
    top.animate = [](const EvalContext& c) {
        return Ops{Op::translate(0, c.control("lift"), 0), Op::rotate(std::fmod(c.control("spin") * c.time, 360.0), 0, 1, 0)};
    };
    Mesh column = cylinder(0.03f, 0.45f, 20, true, true);
    add(column, moved(box({0.5f, 0.025f, 0.06f}), T(0, 0.437f, 0)));
    add(column, moved(box({0.06f, 0.025f, 0.5f}), T(0, 0.437f, 0)));
    Node& col = top.add(part("column", moved(std::move(column), T(0, 0.25f, 0)), chrome));
    // The top's rim as a GL_TRIANGLE_STRIP, its faces as GL_TRIANGLE_FAN disks.
    Node& desk = col.add(part("top", moved(cylinder(0.66f, 0.035f, 64, false, true, Prim::TriangleStrip), T(0, kTopY - 0.035f, 0)), wood, {}, Submission::DrawArrays));
    desk.add(part("top-surface", moved(disk(0.0f, 0.66f, 64, false, Prim::TriangleFan), T(0, kTopY, 0)), mat({0.64f, 0.42f, 0.23f}, {0.35f, 0.3f, 0.25f}, 25.0f), {}, Submission::Immediate));
    desk.add(part("top-underside", moved(disk(0.0f, 0.66f, 64, true, Prim::TriangleFan), T(0, kTopY - 0.035f, 0)), wood, {}, Submission::DrawArrays));
    desk.add(part("edge", moved(torus(0.66f, 0.02f, 64, 8, true), T(0, kTopY - 0.0175f, 0)), edgeMat));

    // Monitor: foot, neck, a tilting screen with bezel and a glowing display.
    Mesh mfoot = boxAt({0.26f, 0.015f, 0.18f}, {0, 0.0075f, 0});
    add(mfoot, boxAt({0.05f, 0.22f, 0.03f}, {0, 0.11f, -0.04f}));
    Node& monitor = desk.add(part("monitor-stand", std::move(mfoot), caseMat, {Op::translate(0.08, kTopY, -0.28), Op::rotate(-8, 0, 1, 0)}));
    Mesh frameMesh = boxAt({0.60f, 0.38f, 0.035f}, {0, 0.19f, 0});
    add(frameMesh, boxAt({0.3f, 0.18f, 0.04f}, {0, 0.19f, -0.035f}));  // the back
    Node& bezelNode = monitor.add(part("monitor", std::move(frameMesh), bezel, {Op::translate(0, 0.17, -0.02)}));
    bezelNode.animate = [](const EvalContext& c) { return Ops{Op::rotate(-c.control("tilt"), 1, 0, 0)}; };
    bezelNode.add(part("screen", boxAt({0.56f, 0.32f, 0.004f}, {0, 0.2f, 0.018f}), screen, {}, Submission::Immediate));

    // System unit on the left with a drive bay and a power LED.
    Node& tower = desk.add(part("tower", boxAt({0.15f, 0.34f, 0.34f}, {0, 0.17f, 0}), towerMat, {Op::translate(-0.47, kTopY, -0.2), Op::rotate(25, 0, 1, 0)}));
    Mesh bays = boxAt({0.12f, 0.03f, 0.006f}, {0, 0.29f, 0.171f});
    add(bays, boxAt({0.12f, 0.03f, 0.006f}, {0, 0.25f, 0.171f}));
    add(bays, boxAt({0.12f, 0.09f, 0.006f}, {0, 0.07f, 0.171f}));
    tower.add(part("drive-bays", std::move(bays), bayMat));
    tower.add(part("power-led", moved(cylinder(0.008f, 0.006f, 12, true, true), T(0.04f, 0.2f, 0.171f) * R(90, 1, 0, 0)), led));

    // Keyboard with its key caps, mouse on a pad.
    Mesh kb = boxAt({0.48f, 0.022f, 0.17f}, {0, 0.011f, 0});
    Node& keyboard = desk.add(part("keyboard", std::move(kb), kbMat, {Op::translate(-0.02, kTopY, 0.2), Op::rotate(-4, 0, 1, 0)}));
    keyboard.add(part("keys", keyCaps(), keyMat, {Op::translate(0, 0.027, 0)}, Submission::ArrayElement));
    Node& pad = desk.add(part("mouse-pad", boxAt({0.2f, 0.004f, 0.17f}, {0, 0.002f, 0}), padMat, {Op::translate(0.38, kTopY, 0.2)}));
    pad.add(part("mouse", moved(sphere(0.03f, 20, 10, true), glm::scale(T(0, 0.016f, 0), glm::vec3(1.1f, 0.55f, 1.7f))), mouseMat));
    return s;
}

}  // namespace lockstep::core::models
