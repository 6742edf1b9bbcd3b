// core/models/m20_elevator.cpp — a panoramic lift: shaft -> car -> sliding doors; counterweight, sheave and ropes follow it.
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

constexpr double kDur = 16.0;
constexpr double kFloorH = 3.4;        // storey height
constexpr double kSheaveY = 10.95, kSheaveR = 0.42;
constexpr double kDoorW = 0.45;        // each door leaf

struct Lift {
    double y = 0;     // car floor height
    double door = 0;  // 0 closed .. 1 open
    int floor = -1;   // the floor the car stands at, or -1 while travelling
};
Lift lift(const EvalContext& c) {
    const double u = loopPhase(c.time * c.control("speed"), kDur);
    Lift l;
    l.y = keyed(u, {{0.0, 0.0}, {0.12, 0.0}, {0.25, kFloorH}, {0.37, kFloorH}, {0.5, 2 * kFloorH}, {0.62, 2 * kFloorH}, {0.9, 0.0}, {1.0, 0.0}});
    const double windows[3][2] = {{0.0, 0.12}, {0.25, 0.37}, {0.5, 0.62}};
    for (int i = 0; i < 3; i++)
        if (u >= windows[i][0] && u <= windows[i][1]) {
            const double k = (u - windows[i][0]) / (windows[i][1] - windows[i][0]);
            l.door = keyed(k, {{0.0, 0.0}, {0.3, 1.0}, {0.7, 1.0}, {1.0, 0.0}});
        }
    for (int i = 0; i < 3; i++)
        if (std::abs(l.y - i * kFloorH) < 1e-9) l.floor = i;
    if (u > 0.9) l.floor = 0;
    if (l.floor >= 0) l.door = std::max(l.door, c.control("door"));
    else l.door = 0.0;
    return l;
}

}  // namespace

Scene elevator() {
    Scene s;
    s.name = "elevator";
    s.description = "A lift going up and down, with opening car and landing doors (manual variant 20)";
    s.clearColor = {0.78f, 0.85f, 0.93f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 80.0;
    s.camera.eye = {8.0, 6.2, 20.0};
    s.camera.center = {0.0, 5.3, 0.0};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 12.0f);
    s.duration = kDur;
    s.controls = {
        {"speed", "schedule speed", "x", 0.25, 2.0, 1.0, 0.5, "Down", "Up"},
        {"door", "hold the doors open at a floor", "", 0.0, 1.0, 0.0, 1.0, "S", "W"},
    };

    const Material concrete = mat({0.7f, 0.68f, 0.64f}, {0.1f, 0.1f, 0.1f}, 8.0f, 0.7f);
    const Material slabMat = mat({0.62f, 0.6f, 0.58f}, {0.15f, 0.15f, 0.15f}, 10.0f, 0.7f);
    const Material steel = mat({0.25f, 0.3f, 0.38f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material machineMat = mat({0.5f, 0.52f, 0.55f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material sheaveMat = mat({0.8f, 0.3f, 0.1f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material ropeMat = mat({0.15f, 0.15f, 0.15f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material carMat = mat({0.66f, 0.4f, 0.2f}, {0.5f, 0.45f, 0.4f}, 40.0f);
    const Material carDoorMat = mat({0.75f, 0.77f, 0.8f}, {1.0f, 1.0f, 1.0f}, 100.0f, 0.5f);
    const Material landingDoorMat = mat({0.55f, 0.6f, 0.66f}, {0.9f, 0.9f, 0.9f}, 80.0f, 0.5f);
    const Material railMat = mat({0.85f, 0.8f, 0.6f}, {1.0f, 0.95f, 0.8f}, 110.0f, 0.5f);
    const Material lampMat = glow({1.0f, 0.98f, 0.9f}, {1.0f, 0.95f, 0.8f});
    const Material weightMat = mat({0.3f, 0.3f, 0.32f}, {0.3f, 0.3f, 0.3f}, 20.0f);
    const Material glass = glassMat({0.55f, 0.72f, 0.8f}, 0.25f);
    const Material indicator = glow({0.2f, 0.9f, 0.3f}, {0.2f, 0.8f, 0.25f});

    s.root.name = "building";
    s.root.add(part("back_wall", boxAt({-3.2f, -0.3f, -1.5f}, {3.2f, 11.0f, -1.1f}), concrete));
    Mesh slabs;
    for (int i = 0; i < 3; i++) {
        const float y = float(i * kFloorH);
        append(slabs, boxAt({-3.2f, y - 0.25f, 1.05f}, {3.2f, y, 2.3f}));
        for (float xs : {-1.0f, 1.0f}) append(slabs, boxAt({xs * 1.2f, y - 0.25f, -1.1f}, {xs * 3.2f, y, 1.05f}));
    }
    s.root.add(part("landings", std::move(slabs), slabMat, {}, Submission::DrawElements));

    // Shaft: a steel frame with glass sides; the machine room and sheave on top.
    Mesh frame;
    for (float x : {-1.05f, 1.05f})
        for (float z : {-1.05f, 1.05f}) append(frame, boxAt({x - 0.07f, -0.25f, z - 0.07f}, {x + 0.07f, 10.2f, z + 0.07f}));
    for (int i = 0; i <= 3; i++) {
        const float y = i < 3 ? float(i * kFloorH) + 2.55f : 10.1f;
        append(frame, boxAt({-1.12f, y, 0.98f}, {1.12f, y + 0.12f, 1.12f}));
        append(frame, boxAt({-1.12f, y, -1.12f}, {1.12f, y + 0.12f, -0.98f}));
        for (float x : {-1.05f, 1.05f}) append(frame, boxAt({x - 0.07f, y, -1.05f}, {x + 0.07f, y + 0.12f, 1.05f}));
    }
    Node shaft = part("shaft", std::move(frame), steel);
    shaft.add(part("machine_room", boxAt({-1.2f, 10.2f, -1.2f}, {1.2f, 10.55f, 1.2f}), machineMat));
    Node sheave = part("sheave", joined({moved(cylinder(float(kSheaveR), 0.25f, 32), T(0, -0.125f, 0)), moved(cylinder(0.12f, 0.5f, 16), T(0, -0.25f, 0))}),
                       sheaveMat, {Op::translate(0, kSheaveY, -kSheaveR), Op::rotate(90, 0, 0, 1)});
    sheave.animate = [](const EvalContext& c) { return Ops{Op::rotate(std::fmod(anim::rollAngle(lift(c).y, kSheaveR), 360.0), 0, 1, 0)}; };
    shaft.add(std::move(sheave));
    Mesh sideGlass = boxAt({-1.04f, -0.2f, -1.0f}, {-1.0f, 10.1f, 1.0f}, Prim::Quads);
    Node glassL = part("glass_left", std::move(sideGlass), glass, {});
    shaft.add(std::move(transparent(glassL)));
    Node glassR = part("glass_right", boxAt({1.0f, -0.2f, -1.0f}, {1.04f, 10.1f, 1.0f}, Prim::Quads), glass);
    shaft.add(std::move(transparent(glassR)));
    Mesh frontGlass;
    for (int i = 0; i < 3; i++) {
        const float y = float(i * kFloorH);
        append(frontGlass, boxAt({-1.0f, y + 2.67f, 1.0f}, {1.0f, y + kFloorH - 0.25f, 1.03f}));
        for (float xs : {-1.0f, 1.0f}) append(frontGlass, boxAt({xs * 0.46f, y, 1.0f}, {xs * 1.0f, y + 2.55f, 1.03f}));
    }
    Node fg = part("glass_front", std::move(frontGlass), glass);
    shaft.add(std::move(transparent(fg)));

    // Landing doors: they open only when the car stands at their floor.
    for (int i = 0; i < 3; i++) {
        for (int side = 0; side < 2; side++) {
            const double sx = side == 0 ? -1.0 : 1.0;
            Node leaf = part("landing" + std::to_string(i) + (side == 0 ? "_left" : "_right"),
                             boxAt({0.0f, 0.0f, -0.02f}, {float(sx * kDoorW), 2.5f, 0.02f}), landingDoorMat, {Op::translate(0, i * kFloorH, 1.08)});
            leaf.animate = [i, sx](const EvalContext& c) {
                const Lift l = lift(c);
                return Ops{Op::translate(l.floor == i ? sx * kDoorW * l.door : 0.0, 0, 0)};
            };
            shaft.add(std::move(leaf));
        }
        Mesh lampPanel = moved(box({0.3f, 0.1f, 0.02f}), T(0, float(i * kFloorH) + 2.75f, 1.11f));
        Node ind = part("indicator" + std::to_string(i), std::move(lampPanel), indicator, {}, Submission::Immediate);
        ind.front.emission = glm::vec4(0.15f + 0.25f * i, 0.8f - 0.2f * i, 0.25f, 1.0f);  // each floor's own
        shaft.add(std::move(ind));
    }

    // Car: walls with a doorway, a handrail, a ceiling lamp; two door leaves slide apart.
    Mesh carMesh = boxAt({-0.92f, 0.0f, -0.85f}, {0.92f, 0.1f, 0.85f});
    append(carMesh, boxAt({-0.92f, 2.4f, -0.85f}, {0.92f, 2.5f, 0.85f}));
    append(carMesh, boxAt({-0.92f, 0.1f, -0.85f}, {0.92f, 2.4f, -0.8f}));
    for (float xs : {-1.0f, 1.0f}) {
        append(carMesh, boxAt({xs * 0.87f, 0.1f, -0.8f}, {xs * 0.92f, 2.4f, 0.85f}));
        append(carMesh, boxAt({xs * 0.46f, 0.1f, 0.78f}, {xs * 0.92f, 2.4f, 0.85f}));
    }
    append(carMesh, boxAt({-0.46f, 2.22f, 0.78f}, {0.46f, 2.4f, 0.85f}));
    append(carMesh, boxAt({-0.3f, 2.5f, -0.15f}, {0.3f, 2.62f, 0.15f}));  // rope hitch
    Node car = part("car", std::move(carMesh), carMat);
    car.animate = [](const EvalContext& c) { return Ops{Op::translate(0, lift(c).y, 0)}; };
    car.add(part("handrail", joined({rod({-0.7f, 0.95f, -0.72f}, {0.7f, 0.95f, -0.72f}, 0.025f, 10),
                                     rod({-0.8f, 0.95f, -0.6f}, {-0.8f, 0.95f, 0.5f}, 0.025f, 10),
                                     rod({0.8f, 0.95f, -0.6f}, {0.8f, 0.95f, 0.5f}, 0.025f, 10)}), railMat));
    car.add(part("ceiling_lamp", disk(0.0f, 0.25f, 24, true, Prim::TriangleFan), lampMat, {Op::translate(0, 2.39, 0)}, Submission::Immediate));
    for (int side = 0; side < 2; side++) {
        const double sx = side == 0 ? -1.0 : 1.0;
        Node leaf = part(side == 0 ? "car_door_left" : "car_door_right", boxAt({0.0f, 0.1f, -0.015f}, {float(sx * kDoorW), 2.22f, 0.015f}, Prim::Quads),
                         carDoorMat, {Op::translate(0, 0, 0.89)});
        leaf.animate = [sx](const EvalContext& c) { return Ops{Op::translate(sx * kDoorW * lift(c).door, 0, 0)}; };
        car.add(std::move(leaf));
    }
    shaft.add(std::move(car));

    // Ropes: from the sheave's front down to the car, from its back down to the counterweight.
    Mesh ropes;
    for (float x : {-0.08f, 0.08f}) append(ropes, moved(cylinder(0.022f, 1.0f, 8, false), T(x, 0, 0)));
    Node carRopes = part("car_ropes", ropes, ropeMat);
    carRopes.animate = [](const EvalContext& c) {
        const double y0 = lift(c).y + 2.62;
        return Ops{Op::translate(0, y0, 0), Op::scale(1, kSheaveY - y0, 1)};
    };
    shaft.add(std::move(carRopes));
    Node weight = part("counterweight", boxAt({-0.4f, 0.0f, -0.12f}, {0.4f, 1.3f, 0.12f}), weightMat, {Op::translate(0, 0, -2 * kSheaveR)});
    weight.animate = [](const EvalContext& c) { return Ops{Op::translate(0, 2 * kFloorH + 0.6 - lift(c).y, 0)}; };
    Node cwRopes = part("counterweight_ropes", ropes, ropeMat);
    cwRopes.front.diffuse = glm::vec4(0.2f, 0.18f, 0.16f, 1.0f);
    cwRopes.animate = [](const EvalContext& c) {
        const double y0 = 2 * kFloorH + 0.6 - lift(c).y + 1.3;
        return Ops{Op::translate(0, 1.3, 0), Op::scale(1, kSheaveY - y0, 1)};
    };
    weight.add(std::move(cwRopes));
    shaft.add(std::move(weight));
    s.root.add(std::move(shaft));
    return s;
}

}  // namespace lockstep::core::models
