// core/models/m23_airship.cpp — a flying airship: envelope -> fins -> rudders/elevators; gondola -> engine pods -> propellers.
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

struct Flight {
    double yaw = 0, pitch = 0, y = 0, z = 0, rudder = 0, elevator = 0;
};
Flight flight(const EvalContext& c) {
    const double w = 2.0 * kPi / kDur;
    Flight f;
    f.yaw = 10.0 * std::sin(w * c.time) + 0.4 * c.control("rudder");
    f.rudder = 22.0 * std::cos(w * c.time) + c.control("rudder");     // leads the yaw
    f.pitch = 3.0 * std::sin(2.0 * w * c.time) + 0.3 * c.control("elevator");
    f.elevator = 12.0 * std::cos(2.0 * w * c.time) + c.control("elevator");
    f.z = -1.2 * std::cos(w * c.time);
    f.y = 0.4 * std::sin(2.0 * w * c.time - 1.0);
    return f;
}
double airspeed(const EvalContext& c) { return 1.0 + 0.01 * c.control("throttle"); }

}  // namespace

Scene airship() {
    Scene s;
    s.name = "airship";
    s.description = "A flying airship with propellers, rudders and elevators (manual variant 23)";
    s.clearColor = {0.5f, 0.7f, 0.93f, 1.0f};
    s.camera.fovy = 38.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 220.0;
    s.camera.eye = {11.0, 5.0, 17.0};
    s.camera.center = {0.0, -0.3, 0.0};
    s.lights = lightsFor(s.camera.eye, s.camera.center, 16.0f);
    s.duration = kDur;
    s.controls = {
        {"throttle", "engine power", "%", 0.0, 100.0, 60.0, 30.0, "PageDown", "PageUp"},
        {"rudder", "rudder angle", "deg", -25.0, 25.0, 0.0, 15.0, "Right", "Left"},
        {"elevator", "elevator angle", "deg", -15.0, 15.0, 0.0, 10.0, "Down", "Up"},
    };

    const Material envelopeMat = mat({0.78f, 0.8f, 0.84f}, {0.9f, 0.9f, 0.9f}, 70.0f, 0.5f);
    const Material noseMat = mat({0.55f, 0.56f, 0.6f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f);
    const Material bandMat = mat({0.75f, 0.1f, 0.12f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material finMat = mat({0.85f, 0.85f, 0.88f}, {0.7f, 0.7f, 0.7f}, 50.0f);
    const Material rudderMat = mat({0.8f, 0.12f, 0.14f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material elevatorMat = mat({0.72f, 0.1f, 0.12f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material gondolaMat = mat({0.22f, 0.24f, 0.3f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material windowMat = glow({0.9f, 0.8f, 0.5f}, {0.8f, 0.65f, 0.3f});
    const Material podMat = mat({0.6f, 0.6f, 0.64f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f);
    const Material strutMat = mat({0.3f, 0.3f, 0.32f}, {0.6f, 0.6f, 0.6f}, 50.0f);
    const Material propMat = mat({0.35f, 0.22f, 0.12f}, {0.4f, 0.35f, 0.3f}, 40.0f);
    const Material spinner = mat({0.85f, 0.75f, 0.2f}, {0.9f, 0.9f, 0.6f}, 80.0f);
    const Material cloudMat = mat({1.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.9f);
    const Material seaA = mat({0.2f, 0.45f, 0.3f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.8f);
    const Material seaB = mat({0.3f, 0.52f, 0.28f}, {0.0f, 0.0f, 0.0f}, 1.0f, 0.8f);

    s.root.name = "sky";
    Mesh fa, fb;
    for (int i = -10; i < 10; i++)
        for (int j = -11; j < 3; j++) append((i + j + 100) % 2 == 0 ? fa : fb, groundGrid(i * 14.0f, i * 14.0f + 14.0f, j * 14.0f, j * 14.0f + 14.0f, 1));
    Node land = part("land", std::move(fa), seaA, {Op::translate(0, -45, 0)});
    land.animate = [](const EvalContext& c) { return Ops{Op::translate(-std::fmod(6.0 * airspeed(c) * c.time, 28.0), 0, 0)}; };
    land.add(part("land_b", std::move(fb), seaB, {Op::translate(0, 0.01, 0)}));
    s.root.add(std::move(land));
    const struct { float x, y, z, s; } clouds[] = {{8, 6, -16, 2.0f}, {-25, -2, -26, 2.8f}, {40, -7, -12, 1.6f}, {-10, 9, -34, 3.2f}};
    for (int i = 0; i < 4; i++) {
        Mesh cl = joined({sphere(1.4f, 16, 8), moved(sphere(1.0f, 14, 7), T(1.5f, -0.3f, 0.2f)), moved(sphere(1.1f, 14, 7), T(-1.4f, -0.2f, -0.3f)),
                          moved(sphere(0.8f, 12, 6), T(0.4f, 0.8f, 0.5f))});
        Node cn = part("cloud" + std::to_string(i + 1), std::move(cl), cloudMat, {Op::translate(0, clouds[i].y, clouds[i].z), Op::scale(clouds[i].s, clouds[i].s * 0.65, clouds[i].s)});
        cn.front.ambient = glm::vec4(0.8f + 0.03f * i, 0.82f + 0.03f * i, 0.86f + 0.02f * i, 1.0f);
        const float x0 = clouds[i].x;
        cn.animate = [x0](const EvalContext& c) { return Ops{Op::translate(50.0 - std::fmod(6.0 * airspeed(c) * c.time + 50.0 - x0, 100.0), 0, 0)}; };
        s.root.add(std::move(cn));
    }

    // Envelope: a revolved streamline body along +x (blunt nose, tapering tail).
    std::vector<glm::vec2> prof;
    const int n = 28;
    for (int i = 0; i <= n; i++) {
        const double y = -6.5 + 12.5 * i / n;  // tail (-6.5) .. nose (+6)
        const double k = y > 1.0 ? (y - 1.0) / 5.0 : (1.0 - y) / 7.5;
        const double r = i == 0 || i == n ? 0.0 : 1.75 * std::pow(std::max(0.0, 1.0 - std::pow(k, y > 1.0 ? 2.0 : 1.7)), y > 1.0 ? 0.5 : 0.75);
        prof.push_back({float(r), float(y)});
    }
    Node ship = part("envelope", moved(revolve(prof, 36, true), R(-90, kZ)), envelopeMat);
    ship.animate = [](const EvalContext& c) {
        const Flight f = flight(c);
        return Ops{Op::translate(0, f.y, f.z), Op::rotate(f.yaw, 0, 1, 0), Op::rotate(f.pitch, 0, 0, 1)};
    };
    ship.add(part("nose_cap", moved(sphere(0.25f, 16, 8), T(5.93f, 0, 0)), noseMat, {}, Submission::Immediate));
    ship.add(part("bands", joined({moved(torus(1.72f, 0.04f, 48, 6), R(90, kZ) * T(0, 0.4f, 0)), moved(torus(1.43f, 0.04f, 48, 6), R(90, kZ) * T(0, -3.2f, 0) * R(0, kY)) }), bandMat));

    // Tail: four fins; the vertical ones carry rudders, the horizontal ones elevators.
    const std::vector<glm::vec2> finOutline = {{-6.1f, 0.0f}, {-3.6f, 0.0f}, {-5.3f, 1.75f}, {-6.1f, 1.75f}};
    for (int k = 0; k < 4; k++) {
        const double roll = 90.0 * k;  // 0 top, 90 left(+z -> ...), 180 bottom, 270
        Node fin = part("fin" + std::to_string(k + 1), moved(extrude(finOutline, 0.1f), T(0, 0.75f, 0)), finMat, {Op::rotate(roll, 1, 0, 0)},
                        k % 2 == 0 ? Submission::DrawElements : Submission::BufferObject);
        fin.front.diffuse.b = 0.88f - 0.01f * k;  // each fin its own
        const bool vertical = k % 2 == 0;
        Node flap = part(vertical ? "rudder" + std::to_string(k / 2 + 1) : "elevator" + std::to_string(k / 2 + 1),
                         moved(extrude({{-0.8f, 0.0f}, {0.0f, 0.0f}, {0.0f, 1.65f}, {-0.8f, 1.65f}}, 0.08f), T(0, 0.8f, 0)), vertical ? rudderMat : elevatorMat,
                         {Op::translate(-6.1, 0, 0)});
        flap.front.diffuse.g = 0.1f + 0.01f * k;
        const double sign = k >= 2 ? -1.0 : 1.0;
        flap.animate = [vertical, sign](const EvalContext& c) {
            const Flight f = flight(c);
            return Ops{Op::rotate(sign * (vertical ? f.rudder : f.elevator), 0, 1, 0)};
        };
        fin.add(std::move(flap));
        ship.add(std::move(fin));
    }

    // Gondola under the envelope, lit windows, engine pods on outriggers with pusher propellers.
    Node gondola = part("gondola", moved(extrude({{-1.6f, 0.0f}, {1.5f, 0.0f}, {2.0f, 0.35f}, {1.9f, 0.7f}, {-1.4f, 0.7f}, {-1.8f, 0.35f}}, 0.9f), T(0.6f, -2.45f, 0)),
                        gondolaMat, {}, Submission::DrawArrays);
    Mesh windows;
    for (int i = 0; i < 5; i++)
        for (float zs : {-1.0f, 1.0f}) append(windows, boxAt({-0.8f + 0.5f * i, -2.05f, zs * 0.455f - 0.01f}, {-0.45f + 0.5f * i, -1.85f, zs * 0.465f}));
    gondola.add(part("windows", std::move(windows), windowMat));
    gondola.add(part("gondola_struts", joined({rod({-0.6f, -1.75f, 0}, {-0.9f, -1.4f, 0}, 0.04f, 6), rod({1.8f, -1.75f, 0}, {1.9f, -1.4f, 0}, 0.04f, 6)}), strutMat));
    for (int side = 0; side < 2; side++) {
        const float z = side == 0 ? -1.35f : 1.35f;
        Node pod = part(side == 0 ? "pod_left" : "pod_right",
                        joined({moved(revolve({{0, -0.6f}, {0.22f, -0.35f}, {0.26f, 0.2f}, {0.2f, 0.55f}, {0, 0.65f}}, 20), T(-0.2f, -2.0f, z) * R(-90, kZ)),
                                rod({-0.2f, -2.0f, z}, {-0.2f, -2.1f, z * 0.3f}, 0.04f, 8)}),
                        podMat);
        pod.front.specular.r = 0.9f - 0.05f * side;
        Node hub = part(side == 0 ? "propeller_left" : "propeller_right", rod({0, 0, 0}, {-0.22f, 0, 0}, 0.09f, 12, 0.02f), spinner,
                        {Op::translate(-0.78, -2.0, z)}, Submission::Immediate);
        const double dir = side == 0 ? 1.0 : -1.0;
        hub.animate = [dir](const EvalContext& c) {
            const double rpm = 60.0 + 9.0 * c.control("throttle");
            return Ops{Op::rotate(dir * std::fmod(rpm * 6.0 * c.time, 360.0), 1, 0, 0)};
        };
        Mesh blades;
        for (int b = 0; b < 3; b++) {
            Mesh blade = extrude({{0.05f, -0.07f}, {0.75f, -0.05f}, {0.8f, 0.0f}, {0.75f, 0.05f}, {0.05f, 0.07f}}, 0.03f);
            transform(blade, T(-0.08f, 0, 0) * R(120.0f * b, kX) * R(90, kZ) * R(float(dir) * 18.0f, kX));
            append(blades, blade);
        }
        hub.add(part(side == 0 ? "blades_left" : "blades_right", std::move(blades), propMat));
        pod.add(std::move(hub));
        gondola.add(std::move(pod));
    }
    ship.add(std::move(gondola));
    s.root.add(std::move(ship));
    return s;
}

}  // namespace lockstep::core::models
