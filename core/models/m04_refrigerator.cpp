// core/models/m04_refrigerator.cpp — variant 4: a refrigerator whose doors open and close (cabinet -> doors -> handles, bins -> bottles).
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

constexpr float kW = 0.70f, kD = 0.66f, kH = 1.80f, kFootH = 0.04f, kWall = 0.035f;
constexpr float kSplit = 1.25f;  // top of the fridge compartment (freezer above), from the cabinet's bottom

}  // namespace

Scene refrigerator() {
    Scene s;
    s.name = "refrigerator";
    s.description = "A refrigerator whose door opens and closes (manual variant 4)";
    s.clearColor = {0.80f, 0.84f, 0.88f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.5;
    s.camera.zFar = 30.0;
    s.camera.eye = {-1.55, 1.75, 3.55};
    s.camera.center = {0.22, 0.92, 0.2};
    Light inside;  // the fridge's lamp: a weak positional light inside the cabinet (outer faces turn away from it)
    inside.enabled = true;
    inside.position = {0.0f, kFootH + kSplit - 0.12f, 0.0f, 1.0f};
    inside.diffuse = {0.45f, 0.45f, 0.4f, 1.0f};
    inside.linearAttenuation = 0.8f;
    s.lights = {keyLight(), fillLight({2.5f, 2.4f, 2.2f}), inside};
    s.controls = {
        {"door", "hold the fridge door open at least this far", "deg", 0.0, 110.0, 0.0, 40.0, "Left", "Right"},
        {"freezer", "hold the freezer door open at least this far", "deg", 0.0, 100.0, 0.0, 40.0, "Down", "Up"},
    };
    s.duration = 12.0;

    const Material tiles = mat({0.62f, 0.6f, 0.56f}, {0.4f, 0.4f, 0.4f}, 40.0f);
    const Material wallMat = mat({0.86f, 0.8f, 0.68f}, {0.05f, 0.05f, 0.05f}, 5.0f);
    const Material enamel = mat({0.96f, 0.96f, 0.97f}, {0.8f, 0.8f, 0.8f}, 80.0f, 0.85f);
    const Material liner = mat({0.85f, 0.9f, 0.94f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material doorMat = mat({0.95f, 0.96f, 0.98f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.85f);
    const Material freezerMat = mat({0.94f, 0.95f, 0.98f}, {0.9f, 0.9f, 0.9f}, 85.0f, 0.85f);
    const Material chrome = mat({0.6f, 0.62f, 0.66f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.4f);
    const Material rubber = mat({0.1f, 0.1f, 0.1f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material shelfGlass = glassMat({0.7f, 0.85f, 0.9f}, 0.35f);
    const Material binMat = glassMat({0.75f, 0.9f, 0.95f}, 0.5f, 60.0f);
    const Material lamp = glow({0.9f, 0.9f, 0.8f}, {1.0f, 0.97f, 0.8f});
    const Material lcd = glow({0.05f, 0.1f, 0.2f}, {0.2f, 0.55f, 0.9f});
    const Material bottleGreen = mat({0.15f, 0.5f, 0.2f}, {0.9f, 0.9f, 0.9f}, 100.0f);
    const Material milk = mat({0.95f, 0.95f, 0.92f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material carton = mat({0.2f, 0.45f, 0.85f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material apple = mat({0.8f, 0.1f, 0.08f}, {0.7f, 0.6f, 0.6f}, 60.0f);
    const Material cheese = mat({0.95f, 0.78f, 0.2f}, {0.3f, 0.3f, 0.2f}, 15.0f);
    const Material juice = mat({0.95f, 0.55f, 0.1f}, {0.6f, 0.6f, 0.6f}, 60.0f);

    s.root.name = "refrigerator";
    Node& floor = s.root.add(part("floor", boxAt({5.0f, 0.04f, 4.0f}, {0, -0.02f, 0.8f}), tiles, {}, Submission::Immediate));
    floor.add(part("wall", boxAt({5.0f, 3.0f, 0.06f}, {0, 1.5f, -kD / 2 - 0.12f}), wallMat, {}, Submission::DrawArrays));

    // The cabinet: a hollow shell (open at the front) standing on four feet, with a divider.
    const float y0 = kFootH, hw = kW / 2, hd = kD / 2;
    Mesh shell = boxAt({kW, kWall, kD}, {0, y0 + kWall / 2, 0});                          // bottom
    add(shell, boxAt({kW, kWall, kD}, {0, y0 + kH - kWall / 2, 0}));                      // top
    add(shell, boxAt({kWall, kH, kD}, {-hw + kWall / 2, y0 + kH / 2, 0}));                // left
    add(shell, boxAt({kWall, kH, kD}, {hw - kWall / 2, y0 + kH / 2, 0}));                 // right
    add(shell, boxAt({kW, kH, kWall}, {0, y0 + kH / 2, -hd + kWall / 2}));                // back
    add(shell, boxAt({kW, 0.05f, kD}, {0, y0 + kSplit, 0}));                              // divider
    for (float x : {-hw + 0.06f, hw - 0.06f})
        for (float z : {-hd + 0.06f, hd - 0.06f}) add(shell, moved(cylinder(0.025f, kFootH, 12, true, true), T(x, 0, z)));
    Node& cabinet = floor.add(part("cabinet", std::move(shell), enamel, {}, Submission::DrawElements));
    // Inner liner (a shade bluer) on the back and the floor of the fridge compartment.
    Mesh lin = boxAt({kW - 2 * kWall - 0.002f, kSplit - 0.06f, 0.004f}, {0, y0 + kWall + (kSplit - 0.06f) / 2, -hd + kWall + 0.002f});
    add(lin, boxAt({kW - 2 * kWall - 0.002f, kH - kSplit - 0.08f, 0.004f}, {0, y0 + kSplit + 0.025f + (kH - kSplit - 0.08f) / 2, -hd + kWall + 0.002f}));
    cabinet.add(part("liner", std::move(lin), liner));
    cabinet.add(part("lamp", moved(sphere(0.035f, 16, 8, true), T(0, y0 + kSplit - 0.045f, -0.05f)), lamp));

    // Glass shelves and what stands on them.
    for (int i = 0; i < 2; i++) {
        const float y = y0 + 0.45f + 0.38f * i;
        Node& shelf = cabinet.add(glassy(part("shelf" + std::to_string(i + 1), boxAt({kW - 2 * kWall, 0.012f, kD - 0.2f}, {0, 0, -0.07f}), shelfGlass, {Op::translate(0, y, 0)})));
        shelf.state.cull = CullMode::None;
        (void)shelf;
    }
    const std::vector<glm::vec2> bottleProfile = {{0.0f, 0.0f}, {0.04f, 0.0f}, {0.04f, 0.2f}, {0.03f, 0.24f}, {0.014f, 0.27f}, {0.014f, 0.31f}, {0.0f, 0.31f}};
    cabinet.add(part("wine", moved(revolve(bottleProfile, 20, true), T(-0.12f, y0 + 0.456f, 0.02f)), bottleGreen));
    Mesh cartonMesh = boxAt({0.09f, 0.2f, 0.09f}, {0, 0.1f, 0});
    add(cartonMesh, moved(wedge(0.045f, 0.04f, 0.09f), T(0, 0.2f, 0)));
    add(cartonMesh, moved(wedge(0.045f, 0.04f, 0.09f), T(0, 0.2f, 0) * R(180, 0, 1, 0)));
    cabinet.add(part("milk", moved(std::move(cartonMesh), T(0.05f, y0 + 0.456f, -0.1f)), milk));
    cabinet.add(part("juice-box", boxAt({0.1f, 0.16f, 0.06f}, {0.19f, y0 + 0.456f + 0.08f, -0.02f}), carton));
    Mesh apples;
    for (int i = 0; i < 3; i++) add(apples, moved(sphere(0.04f, 16, 8, true), T(-0.15f + 0.085f * i, y0 + 0.836f + 0.04f, 0.02f - 0.03f * i)));
    cabinet.add(part("apples", std::move(apples), apple));
    cabinet.add(part("cheese", moved(wedge(0.16f, 0.07f, 0.12f), T(0.05f, y0 + 0.836f + 0.006f, -0.12f)), cheese));
    // The freezer: a frosty ice tray and a tub of ice cream.
    const Material frost = mat({0.8f, 0.9f, 1.0f}, {0.9f, 0.9f, 1.0f}, 90.0f, 0.8f);
    Mesh tray = boxAt({0.3f, 0.05f, 0.22f}, {-0.1f, y0 + kSplit + 0.05f, -0.05f});
    add(tray, boxAt({0.3f, 0.05f, 0.22f}, {-0.1f, y0 + kSplit + 0.1f, -0.08f}));
    cabinet.add(part("ice-trays", std::move(tray), frost));
    cabinet.add(part("ice-cream", moved(cone(0.07f, 0.08f, 0.12f, 24, true, true), T(0.15f, y0 + kSplit + 0.025f, -0.02f)), mat({0.95f, 0.6f, 0.7f}, {0.5f, 0.5f, 0.5f}, 40.0f)));
    cabinet.add(glassy(part("crisper", boxAt({kW - 2 * kWall - 0.02f, 0.2f, kD - 0.2f}, {0, y0 + kWall + 0.1f, -0.07f}), binMat)));

    // Fridge door: hinged on the right front edge; the handle, the gasket, the door bins and the
    // bottles in them are dependent objects that swing with it.
    Node& door = cabinet.add(part("door", boxAt({kW, kSplit - 0.01f, 0.06f}, {-hw, y0 + (kSplit - 0.01f) / 2, 0.03f}), doorMat,
                                  {Op::translate(hw, 0, hd)}));
    door.animate = [](const EvalContext& c) {
        const double a = std::max(105.0 * window(c.time, 0.0, 7.0, 12.0), c.control("door"));
        return Ops{Op::rotate(a, 0, 1, 0)};
    };
    Mesh handle = rod({-kW + 0.06f, y0 + kSplit - 0.5f, 0.09f}, {-kW + 0.06f, y0 + kSplit - 0.08f, 0.09f}, 0.014f, 12);
    for (float y : {y0 + kSplit - 0.47f, y0 + kSplit - 0.11f}) add(handle, boxAt({0.02f, 0.02f, 0.035f}, {-kW + 0.06f, y, 0.075f}));
    door.add(part("handle", std::move(handle), chrome));
    Mesh gasket = boxAt({kW - 0.04f, 0.02f, 0.012f}, {-hw, y0 + 0.03f, -0.006f});
    add(gasket, boxAt({kW - 0.04f, 0.02f, 0.012f}, {-hw, y0 + kSplit - 0.04f, -0.006f}));
    add(gasket, boxAt({0.02f, kSplit - 0.07f, 0.012f}, {-0.03f, y0 + kSplit / 2, -0.006f}));
    add(gasket, boxAt({0.02f, kSplit - 0.07f, 0.012f}, {-kW + 0.03f, y0 + kSplit / 2, -0.006f}));
    door.add(part("gasket", std::move(gasket), rubber));
    for (int i = 0; i < 2; i++) {
        const float y = y0 + 0.35f + 0.45f * i;
        Node& bin = door.add(glassy(part("door-bin" + std::to_string(i + 1), boxAt({kW - 0.14f, 0.09f, 0.09f}, {-hw, 0.045f, -0.055f}), binMat,
                                          {Op::translate(0, y, 0)})));
        if (i == 0) {
            Mesh bottles;
            for (int k = 0; k < 3; k++) add(bottles, moved(revolve(bottleProfile, 16, true), T(-0.18f - 0.16f * k, 0.005f, -0.055f) * glm::scale(glm::mat4(1.0f), glm::vec3(0.85f, 0.9f, 0.85f))));
            bin.add(part("bottles", std::move(bottles), juice));
        }
    }

    // Freezer door above, hinged on the same side, with its own handle and a display.
    Node& freezer = cabinet.add(part("freezer-door", boxAt({kW, kH - kSplit - 0.01f, 0.06f}, {-hw, y0 + kSplit + 0.005f + (kH - kSplit - 0.01f) / 2, 0.03f}),
                                     freezerMat, {Op::translate(hw, 0, hd)}));
    freezer.animate = [](const EvalContext& c) {
        const double a = std::max(85.0 * window(c.time, 7.0, 5.0, 12.0), c.control("freezer"));
        return Ops{Op::rotate(a, 0, 1, 0)};
    };
    Mesh fhandle = rod({-kW + 0.06f, y0 + kSplit + 0.06f, 0.09f}, {-kW + 0.06f, y0 + kSplit + 0.3f, 0.09f}, 0.014f, 12);
    for (float y : {y0 + kSplit + 0.09f, y0 + kSplit + 0.27f}) add(fhandle, boxAt({0.02f, 0.02f, 0.035f}, {-kW + 0.06f, y, 0.075f}));
    freezer.add(part("freezer-handle", std::move(fhandle), chrome));
    freezer.add(part("display", boxAt({0.14f, 0.06f, 0.006f}, {-hw, y0 + kH - 0.12f, 0.062f}), lcd, {}, Submission::Immediate));
    return s;
}

}  // namespace lockstep::core::models
