// core/models/m21_well.cpp — a working well: the windlass drum turns, the crank turns with it, the rope pays out and the bucket sinks.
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

constexpr double kDur = 10.0;
constexpr double kDrumR = 0.13;     // rope on the drum
constexpr double kDrumY = 1.75;     // axle height
constexpr double kRopeZ = 0.15;     // the rope leaves the drum on its front
constexpr double kBucketTop = 1.15; // bucket handle height when wound up

// How far the bucket has been let down: the windlass turns one way then back.
double lowered(const EvalContext& c) {
    const double u = loopPhase(c.time * c.control("speed"), kDur);
    return c.control("depth") * (0.5 - 0.5 * std::cos(2.0 * kPi * u));
}

}  // namespace

Scene well() {
    Scene s;
    s.name = "well";
    s.description = "A working well with a windlass: crank, drum, rope and bucket (manual variant 21)";
    s.clearColor = {0.72f, 0.83f, 0.94f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.5;
    s.camera.zFar = 40.0;
    s.camera.eye = {4.3, 3.9, 6.6};
    s.camera.center = {0.0, 1.45, 0.0};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 5.0f);
    s.duration = kDur;
    s.controls = {
        {"depth", "how far the bucket is let down", "m", 0.5, 2.6, 1.5, 0.5, "Up", "Down"},
        {"speed", "cranking speed", "x", 0.25, 2.0, 1.0, 0.5, "Left", "Right"},
    };

    const Material grass = mat({0.38f, 0.55f, 0.25f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material stone = mat({0.58f, 0.56f, 0.52f}, {0.15f, 0.15f, 0.15f}, 10.0f, 0.7f);
    const Material capStone = mat({0.68f, 0.66f, 0.62f}, {0.2f, 0.2f, 0.2f}, 12.0f, 0.7f);
    const Material wood = mat({0.5f, 0.33f, 0.17f}, {0.2f, 0.15f, 0.1f}, 12.0f);
    const Material drumWood = mat({0.62f, 0.45f, 0.25f}, {0.25f, 0.2f, 0.15f}, 14.0f);
    const Material shingles = mat({0.55f, 0.16f, 0.1f}, {0.2f, 0.15f, 0.15f}, 10.0f);
    const Material iron = mat({0.22f, 0.22f, 0.24f}, {0.7f, 0.7f, 0.7f}, 70.0f, 0.5f);
    const Material rope = mat({0.78f, 0.68f, 0.48f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material coil = mat({0.72f, 0.62f, 0.42f}, {0.1f, 0.1f, 0.1f}, 6.0f);
    const Material bucketWood = mat({0.6f, 0.4f, 0.2f}, {0.2f, 0.18f, 0.12f}, 16.0f);
    const Material bands = mat({0.35f, 0.35f, 0.38f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f);
    const Material shaftDark = mat({0.2f, 0.19f, 0.18f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    Material water = glassMat({0.25f, 0.5f, 0.7f}, 0.7f);

    s.root.name = "yard";
    s.root.add(part("ground", disk(0.78f, 6.0f, 64), grass));
    // Stone ring: a thick tube, its inner wall going down the shaft; a cap ring on top.
    Node ring = part("well_ring", revolve({{0.78f, -3.0f}, {0.78f, -3.0f}, {0.95f, -3.0f}, {0.95f, -3.0f}, {0.95f, 0.75f}, {0.95f, 0.75f},
                                           {0.78f, 0.75f}, {0.78f, 0.75f}, {0.78f, -3.0f}}, 40, true),
                     stone, {}, Submission::DrawElements);
    ring.add(part("ring_cap", torus(0.87f, 0.11f, 40, 10), capStone, {Op::translate(0, 0.78, 0)}));
    ring.add(part("shaft_floor", disk(0.0f, 0.8f, 24), shaftDark, {Op::translate(0, -2.9, 0)}));
    Node waterNode = part("water", disk(0.0f, 0.79f, 32, false, Prim::TriangleFan), water, {Op::translate(0, 0.25, 0)}, Submission::Immediate);
    ring.add(std::move(transparent(waterNode)));

    // Posts, cross beam and a gable roof.
    Mesh posts;
    for (float x : {-1.1f, 1.1f}) append(posts, boxAt({x - 0.08f, 0.0f, -0.08f}, {x + 0.08f, 2.55f, 0.08f}));
    append(posts, boxAt({-1.25f, 2.55f, -0.1f}, {1.25f, 2.68f, 0.1f}));
    Node frame = part("posts", std::move(posts), wood);
    Mesh roof = extrude({{-1.05f, 2.35f}, {0.0f, 3.05f}, {1.05f, 2.35f}, {1.05f, 2.47f}, {0.0f, 3.19f}, {-1.05f, 2.47f}}, 2.9f);
    transform(roof, R(90, kY));
    frame.add(part("roof", std::move(roof), shingles));
    frame.add(part("ridge", rod({-1.45f, 3.16f, 0}, {1.45f, 3.16f, 0}, 0.06f, 12), wood));

    // Windlass: the drum turns on its axle; the crank and the coil of rope turn with it.
    Node drum = part("drum", joined({rod({-1.02f, 0, 0}, {1.02f, 0, 0}, 0.11f, 20), rod({-1.2f, 0, 0}, {1.2f, 0, 0}, 0.03f, 10)}), drumWood,
                     {Op::translate(0, kDrumY, 0)});
    drum.animate = [](const EvalContext& c) { return Ops{Op::rotate(std::fmod(-lowered(c) / kDrumR * 180.0 / kPi, 360.0), 1, 0, 0)}; };
    drum.add(part("rope_coil", rod({-0.32f, 0, 0}, {0.32f, 0, 0}, float(kDrumR), 24), coil));
    drum.add(part("crank", joined({rod({1.2f, 0, 0}, {1.2f, 0.42f, 0}, 0.025f, 10), rod({1.2f, 0.42f, 0}, {1.45f, 0.42f, 0}, 0.028f, 10),
                                    moved(sphere(0.045f, 10, 6), T(1.2f, 0, 0))}), iron, {}, Submission::DrawArrays));
    frame.add(std::move(drum));

    // The rope hangs from the drum's front; the bucket hangs on it and sways a little.
    Node hanger = group("hanger", {Op::translate(0, kDrumY, kRopeZ)});
    hanger.animate = [](const EvalContext& c) { return Ops{Op::rotate(anim::oscillate(c.time, 2.0, 2.3), 1, 0, 0)}; };
    Node ropeNode = part("rope", moved(cylinder(0.014f, 1.0f, 8, false), T(0, -1.0f, 0)), rope);
    ropeNode.animate = [](const EvalContext& c) { return Ops{Op::scale(1, kDrumY - kBucketTop + lowered(c), 1)}; };
    hanger.add(std::move(ropeNode));
    Node bucket = part("bucket", revolve({{0.0f, -0.4f}, {0.15f, -0.4f}, {0.15f, -0.4f}, {0.19f, 0.0f}, {0.19f, 0.0f}, {0.17f, 0.0f}, {0.17f, 0.0f}, {0.13f, -0.36f}, {0.13f, -0.36f}, {0.0f, -0.36f}}, 28, true),
                       bucketWood, {Op::translate(0, kBucketTop - kDrumY - 0.19, 0)});
    bucket.animate = [](const EvalContext& c) { return Ops{Op::translate(0, -lowered(c), 0)}; };
    bucket.add(part("bucket_bands", joined({moved(torus(0.165f, 0.012f, 28, 6), T(0, -0.33f, 0)), moved(torus(0.187f, 0.012f, 28, 6), T(0, -0.06f, 0))}), bands));
    Mesh handle = torus(0.19f, 0.01f, 24, 6);
    transform(handle, R(90, kX));
    Node handleNode = part("bucket_handle", std::move(handle), iron, {});
    bucket.add(std::move(handleNode));
    hanger.add(std::move(bucket));
    frame.add(std::move(hanger));
    ring.add(std::move(frame));
    s.root.add(std::move(ring));
    return s;
}

}  // namespace lockstep::core::models
