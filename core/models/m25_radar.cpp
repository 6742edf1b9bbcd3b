// core/models/m25_radar.cpp — a working radar: building -> pedestal -> turntable -> yoke -> dish -> feed; the console's sweep turns with it.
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

constexpr double kDur = 10.0;  // one revolution at the default rate

double azimuth(const EvalContext& c) { return std::fmod(c.control("rpm") * 6.0 * c.time, 360.0); }
double elevation(const EvalContext& c) { return c.control("elevation") + anim::oscillate(c.time, 6.0, kDur / 2); }

// A parabolic dish of radius r, depth from the focal length f, as a thin solid; axis +y, opening up.
Mesh dish(float r, float f, float thick) {
    std::vector<glm::vec2> p;
    const int n = 10;
    p.push_back({0.0f, -thick});
    for (int i = 1; i <= n; i++) {
        const float x = r * i / n;
        p.push_back({x, x * x / (4 * f) - thick});
    }
    p.push_back({r, r * r / (4 * f) - thick});
    p.push_back({r, r * r / (4 * f)});
    p.push_back({r, r * r / (4 * f)});
    for (int i = n - 1; i >= 0; i--) {
        const float x = r * i / n;
        p.push_back({x, x * x / (4 * f)});
    }
    return revolve(p, 40, true);
}

}  // namespace

Scene radar() {
    Scene s;
    s.name = "radar";
    s.description = "A working radar installation: the antenna turns and nods, the console's sweep follows it (manual variant 25)";
    s.clearColor = {0.6f, 0.74f, 0.9f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 80.0;
    s.camera.eye = {12.0, 8.5, 16.5};
    s.camera.center = {0.0, 2.8, 0.8};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 12.0f);
    s.duration = kDur;
    s.controls = {
        {"rpm", "antenna rotation rate", "rpm", 0.0, 20.0, 6.0, 3.0, "Down", "Up"},
        {"elevation", "antenna elevation", "deg", -10.0, 40.0, 12.0, 10.0, "PageDown", "PageUp"},
    };

    const Material ground = mat({0.48f, 0.56f, 0.36f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material pad = mat({0.62f, 0.62f, 0.6f}, {0.1f, 0.1f, 0.1f}, 8.0f, 0.7f);
    const Material wall = mat({0.82f, 0.8f, 0.74f}, {0.15f, 0.15f, 0.15f}, 10.0f, 0.7f);
    const Material roofMat = mat({0.35f, 0.36f, 0.38f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material doorMat = mat({0.3f, 0.4f, 0.32f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material pedestalMat = mat({0.5f, 0.52f, 0.55f}, {0.7f, 0.7f, 0.7f}, 60.0f, 0.5f);
    const Material turntableMat = mat({0.28f, 0.3f, 0.33f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material yokeMat = mat({0.62f, 0.64f, 0.68f}, {0.8f, 0.8f, 0.8f}, 80.0f, 0.5f);
    const Material dishMat = mat({0.92f, 0.92f, 0.94f}, {0.9f, 0.9f, 0.9f}, 60.0f, 0.55f);
    const Material strutMat = mat({0.55f, 0.56f, 0.6f}, {0.8f, 0.8f, 0.8f}, 70.0f, 0.5f);
    const Material hornMat = mat({0.85f, 0.55f, 0.15f}, {0.7f, 0.6f, 0.4f}, 60.0f);
    const Material consoleMat = mat({0.3f, 0.33f, 0.3f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material screenMat = glow({0.02f, 0.12f, 0.04f}, {0.02f, 0.16f, 0.05f});
    const Material sweepMat = glow({0.3f, 1.0f, 0.4f}, {0.3f, 1.0f, 0.35f});
    const Material ringMat = glow({0.1f, 0.5f, 0.15f}, {0.08f, 0.45f, 0.12f});
    const Material beacon = glow({1.0f, 0.15f, 0.1f}, {0.9f, 0.08f, 0.05f});
    const Material railMat = mat({0.8f, 0.7f, 0.1f}, {0.6f, 0.6f, 0.4f}, 40.0f);

    s.root.name = "site";
    Node site = part("ground", disk(0.0f, 11.0f, 64), ground);
    site.add(part("pad", boxAt({-3.6f, 0.0f, -3.0f}, {3.6f, 0.15f, 4.6f}), pad, {}, Submission::Immediate));

    // Equipment building with the pedestal on its roof.
    Node building = part("building", boxAt({-2.4f, 0.15f, -2.0f}, {2.4f, 2.8f, 2.0f}), wall, {}, Submission::DrawElements);
    building.add(part("roof", boxAt({-2.55f, 2.8f, -2.15f}, {2.55f, 3.0f, 2.15f}), roofMat));
    building.add(part("door", boxAt({0.6f, 0.15f, 2.0f}, {1.5f, 2.2f, 2.05f}), doorMat));
    Mesh rail;
    for (float x : {-2.4f, 2.4f}) append(rail, rod({x, 3.0f, -2.0f}, {x, 3.0f, 2.0f}, 0.03f, 6));
    for (float z : {-2.0f, 2.0f}) append(rail, rod({-2.4f, 3.0f, z}, {2.4f, 3.0f, z}, 0.03f, 6));
    Mesh railing;
    for (float x : {-2.4f, 2.4f})
        for (float z : {-2.0f, 2.0f}) append(railing, rod({x, 3.0f, z}, {x, 3.8f, z}, 0.035f, 6));
    append(railing, moved(rail, T(0, 0.8f, 0)));
    append(railing, moved(rail, T(0, 0.4f, 0)));
    building.add(part("railing", std::move(railing), railMat));

    Node pedestal = part("pedestal", joined({cylinder(0.75f, 1.2f, 32), moved(cylinder(0.9f, 0.12f, 32), T(0, 1.2f, 0))}), pedestalMat, {Op::translate(0, 3.0, 0)});
    // Turntable: turns in azimuth; yoke, dish, feed and beacon turn with it.
    Node turntable = part("turntable", cylinder(0.85f, 0.3f, 32), turntableMat, {Op::translate(0, 1.32, 0)});
    turntable.animate = [](const EvalContext& c) { return Ops{Op::rotate(azimuth(c), 0, 1, 0)}; };
    Mesh yoke = boxAt({-0.35f, 0.3f, -0.55f}, {0.35f, 0.5f, 0.55f});
    for (float z : {-1.0f, 1.0f}) append(yoke, moved(extrude({{-0.35f, 0.3f}, {0.35f, 0.3f}, {0.18f, 1.55f}, {-0.18f, 1.55f}}, 0.12f), T(0, 0, z * 0.6f)));
    append(yoke, rod({0, 1.35f, -0.72f}, {0, 1.35f, 0.72f}, 0.1f, 16));
    turntable.add(part("yoke", std::move(yoke), yokeMat));
    // Dish: tilts in elevation on the yoke's trunnions; the feed horn on its tripod follows.
    Node dishNode = part("dish", moved(dish(1.8f, 1.1f, 0.06f), T(0.35f, 0, 0) * R(-90, kZ) * T(0, 0, 0)), dishMat, {Op::translate(0, 1.35, 0)});
    dishNode.animate = [](const EvalContext& c) { return Ops{Op::rotate(elevation(c), 0, 0, 1)}; };
    Mesh struts;
    const float rimX = 0.35f + 1.8f * 1.8f / (4 * 1.1f), focus = 0.35f + 1.1f;
    for (int k = 0; k < 3; k++) {
        const float a = float(2 * kPi * k / 3 + kPi / 2);
        append(struts, rod({rimX - 0.02f, 1.7f * std::cos(a), 1.7f * std::sin(a)}, {focus, 0, 0}, 0.025f, 6));
    }
    append(struts, moved(cylinder(0.22f, 0.35f, 16), T(0.35f, 0, 0) * R(90, kZ)));  // back mount
    dishNode.add(part("feed_struts", std::move(struts), strutMat));
    dishNode.add(part("feed_horn", rod({focus + 0.1f, 0, 0}, {focus - 0.25f, 0, 0}, 0.08f, 12, 0.16f), hornMat, {}, Submission::DrawArrays));
    turntable.add(std::move(dishNode));
    turntable.add(part("beacon", moved(sphere(0.09f, 12, 6), T(0, 1.7f, 0.72f)), beacon));
    pedestal.add(std::move(turntable));
    building.add(std::move(pedestal));
    site.add(std::move(building));

    // Operator's console on the pad, facing the viewer; its sweep line turns with the antenna.
    Node console = part("console", extrude({{-0.45f, 0.0f}, {0.45f, 0.0f}, {0.45f, 0.8f}, {0.2f, 1.35f}, {-0.45f, 1.35f}}, 1.3f), consoleMat,
                        {Op::translate(-1.6, 0.15, 3.7), Op::rotate(-54, 0, 1, 0), Op::scale(1.25, 1.25, 1.25)});
    // The screen lies in the console's sloping face (normal along (0.9, 0.45) in its side profile).
    Node screen = part("screen", disk(0.0f, 0.42f, 40, false, Prim::TriangleFan), screenMat,
                       {Op::translate(0.34, 1.08, 0), Op::rotate(-63.4, 0, 0, 1)}, Submission::Immediate);
    screen.add(part("range_rings", joined({disk(0.2f, 0.215f, 40), disk(0.4f, 0.42f, 40)}), ringMat, {Op::translate(0, 0.004, 0)}));
    Node sweep = part("sweep", boxAt({0.0f, 0.0f, -0.012f}, {0.4f, 0.006f, 0.012f}), sweepMat, {Op::translate(0, 0.008, 0)});
    sweep.animate = [](const EvalContext& c) { return Ops{Op::rotate(azimuth(c), 0, 1, 0)}; };
    screen.add(std::move(sweep));
    console.add(std::move(screen));
    site.add(std::move(console));
    s.root.add(std::move(site));
    return s;
}

}  // namespace lockstep::core::models
