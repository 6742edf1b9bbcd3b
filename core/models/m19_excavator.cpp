// core/models/m19_excavator.cpp — a working tracked excavator: undercarriage -> slewing house -> boom -> stick -> bucket.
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

constexpr double kDur = 12.0;
constexpr double kBoomX = 0.95, kBoomY = 0.95, kBoomZ = 0.15;  // boom foot on the house
constexpr double kTipX = 5.2, kTipY = 0.25;                     // stick pivot on the boom
constexpr double kStickLen = 2.9;

// The dig cycle, keyed over one loop: reach out, lower, drag in and curl, lift, swing, dump, swing back.
double boomAngle(const EvalContext& c) {
    const double u = loopPhase(c.time, kDur);
    return c.control("boom") + keyed(u, {{0.0, 30}, {0.15, 4}, {0.35, 6}, {0.47, 36}, {0.7, 32}, {0.8, 32}, {0.95, 30}, {1.0, 30}});
}
double stickAngle(const EvalContext& c) {
    const double u = loopPhase(c.time, kDur);
    return c.control("stick") + keyed(u, {{0.0, -62}, {0.15, -70}, {0.35, -128}, {0.47, -112}, {0.7, -62}, {0.8, -60}, {1.0, -62}});
}
double bucketCurl(const EvalContext& c) {
    const double u = loopPhase(c.time, kDur);
    return c.control("bucket") + keyed(u, {{0.0, -20}, {0.15, -35}, {0.35, 45}, {0.47, 70}, {0.65, 70}, {0.75, -45}, {0.85, -45}, {1.0, -20}});
}
double slewAngle(const EvalContext& c) {
    const double u = loopPhase(c.time, kDur);
    return c.control("slew") + keyed(u, {{0.0, 0}, {0.47, 0}, {0.65, 100}, {0.8, 100}, {0.97, 0}, {1.0, 0}});
}
glm::dvec2 rot2(glm::dvec2 p, double deg) {
    const double a = deg * kPi / 180.0;
    return {p.x * std::cos(a) - p.y * std::sin(a), p.x * std::sin(a) + p.y * std::cos(a)};
}
// Boom ram: base on the house at (1.7, 0.45); lug under the boom at boom-local (2.0, 0.55). House coordinates.
constexpr double kBoomRamX = 1.75, kBoomRamY = 0.45;
glm::dvec2 boomRamVector(const EvalContext& c) {
    return glm::dvec2(kBoomX, kBoomY) + rot2({2.0, 0.55}, boomAngle(c)) - glm::dvec2(kBoomRamX, kBoomRamY);
}
// Stick ram: base on top of the boom at boom-local (2.5, 1.95); lug on the stick's tail (stick-local (-0.55, 0.2)).
glm::dvec2 stickRamVector(const EvalContext& c) {
    return glm::dvec2(kTipX, kTipY) + rot2({-0.55, 0.2}, stickAngle(c)) - glm::dvec2(2.5, 1.95);
}

}  // namespace

Scene excavator() {
    Scene s;
    s.name = "excavator";
    s.description = "A working tracked excavator: the house slews, boom, stick and bucket dig and dump (manual variant 19)";
    s.clearColor = {0.74f, 0.83f, 0.93f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 80.0;
    s.camera.eye = {13.5, 9.5, 17.0};
    s.camera.center = {3.0, 2.4, -0.8};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 14.0f);
    s.duration = kDur;
    s.controls = {
        {"slew", "house swing offset", "deg", -90.0, 90.0, 0.0, 30.0, "Right", "Left"},
        {"boom", "boom angle offset", "deg", -10.0, 20.0, 0.0, 10.0, "Down", "Up"},
        {"stick", "stick angle offset", "deg", -25.0, 25.0, 0.0, 15.0, "S", "W"},
        {"bucket", "bucket curl offset", "deg", -30.0, 30.0, 0.0, 20.0, "D", "E"},
    };

    const Material trackMat = mat({0.12f, 0.12f, 0.12f}, {0.35f, 0.35f, 0.35f}, 20.0f);
    const Material undercarriage = mat({0.22f, 0.22f, 0.24f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material wheelSteel = mat({0.45f, 0.45f, 0.47f}, {0.8f, 0.8f, 0.8f}, 70.0f, 0.5f);
    const Material housePaint = mat({0.96f, 0.7f, 0.08f}, {0.6f, 0.6f, 0.5f}, 50.0f);
    const Material boomPaint = mat({0.92f, 0.66f, 0.06f}, {0.55f, 0.55f, 0.45f}, 45.0f);
    const Material stickPaint = mat({0.9f, 0.62f, 0.05f}, {0.55f, 0.55f, 0.45f}, 45.0f);
    const Material weightMat = mat({0.18f, 0.18f, 0.2f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material cabFrameMat = mat({0.09f, 0.09f, 0.1f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material glass = glassMat({0.3f, 0.45f, 0.55f}, 0.4f);
    const Material bucketMat = mat({0.28f, 0.28f, 0.3f}, {0.6f, 0.6f, 0.6f}, 60.0f);
    const Material teethMat = mat({0.55f, 0.55f, 0.57f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f);
    const Material ramBarrel = mat({0.14f, 0.14f, 0.15f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material ramRod = mat({0.85f, 0.86f, 0.88f}, {1.0f, 1.0f, 1.0f}, 120.0f, 0.4f);
    const Material grass = mat({0.42f, 0.55f, 0.28f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material soil = mat({0.5f, 0.36f, 0.22f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material pit = mat({0.32f, 0.22f, 0.13f}, {0.02f, 0.02f, 0.02f}, 2.0f, 0.7f);
    const Material exhaust = mat({0.6f, 0.6f, 0.62f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f);

    s.root.name = "site";
    s.root.add(part("ground", boxAt({-16, -0.1f, -16}, {16, 0, 16}), grass));
    s.root.add(part("trench", disk(0.0f, 1.6f, 32, false, Prim::TriangleFan), pit, {Op::translate(5.9, 0.01, 0.15), Op::scale(1.4, 1, 0.8)}, Submission::Immediate));
    s.root.add(part("spoil_heap", cone(2.0f, 0.25f, 1.3f, 32), soil, {Op::translate(-1.0, 0, -6.4)}));

    // Undercarriage: two tracks (stadium profiles), sprockets, idlers and rollers, a car body.
    Mesh tracks;
    std::vector<glm::vec2> stadium;
    for (int i = 0; i <= 10; i++) { const double a = -kPi / 2 + kPi * i / 10; stadium.push_back({float(1.85 + 0.45 * std::cos(a)), float(0.45 + 0.45 * std::sin(a))}); }
    for (int i = 0; i <= 10; i++) { const double a = kPi / 2 + kPi * i / 10; stadium.push_back({float(-1.85 + 0.45 * std::cos(a)), float(0.45 + 0.45 * std::sin(a))}); }
    for (float z : {-1.15f, 1.15f}) append(tracks, moved(extrude(stadium, 0.6f), T(0, 0, z)));
    Node under = part("undercarriage", std::move(tracks), trackMat, {}, Submission::DrawElements);
    Mesh rollers;
    for (float z : {-1.15f, 1.15f}) {
        for (float x : {-1.85f, 1.85f}) append(rollers, rod({x, 0.45f, z - 0.33f}, {x, 0.45f, z + 0.33f}, 0.36f, 20));
        for (float x : {-1.0f, -0.3f, 0.4f, 1.1f}) append(rollers, rod({x, 0.2f, z - 0.32f}, {x, 0.2f, z + 0.32f}, 0.15f, 14));
    }
    under.add(part("rollers", std::move(rollers), wheelSteel));
    under.add(part("car_body", joined({boxAt({-1.4f, 0.45f, -0.9f}, {1.4f, 0.95f, 0.9f}), rod({0, 0.95f, 0}, {0, 1.1f, 0}, 1.0f, 32)}), undercarriage));

    // House: slews about the vertical axis on the car body; everything above follows it.
    Mesh houseMesh = boxAt({-2.0f, 0.0f, -1.35f}, {1.35f, 0.3f, 1.35f});
    append(houseMesh, boxAt({-2.0f, 0.3f, -1.3f}, {0.0f, 1.35f, 1.3f}));
    append(houseMesh, boxAt({0.0f, 0.3f, 0.45f}, {1.3f, 0.85f, 1.3f}));  // tool box beside the boom
    Node house = part("house", std::move(houseMesh), housePaint, {Op::translate(0, 1.1, 0)});
    house.animate = [](const EvalContext& c) { return Ops{Op::rotate(slewAngle(c), 0, 1, 0)}; };
    house.add(part("counterweight", extrude({{-2.55f, 0.05f}, {-1.95f, 0.05f}, {-1.95f, 1.3f}, {-2.4f, 1.25f}, {-2.6f, 0.9f}}, 2.7f), weightMat));
    house.add(part("exhaust", rod({-1.3f, 1.35f, 0.8f}, {-1.3f, 1.9f, 0.8f}, 0.07f, 12), exhaust, {}, Submission::Immediate));
    Mesh cabMesh = boxAt({0.0f, 0.3f, -1.3f}, {1.3f, 0.4f, -0.35f});
    for (float x : {0.05f, 1.25f})
        for (float z : {-1.25f, -0.4f}) append(cabMesh, boxAt({x - 0.05f, 0.4f, z - 0.05f}, {x + 0.05f, 2.1f, z + 0.05f}));
    append(cabMesh, boxAt({-0.05f, 2.1f, -1.35f}, {1.35f, 2.2f, -0.3f}));
    Node cab = part("cab", std::move(cabMesh), cabFrameMat);
    Node cabGlass = part("cab_glass", box({1.18f, 1.68f, 0.82f}, Prim::Quads), glass, {Op::translate(0.65, 1.25, -0.825)});
    cab.add(std::move(transparent(cabGlass)));
    house.add(std::move(cab));

    // Boom ram pair under the boom (barrels pivot on the house, rods slide out).
    Mesh barrels, rods;
    for (float z : {-0.33f, 0.33f}) {
        append(barrels, rod({0, 0, float(kBoomZ) + z}, {1.5f, 0, float(kBoomZ) + z}, 0.11f, 14));
        append(rods, rod({0, 0, float(kBoomZ) + z}, {1.5f, 0, float(kBoomZ) + z}, 0.065f, 12));
    }
    Node boomRam = part("boom_ram", std::move(barrels), ramBarrel, {Op::translate(kBoomRamX, kBoomRamY, 0)});
    boomRam.animate = [](const EvalContext& c) {
        const glm::dvec2 v = boomRamVector(c);
        return Ops{Op::rotate(std::atan2(v.y, v.x) * 180.0 / kPi, 0, 0, 1)};
    };
    Node boomRamRod = part("boom_ram_rod", std::move(rods), ramRod);
    boomRamRod.animate = [](const EvalContext& c) { return Ops{Op::translate(glm::length(boomRamVector(c)) - 1.5, 0, 0)}; };
    boomRam.add(std::move(boomRamRod));
    house.add(std::move(boomRam));

    // Boom: a bent (banana) beam.
    const std::vector<glm::vec2> boomOutline = {{-0.3f, -0.05f}, {0.1f, -0.3f}, {2.6f, 1.15f}, {5.2f, 0.0f}, {5.45f, 0.3f}, {5.2f, 0.55f}, {2.65f, 1.95f}, {-0.1f, 0.3f}};
    Node boom = part("boom", extrude(boomOutline, 0.55f), boomPaint, {Op::translate(kBoomX, kBoomY, kBoomZ)});
    boom.animate = [](const EvalContext& c) { return Ops{Op::rotate(boomAngle(c), 0, 0, 1)}; };
    // Stick ram on top of the boom.
    Node stickRam = part("stick_ram", rod({0, 0, 0}, {1.6f, 0, 0}, 0.12f, 14), ramBarrel, {Op::translate(2.5, 1.95, 0)});
    stickRam.animate = [](const EvalContext& c) {
        const glm::dvec2 v = stickRamVector(c);
        return Ops{Op::rotate(std::atan2(v.y, v.x) * 180.0 / kPi, 0, 0, 1)};
    };
    Node stickRamRod = part("stick_ram_rod", rod({0, 0, 0}, {1.6f, 0, 0}, 0.07f, 12), ramRod);
    stickRamRod.animate = [](const EvalContext& c) { return Ops{Op::translate(glm::length(stickRamVector(c)) - 1.6, 0, 0)}; };
    stickRam.add(std::move(stickRamRod));
    boom.add(std::move(stickRam));

    // Stick: pivots at the boom tip; its tail carries the stick ram's lug.
    const std::vector<glm::vec2> stickOutline = {{-0.7f, 0.1f}, {-0.45f, -0.2f}, {float(kStickLen), -0.12f}, {float(kStickLen) + 0.12f, 0.05f}, {float(kStickLen), 0.2f}, {-0.5f, 0.4f}};
    Node stick = part("stick", extrude(stickOutline, 0.42f), stickPaint, {Op::translate(kTipX, kTipY, 0)}, Submission::DrawArrays);
    stick.animate = [](const EvalContext& c) { return Ops{Op::rotate(stickAngle(c), 0, 0, 1)}; };

    // Bucket: a shell opening towards the machine, side plates and five teeth.
    const std::vector<glm::vec2> shellOutline = {{-0.15f, 0.15f}, {0.3f, 0.5f}, {0.9f, 0.55f}, {1.3f, 0.3f}, {1.5f, -0.1f}, {1.55f, -0.45f},
                                                 {1.42f, -0.38f}, {1.37f, -0.06f}, {1.19f, 0.2f}, {0.86f, 0.42f}, {0.34f, 0.38f}, {0.0f, 0.08f}};
    Mesh bucketMesh = extrude(shellOutline, 1.1f);
    const std::vector<glm::vec2> sidePlate = {{-0.15f, 0.15f}, {0.3f, 0.5f}, {0.9f, 0.55f}, {1.3f, 0.3f}, {1.5f, -0.1f}, {1.55f, -0.45f}, {0.6f, -0.15f}};
    for (float z : {-0.55f, 0.55f}) append(bucketMesh, moved(extrude(sidePlate, 0.05f), T(0, 0, z)));
    Node bucket = part("bucket", std::move(bucketMesh), bucketMat, {Op::translate(kStickLen, 0, 0)});
    bucket.animate = [](const EvalContext& c) { return Ops{Op::rotate(-bucketCurl(c), 0, 0, 1)}; };
    Mesh teeth;
    for (int i = 0; i < 5; i++) {
        const float z = -0.44f + 0.22f * i;
        append(teeth, rod({1.5f, -0.38f, z}, {1.62f, -0.7f, z}, 0.055f, 8, 0.01f));
    }
    bucket.add(part("teeth", std::move(teeth), teethMat));
    stick.add(std::move(bucket));
    boom.add(std::move(stick));
    house.add(std::move(boom));
    under.add(std::move(house));
    s.root.add(std::move(under));
    return s;
}

}  // namespace lockstep::core::models
