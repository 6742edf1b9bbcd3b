// core/models/m09_tractor.cpp — variant 9: a tractor driving on a plane.
//
// The tractor drives round a ploughed ring on a field. Hierarchy (dependent objects indented):
//   field -> track ring
//   tractor (chassis; moves along the circle and turns with its heading)
//     hood -> grille -> headlights, exhaust stack -> cap
//     cab floor -> pillars, roof -> beacon, glass, seat, steering wheel
//     fenders
//     rear wheels (tyre -> rim -> hub)       roll with the distance each travels
//     front axle -> front wheels (steer + roll)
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

// Tyre around +z (axle), centred on the origin: a revolved rounded section plus chevron lugs.
Mesh tyre(float ri, float ro, float w, int lugs) {
    const float c = w * 0.22f;
    Mesh m = revolve({{ri, -w / 2}, {ro - c, -w / 2}, {ro - c * 0.3f, -w / 2 + c * 0.3f}, {ro, -w / 2 + c},
                      {ro, w / 2 - c}, {ro - c * 0.3f, w / 2 - c * 0.3f}, {ro - c, w / 2}, {ri, w / 2}},
                     40, true);
    transform(m, R(90, {1, 0, 0}));
    for (int i = 0; i < lugs; i++) {
        const float a = float(360.0 * i / lugs);
        for (int side = -1; side <= 1; side += 2) {
            Mesh lug = box({ro * 0.13f, ro * 0.11f, w * 0.5f});
            transform(lug, T(0, 0, side * w * 0.24f) * R(a, {0, 0, 1}) * T(ro, 0, 0) * R(side * 28.0f, {1, 0, 0}));
            append(m, lug);
        }
    }
    return m;
}

// Rim dish facing +z with bolts, for a tyre of inner radius ri and width w.
Mesh rim(float ri, float w) {
    Mesh m = revolve({{0, -w * 0.1f}, {ri * 0.35f, -w * 0.1f}, {ri * 0.5f, w * 0.18f}, {ri * 0.95f, w * 0.3f},
                      {ri * 1.0f, w * 0.42f}, {ri * 0.92f, w * 0.42f}, {ri * 0.5f, w * 0.3f}, {0, w * 0.3f}},
                     32, false);
    transform(m, R(90, {1, 0, 0}));
    return m;
}

Mesh hub(float ri, float w) {
    Mesh m = cone(ri * 0.32f, ri * 0.18f, w * 0.22f, 20, true, true);
    transform(m, T(0, 0, w * 0.3f) * R(90, {1, 0, 0}));
    for (int i = 0; i < 6; i++) {
        Mesh bolt = cylinder(ri * 0.04f, w * 0.08f, 8, true, true);
        transform(bolt, R(60.0f * i, {0, 0, 1}) * T(ri * 0.25f, 0, w * 0.3f) * R(90, {1, 0, 0}));
        append(m, bolt);
    }
    return m;
}

}  // namespace

Scene tractor() {
    Scene s;
    s.name = "tractor";
    s.description = "A farm tractor driving round a ring on a field; wheels roll with the distance, front wheels steer (manual variant 9)";
    s.clearColor = {0.62f, 0.76f, 0.9f, 1.0f};
    s.camera.fovy = 36.0;
    s.camera.zNear = 1.0;
    s.camera.zFar = 60.0;
    s.camera.eye = {-6.5, 9.5, 10.0};
    s.camera.center = {0.0, 0.2, 0.0};

    s.lights = keyAndFill({-0.5f, 1.0f, 0.7f}, {0.8f, 0.78f, 0.72f}, {0.7f, 0.7f, 0.7f},  // key: direction, diffuse, specular
                          {8.0f, 5.0f, 4.0f}, {0.3f, 0.3f, 0.36f}, {0.2f, 0.2f, 0.2f});  // fill: position, diffuse, specular

    const double r0 = 3.2, v0 = 1.5;
    s.controls = {
        {"speed", "driving speed", "m/s", 0.0, 4.0, v0, 1.0, "Down", "Up"},
        {"radius", "radius of the circle driven (steering)", "m", 2.6, 5.0, r0, 0.5, "Left", "Right"},
    };
    s.duration = 2.0 * kPi * r0 / v0;  // one lap at the default speed

    const Material grass = mat({0.33f, 0.52f, 0.2f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material soil = mat({0.42f, 0.3f, 0.18f}, {0.05f, 0.05f, 0.05f}, 4.0f, 0.7f);
    const Material paint = mat({0.12f, 0.45f, 0.16f}, {0.75f, 0.75f, 0.7f}, 60.0f);
    const Material paintDark = mat({0.08f, 0.3f, 0.1f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material yellow = mat({0.95f, 0.78f, 0.1f}, {0.8f, 0.8f, 0.6f}, 50.0f);
    const Material hubMat = mat({0.85f, 0.7f, 0.12f}, {0.9f, 0.9f, 0.8f}, 80.0f);
    const Material rubber = mat({0.07f, 0.07f, 0.07f}, {0.15f, 0.15f, 0.15f}, 8.0f, 0.8f);
    const Material rubberFront = mat({0.09f, 0.085f, 0.08f}, {0.15f, 0.15f, 0.15f}, 10.0f, 0.8f);
    const Material iron = mat({0.2f, 0.2f, 0.22f}, {0.5f, 0.5f, 0.5f}, 30.0f);
    const Material chrome = mat({0.6f, 0.62f, 0.65f}, {0.95f, 0.95f, 0.95f}, 100.0f, 0.4f);
    const Material frameMat = mat({0.1f, 0.1f, 0.11f}, {0.4f, 0.4f, 0.4f}, 30.0f);
    const Material roofMat = mat({0.9f, 0.9f, 0.86f}, {0.6f, 0.6f, 0.6f}, 40.0f);
    const Material glass = mat({0.55f, 0.75f, 0.85f}, {0.9f, 0.9f, 0.9f}, 90.0f, 0.5f, 0.3f);
    const Material lamp = mat({0.9f, 0.9f, 0.8f}, {1, 1, 1}, 100.0f, 0.5f, 1.0f, {0.9f, 0.9f, 0.7f});
    const Material beaconMat = mat({1.0f, 0.5f, 0.05f}, {1, 1, 1}, 80.0f, 0.5f, 1.0f, {0.7f, 0.3f, 0.0f});
    const Material seatMat = mat({0.25f, 0.22f, 0.2f}, {0.2f, 0.2f, 0.2f}, 10.0f);
    const Material grilleMat = mat({0.15f, 0.15f, 0.14f}, {0.6f, 0.6f, 0.6f}, 50.0f);

    s.root.name = "scene";
    Node& field = s.root.add(part("field", disk(0.0f, 9.0f, 64, false, Prim::TriangleFan), grass, {}, Submission::DrawArrays));
    Node& ring = field.add(part("track", disk(r0 - 1.15f, r0 + 1.15f, 72), soil, {Op::translate(0, 0.01, 0)}));
    ring.animate = [r0](const EvalContext& c) {
        const double k = c.control("radius") / r0;
        return Ops{Op::scale(k, 1, k)};
    };

    // Local frame of the tractor: forward +x, up +y, right +z; origin on the ground between the axles.
    const float rr = 0.8f, rw = 0.45f, rx = -0.7f, rz = 0.85f;    // rear wheels
    const float fr = 0.45f, fw = 0.26f, fx = 1.45f, fz = 0.72f;   // front wheels
    const double wheelbase = fx - rx;

    Node& body = s.root.add(part("tractor", box({2.9f, 0.42f, 0.62f}), iron));
    body.animate = [](const EvalContext& c) {
        const double R = c.control("radius");
        const double theta = c.control("speed") * c.time / R * 180.0 / kPi;  // degrees around the centre
        return Ops{Op::rotate(theta, 0, 1, 0), Op::translate(R, 0, 0), Op::rotate(90, 0, 1, 0), Op::translate(0.45, 0.68, 0)};
    };
    // Children are placed relative to the chassis centre (0.45, 0.68, 0) of the tractor frame.
    const float bx = 0.45f, by = 0.68f;
    auto at = [&](float x, float y, float z) { return Ops{Op::translate(x - bx, y - by, z)}; };

    // Hood: side profile extruded across the tractor.
    std::vector<glm::vec2> hoodOutline = {{0.0f, 0.0f}, {1.8f, 0.0f}, {1.82f, 0.42f}};
    for (int i = 0; i <= 6; i++) {  // rounded nose
        const float a = float(kPi * 0.5 * i / 6);
        hoodOutline.push_back({1.62f + 0.2f * std::cos(a), 0.42f + 0.16f * std::sin(a)});
    }
    hoodOutline.push_back({0.0f, 0.62f});
    Node& hood = body.add(part("hood", extrude(hoodOutline, 0.78f), paint, at(0.2f, 0.86f, 0)));
    Node& grille = hood.add(part("grille", box({0.04f, 0.46f, 0.6f}), grilleMat, {Op::translate(1.83, 0.27, 0)}, Submission::Immediate));
    for (int side = -1; side <= 1; side += 2) {
        Mesh l = cylinder(0.07f, 0.05f, 20, true, true);
        transform(l, R(-90, {0, 0, 1}));
        grille.add(part(side < 0 ? "headlight-left" : "headlight-right", std::move(l), lamp, {Op::translate(0.02, 0.12, side * 0.22)}));
    }
    // The stack's side as a GL_TRIANGLE_STRIP (glBegin/glEnd), capped by a fan drawn with glDrawArrays.
    Node& stack = hood.add(part("exhaust", cylinder(0.055f, 1.1f, 16, false, true, Prim::TriangleStrip), frameMat, {Op::translate(1.25, 0.55, 0.24)}, Submission::Immediate));
    stack.add(part("exhaust-cap", cone(0.075f, 0.06f, 0.16f, 16, true, true), chrome, {Op::translate(0, 1.1, 0)}));
    // Badge stripe along the hood sides.
    Mesh stripe = box({1.5f, 0.07f, 0.8f});
    hood.add(part("stripe", std::move(stripe), yellow, {Op::translate(0.85, 0.44, 0)}, Submission::DrawArrays));

    // Cab over the rear axle.
    Node& cab = body.add(part("cab-floor", box({1.45f, 0.08f, 1.3f}), frameMat, at(-0.5f, 1.0f, 0)));
    {
        Mesh pillars;
        for (float px : {-0.68f, 0.68f})
            for (float pz : {-0.61f, 0.61f}) append(pillars, moved(box({0.07f, 1.4f, 0.07f}), T(px, 0.72f, pz)));
        cab.add(part("pillars", std::move(pillars), frameMat, {}, Submission::DrawElements));
        Mesh roof = box({1.7f, 0.09f, 1.5f});
        append(roof, moved(box({1.6f, 0.06f, 1.4f}), T(0, 0.07f, 0)));
        Node& roofN = cab.add(part("roof", std::move(roof), roofMat, {Op::translate(0, 1.45, 0)}));
        roofN.add(part("beacon", sphere(0.07f, 16, 8), beaconMat, {Op::translate(-0.5, 0.1, -0.55)}));
        Mesh g;
        append(g, box({0.02f, 1.2f, 1.16f}));                                   // windscreen
        transform(g, T(0.68f, 0.7f, 0));
        append(g, moved(box({0.02f, 1.2f, 1.16f}), T(-0.68f, 0.7f, 0)));      // rear window
        append(g, moved(box({1.3f, 1.2f, 0.02f}), T(0, 0.7f, 0.61f)));        // side windows
        append(g, moved(box({1.3f, 1.2f, 0.02f}), T(0, 0.7f, -0.61f)));
        Node& glassN = cab.add(part("glass", std::move(g), glass));
        glassN.state.blend = true;
        glassN.state.depthMask = false;
        Mesh seat = box({0.45f, 0.1f, 0.5f});
        append(seat, moved(box({0.08f, 0.55f, 0.5f}), T(-0.22f, 0.3f, 0)));
        cab.add(part("seat", std::move(seat), seatMat, {Op::translate(-0.25, 0.42, 0)}));
        Mesh wheel = torus(0.17f, 0.02f, 24, 8);
        append(wheel, moved(cylinder(0.025f, 0.6f, 8), T(0, -0.6f, 0)));
        cab.add(part("steering-wheel", std::move(wheel), chrome, {Op::translate(0.35, 0.95, 0), Op::rotate(40, 0, 0, 1)}));
    }

    // Rear fenders: arc bands over the big wheels.
    for (int side = -1; side <= 1; side += 2) {
        std::vector<glm::vec2> arc;
        const int n = 14;
        for (int i = 0; i <= n; i++) {
            const float a = glm::radians(15.0f + 150.0f * i / n);
            arc.push_back({0.96f * std::cos(a), 0.96f * std::sin(a)});
        }
        for (int i = n; i >= 0; i--) {
            const float a = glm::radians(15.0f + 150.0f * i / n);
            arc.push_back({0.9f * std::cos(a), 0.9f * std::sin(a)});
        }
        body.add(part(side < 0 ? "fender-left" : "fender-right", extrude(arc, 0.56f), paintDark, at(rx, rr, side * rz)));
    }

    // Wheels. The right wheels face +z, the left ones are turned round (hub outwards).
    auto addWheel = [&](Node& parent, const std::string& name, float radius, float width, Ops ops, int side,
                        std::function<double(const EvalContext&)> roll, std::function<double(const EvalContext&)> steer,
                        const Material& tyreMat) {
        const float ri = radius * 0.62f;
        Node w = part(name, tyre(ri, radius, width, radius > 0.6f ? 18 : 14), tyreMat, std::move(ops));
        w.animate = [side, roll, steer](const EvalContext& c) {
            Ops o;
            if (steer) o.push_back(Op::rotate(steer(c), 0, 1, 0));
            if (side < 0) o.push_back(Op::rotate(180, 0, 1, 0));
            o.push_back(Op::rotate(side < 0 ? -roll(c) : roll(c), 0, 0, 1));
            return o;
        };
        Node& rimN = w.add(part(name + "-rim", rim(ri, width), radius > 0.6f ? yellow : hubMat));
        rimN.add(part(name + "-hub", hub(ri, width), chrome));
        parent.add(std::move(w));
    };
    // Each wheel rolls the distance its own track travels round the circle (no slipping).
    auto rollOf = [](double offset, double radius) {
        return [offset, radius](const EvalContext& c) {
            const double R = c.control("radius");
            const double dist = c.control("speed") * c.time * (R + offset) / R;
            return anim::rollAngle(dist, radius);
        };
    };
    addWheel(body, "rear-wheel-left", rr, rw, at(rx, rr, -rz), -1, rollOf(-rz, rr), nullptr, rubber);
    addWheel(body, "rear-wheel-right", rr, rw, at(rx, rr, rz), 1, rollOf(rz, rr), nullptr, rubber);

    Node& axle = body.add(part("front-axle", moved(cylinder(0.06f, 2.0f * fz - 0.1f, 12, true, true), T(0, 0, -(fz - 0.05f)) * R(90, {1, 0, 0})),
                               iron, {Op::translate(fx - bx, fr - by, 0)}));
    // Ackermann steering: each front wheel points at the circle's centre line.
    auto steerOf = [wheelbase](double offset) {
        return [wheelbase, offset](const EvalContext& c) {
            return std::atan2(wheelbase, c.control("radius") + offset) * 180.0 / kPi;
        };
    };
    addWheel(axle, "front-wheel-left", fr, fw, {Op::translate(0, 0, -fz)}, -1, rollOf(-fz, fr), steerOf(-fz), rubberFront);
    addWheel(axle, "front-wheel-right", fr, fw, {Op::translate(0, 0, fz)}, 1, rollOf(fz, fr), steerOf(fz), rubberFront);
    return s;
}

}  // namespace lockstep::core::models
