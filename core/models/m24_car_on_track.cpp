// core/models/m24_car_on_track.cpp — a car driving round a circular track: body -> steering knuckles -> front wheels; rear wheels roll.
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

constexpr double kTrackR = 7.0;    // centre line of the road
constexpr double kWheelBase = 2.6;
constexpr double kWheelR = 0.33;
constexpr double kDur = 10.0;      // one lap at the default speed

struct Drive {
    double angle = 0, radius = kTrackR, dist = 0, steer = 0;
};
Drive drive(const EvalContext& c) {
    Drive d;
    d.radius = kTrackR + c.control("lane");
    d.dist = c.control("speed") * c.time;
    d.angle = d.dist / d.radius;  // radians round the centre, counter-clockwise seen from above
    d.steer = std::atan(kWheelBase / d.radius) * 180.0 / kPi;  // the front wheels follow the curve
    return d;
}

}  // namespace

Scene carOnTrack() {
    Scene s;
    s.name = "car-on-track";
    s.description = "A car driving around a circular track, wheels rolling and front wheels steering (manual variant 24)";
    s.clearColor = {0.62f, 0.76f, 0.92f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 100.0;
    s.camera.eye = {14.0, 13.0, 20.5};
    s.camera.center = {0.0, -0.8, 0.8};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 18.0f);
    s.duration = kDur;
    const double lapSpeed = 2.0 * kPi * kTrackR / kDur;
    s.controls = {
        {"speed", "driving speed", "m/s", 0.0, 12.0, lapSpeed, 2.0, "Down", "Up"},
        {"lane", "distance from the centre line (+ outwards)", "m", -1.2, 1.2, 0.0, 0.6, "Left", "Right"},
    };

    const Material grass = mat({0.35f, 0.58f, 0.25f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material infield = mat({0.4f, 0.63f, 0.28f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material asphalt = mat({0.25f, 0.25f, 0.27f}, {0.15f, 0.15f, 0.15f}, 10.0f, 0.7f);
    const Material paint = mat({0.95f, 0.95f, 0.9f}, {0.2f, 0.2f, 0.2f}, 10.0f, 0.7f);
    const Material kerbRed = mat({0.85f, 0.12f, 0.1f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material kerbWhite = mat({0.92f, 0.92f, 0.92f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material checkerBlack = mat({0.05f, 0.05f, 0.05f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material trunk = mat({0.4f, 0.26f, 0.14f}, {0.05f, 0.05f, 0.05f}, 4.0f);
    const Material leaves = mat({0.16f, 0.42f, 0.18f}, {0.1f, 0.1f, 0.1f}, 8.0f);
    const Material carPaint = mat({0.1f, 0.3f, 0.8f}, {1.0f, 1.0f, 1.0f}, 100.0f);
    const Material glass = glassMat({0.15f, 0.2f, 0.28f}, 0.55f);
    const Material rubber = mat({0.06f, 0.06f, 0.06f}, {0.15f, 0.15f, 0.15f}, 8.0f);
    const Material alloy = mat({0.75f, 0.76f, 0.8f}, {1.0f, 1.0f, 1.0f}, 110.0f, 0.5f);
    const Material headlight = glow({1.0f, 1.0f, 0.9f}, {1.0f, 0.95f, 0.75f});
    const Material taillight = glow({0.8f, 0.05f, 0.05f}, {0.7f, 0.05f, 0.05f});
    const Material bumperMat = mat({0.1f, 0.1f, 0.11f}, {0.5f, 0.5f, 0.5f}, 40.0f);

    s.root.name = "circuit";
    Node ground = part("grass", disk(kTrackR + 2.2f, 14.0f, 64), grass, {Op::translate(0, -0.02, 0)});
    ground.add(part("infield", disk(0.0f, float(kTrackR) - 2.2f, 64, false, Prim::TriangleFan), infield, {}, Submission::Immediate));
    Node road = part("road", disk(float(kTrackR) - 2.0f, float(kTrackR) + 2.0f, 96), asphalt, {}, Submission::DrawElements);
    Mesh lines;
    const int dashes = 36;
    for (int i = 0; i < dashes; i++) {
        const float a0 = float(2 * kPi * i / dashes), a1 = a0 + float(2 * kPi / dashes * 0.5);
        Mesh seg;
        seg.mode = Prim::Triangles;
        const int k = 4;
        for (int j = 0; j < k; j++) {
            const float b0 = a0 + (a1 - a0) * j / k, b1 = a0 + (a1 - a0) * (j + 1) / k;
            const float r0 = float(kTrackR) - 0.08f, r1 = float(kTrackR) + 0.08f;
            const glm::vec3 p[4] = {{r0 * std::cos(b0), 0, -r0 * std::sin(b0)}, {r1 * std::cos(b0), 0, -r1 * std::sin(b0)},
                                    {r1 * std::cos(b1), 0, -r1 * std::sin(b1)}, {r0 * std::cos(b1), 0, -r0 * std::sin(b1)}};
            for (int t : {0, 1, 2, 0, 2, 3}) {
                seg.positions.push_back(glm::vec4(p[t], 1.0f));
                seg.normals.push_back({0, 1, 0});
            }
        }
        append(lines, seg);
    }
    for (float r : {float(kTrackR) - 1.85f, float(kTrackR) + 1.85f}) append(lines, disk(r - 0.06f, r + 0.06f, 96));
    road.add(part("lane_markings", std::move(lines), paint, {Op::translate(0, 0.01, 0)}));
    // Kerbs: alternating red and white blocks along both edges.
    Mesh red, white;
    const int blocks = 48;
    for (int i = 0; i < blocks; i++) {
        for (float r : {float(kTrackR) - 2.15f, float(kTrackR) + 2.15f}) {
            const float a = float(2 * kPi * (i + 0.5) / blocks);
            const float len = r * float(2 * kPi / blocks);
            Mesh b = moved(box({0.3f, 0.08f, len * 1.01f}), T(r * std::cos(a), 0.04f, -r * std::sin(a)) * R(glm::degrees(a), kY));
            append(i % 2 == 0 ? red : white, b);
        }
    }
    road.add(part("kerb_red", std::move(red), kerbRed));
    road.add(part("kerb_white", std::move(white), kerbWhite));
    // Start line: a chequered band across the road at angle 0.
    Mesh blackSq, whiteSq;
    for (int i = 0; i < 16; i++)
        for (int j = 0; j < 2; j++)
            append((i + j) % 2 == 0 ? blackSq : whiteSq, boxAt({float(kTrackR) - 2.0f + 0.25f * i, 0.0f, -0.5f + 0.25f * j}, {float(kTrackR) - 1.75f + 0.25f * i, 0.02f, -0.25f + 0.25f * j}));
    road.add(part("start_black", std::move(blackSq), checkerBlack, {Op::translate(0, 0.005, 0.25)}));
    road.add(part("start_white", std::move(whiteSq), paint, {Op::translate(0, 0.004, 0.25)}));
    road.children.back().front.specular = glm::vec4(0.3f, 0.3f, 0.3f, 1.0f);
    ground.add(std::move(road));
    // Trees round the outside and in the infield.
    Mesh trunks, crowns;
    const glm::vec2 trees[] = {{-11, -4.2f}, {-10, 5}, {-3.4f, -11}, {5, -10.6f}, {10.6f, -4.2f}, {-7.2f, -9.4f}, {0.8f, -11.5f}, {11.5f, 0.8f}};
    for (glm::vec2 t : trees) {
        append(trunks, moved(cylinder(0.18f, 1.2f, 10), T(t.x, 0, t.y)));
        append(crowns, moved(cone(1.0f, 0.0f, 2.6f, 14), T(t.x, 1.0f, t.y)));
        append(crowns, moved(cone(0.75f, 0.0f, 2.0f, 14), T(t.x, 2.2f, t.y)));
    }
    ground.add(part("tree_trunks", std::move(trunks), trunk));
    ground.add(part("tree_crowns", std::move(crowns), leaves));
    s.root.add(std::move(ground));

    // The car faces +x; it is placed on the circle and turned to the tangent.
    std::vector<glm::vec2> side = {{-2.1f, 0.22f}};
    for (double cx : {-kWheelBase / 2 + 0.05, kWheelBase / 2 + 0.05})  // wheel arches
        for (int i = 0; i <= 8; i++) {
            const double a = kPi - kPi * i / 8;
            side.push_back({float(cx + 0.42 * std::cos(a)), float(kWheelR + 0.42 * std::sin(a) - (i == 0 || i == 8 ? 0.11 : 0.0))});
        }
    for (glm::vec2 p : {glm::vec2(2.05f, 0.22f), glm::vec2(2.15f, 0.45f), glm::vec2(2.1f, 0.68f), glm::vec2(0.9f, 0.8f), glm::vec2(-1.2f, 0.82f),
                        glm::vec2(-2.1f, 0.78f), glm::vec2(-2.18f, 0.5f)})
        side.push_back(p);
    Node car = part("car_body", extrude(side, 1.72f), carPaint, {}, Submission::DrawElements);
    car.animate = [](const EvalContext& c) {
        const Drive d = drive(c);
        return Ops{Op::translate(d.radius * std::cos(d.angle), 0, -d.radius * std::sin(d.angle)), Op::rotate(d.angle * 180.0 / kPi + 90.0, 0, 1, 0)};
    };
    Node cabin = part("cabin", extrude({{-1.5f, 0.8f}, {0.85f, 0.8f}, {0.15f, 1.3f}, {-1.15f, 1.32f}, {-1.65f, 0.82f}}, 1.5f), glass);
    car.add(std::move(transparent(cabin)));
    car.add(part("roof", boxAt({-1.12f, 1.3f, -0.66f}, {0.12f, 1.36f, 0.66f}), carPaint));
    car.children.back().front.diffuse = glm::vec4(0.08f, 0.26f, 0.72f, 1.0f);
    car.add(part("bumpers", joined({boxAt({2.0f, 0.2f, -0.88f}, {2.22f, 0.42f, 0.88f}), boxAt({-2.22f, 0.2f, -0.88f}, {-2.05f, 0.42f, 0.88f})}), bumperMat));
    Mesh heads, tails;
    for (float z : {-0.6f, 0.6f}) {
        append(heads, moved(box({0.06f, 0.14f, 0.36f}), T(2.13f, 0.58f, z)));
        append(tails, moved(box({0.06f, 0.12f, 0.32f}), T(-2.16f, 0.62f, z)));
    }
    car.add(part("headlights", std::move(heads), headlight, {}, Submission::Immediate));
    car.add(part("taillights", std::move(tails), taillight, {}, Submission::Immediate));
    for (int i = 0; i < 4; i++) {
        const bool front = i < 2;
        const double x = front ? kWheelBase / 2 + 0.05 : -kWheelBase / 2 + 0.05;
        const double z = i % 2 == 0 ? -0.78 : 0.78;
        const std::string name = std::string(front ? "wheel_f" : "wheel_r") + (i % 2 == 0 ? "l" : "r");
        Node wheel = wheelZ(name, float(kWheelR), 0.21f, 0.24f, rubber, alloy, {}, Submission::BufferObject);
        wheel.animate = [](const EvalContext& c) { return Ops{Op::rotate(std::fmod(anim::rollAngle(drive(c).dist, kWheelR), 360.0), 0, 0, 1)}; };
        if (front) {
            Node knuckle = group(name + "_knuckle", {Op::translate(x, kWheelR, z)});
            knuckle.animate = [](const EvalContext& c) { return Ops{Op::rotate(drive(c).steer, 0, 1, 0)}; };
            knuckle.add(std::move(wheel));
            car.add(std::move(knuckle));
        } else {
            wheel.ops = {Op::translate(x, kWheelR, z)};
            car.add(std::move(wheel));
        }
    }
    s.root.add(std::move(car));
    return s;
}

}  // namespace lockstep::core::models
