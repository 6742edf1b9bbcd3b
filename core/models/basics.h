// core/models/basics.h — helpers shared by models 9–16: a material from colours, a part (a node
// with a mesh, material, ops and submission path), a transformed copy of a mesh, transparency.
#pragma once
#include <string>

#include <glm/glm.hpp>

#include "core/geometry.h"
#include "core/scene.h"

namespace lockstep::core::models::basics {

using namespace geometry;

inline Material mat(glm::vec3 d, glm::vec3 s, float sh, float amb = 0.6f, float alpha = 1.0f, glm::vec3 e = {0, 0, 0}) {
    Material m;
    m.ambient = glm::vec4(d * amb, 1.0f);
    m.diffuse = glm::vec4(d, alpha);
    m.specular = glm::vec4(s, 1.0f);
    m.emission = glm::vec4(e, 1.0f);
    m.shininess = sh;
    return m;
}

inline Node part(std::string name, Mesh mesh, const Material& m, Ops ops = {}, Submission sub = Submission::BufferObject) {
    Node n;
    n.name = std::move(name);
    n.mesh = finish(std::move(mesh));
    n.front = m;
    n.ops = std::move(ops);
    n.submission = sub;
    n.state.normalize = true;
    return n;
}

inline void transparent(Node& n) { n.state.blend = true; n.state.depthMask = false; }

inline Mesh moved(Mesh m, const glm::mat4& xf) { transform(m, xf); return m; }

}  // namespace lockstep::core::models::basics
