// core/models/m06_desk_drawers.cpp — variant 6: a desk with sliding drawers (desk -> drawers -> box, pull, contents).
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

// An open drawer box behind a front panel: front face at z = 0, body back to z = -depth.
// Front panel and body come separately (different woods).
Mesh drawerBody(float w, float h, float depth) {
    const float t = 0.012f;
    Mesh m = boxAt({w, t, depth}, {0, -h / 2 + t / 2, -depth / 2 - 0.02f});          // bottom
    add(m, boxAt({t, h, depth}, {-w / 2 + t / 2, 0, -depth / 2 - 0.02f}));            // sides
    add(m, boxAt({t, h, depth}, {w / 2 - t / 2, 0, -depth / 2 - 0.02f}));
    add(m, boxAt({w, h, t}, {0, 0, -depth - 0.02f + t / 2}));                          // back
    return m;
}

struct DrawerSpec {
    const char* name;
    const char* control;
    float x, y, w, h;   // centre of the front, its size
    double t0;          // when it opens in the cycle
};

}  // namespace

Scene deskDrawers() {
    Scene s;
    s.name = "desk-drawers";
    s.description = "A desk with sliding drawers (manual variant 6)";
    s.clearColor = {0.80f, 0.84f, 0.88f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.3;
    s.camera.zFar = 20.0;
    s.camera.eye = {-1.25, 1.75, 2.5};
    s.camera.center = {0.05, 0.52, 0.1};
    s.lights = {keyLight(), fillLight({2.0f, 2.0f, 2.0f})};
    s.controls = {
        {"top-drawer", "hold the top drawer out at least this far", "m", 0.0, 0.38, 0.0, 0.15, "A", "Q"},
        {"middle-drawer", "hold the middle drawer out at least this far", "m", 0.0, 0.38, 0.0, 0.15, "S", "W"},
        {"bottom-drawer", "hold the bottom drawer out at least this far", "m", 0.0, 0.38, 0.0, 0.15, "D", "E"},
        {"centre-drawer", "hold the centre drawer out at least this far", "m", 0.0, 0.35, 0.0, 0.15, "Down", "Up"},
    };
    s.duration = 10.0;

    const Material floorMat = mat({0.55f, 0.42f, 0.3f}, {0.25f, 0.2f, 0.15f}, 20.0f);
    const Material walnut = mat({0.45f, 0.27f, 0.14f}, {0.35f, 0.3f, 0.25f}, 30.0f);
    const Material topMat = mat({0.5f, 0.31f, 0.16f}, {0.5f, 0.45f, 0.4f}, 50.0f);
    const Material frontMats[4] = {mat({0.58f, 0.36f, 0.19f}, {0.4f, 0.35f, 0.3f}, 35.0f), mat({0.57f, 0.35f, 0.18f}, {0.4f, 0.35f, 0.3f}, 35.0f),
                                   mat({0.56f, 0.34f, 0.18f}, {0.4f, 0.35f, 0.3f}, 35.0f), mat({0.59f, 0.37f, 0.2f}, {0.4f, 0.35f, 0.3f}, 35.0f)};
    const Material ply = mat({0.85f, 0.72f, 0.52f}, {0.1f, 0.1f, 0.1f}, 8.0f);
    const Material brass = mat({0.78f, 0.6f, 0.22f}, {1.0f, 0.9f, 0.6f}, 90.0f, 0.4f);
    const Material paper = mat({0.95f, 0.95f, 0.92f}, {0.1f, 0.1f, 0.1f}, 5.0f);
    const Material pencil = mat({0.95f, 0.75f, 0.1f}, {0.3f, 0.3f, 0.2f}, 20.0f);
    const Material folder = mat({0.2f, 0.4f, 0.75f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material boxMat = mat({0.7f, 0.15f, 0.15f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material lampMat = mat({0.1f, 0.35f, 0.3f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material lampArm = mat({0.65f, 0.67f, 0.7f}, {1.0f, 1.0f, 1.0f}, 100.0f, 0.4f);
    const Material bulb = glow({1.0f, 0.95f, 0.8f}, {1.0f, 0.92f, 0.7f});
    const Material book = mat({0.55f, 0.1f, 0.12f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material mug = mat({0.92f, 0.92f, 0.95f}, {0.8f, 0.8f, 0.8f}, 80.0f);

    s.root.name = "desk-drawers";
    Node& floor = s.root.add(part("floor", boxAt({4.0f, 0.04f, 3.0f}, {0, -0.02f, 0.3f}), floorMat, {}, Submission::Immediate));

    // The carcass: top, left panel, modesty panel and the right pedestal with its rails.
    const float topY = 0.76f, d = 0.7f;
    Mesh carcass = boxAt({0.03f, topY - 0.02f, d - 0.04f}, {-0.67f, (topY - 0.02f) / 2, 0});            // left panel
    add(carcass, boxAt({0.9f, 0.4f, 0.02f}, {-0.22f, topY - 0.24f, -0.3f}));                           // modesty panel
    add(carcass, boxAt({0.02f, topY - 0.02f, d - 0.04f}, {0.235f, (topY - 0.02f) / 2, 0}));            // pedestal sides
    add(carcass, boxAt({0.02f, topY - 0.02f, d - 0.04f}, {0.665f, (topY - 0.02f) / 2, 0}));
    add(carcass, boxAt({0.45f, topY - 0.02f, 0.02f}, {0.45f, (topY - 0.02f) / 2, -0.32f}));            // pedestal back
    add(carcass, boxAt({0.45f, 0.06f, d - 0.06f}, {0.45f, 0.03f, -0.01f}));                           // plinth
    for (float y : {0.305f, 0.525f}) add(carcass, boxAt({0.41f, 0.015f, d - 0.06f}, {0.45f, y, -0.01f}));  // rails
    add(carcass, boxAt({0.86f, 0.015f, d - 0.1f}, {-0.215f, 0.64f, -0.03f}));                         // centre drawer shelf
    Node& desk = floor.add(part("desk", std::move(carcass), walnut, {}, Submission::DrawElements));
    Mesh top = boxAt({1.44f, 0.04f, d + 0.04f}, {0, topY, 0});
    desk.add(part("top", std::move(top), topMat, {}, Submission::DrawArrays));

    // The drawers slide out along +z one after another; knobs and contents go with them.
    const DrawerSpec specs[4] = {
        {"top-drawer", "top-drawer", 0.45f, 0.62f, 0.43f, 0.18f, 0.0},
        {"middle-drawer", "middle-drawer", 0.45f, 0.415f, 0.43f, 0.2f, 1.2},
        {"bottom-drawer", "bottom-drawer", 0.45f, 0.18f, 0.43f, 0.235f, 2.4},
        {"centre-drawer", "centre-drawer", -0.22f, 0.695f, 0.8f, 0.08f, 5.0},
    };
    const double ext[4] = {0.36, 0.34, 0.32, 0.3};
    for (int i = 0; i < 4; i++) {
        const DrawerSpec& sp = specs[i];
        const bool centre = i == 3;
        const float depth = centre ? 0.5f : 0.58f;
        Node& drawer = desk.add(part(sp.name, boxAt({sp.w, sp.h, 0.02f}, {0, 0, -0.01f}), frontMats[i], {Op::translate(sp.x, sp.y, d / 2 - 0.015f)}));
        const std::string control = sp.control;
        const double t0 = sp.t0, e = ext[i];
        drawer.animate = [control, t0, e](const EvalContext& c) {
            return Ops{Op::translate(0, 0, std::max(e * window(c.time, t0, 4.4, 10.0), c.control(control)))};
        };
        drawer.add(part(std::string(sp.name) + "-box", drawerBody(sp.w - 0.05f, sp.h - 0.03f, depth), ply));
        Mesh knob = moved(cylinder(0.008f, 0.025f, 12, true, true), R(90, 1, 0, 0));
        if (centre) {
            add(knob, moved(sphere(0.018f, 16, 8, true), T(0, 0, 0.03f)));
        } else {  // a bar pull on two posts
            knob = rod({-0.1f, 0, 0.035f}, {0.1f, 0, 0.035f}, 0.009f, 12);
            add(knob, rod({-0.08f, 0, 0}, {-0.08f, 0, 0.035f}, 0.006f, 8));
            add(knob, rod({0.08f, 0, 0}, {0.08f, 0, 0.035f}, 0.006f, 8));
        }
        drawer.add(part(std::string(sp.name) + "-pull", std::move(knob), brass));
        const float floorY = -(sp.h - 0.03f) / 2 + 0.012f;
        if (i == 0) {
            Mesh pencils;
            for (int k = 0; k < 4; k++) add(pencils, moved(cone(0.006f, 0.0f, 0.02f, 6, false, false), T(-0.1f + 0.045f * k, floorY + 0.007f, -0.2f) * R(90, 1, 0, 0)));
            Mesh bodies;
            for (int k = 0; k < 4; k++) add(bodies, rod({-0.1f + 0.045f * k, floorY + 0.007f, -0.2f - 0.16f}, {-0.1f + 0.045f * k, floorY + 0.007f, -0.2f}, 0.006f, 6));
            drawer.add(part("pencils", std::move(bodies), pencil)).add(part("pencil-tips", std::move(pencils), mat({0.85f, 0.7f, 0.5f}, {0.1f, 0.1f, 0.1f}, 5.0f)));
            drawer.add(part("papers", boxAt({0.21f, 0.03f, 0.297f}, {0.06f, floorY + 0.015f, -0.25f}), paper));
        } else if (i == 1) {
            drawer.add(part("folders", boxAt({0.3f, 0.05f, 0.4f}, {0, floorY + 0.025f, -0.3f}), folder));
        } else if (i == 2) {
            drawer.add(part("shoe-box", boxAt({0.28f, 0.14f, 0.3f}, {0, floorY + 0.07f, -0.3f}), boxMat));
        }
    }

    // On the top: a desk lamp (its shade follows the arm), a book and a mug.
    Node& lamp = desk.add(part("lamp-base", moved(cylinder(0.08f, 0.025f, 32, true, true), T(0, topY + 0.02f, 0)), lampMat, {Op::translate(0.5, 0, -0.15)}));
    Mesh arm = rod({0, topY + 0.045f, 0}, {-0.12f, topY + 0.4f, 0.05f}, 0.01f, 10);
    add(arm, rod({-0.12f, topY + 0.4f, 0.05f}, {-0.3f, topY + 0.42f, 0.15f}, 0.01f, 10));
    Node& armNode = lamp.add(part("lamp-arm", std::move(arm), lampArm));
    Mesh shade = moved(cone(0.1f, 0.03f, 0.12f, 28, false, true), T(-0.33f, topY + 0.3f, 0.17f) * R(-20, 0, 0, 1));
    Node& shadeNode = armNode.add(part("lamp-shade", std::move(shade), lampMat));
    shadeNode.front.diffuse = {0.12f, 0.38f, 0.33f, 1.0f};
    shadeNode.add(part("lamp-bulb", moved(sphere(0.035f, 16, 8, true), T(-0.34f, topY + 0.34f, 0.17f)), bulb));
    desk.add(part("book", boxAt({0.22f, 0.04f, 0.3f}, {-0.3f, topY + 0.04f, -0.05f}), book, {Op::rotate(15, 0, 1, 0)}));
    const std::vector<glm::vec2> mugProfile = {{0.0f, 0.0f}, {0.045f, 0.0f}, {0.05f, 0.1f}, {0.043f, 0.1f}, {0.04f, 0.01f}, {0.0f, 0.01f}};
    desk.add(part("mug", moved(revolve(mugProfile, 24, true), T(-0.05f, topY + 0.02f, 0.12f)), mug));
    return s;
}

}  // namespace lockstep::core::models
