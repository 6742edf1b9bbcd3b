// core/models/m13_bascule_bridge.cpp — variant 13: a working bascule bridge over a canal.
//
// A double-leaf bascule bridge: barriers drop and the lights turn red, both leaves swing up about
// their hinges, a boat passes along the canal, the leaves come down again. Hierarchy:
//   banks -> quay walls, road; canal bed -> water
//   leaf (west / east; turns about its hinge) -> railings, counterweight
//   control house -> roof
//   traffic light (per bank) -> red lamp, green lamp (the lit lens slides out of its hood)
//   barrier post (per bank) -> arm (drops while the bridge is open)
//   boat (moves along the canal) -> cabin -> window band, mast -> pennant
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

constexpr float kHalf = 4.0f;   // half the canal's width: hinges at x = +-kHalf
constexpr double kCycle = 20.0;
constexpr double kOpen = 72.0;  // degrees the leaves rise

double smooth(double x) { x = std::clamp(x, 0.0, 1.0); return x * x * (3 - 2 * x); }

// Raised fraction of the leaves: the control when >= 0, else the cycle (closed, rise, open, fall).
double raised(const EvalContext& c) {
    const double v = c.control("bridge");
    if (v >= 0.0) return std::min(v, 1.0);
    const double u = std::fmod(c.time, kCycle);
    if (u < 2.0) return 0.0;
    if (u < 6.0) return smooth((u - 2.0) / 4.0);
    if (u < 13.0) return 1.0;
    if (u < 17.0) return 1.0 - smooth((u - 13.0) / 4.0);
    return 0.0;
}
double closedToTraffic(const EvalContext& c) { return std::clamp(raised(c) * 10.0, 0.0, 1.0); }

}  // namespace

Scene basculeBridge() {
    Scene s;
    s.name = "bascule-bridge";
    s.description = "A double-leaf bascule bridge that opens to let a boat through the canal (manual variant 13)";
    s.clearColor = {0.62f, 0.75f, 0.9f, 1.0f};
    s.camera.fovy = 40.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 90.0;
    s.camera.eye = {-15.0, 11.0, 18.0};
    s.camera.center = {0.0, 0.8, -1.0};

    s.lights = keyAndFill({-0.6f, 1.0f, 0.7f}, {0.8f, 0.78f, 0.72f}, {0.6f, 0.6f, 0.6f},  // key: direction, diffuse, specular
                          {12.0f, 8.0f, 6.0f}, {0.3f, 0.3f, 0.35f}, {0.2f, 0.2f, 0.2f});  // fill: position, diffuse, specular

    s.controls = {
        {"bridge", "leaves raised 0..1 (negative: automatic cycle)", "", -1.0, 1.0, -1.0, 0.5, "Down", "Up"},
        {"lane", "the boat's offset across the canal", "m", -2.0, 2.0, 0.0, 1.0, "Left", "Right"},
    };
    s.duration = kCycle;

    const Material grass = mat({0.34f, 0.52f, 0.22f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material quay = mat({0.55f, 0.52f, 0.48f}, {0.12f, 0.12f, 0.12f}, 8.0f);
    const Material asphalt = mat({0.22f, 0.22f, 0.24f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material bedMat = mat({0.2f, 0.22f, 0.2f}, {0.0f, 0.0f, 0.0f}, 1.0f);
    const Material water = mat({0.12f, 0.32f, 0.5f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f, 0.7f);
    const Material deckWest = mat({0.3f, 0.3f, 0.32f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material deckEast = mat({0.31f, 0.3f, 0.31f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material steelBlue = mat({0.15f, 0.35f, 0.6f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material steelBlue2 = mat({0.16f, 0.36f, 0.58f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material concrete = mat({0.6f, 0.6f, 0.58f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material houseWall = mat({0.9f, 0.86f, 0.76f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material houseRoof = mat({0.55f, 0.18f, 0.14f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material poleMat = mat({0.25f, 0.25f, 0.27f}, {0.6f, 0.6f, 0.6f}, 40.0f);
    const Material hoodMat = mat({0.08f, 0.08f, 0.08f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material redOn = mat({0.9f, 0.1f, 0.05f}, {0.5f, 0.5f, 0.5f}, 60.0f, 0.5f, 1.0f, {1.0f, 0.12f, 0.05f});
    const Material greenOn = mat({0.1f, 0.9f, 0.2f}, {0.5f, 0.5f, 0.5f}, 60.0f, 0.5f, 1.0f, {0.1f, 0.95f, 0.25f});
    const Material lensOff = mat({0.2f, 0.12f, 0.1f}, {0.5f, 0.5f, 0.5f}, 60.0f);
    const Material barrierArm = mat({0.95f, 0.92f, 0.9f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material barrierBand = mat({0.85f, 0.1f, 0.1f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material hullMat = mat({0.1f, 0.2f, 0.45f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material cabinMat = mat({0.95f, 0.95f, 0.92f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material glassMat = mat({0.1f, 0.15f, 0.22f}, {0.9f, 0.9f, 0.9f}, 100.0f, 0.4f);
    const Material mastMat = mat({0.7f, 0.55f, 0.35f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material pennantMat = mat({0.95f, 0.75f, 0.1f}, {0.2f, 0.2f, 0.2f}, 10.0f);

    s.root.name = "canal";
    Mesh banks = moved(box({14.0f, 0.3f, 40.0f}), T(-kHalf - 7.0f, -0.15f, 0));
    append(banks, moved(box({14.0f, 0.3f, 40.0f}), T(kHalf + 7.0f, -0.15f, 0)));
    Node& bankN = s.root.add(part("banks", std::move(banks), grass));
    Mesh walls = moved(box({1.0f, 2.7f, 40.0f}), T(-kHalf - 0.5f, -1.65f, 0));
    append(walls, moved(box({1.0f, 2.7f, 40.0f}), T(kHalf + 0.5f, -1.65f, 0)));
    bankN.add(part("quay-walls", std::move(walls), quay, {}, Submission::DrawElements));
    Mesh road = moved(box({13.0f, 0.05f, 4.0f}), T(-kHalf - 6.5f, 0.025f, 0));
    append(road, moved(box({13.0f, 0.05f, 4.0f}), T(kHalf + 6.5f, 0.025f, 0)));
    bankN.add(part("road", std::move(road), asphalt));
    Node& bed = s.root.add(part("canal-bed", box({2 * kHalf - 0.02f, 0.2f, 39.9f}), bedMat, {Op::translate(0, -3.1, 0)}, Submission::Immediate));
    Node& waterN = bed.add(part("water", box({2 * kHalf - 0.04f, 1.78f, 39.8f}), water, {Op::translate(0, 1.0, 0)}));
    waterN.state.blend = true;
    waterN.state.depthMask = false;

    // The two leaves: hinged at the quay edges, tips meeting over the middle of the canal.
    for (int side = -1; side <= 1; side += 2) {  // -1 west (hinge at -kHalf, deck along +x), +1 east
        const std::string tag = side < 0 ? "west" : "east";
        Mesh deck = moved(box({kHalf - 0.03f, 0.35f, 4.2f}), T(-side * (kHalf - 0.03f) / 2, -0.125f, 0));
        Node leaf = part("leaf-" + tag, std::move(deck), side < 0 ? deckWest : deckEast, {Op::translate(side * kHalf, 0, 0)});
        leaf.animate = [side](const EvalContext& c) { return Ops{Op::rotate(-side * kOpen * raised(c), 0, 0, 1)}; };
        Mesh rail;
        for (float z : {-2.05f, 2.05f}) {
            append(rail, moved(box({kHalf - 0.1f, 0.08f, 0.08f}), T(-side * kHalf / 2, 1.0f, z)));
            append(rail, moved(box({kHalf - 0.1f, 0.06f, 0.06f}), T(-side * kHalf / 2, 0.55f, z)));
            for (int i = 0; i < 6; i++) append(rail, moved(box({0.08f, 1.0f, 0.08f}), T(-side * (0.1f + i * (kHalf - 0.25f) / 5), 0.5f, z)));
            append(rail, moved(box({kHalf - 0.05f, 0.5f, 0.1f}), T(-side * kHalf / 2, -0.5f, z)));  // side girder
        }
        leaf.add(part("railings-" + tag, std::move(rail), side < 0 ? steelBlue : steelBlue2));
        leaf.add(part("trunnion-" + tag, moved(cylinder(0.3f, 4.6f, 20, true, true), T(0, 0, -2.3f) * R(90, {1, 0, 0})), concrete, {Op::translate(0, -0.25, 0)}));
        s.root.add(std::move(leaf));
    }

    // Control house on the west bank.
    Node& house = s.root.add(part("control-house", moved(box({2.2f, 2.4f, 2.2f}), T(0, 1.2f, 0)), houseWall, {Op::translate(-kHalf - 3.0, 0, -5.5)}));
    {
        Mesh roof = moved(cone(1.9f, 0.0f, 1.3f, 4, true, false), R(45, {0, 1, 0}));
        Node& r = house.add(part("house-roof", std::move(roof), houseRoof, {Op::translate(0, 2.4, 0)}));
        r.submission = Submission::DrawElements;
        house.add(part("house-windows", moved(box({2.24f, 0.7f, 1.4f}), T(0, 1.6f, 0)), glassMat));
    }

    // Traffic lights and barriers on both banks, facing the road.
    for (int side = -1; side <= 1; side += 2) {
        const std::string tag = side < 0 ? "west" : "east";
        const float x = side * (kHalf + 1.6f);
        Node pole = part("signal-" + tag, moved(cylinder(0.08f, 2.6f, 10, true, true), glm::mat4(1.0f)), poleMat, {Op::translate(x, 0, -side * 2.4f)});
        Node& hood = pole.add(part("signal-head-" + tag, box({0.35f, 0.9f, 0.4f}), hoodMat, {Op::translate(0, 2.9, 0)}));
        const float face = side * 0.18f;  // the lamps look at the traffic coming onto the bridge
        Mesh lens = moved(cylinder(0.12f, 0.06f, 16, true, true), R(-90.0f * side, {0, 0, 1}));
        hood.add(part("red-off-" + tag, lens, lensOff, {Op::translate(face * 0.95, 0.2, 0)}));
        hood.add(part("green-off-" + tag, lens, lensOff, {Op::translate(face * 0.95, -0.2, 0)}));
        Node& red = hood.add(part("red-lamp-" + tag, lens, redOn, {Op::translate(face, 0.2, 0)}));
        red.animate = [side](const EvalContext& c) {  // lit: slides out of the hood; dark: hidden inside it
            return Ops{Op::translate(-side * (closedToTraffic(c) > 0.5 ? 0.0 : 0.2), 0, 0)};
        };
        Node& green = hood.add(part("green-lamp-" + tag, lens, greenOn, {Op::translate(face, -0.2, 0)}));
        green.animate = [side](const EvalContext& c) {
            return Ops{Op::translate(-side * (closedToTraffic(c) > 0.5 ? 0.2 : 0.0), 0, 0)};
        };
        s.root.add(std::move(pole));

        Node post = part("barrier-post-" + tag, moved(box({0.3f, 1.1f, 0.3f}), T(0, 0.55f, 0)), concrete, {Op::translate(side * (kHalf + 1.0f), 0, -2.4f)});
        Mesh arm = moved(box({0.12f, 0.12f, 3.9f}), T(0, 0, 1.95f));
        Node& armN = post.add(part("barrier-arm-" + tag, std::move(arm), barrierArm, {Op::translate(0, 1.0, 0.1)}));
        Mesh bands;
        for (int i = 0; i < 4; i++) append(bands, moved(box({0.13f, 0.13f, 0.45f}), T(0, 0, 0.5f + i * 0.95f)));
        armN.add(part("barrier-bands-" + tag, std::move(bands), barrierBand));
        armN.animate = [](const EvalContext& c) { return Ops{Op::rotate(-85.0 * (1.0 - closedToTraffic(c)), 1, 0, 0)}; };
        s.root.add(std::move(post));
    }

    // The boat: waits, steams through while the leaves are up, and carries on.
    std::vector<glm::vec2> hullSide = {{-3.0f, 0.3f}, {-2.8f, -0.6f}, {2.0f, -0.6f}, {3.2f, 0.5f}, {3.3f, 0.7f}, {-3.0f, 0.7f}};
    Mesh hull = extrude(hullSide, 2.0f);
    transform(hull, R(-90, {0, 1, 0}));  // bow towards +z
    Node& boat = s.root.add(part("boat", std::move(hull), hullMat));
    boat.animate = [](const EvalContext& c) {
        const double u = std::fmod(c.time, kCycle);
        const double z = u < 5.0 ? -16.0 : -16.0 + 4.0 * (u - 5.0);
        return Ops{Op::translate(c.control("lane"), -1.0 + anim::oscillate(c.time, 0.05, 2.7), z)};
    };
    Node& cabin = boat.add(part("cabin", moved(box({1.6f, 1.1f, 2.4f}), T(0, 0.55f, 0)), cabinMat, {Op::translate(0, 0.7, -0.8)}));
    cabin.add(part("cabin-windows", moved(box({1.64f, 0.35f, 2.0f}), T(0, 0.75f, 0)), glassMat));
    Node& mast = cabin.add(part("mast", cylinder(0.07f, 4.2f, 10, true, true), mastMat, {Op::translate(0, 1.1, 0.6)}));
    std::vector<glm::vec2> pennant = {{0.0f, 0.0f}, {0.0f, 0.5f}, {-1.0f, 0.25f}};
    Node& p = mast.add(part("pennant", moved(extrude(pennant, 0.03f), R(90, {0, 1, 0})), pennantMat, {Op::translate(0, 3.6, 0)}));
    p.animate = [](const EvalContext& c) { return Ops{Op::rotate(anim::oscillate(c.time, 12.0, 1.3), 0, 1, 0)}; };
    return s;
}

}  // namespace lockstep::core::models
