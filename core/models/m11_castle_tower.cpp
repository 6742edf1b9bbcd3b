// core/models/m11_castle_tower.cpp — variant 11: a castle tower with a drawbridge over a moat.
//
// Hierarchy (dependent objects indented):
//   banks, moat bed, water
//   tower -> parapet -> merlons, roof -> flag pole -> flag; windows
//     gatehouse -> passage, portcullis (rises as the bridge lowers)
//       drawbridge (turns about its hinge) -> planks, chains (re-aimed at the wall each frame)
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

constexpr double kGateZ = 3.0;      // front face of the gatehouse, where the hinge is
constexpr double kSpan = 3.4;       // bridge length (the moat is 3 m wide)
constexpr double kAnchorY = 4.3;    // chain anchors on the gatehouse wall, above the hinge
constexpr double kChainX = 0.72;
constexpr double kCycle = 14.0;

// Lowered fraction of the bridge: the control when >= 0, else the automatic cycle.
double lowered(const EvalContext& c) {
    const double v = c.control("bridge");
    return v >= 0.0 ? std::min(v, 1.0) : anim::easedPingPong(c.time, 0.0, 1.0, kCycle);
}
double bridgeAngle(const EvalContext& c) { return -90.0 * (1.0 - lowered(c)); }  // about +x; -90 = up

// A chain of links along +y from 0 to `len`.
Mesh chain(float len, int links) {
    Mesh m;
    const float pitch = len / links;
    for (int i = 0; i < links; i++) {
        Mesh l = torus(pitch * 0.42f, pitch * 0.13f, 12, 6);
        transform(l, T(0, pitch * (i + 0.5f), 0) * R(i % 2 ? 90.0f : 0.0f, {0, 1, 0}) * R(90, {1, 0, 0}) *
                         glm::scale(glm::mat4(1.0f), {0.7f, 1.0f, 1.25f}));
        append(m, l);
    }
    return m;
}

}  // namespace

Scene castleTower() {
    Scene s;
    s.name = "castle-tower";
    s.description = "A round castle tower whose drawbridge lowers over the moat on chains (manual variant 11)";
    s.clearColor = {0.58f, 0.72f, 0.88f, 1.0f};
    s.camera.fovy = 40.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 80.0;
    s.camera.eye = {-9.0, 9.0, 24.0};
    s.camera.center = {0.0, 6.2, 1.5};

    s.lights = keyAndFill({-0.6f, 0.9f, 0.8f}, {0.82f, 0.8f, 0.74f}, {0.5f, 0.5f, 0.5f},  // key: direction, diffuse, specular
                          {12.0f, 6.0f, 10.0f}, {0.28f, 0.3f, 0.36f}, {0.2f, 0.2f, 0.2f});  // fill: position, diffuse, specular

    s.controls = {
        {"bridge", "drawbridge lowered 0..1 (negative: automatic cycle)", "", -1.0, 1.0, -1.0, 0.5, "Up", "Down"},
        {"wind", "wind direction for the flag", "deg", -180.0, 180.0, -10.0, 60.0, "Left", "Right"},
    };
    s.duration = kCycle;

    const Material grass = mat({0.3f, 0.5f, 0.2f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material bankStone = mat({0.45f, 0.42f, 0.36f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material mud = mat({0.22f, 0.2f, 0.14f}, {0.0f, 0.0f, 0.0f}, 1.0f);
    const Material water = mat({0.1f, 0.3f, 0.62f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f, 0.72f);
    const Material towerStone = mat({0.68f, 0.64f, 0.56f}, {0.15f, 0.15f, 0.14f}, 8.0f);
    const Material parapetStone = mat({0.6f, 0.57f, 0.5f}, {0.12f, 0.12f, 0.12f}, 8.0f);
    const Material merlonStone = mat({0.64f, 0.6f, 0.52f}, {0.14f, 0.14f, 0.13f}, 9.0f);
    const Material wallStone = mat({0.62f, 0.6f, 0.55f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material gateStone = mat({0.58f, 0.54f, 0.48f}, {0.12f, 0.12f, 0.12f}, 8.0f);
    const Material dark = mat({0.06f, 0.05f, 0.05f}, {0.0f, 0.0f, 0.0f}, 1.0f);
    const Material slate = mat({0.24f, 0.28f, 0.4f}, {0.4f, 0.4f, 0.45f}, 30.0f);
    const Material poleWood = mat({0.4f, 0.28f, 0.16f}, {0.2f, 0.2f, 0.2f}, 20.0f);
    const Material flagCloth = mat({0.8f, 0.1f, 0.12f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material windowGlow = mat({0.9f, 0.7f, 0.3f}, {0.2f, 0.2f, 0.2f}, 10.0f, 0.5f, 1.0f, {0.85f, 0.6f, 0.2f});
    const Material plankWood = mat({0.55f, 0.38f, 0.2f}, {0.15f, 0.12f, 0.1f}, 12.0f);
    const Material strapIron = mat({0.18f, 0.18f, 0.2f}, {0.6f, 0.6f, 0.6f}, 40.0f);
    const Material chainIron = mat({0.3f, 0.3f, 0.32f}, {0.8f, 0.8f, 0.8f}, 60.0f, 0.5f);
    const Material portIron = mat({0.22f, 0.2f, 0.2f}, {0.5f, 0.5f, 0.5f}, 30.0f);

    s.root.name = "castle";
    // Ground: banks either side of the moat (grass on stone), the moat's bed and its water.
    Mesh banks = moved(box({30.0f, 0.2f, 13.0f}), T(0, -0.1f, -3.5f));
    append(banks, moved(box({30.0f, 0.2f, 7.0f}), T(0, -0.1f, 9.5f)));
    Node& ground = s.root.add(part("banks", std::move(banks), grass));
    Mesh walls = moved(box({30.0f, 1.4f, 13.0f}), T(0, -0.9f, -3.5f));
    append(walls, moved(box({30.0f, 1.4f, 7.0f}), T(0, -0.9f, 9.5f)));
    ground.add(part("bank-walls", std::move(walls), bankStone));
    ground.add(part("moat-bed", box({29.9f, 0.2f, 2.96f}), mud, {Op::translate(0, -1.45, 4.5)}, Submission::BufferObject));
    Node& waterN = ground.add(part("water", box({29.9f, 0.96f, 2.97f}), water, {Op::translate(0, -0.85, 4.5)}));
    waterN.state.blend = true;
    waterN.state.depthMask = false;
    waterN.animate = [](const EvalContext& c) { return Ops{Op::translate(0, anim::oscillate(c.time, 0.03, 3.5), 0)}; };

    // The tower.
    Node& tower = s.root.add(part("tower", cylinder(2.2f, 9.0f, 40, true, true), towerStone, {}, Submission::DrawElements));
    Node& parapet = tower.add(part("parapet", cone(2.2f, 2.45f, 0.9f, 40, true, true), parapetStone, {Op::translate(0, 9.0, 0)}));
    {
        Mesh m;
        for (int i = 0; i < 14; i++) {
            const float a = float(360.0 * i / 14);
            append(m, moved(box({0.55f, 0.7f, 0.35f}), R(a, {0, 1, 0}) * T(0, 1.25f, 2.3f)));
        }
        parapet.add(part("merlons", std::move(m), merlonStone));
    }
    Node& roof = parapet.add(part("roof", cone(2.05f, 0.0f, 4.0f, 40, true, true), slate, {Op::translate(0, 0.9, 0)}));
    Node& pole = roof.add(part("flag-pole", cylinder(0.05f, 1.6f, 8, true, true), poleWood, {Op::translate(0, 3.85, 0)}));
    pole.animate = [](const EvalContext& c) {
        return Ops{Op::rotate(c.control("wind") + anim::oscillate(c.time, 10.0, 3.1), 0, 1, 0)};
    };
    std::vector<glm::vec2> pennant = {{0.0f, 0.0f}, {1.9f, 0.4f}, {0.0f, 0.85f}};
    Node& flag = pole.add(part("flag", extrude(pennant, 0.03f), flagCloth, {Op::translate(0.03, 0.95, 0)}));
    flag.animate = [](const EvalContext& c) { return Ops{Op::rotate(anim::oscillate(c.time, 14.0, 0.9), 0, 1, 0)}; };
    {
        Mesh slits;
        const float ys[] = {2.5f, 5.2f, 7.4f};
        const float as[] = {-50.0f, 40.0f, -20.0f, 80.0f, -80.0f, 10.0f};
        for (int i = 0; i < 6; i++) append(slits, moved(box({0.2f, 0.9f, 0.3f}), R(as[i], {0, 1, 0}) * T(0, ys[i % 3] + (i / 3) * 0.6f, 2.13f)));
        tower.add(part("arrow-slits", std::move(slits), dark));
        tower.add(part("lit-window", box({0.5f, 0.8f, 0.3f}), windowGlow, {Op::rotate(-30, 0, 1, 0), Op::translate(0, 6.6, 2.1)}));
    }

    // Curtain walls running off either side of the tower, with a wall walk of merlons.
    {
        Mesh w;
        for (int side = -1; side <= 1; side += 2) {
            append(w, moved(box({8.0f, 5.0f, 1.4f}), T(side * 5.8f, 2.5f, -0.6f)));
            for (int i = 0; i < 8; i++) append(w, moved(box({0.55f, 0.6f, 0.4f}), T(side * (2.6f + i * 1.0f), 5.3f, -0.05f)));
        }
        tower.add(part("curtain-walls", std::move(w), wallStone));
    }

    // Gatehouse: a front wall with an arched opening (extruded), side walls and a roof slab.
    const float gw = 1.5f, gh = 4.8f, aw = 0.85f, ah = 2.0f;
    std::vector<glm::vec2> front = {{-gw, 0}, {-aw, 0}, {-aw, ah}};
    for (int i = 1; i < 10; i++) {
        const float a = float(kPi * i / 10);
        front.push_back({-aw * std::cos(a), ah + aw * std::sin(a)});
    }
    front.insert(front.end(), {{aw, ah}, {aw, 0}, {gw, 0}, {gw, gh}, {-gw, gh}});
    Mesh gate = moved(extrude(front, 0.5f), T(0, 0, -0.25f));
    append(gate, moved(box({0.5f, gh, 1.3f}), T(-gw + 0.25f, gh / 2, -1.15f)));
    append(gate, moved(box({0.5f, gh, 1.3f}), T(gw - 0.25f, gh / 2, -1.15f)));
    append(gate, moved(box({2 * gw, 0.5f, 1.3f}), T(0, gh - 0.25f, -1.15f)));
    for (int i = 0; i < 5; i++) append(gate, moved(box({0.4f, 0.5f, 0.5f}), T(-gw + 0.2f + i * (2 * gw - 0.4f) / 4, gh + 0.25f, -0.25f)));
    Node& gatehouse = tower.add(part("gatehouse", std::move(gate), gateStone, {Op::translate(0, 0, kGateZ)}));
    gatehouse.add(part("passage", box({2 * aw, ah + aw, 0.1f}), dark, {Op::translate(0, (ah + aw) / 2, -1.7)}));
    {
        Mesh grid;
        for (int i = 0; i < 6; i++) append(grid, moved(box({0.08f, 2.6f, 0.08f}), T(-0.7f + i * 0.28f, 1.3f, 0)));
        for (int j = 0; j < 5; j++) append(grid, moved(box({1.75f, 0.07f, 0.07f}), T(0, 0.3f + j * 0.55f, 0)));
        for (int i = 0; i < 6; i++) append(grid, moved(cone(0.05f, 0.0f, 0.2f, 6, false, false), T(-0.7f + i * 0.28f, 0, 0) * R(180, {1, 0, 0})));
        Node& port = gatehouse.add(part("portcullis", std::move(grid), portIron, {Op::translate(0, 0.2, -0.6)}));
        port.animate = [](const EvalContext& c) { return Ops{Op::translate(0, 2.0 * lowered(c), 0)}; };
    }

    // The drawbridge: hinged on the front edge of the gate's sill; lowered it spans the moat.
    Mesh planks = moved(box({1.62f, 0.16f, float(kSpan)}), T(0, -0.08f, float(kSpan) / 2));
    Node& bridge = gatehouse.add(part("drawbridge", std::move(planks), plankWood, {Op::translate(0, 0.0, 0.05)}));
    bridge.animate = [](const EvalContext& c) { return Ops{Op::rotate(bridgeAngle(c), 1, 0, 0)}; };
    {
        Mesh straps;
        for (float z : {0.5f, 1.7f, 2.9f}) append(straps, moved(box({1.66f, 0.04f, 0.14f}), T(0, 0.01f, z)));
        for (float x : {-0.5f, 0.0f, 0.5f}) append(straps, moved(box({0.03f, 0.02f, float(kSpan) - 0.1f}), T(x, 0.005f, float(kSpan) / 2)));
        bridge.add(part("straps", std::move(straps), strapIron, {}, Submission::DrawElements));
    }
    // Chains from the bridge's tip to anchors on the wall: the anchor, fixed in the gatehouse, is
    // seen from the turning bridge frame, so direction and length are solved every frame.
    const float chainLen0 = 3.6f;
    for (int side = -1; side <= 1; side += 2) {
        Node& ch = bridge.add(part(side < 0 ? "chain-left" : "chain-right", chain(chainLen0, 18), chainIron));
        ch.animate = [side, chainLen0](const EvalContext& c) {
            const double a = glm::radians(bridgeAngle(c));
            const glm::dvec3 tip(side * kChainX, 0.02, kSpan - 0.15);
            // Anchor (side*x, kAnchorY, -0.05) in the gatehouse frame, expressed in the bridge frame (inverse of Rx(a)).
            const double ay = kAnchorY, az = -0.1;
            const glm::dvec3 anchor(side * kChainX, ay * std::cos(a) + az * std::sin(a), -ay * std::sin(a) + az * std::cos(a));
            const glm::dvec3 d = anchor - tip;
            const double len = glm::length(d);
            const double phi = std::atan2(d.z, d.y) * 180.0 / kPi;
            return Ops{Op::translate(tip.x, tip.y, tip.z), Op::rotate(phi, 1, 0, 0), Op::scale(1, len / chainLen0, 1)};
        };
    }
    return s;
}

}  // namespace lockstep::core::models
