// core/models/kit.h — building blocks shared by models 17–25 on top of common.h: glass, boxes,
// rods, tyres and wheels, ground grids, keyframe easing and a three-light rig.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/animation.h"
#include "core/geometry.h"
#include "core/models/common.h"
#include "core/scene.h"

namespace lockstep::core::models::kit {

using namespace geometry;
using common::kPi, common::mat, common::glow, common::group, common::part, common::transparent, common::T, common::R, common::moved;

inline Material glassMat(glm::vec3 tint, float alpha) {
    Material m = mat(tint, {0.9f, 0.9f, 0.9f}, 96.0f, 0.5f);
    m.ambient.a = alpha;
    m.diffuse.a = alpha;
    return m;
}

inline glm::mat4 S(float x, float y, float z) { return glm::scale(glm::mat4(1.0f), glm::vec3(x, y, z)); }
inline const glm::vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

inline Mesh joined(std::initializer_list<Mesh> parts) {
    Mesh out;
    for (const Mesh& p : parts) append(out, p);
    return out;
}
// Box between two corners.
inline Mesh boxAt(glm::vec3 a, glm::vec3 b, Prim mode = Prim::Triangles) {
    const glm::vec3 lo = glm::min(a, b), hi = glm::max(a, b);
    return moved(box(hi - lo, mode), T((lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2));
}
// Cylinder (or cone when r1 != r0) from point a to point b.
inline Mesh rod(glm::vec3 a, glm::vec3 b, float r0, int seg, float r1 = -1.0f, bool smooth = true) {
    const glm::vec3 d = b - a;
    const float len = glm::length(d);
    Mesh m = r1 < 0 ? cylinder(r0, len, seg, true, smooth) : cone(r0, r1, len, seg, true, smooth);
    const glm::vec3 dir = d / len;
    const glm::vec3 axis = glm::cross(kY, dir);
    const float s = glm::length(axis), c = glm::dot(kY, dir);
    glm::mat4 rot(1.0f);
    if (s > 1e-6f) rot = glm::rotate(glm::mat4(1.0f), std::atan2(s, c), axis / s);
    else if (c < 0) rot = R(180.0f, kX);
    return moved(std::move(m), T(a.x, a.y, a.z) * rot);
}
// A tyre around the y axis, centred on y = 0: a rounded-rectangle section revolved.
inline Mesh tyreY(float outerR, float innerR, float width, int seg) {
    const float c = std::min(width * 0.3f, (outerR - innerR) * 0.45f);
    const float h = width / 2;
    std::vector<glm::vec2> p;
    p.push_back({innerR, -h});
    p.push_back({innerR, -h});
    for (int i = 0; i <= 5; i++) {
        const float a = float(-kPi / 2 + kPi / 2 * i / 5);
        p.push_back({outerR - c + c * std::cos(a), -h + c + c * std::sin(a)});
    }
    for (int i = 0; i <= 5; i++) {
        const float a = float(kPi / 2 * i / 5);
        p.push_back({outerR - c + c * std::cos(a), h - c + c * std::sin(a)});
    }
    p.push_back({innerR, h});
    p.push_back({innerR, h});
    p.push_back({innerR, -h});
    return revolve(p, seg, true);
}
// A wheel rim with a hub boss around y, centred on y = 0.
inline Mesh rimY(float r, float width, int seg) {
    Mesh m = moved(cylinder(r, width, seg, true, true), T(0, -width / 2, 0));
    append(m, moved(cone(r * 0.45f, r * 0.25f, width * 0.35f, seg / 2, true, true), T(0, width / 2, 0)));
    append(m, moved(cone(r * 0.45f, r * 0.25f, width * 0.35f, seg / 2, true, true), R(180, kX) * T(0, width / 2, 0)));
    return m;
}
// A wheel (tyre + dependent rim) whose axle is the z axis; the node named `name` is the tyre.
inline Node wheelZ(const std::string& name, float outerR, float innerR, float width, const Material& rubber,
            const Material& metal, Ops ops, Submission sub = Submission::BufferObject) {
    Node w = part(name, moved(tyreY(outerR, innerR, width, 36), R(90, kX)), rubber, std::move(ops), sub);
    w.add(part(name + "_rim", moved(rimY(innerR * 1.02f, width * 0.8f, 24), R(90, kX)), metal));
    return w;
}

// A flat ground in the xz plane at y = 0 facing up, n x n quads (GL_QUADS).
inline Mesh groundGrid(float x0, float x1, float z0, float z1, int n) {
    Mesh m;
    m.mode = Prim::Quads;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            const float xa = x0 + (x1 - x0) * i / n, xb = x0 + (x1 - x0) * (i + 1) / n;
            const float za = z0 + (z1 - z0) * j / n, zb = z0 + (z1 - z0) * (j + 1) / n;
            for (glm::vec2 p : {glm::vec2(xa, za), glm::vec2(xa, zb), glm::vec2(xb, zb), glm::vec2(xb, za)}) {
                m.positions.push_back({p.x, 0.0f, p.y, 1.0f});
                m.normals.push_back({0.0f, 1.0f, 0.0f});
            }
        }
    return m;
}
// Fraction of the loop at time t, in [0, 1).
inline double loopPhase(double t, double period) {
    double u = std::fmod(t / period, 1.0);
    return u < 0 ? u + 1.0 : u;
}
// Piecewise keyframes (u, value), u increasing from 0 to 1, eased (smoothstep) between keys.
inline double keyed(double u, const std::vector<std::pair<double, double>>& keys) {
    if (u <= keys.front().first) return keys.front().second;
    for (std::size_t i = 1; i < keys.size(); i++) {
        if (u <= keys[i].first) {
            const double k = (u - keys[i - 1].first) / (keys[i].first - keys[i - 1].first);
            return keys[i - 1].second + (keys[i].second - keys[i - 1].second) * k * k * (3.0 - 2.0 * k);
        }
    }
    return keys.back().second;
}

// A key light from the viewer's upper left front, a warm positional fill on the right, a cool rim.
inline std::vector<Light> lightsFor(glm::dvec3 eye, glm::dvec3 center, float fillDist) {
    const glm::dvec3 d = glm::normalize(glm::dvec3(eye.x - center.x, 0.0, eye.z - center.z));
    const glm::dvec3 left = glm::cross(d, glm::dvec3(0, 1, 0));
    const glm::dvec3 k = glm::normalize(d * 1.0 + left * 0.75 + glm::dvec3(0, 1.3, 0));
    Light key = gl0();
    key.position = {float(k.x), float(k.y), float(k.z), 0.0f};
    key.ambient = {0.12f, 0.12f, 0.12f, 1.0f};
    key.diffuse = {0.8f, 0.78f, 0.74f, 1.0f};
    key.specular = {0.7f, 0.7f, 0.7f, 1.0f};
    Light fill;
    fill.enabled = true;
    const glm::dvec3 f = center + (d - left * 0.9 + glm::dvec3(0, 0.6, 0)) * double(fillDist);
    fill.position = {float(f.x), float(f.y), float(f.z), 1.0f};
    fill.diffuse = {0.32f, 0.28f, 0.24f, 1.0f};
    fill.specular = {0.25f, 0.22f, 0.2f, 1.0f};
    Light rim;
    rim.enabled = true;
    const glm::dvec3 r = glm::normalize(-d + glm::dvec3(0, 0.8, 0));
    rim.position = {float(r.x), float(r.y), float(r.z), 0.0f};
    rim.diffuse = {0.18f, 0.2f, 0.26f, 1.0f};
    return {key, fill, rim};
}

}  // namespace lockstep::core::models::kit
