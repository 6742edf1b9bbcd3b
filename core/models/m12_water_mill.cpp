// core/models/m12_water_mill.cpp — variant 12: a working water mill.
//
// An overshot wheel beside a stone mill house: water runs along a wooden flume, past a sluice
// gate, pours onto the wheel's buckets and drops into the tailrace. Hierarchy:
//   ground -> tailrace bed -> tailrace water
//   mill house -> gables -> roof -> chimney; door, windows
//     wheel (turns; speed = flow) -> rims, spokes, buckets
//   flume (on posts) -> flume water, sluice gate (rises with the flow) -> falling water -> drops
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

constexpr float kWheelX = -3.15f, kWheelY = 1.75f, kWheelR = 1.8f, kWheelW = 0.9f;
constexpr float kFlumeY = kWheelY + kWheelR + 0.3f;  // flume bottom

double flow(const EvalContext& c) { return c.control("sluice"); }

}  // namespace

Scene waterMill() {
    Scene s;
    s.name = "water-mill";
    s.description = "A stone water mill whose overshot wheel turns as water pours from the flume (manual variant 12)";
    s.clearColor = {0.6f, 0.74f, 0.88f, 1.0f};
    s.camera.fovy = 38.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 60.0;
    s.camera.eye = {-11.5, 6.2, 10.5};
    s.camera.center = {-1.2, 2.1, -0.8};

    s.lights = keyAndFill({-0.7f, 1.0f, 0.6f}, {0.8f, 0.78f, 0.72f}, {0.6f, 0.6f, 0.6f},  // key: direction, diffuse, specular
                          {6.0f, 5.0f, 9.0f}, {0.3f, 0.3f, 0.35f}, {0.2f, 0.2f, 0.2f});  // fill: position, diffuse, specular

    const double rpm0 = 6.0, sluice0 = 0.8;
    s.controls = {
        {"sluice", "sluice gate opening (the flow onto the wheel)", "", 0.0, 1.0, sluice0, 0.4, "Down", "Up"},
        {"rpm", "wheel speed at full flow", "rpm", 1.0, 12.0, rpm0, 3.0, "Left", "Right"},
    };
    s.duration = 60.0 / (rpm0 * sluice0);  // one turn of the wheel

    const Material grass = mat({0.32f, 0.52f, 0.2f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material bed = mat({0.35f, 0.32f, 0.26f}, {0.05f, 0.05f, 0.05f}, 4.0f);
    const Material water = mat({0.2f, 0.45f, 0.65f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f, 0.55f);
    const Material falling = mat({0.6f, 0.78f, 0.9f}, {1.0f, 1.0f, 1.0f}, 100.0f, 0.5f, 0.5f);
    const Material drops = mat({0.75f, 0.88f, 0.95f}, {1.0f, 1.0f, 1.0f}, 100.0f, 0.6f, 0.7f);
    const Material stone = mat({0.7f, 0.66f, 0.58f}, {0.12f, 0.12f, 0.12f}, 8.0f);
    const Material plaster = mat({0.88f, 0.84f, 0.74f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material tiles = mat({0.62f, 0.25f, 0.16f}, {0.3f, 0.25f, 0.2f}, 20.0f);
    const Material brick = mat({0.55f, 0.3f, 0.22f}, {0.1f, 0.1f, 0.1f}, 8.0f);
    const Material doorWood = mat({0.4f, 0.26f, 0.14f}, {0.2f, 0.2f, 0.2f}, 15.0f);
    const Material windowMat = mat({0.15f, 0.2f, 0.28f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.4f);
    const Material frameWood = mat({0.92f, 0.9f, 0.85f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material hubIron = mat({0.2f, 0.2f, 0.22f}, {0.7f, 0.7f, 0.7f}, 50.0f);
    const Material rimWood = mat({0.38f, 0.25f, 0.14f}, {0.15f, 0.12f, 0.1f}, 12.0f);
    const Material spokeWood = mat({0.5f, 0.34f, 0.18f}, {0.15f, 0.12f, 0.1f}, 12.0f);
    const Material bucketWood = mat({0.6f, 0.44f, 0.26f}, {0.15f, 0.12f, 0.1f}, 12.0f);
    const Material flumeWood = mat({0.55f, 0.4f, 0.24f}, {0.12f, 0.1f, 0.08f}, 10.0f);
    const Material gateWood = mat({0.45f, 0.3f, 0.18f}, {0.2f, 0.2f, 0.2f}, 16.0f);

    s.root.name = "mill";
    // Ground either side of the tailrace that runs along z under the wheel.
    const float cx0 = kWheelX - 0.65f, cx1 = kWheelX + 0.65f;
    Mesh g = moved(box({10.0f, 0.6f, 16.0f}), T(cx0 - 5.0f, -0.3f, -2.0f));
    append(g, moved(box({12.0f, 0.6f, 16.0f}), T(cx1 + 6.0f, -0.3f, -2.0f)));
    Node& ground = s.root.add(part("ground", std::move(g), grass));
    Node& race = ground.add(part("tailrace-bed", box({cx1 - cx0 - 0.02f, 0.2f, 15.98f}), bed, {Op::translate(kWheelX, -0.7, -2.0)}, Submission::Immediate));
    Node& raceWater = race.add(part("tailrace-water", box({cx1 - cx0 - 0.03f, 0.45f, 15.97f}), water, {Op::translate(0, 0.32, 0)}));
    transparent(raceWater);
    raceWater.animate = [](const EvalContext& c) { return Ops{Op::translate(0, anim::oscillate(c.time, 0.02, 2.3), 0)}; };

    // Mill house: stone walls, plaster gables, tiled roof, a brick chimney.
    Node& house = s.root.add(part("mill-house", moved(box({5.0f, 3.6f, 4.2f}), T(0, 1.8f, 0)), stone, {}, Submission::DrawElements));
    std::vector<glm::vec2> gableOutline = {{-2.1f, 0.0f}, {2.1f, 0.0f}, {0.0f, 2.0f}};
    Mesh gable = extrude(gableOutline, 4.9f);
    transform(gable, T(0, 3.6f, 0) * R(90, {0, 1, 0}));
    Node& gables = house.add(part("gables", std::move(gable), plaster));
    {
        const float slope = std::atan2(2.0f, 2.1f) * 180.0f / float(kPi), len = std::sqrt(2.0f * 2.0f + 2.1f * 2.1f) + 0.45f;
        Mesh roof = moved(box({5.6f, 0.14f, len}), T(0, 3.6f + 1.0f + 0.1f, 1.05f) * R(slope, {1, 0, 0}) * T(0, 0, 0.12f));
        append(roof, moved(box({5.6f, 0.14f, len}), T(0, 3.6f + 1.0f + 0.1f, -1.05f) * R(-slope, {1, 0, 0}) * T(0, 0, -0.12f)));
        append(roof, moved(cylinder(0.1f, 5.7f, 12, true, true), T(2.85f, 5.68f, 0) * R(90, {0, 0, 1})));
        Node& roofN = gables.add(part("roof", std::move(roof), tiles));
        Mesh ch = box({0.6f, 1.8f, 0.6f});
        append(ch, moved(box({0.72f, 0.15f, 0.72f}), T(0, 0.9f, 0)));
        roofN.add(part("chimney", std::move(ch), brick, {Op::translate(1.4, 5.3, -0.8)}));
    }
    house.add(part("door", box({1.0f, 2.0f, 0.12f}, Prim::Quads), doorWood, {Op::translate(0.9, 1.0, 2.1)}, Submission::DrawArrays));
    {
        Mesh panes, frames;
        const glm::vec3 spots[] = {{-1.0f, 2.3f, 2.1f}, {1.6f, 2.6f, 2.1f}};
        for (const glm::vec3& p : spots) {
            append(panes, moved(box({0.8f, 0.9f, 0.1f}), T(p.x, p.y, p.z)));
            append(frames, moved(box({0.95f, 0.08f, 0.16f}), T(p.x, p.y - 0.48f, p.z)));
            append(frames, moved(box({0.95f, 0.08f, 0.16f}), T(p.x, p.y + 0.48f, p.z)));
            append(frames, moved(box({0.06f, 0.9f, 0.14f}), T(p.x, p.y, p.z)));
            append(frames, moved(box({0.8f, 0.05f, 0.14f}), T(p.x, p.y, p.z)));
        }
        append(panes, moved(box({0.1f, 0.9f, 0.8f}), T(-2.5f, 2.6f, -1.0f)));  // side window behind the wheel
        Node& win = house.add(part("windows", std::move(panes), windowMat));
        win.add(part("window-frames", std::move(frames), frameWood));
    }

    // The wheel: axis along x, turning so its front-top moves away from the flume (overshot).
    Mesh hubMesh = moved(cylinder(0.22f, kWheelW + 0.2f, 20, true, true), T(-(kWheelW + 0.2f) / 2, 0, 0) * R(-90, {0, 0, 1}));
    append(hubMesh, moved(cylinder(0.09f, 1.0f, 12, true, true), T(0.45f, 0, 0) * R(-90, {0, 0, 1})));  // axle into the wall
    Node& wheel = house.add(part("wheel", std::move(hubMesh), hubIron, {Op::translate(kWheelX, kWheelY, 0)}));
    wheel.animate = [](const EvalContext& c) {
        const double deg = std::fmod(c.control("rpm") * 6.0 * flow(c) * c.time, 360.0);
        return Ops{Op::rotate(deg, 1, 0, 0)};
    };
    {
        Mesh rims;
        for (float x : {-kWheelW / 2, kWheelW / 2}) {
            append(rims, moved(torus(kWheelR - 0.12f, 0.07f, 48, 8), T(x, 0, 0) * R(90, {0, 0, 1})));
            append(rims, moved(torus(kWheelR * 0.55f, 0.05f, 40, 6), T(x, 0, 0) * R(90, {0, 0, 1})));
        }
        wheel.add(part("rims", std::move(rims), rimWood));
        Mesh spokes;
        for (int i = 0; i < 8; i++)
            for (float x : {-kWheelW / 2, kWheelW / 2})
                append(spokes, moved(box({0.1f, kWheelR - 0.15f, 0.12f}), R(45.0f * i, {1, 0, 0}) * T(x, (kWheelR - 0.15f) / 2, 0)));
        wheel.add(part("spokes", std::move(spokes), spokeWood, {}, Submission::DrawElements));
        Mesh buckets;
        for (int i = 0; i < 16; i++) {
            const float a = 22.5f * i;
            append(buckets, moved(box({kWheelW + 0.1f, 0.42f, 0.06f}), R(a, {1, 0, 0}) * T(0, kWheelR - 0.12f, 0) * R(-25, {1, 0, 0}) * T(0, 0.05f, 0)));
            append(buckets, moved(box({kWheelW + 0.1f, 0.05f, 0.4f}), R(a + 8.0f, {1, 0, 0}) * T(0, kWheelR * 0.78f, 0)));
        }
        wheel.add(part("buckets", std::move(buckets), bucketWood));
    }

    // Flume from the hill behind, on posts, ending above the wheel's front-top.
    const float fz0 = -7.5f, fz1 = 0.7f, flen = fz1 - fz0, fzc = (fz0 + fz1) / 2;
    Mesh trough = moved(box({1.0f, 0.08f, flen}), T(0, 0.04f, 0));
    append(trough, moved(box({0.08f, 0.45f, flen}), T(-0.5f, 0.225f, 0)));
    append(trough, moved(box({0.08f, 0.45f, flen}), T(0.5f, 0.225f, 0)));
    for (float z : {-3.6f, -1.6f, 0.2f}) append(trough, moved(box({1.1f, 0.1f, 0.1f}), T(0, 0.5f, z - fzc)));
    for (float z : {-6.8f, -4.4f, -2.2f}) {
        for (float x : {-0.45f, 0.45f}) append(trough, moved(cylinder(0.08f, kFlumeY + 0.7f, 10, true, true), T(x, -kFlumeY - 0.7f, z - fzc)));
    }
    Node& flume = s.root.add(part("flume", std::move(trough), flumeWood, {Op::translate(kWheelX, kFlumeY, fzc)}));
    Node& flumeWater = flume.add(part("flume-water", box({0.92f, 0.3f, flen}), water, {Op::translate(0, 0.08, 0)}));
    transparent(flumeWater);
    flumeWater.animate = [](const EvalContext& c) {
        const double k = 0.3 + 0.7 * flow(c);
        return Ops{Op::scale(1, k, 1), Op::translate(0, 0.15, 0)};
    };
    Node& gate = flume.add(part("sluice-gate", box({1.2f, 0.7f, 0.07f}), gateWood, {Op::translate(0, 0.4, flen / 2 - 0.6)}));
    gate.add(part("gate-handle", cylinder(0.03f, 0.5f, 8, true, true), hubIron, {Op::translate(0, 0.35, 0)}));
    gate.animate = [](const EvalContext& c) { return Ops{Op::translate(0, 0.35 * flow(c), 0)}; };
    // Water pouring from the end of the flume down the front of the wheel into the tailrace.
    const float fallH = kFlumeY + 0.1f;
    Node& fall = flume.add(part("falling-water", moved(box({0.8f, fallH, 1.0f}), T(0, -fallH / 2, 0)), falling, {Op::translate(0, 0.1, flen / 2 + 0.1)}));
    transparent(fall);
    fall.animate = [](const EvalContext& c) { return Ops{Op::scale(1, 1, std::max(0.02, 0.12 * flow(c)))}; };
    Mesh dropMesh;
    for (int i = 0; i < 3; i++) append(dropMesh, moved(sphere(0.06f, 10, 6), T(-0.25f + 0.25f * i, -0.4f * i, 0.02f * i)));
    Node& dropN = flume.add(part("drops", std::move(dropMesh), drops, {Op::translate(0, 0.0, flen / 2 + 0.2)}));
    transparent(dropN);
    dropN.animate = [fallH](const EvalContext& c) {
        const double k = std::max(0.05, flow(c));
        const double y = -std::fmod(c.time * 2.5, double(fallH) - 0.9);
        return Ops{Op::translate(0, y, 0), Op::scale(k, k, k)};
    };
    return s;
}

}  // namespace lockstep::core::models
