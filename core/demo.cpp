// core/demo.cpp — the desk fan: dependent objects (head -> rotor -> blades), a material per part.
#include "core/demo.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/geometry.h"

namespace lockstep::core {

namespace {

Material material(glm::vec3 diffuse, glm::vec3 specular, float shininess, float ambientScale = 0.6f) {
    Material m;
    m.ambient = glm::vec4(diffuse * ambientScale, 1.0f);
    m.diffuse = glm::vec4(diffuse, 1.0f);
    m.specular = glm::vec4(specular, 1.0f);
    m.shininess = shininess;
    return m;
}

Node part(std::string name, Mesh mesh, Material mat, Ops ops = {}) {
    Node n;
    n.name = std::move(name);
    n.mesh = finish(std::move(mesh));
    n.front = mat;
    n.ops = std::move(ops);
    n.state.normalize = true;  // the manual: required when a model is scaled
    return n;
}

// A paddle-shaped blade outline in xy, along +x, counter-clockwise.
std::vector<glm::vec2> bladeOutline() {
    std::vector<glm::vec2> pts;
    pts.push_back({0.05f, -0.025f});
    const int n = 10;
    for (int i = 0; i <= n; i++) {  // rounded tip: a half-ellipse around x = 0.46
        const float a = float(-M_PI / 2 + M_PI * i / n);
        pts.push_back({0.40f + 0.08f * std::cos(a), 0.10f * std::sin(a) + 0.01f});
    }
    pts.push_back({0.05f, 0.025f});
    return pts;
}

}  // namespace

Scene deskFan() {
    using namespace geometry;
    Scene s;
    s.name = "desk-fan";
    s.description = "A working desk fan that slowly turns about its vertical axis (manual variant 1)";
    s.clearColor = {0.82f, 0.86f, 0.90f, 1.0f};
    s.camera.fovy = 35.0;
    s.camera.zNear = 0.5;
    s.camera.zFar = 20.0;
    s.camera.eye = {1.7, 1.9, 3.4};
    s.camera.center = {0.0, 0.8, 0.0};

    Light key = gl0();                       // directional, from the upper left front
    key.position = {-0.5f, 1.0f, 0.8f, 0.0f};
    key.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
    key.diffuse = {0.75f, 0.75f, 0.72f, 1.0f};
    key.specular = {0.6f, 0.6f, 0.6f, 1.0f};
    Light fill;                              // positional, warm, to the right
    fill.enabled = true;
    fill.position = {2.5f, 2.0f, 1.5f, 1.0f};
    fill.diffuse = {0.35f, 0.28f, 0.2f, 1.0f};
    fill.specular = {0.3f, 0.25f, 0.2f, 1.0f};
    s.lights = {key, fill};

    s.controls = {
        {"speed", "blade speed", "rpm", 0.0, 600.0, 90.0, 120.0, "Down", "Up"},
        {"sweep", "head oscillation amplitude", "deg", 0.0, 80.0, 40.0, 20.0, "Left", "Right"},
        {"tilt", "head tilt", "deg", -20.0, 30.0, 8.0, 10.0, "PageDown", "PageUp"},
    };
    s.duration = 8.0;

    const Material plastic = material({0.16f, 0.17f, 0.2f}, {0.5f, 0.5f, 0.5f}, 40.0f);
    const Material chrome = material({0.62f, 0.64f, 0.68f}, {0.95f, 0.95f, 0.95f}, 90.0f, 0.4f);
    const Material housing = material({0.12f, 0.36f, 0.7f}, {0.7f, 0.7f, 0.7f}, 60.0f);
    const Material hubMat = material({0.78f, 0.16f, 0.12f}, {0.6f, 0.6f, 0.6f}, 30.0f);
    const Material bladeMat = material({0.92f, 0.9f, 0.84f}, {0.3f, 0.3f, 0.3f}, 12.0f);
    const Material guardMat = material({0.5f, 0.5f, 0.52f}, {0.9f, 0.9f, 0.9f}, 70.0f, 0.5f);

    s.root.name = "fan";
    Node& base = s.root.add(part("base", cylinder(0.55f, 0.08f, 48, true, true), plastic));
    base.submission = Submission::Immediate;  // glBegin/glEnd, as the manual starts
    Node& stand = base.add(part("stand", cylinder(0.045f, 0.95f, 24, true, true), chrome, {Op::translate(0, 0.08, 0)}));
    stand.submission = Submission::DrawElements;

    // The head sweeps about the stand's vertical axis and tilts; everything on it follows.
    Mesh body = cylinder(0.17f, 0.34f, 40, true, true);
    transform(body, glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0)));  // along +z
    transform(body, glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -0.22f)));
    Node& head = stand.add(part("head", std::move(body), housing, {Op::translate(0, 0.95, 0)}));
    head.animate = [](const EvalContext& c) {
        const double yaw = c.control("sweep") * std::sin(2.0 * M_PI * c.time / 8.0);
        return Ops{Op::rotate(yaw, 0, 1, 0), Op::rotate(-c.control("tilt"), 1, 0, 0)};
    };

    Mesh guardRing = torus(0.58f, 0.012f, 64, 8, true);
    transform(guardRing, glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(1, 0, 0)));  // in xy
    head.add(part("guard", std::move(guardRing), guardMat, {Op::translate(0, 0, 0.2)}));

    Node& rotor = head.add(part("hub", sphere(0.07f, 24, 12, true), hubMat, {Op::translate(0, 0, 0.16)}));
    rotor.animate = [](const EvalContext& c) {
        const double deg = std::fmod(c.control("speed") * 6.0 * c.time, 360.0);  // rpm -> deg/s
        return Ops{Op::rotate(deg, 0, 0, 1)};
    };
    for (int i = 0; i < 3; i++) {
        Node blade = part("blade" + std::to_string(i + 1), extrude(bladeOutline(), 0.012f), bladeMat,
                          {Op::rotate(120.0 * i, 0, 0, 1), Op::rotate(22.0, 1, 0, 0)});
        rotor.add(std::move(blade));
    }
    return s;
}

}  // namespace lockstep::core
