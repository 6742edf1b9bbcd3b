// core/models/parts.h — building blocks shared by models 2–8 on top of common.h: glass, boxes,
// rods and lights.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/animation.h"
#include "core/geometry.h"
#include "core/models/common.h"
#include "core/scene.h"

namespace lockstep::core::models::parts {

using namespace geometry;
using common::kPi, common::mat, common::glow, common::group, common::part, common::T, common::R, common::moved;

// Glass-like: drawn blended (alpha in the diffuse), see glassy().
inline Material glassMat(glm::vec3 diffuse, float alpha, float shininess = 100.0f) {
    Material m = mat(diffuse, {0.9f, 0.9f, 0.9f}, shininess, 0.4f);
    m.ambient.a = alpha;
    m.diffuse.a = alpha;
    return m;
}

// Transparent parts: blended, no depth writes (evaluate() sorts them last, back to front).
inline Node glassy(Node n) { return common::transparent(n); }

inline Mesh boxAt(glm::vec3 size, glm::vec3 centre, Prim mode = Prim::Triangles) { return moved(box(size, mode), T(centre.x, centre.y, centre.z)); }
inline void add(Mesh& into, const Mesh& m) { append(into, m); }
// Joins two non-indexed meshes of the same list mode (Quads, Triangles) without expanding them.
inline void concat(Mesh& into, const Mesh& m) {
    if (into.positions.empty()) { into = m; into.id = 0; return; }
    into.positions.insert(into.positions.end(), m.positions.begin(), m.positions.end());
    into.normals.insert(into.normals.end(), m.normals.begin(), m.normals.end());
}
// A round rod (cylinder) from a to b.
inline Mesh rod(glm::vec3 a, glm::vec3 b, float r, int segments = 8, bool caps = true) {
    const glm::vec3 d = b - a;
    const float len = glm::length(d);
    Mesh m = cylinder(r, len, segments, caps, true);
    const glm::vec3 y(0, 1, 0), dir = d / len;
    const glm::vec3 axis = glm::cross(y, dir);
    const float s = glm::length(axis), c = glm::dot(y, dir);
    glm::mat4 rot(1.0f);
    if (s > 1e-6f) rot = glm::rotate(glm::mat4(1.0f), std::atan2(s, c), axis / s);
    else if (c < 0) rot = R(180, 1, 0, 0);
    transform(m, T(a.x, a.y, a.z) * rot);
    return m;
}

// 0 -> 1 -> 0 within [t0, t0 + len) of a loop of `period`, resting at both ends; 0 elsewhere
// (a door or drawer that opens and closes once per loop).
inline double window(double t, double t0, double len, double period) {
    double u = std::fmod(t, period);
    if (u < 0) u += period;
    if (u < t0 || u >= t0 + len) return 0.0;
    return anim::easedPingPong(u - t0, 0.0, 1.0, len);
}

// Key light: directional, world-fixed, from the front-left-top; fill: positional, warm, right.
inline Light keyLight(glm::vec3 dir = {-0.5f, 1.0f, 0.8f}) {
    Light l = gl0();
    l.position = glm::vec4(dir, 0.0f);
    l.ambient = {0.1f, 0.1f, 0.1f, 1.0f};
    l.diffuse = {0.78f, 0.78f, 0.74f, 1.0f};
    l.specular = {0.6f, 0.6f, 0.6f, 1.0f};
    return l;
}
inline Light fillLight(glm::vec3 pos, float k = 1.0f) {
    Light l;
    l.enabled = true;
    l.position = glm::vec4(pos, 1.0f);
    l.diffuse = glm::vec4(0.35f * k, 0.3f * k, 0.24f * k, 1.0f);
    l.specular = glm::vec4(0.25f * k, 0.22f * k, 0.2f * k, 1.0f);
    return l;
}

}  // namespace lockstep::core::models::parts
