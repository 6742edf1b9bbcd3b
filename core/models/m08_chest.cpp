// core/models/m08_chest.cpp — variant 8: a chest that opens and closes (body -> lid -> bands, hasp; body -> lock, handles, treasure).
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

// Eased trapezoid: 0 before a, rises to 1 by b, holds until c, falls to 0 by d (times in the loop).
double trapezoid(double t, double period, double a, double b, double c, double d) {
    double u = std::fmod(t, period);
    if (u < 0) u += period;
    auto ease = [](double x) { return 0.5 - 0.5 * std::cos(kPi * x); };
    if (u < a || u >= d) return 0.0;
    if (u < b) return ease((u - a) / (b - a));
    if (u < c) return 1.0;
    return ease((d - u) / (d - c));
}

constexpr float kW = 0.9f, kD = 0.5f, kH = 0.42f, kT = 0.03f;  // body size, plank thickness

// The lid's cross-section seen from the side: flat bottom, short sides, a flattened arch; x runs
// from the hinge (0) to the front (kD), y up. Counter-clockwise.
std::vector<glm::vec2> lidOutline(float grow = 0.0f) {
    std::vector<glm::vec2> pts = {{-grow, -grow * 0.2f}, {kD + grow, -grow * 0.2f}, {kD + grow, 0.06f}};
    const int n = 16;
    for (int i = 1; i < n; i++) {
        const double a = kPi * i / n;
        pts.push_back({float(kD / 2 + (kD / 2 + grow) * std::cos(a)), float(0.06f + (0.16f + grow) * std::sin(a))});
    }
    pts.push_back({-grow, 0.06f});
    return pts;
}
// Lid-shaped slab along x (extrude depth along x), origin at the hinge line.
Mesh lidSlab(float grow, float width, float x) { return moved(extrude(lidOutline(grow), width), T(x, 0, 0) * R(-90, 0, 1, 0)); }

}  // namespace

Scene chest() {
    Scene s;
    s.name = "chest";
    s.description = "A chest that opens and closes (manual variant 8)";
    s.clearColor = {0.72f, 0.74f, 0.8f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.3;
    s.camera.zFar = 20.0;
    s.camera.eye = {-1.25, 1.55, 2.35};
    s.camera.center = {0.0, 0.36, 0.0};
    s.lights = {keyLight(), fillLight({1.6f, 1.5f, 1.4f})};
    s.controls = {
        {"lid", "hold the lid open at least this far", "deg", 0.0, 105.0, 0.0, 40.0, "Down", "Up"},
        {"hasp", "hold the hasp up at least this far", "deg", 0.0, 120.0, 0.0, 60.0, "A", "Q"},
        {"turn", "turn of the chest on the floor", "deg", -180.0, 180.0, 0.0, 45.0, "Left", "Right"},
    };
    s.duration = 8.0;

    const Material floorMat = mat({0.45f, 0.43f, 0.42f}, {0.15f, 0.15f, 0.15f}, 10.0f);
    const Material rug = mat({0.55f, 0.12f, 0.12f}, {0.05f, 0.05f, 0.05f}, 4.0f);
    const Material oak = mat({0.5f, 0.3f, 0.14f}, {0.3f, 0.25f, 0.2f}, 25.0f);
    const Material lidOak = mat({0.52f, 0.32f, 0.15f}, {0.35f, 0.3f, 0.25f}, 30.0f);
    const Material iron = mat({0.2f, 0.2f, 0.22f}, {0.7f, 0.7f, 0.7f}, 70.0f);
    const Material lidIron = mat({0.22f, 0.21f, 0.22f}, {0.7f, 0.7f, 0.7f}, 70.0f);
    const Material brass = mat({0.8f, 0.62f, 0.2f}, {1.0f, 0.9f, 0.5f}, 90.0f, 0.4f);
    const Material haspMat = mat({0.75f, 0.58f, 0.2f}, {1.0f, 0.9f, 0.5f}, 90.0f, 0.4f);
    const Material velvet = mat({0.45f, 0.05f, 0.1f}, {0.1f, 0.05f, 0.05f}, 5.0f);
    Material gold = mat({0.9f, 0.7f, 0.15f}, {1.0f, 0.95f, 0.6f}, 100.0f, 0.5f);
    gold.emission = {0.18f, 0.13f, 0.0f, 1.0f};
    const Material ruby = glow({0.8f, 0.05f, 0.1f}, {0.45f, 0.0f, 0.05f});
    const Material pearl = mat({0.95f, 0.93f, 0.88f}, {1.0f, 1.0f, 1.0f}, 120.0f);
    const Material ringMat = mat({0.3f, 0.3f, 0.32f}, {0.8f, 0.8f, 0.8f}, 80.0f);

    s.root.name = "chest";
    Node& floor = s.root.add(part("floor", boxAt({4.0f, 0.04f, 4.0f}, {0, -0.02f, 0}), floorMat, {}, Submission::Immediate));
    floor.add(part("rug", moved(disk(0.0f, 0.85f, 48, false, Prim::Polygon), T(0, 0.002f, 0)), rug, {}, Submission::DrawArrays));

    // The body: a hollow box of planks on four feet, turned by "turn".
    const float y0 = 0.04f;
    Mesh body = boxAt({kW, kT, kD}, {0, y0 + kT / 2, 0});
    add(body, boxAt({kW, kH, kT}, {0, y0 + kH / 2, kD / 2 - kT / 2}));
    add(body, boxAt({kW, kH, kT}, {0, y0 + kH / 2, -kD / 2 + kT / 2}));
    add(body, boxAt({kT, kH, kD}, {kW / 2 - kT / 2, y0 + kH / 2, 0}));
    add(body, boxAt({kT, kH, kD}, {-kW / 2 + kT / 2, y0 + kH / 2, 0}));
    for (float x : {-kW / 2 + 0.05f, kW / 2 - 0.05f})
        for (float z : {-kD / 2 + 0.05f, kD / 2 - 0.05f}) add(body, boxAt({0.08f, y0, 0.08f}, {x, y0 / 2, z}));
    Node& chestBody = floor.add(part("body", std::move(body), oak, {}, Submission::DrawElements));
    chestBody.animate = [](const EvalContext& c) { return Ops{Op::rotate(c.control("turn"), 0, 1, 0)}; };

    // Iron bands round the body and corner brackets.
    Mesh bands;
    for (float x : {-0.3f, 0.3f}) {
        add(bands, boxAt({0.05f, kH + 0.01f, 0.008f}, {x, y0 + kH / 2, kD / 2 + 0.004f}));
        add(bands, boxAt({0.05f, kH + 0.01f, 0.008f}, {x, y0 + kH / 2, -kD / 2 - 0.004f}));
    }
    for (float y : {y0 + 0.03f, y0 + kH - 0.02f}) {  // rims: four straps each
        add(bands, boxAt({kW + 0.016f, 0.035f, 0.012f}, {0, y, kD / 2 + 0.002f}));
        add(bands, boxAt({kW + 0.016f, 0.035f, 0.012f}, {0, y, -kD / 2 - 0.002f}));
        add(bands, boxAt({0.012f, 0.035f, kD + 0.016f}, {kW / 2 + 0.002f, y, 0}));
        add(bands, boxAt({0.012f, 0.035f, kD + 0.016f}, {-kW / 2 - 0.002f, y, 0}));
    }
    chestBody.add(part("bands", std::move(bands), iron));
    // Red velvet lining on the inner walls.
    const float iw = kW - 2 * kT, id = kD - 2 * kT, lh = kH - kT - 0.01f, ly = y0 + kT + lh / 2;
    Mesh lining = boxAt({iw, lh, 0.006f}, {0, ly, id / 2 - 0.003f});
    add(lining, boxAt({iw, lh, 0.006f}, {0, ly, -id / 2 + 0.003f}));
    add(lining, boxAt({0.006f, lh, id}, {iw / 2 - 0.003f, ly, 0}));
    add(lining, boxAt({0.006f, lh, id}, {-iw / 2 + 0.003f, ly, 0}));
    chestBody.add(part("lining", std::move(lining), velvet));
    // Lock plate with a keyhole on the front.
    Node& lock = chestBody.add(part("lock-plate", boxAt({0.1f, 0.11f, 0.012f}, {0, y0 + kH - 0.08f, kD / 2 + 0.012f}), brass));
    Mesh keyhole = moved(cylinder(0.011f, 0.004f, 12, true, true), T(0, y0 + kH - 0.07f, kD / 2 + 0.018f) * R(90, 1, 0, 0));
    add(keyhole, boxAt({0.008f, 0.025f, 0.004f}, {0, y0 + kH - 0.085f, kD / 2 + 0.02f}));
    lock.add(part("keyhole", std::move(keyhole), mat({0.02f, 0.02f, 0.02f}, {0.1f, 0.1f, 0.1f}, 5.0f)));
    // Carrying handles: rings hanging from brackets on each end.
    for (int side : {-1, 1}) {
        Node& br = chestBody.add(part(side < 0 ? "bracket-left" : "bracket-right", boxAt({0.014f, 0.05f, 0.08f}, {side * (kW / 2 + 0.007f), y0 + kH - 0.1f, 0}), iron));
        br.add(part(side < 0 ? "handle-left" : "handle-right", moved(torus(0.055f, 0.009f, 24, 8, true), T(side * (kW / 2 + 0.02f), y0 + kH - 0.16f, 0) * R(90, 0, 0, 1)), ringMat));
    }
    // The treasure: a heap of gold coins, a ruby and a string of pearls.
    Mesh coins;
    const float fy = y0 + kH - 0.14f;  // the hoard fills the chest nearly to the brim
    for (int i = 0; i < 40; i++) {
        const float a = float(i * 2.39996), r = 0.33f * std::sqrt((i + 0.5f) / 40.0f);
        const float x = r * std::cos(a) * 1.05f, z = r * std::sin(a) * 0.5f;
        const float q = 1.0f - (x / 0.41f) * (x / 0.41f) - (z / 0.2f) * (z / 0.2f);
        const float h = 0.12f * std::sqrt(std::max(q, 0.0f)) + 0.002f;  // on the heap's surface
        add(coins, moved(cylinder(0.03f, 0.006f, 14, true, true), T(x, fy + h, z) * R(float(i * 37 % 30) - 15.0f, 1, 0, 0.3f)));
    }
    add(coins, moved(sphere(1.0f, 24, 8, true), T(0, fy, 0) * glm::scale(glm::mat4(1.0f), glm::vec3(0.41f, 0.12f, 0.2f))));
    chestBody.add(part("coins", std::move(coins), gold));
    chestBody.add(part("ruby", moved(sphere(0.035f, 8, 4, false), T(-0.12f, fy + 0.13f, 0.02f)), ruby));
    Mesh pearls;
    for (int i = 0; i < 24; i++) {
        const float a = float(2.0 * kPi * i / 24.0);
        add(pearls, moved(sphere(0.012f, 10, 5, true), T(0.2f + 0.09f * std::cos(a), fy + 0.06f + 0.02f * std::sin(a * 2.0f), 0.07f * std::sin(a))));
    }
    chestBody.add(part("pearls", std::move(pearls), pearl));

    // The lid: hinged along the back top edge; its bands, hasp and studs go with it.
    Node& lid = chestBody.add(part("lid", lidSlab(0.0f, kW, 0.0f), lidOak, {Op::translate(0, y0 + kH, -kD / 2)}));
    lid.animate = [](const EvalContext& c) {
        const double a = std::max(100.0 * trapezoid(c.time, 8.0, 1.2, 3.2, 4.6, 6.6), c.control("lid"));
        return Ops{Op::rotate(-a, 1, 0, 0)};
    };
    Mesh lidBands = lidSlab(0.008f, 0.05f, -0.3f);
    add(lidBands, lidSlab(0.008f, 0.05f, 0.3f));
    add(lidBands, lidSlab(0.008f, 0.03f, -kW / 2 + 0.012f));
    add(lidBands, lidSlab(0.008f, 0.03f, kW / 2 - 0.012f));
    lid.add(part("lid-bands", std::move(lidBands), lidIron));
    Mesh studs;
    for (float x : {-0.3f, 0.3f})
        for (int i = 1; i < 8; i++) {
            const double a = kPi * i / 8;
            add(studs, moved(sphere(0.012f, 8, 4, true), T(x, float(0.06f + 0.168f * std::sin(a)), float(kD / 2 + 0.258f * std::cos(a)))));
        }
    lid.add(part("studs", std::move(studs), brass)).front.shininess = 70.0f;
    // The hasp hangs from a hinge on the lid's front and flips up before the lid opens.
    Node& hasp = lid.add(part("hasp", boxAt({0.06f, 0.1f, 0.01f}, {0, -0.05f, 0.005f}), haspMat, {Op::translate(0, 0.045, kD + 0.02)}));
    hasp.animate = [](const EvalContext& c) {
        const double a = std::max(110.0 * trapezoid(c.time, 8.0, 0.2, 1.1, 6.7, 7.6), c.control("hasp"));
        return Ops{Op::rotate(-a, 1, 0, 0)};
    };
    hasp.add(part("hasp-hinge", moved(cylinder(0.01f, 0.07f, 12, true, true), T(0.035f, 0, 0.005f) * R(90, 0, 0, 1)), iron));
    return s;
}

}  // namespace lockstep::core::models
