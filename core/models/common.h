// core/models/common.h — the helpers every built-in model uses: a fixed-function material from
// colours, a self-lit one, a part (a node with a mesh, its material, ops and submission path), a
// group, a transformed copy of a mesh, transparency, a key and fill light pair, translation and
// rotation matrices. parts.h (models 2-8), basics.h (9-16) and
// kit.h (17-25) bring these into their namespaces and add the pieces their models share.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/geometry.h"
#include "core/scene.h"

namespace lockstep::core::models::common {

constexpr double kPi = 3.14159265358979323846;

// A lit material: ambient follows the diffuse colour (times ambientScale), specular and shininess
// give the finish; alpha < 1 for blended parts, emission for self-lit ones.
inline Material mat(glm::vec3 diffuse, glm::vec3 specular, float shininess, float ambientScale = 0.6f, float alpha = 1.0f,
                    glm::vec3 emission = {0, 0, 0}) {
    Material m;
    m.ambient = glm::vec4(diffuse * ambientScale, 1.0f);
    m.diffuse = glm::vec4(diffuse, alpha);
    m.specular = glm::vec4(specular, 1.0f);
    m.emission = glm::vec4(emission, 1.0f);
    m.shininess = shininess;
    return m;
}
// A self-lit material (lamps, screens, embers).
inline Material glow(glm::vec3 diffuse, glm::vec3 emission) { return mat(diffuse, {0.3f, 0.3f, 0.3f}, 20.0f, 0.3f, 1.0f, emission); }

inline Node group(std::string name, Ops ops = {}) {
    Node n;
    n.name = std::move(name);
    n.ops = std::move(ops);
    return n;
}
// A drawn part; its matrices may scale, so GL_NORMALIZE is on.
inline Node part(std::string name, Mesh mesh, const Material& m, Ops ops = {}, Submission sub = Submission::BufferObject) {
    Node n = group(std::move(name), std::move(ops));
    n.mesh = finish(std::move(mesh));
    n.front = m;
    n.submission = sub;
    n.state.normalize = true;
    return n;
}
// Transparent: blended, no depth writes (evaluate() sorts blended draws last, back to front).
inline Node& transparent(Node& n) {
    n.state.blend = true;
    n.state.depthMask = false;
    return n;
}

// A directional key light (GL_LIGHT0's white defaults with ambient 0.12) and a positional fill.
inline std::vector<Light> keyAndFill(glm::vec3 keyDirection, glm::vec3 keyDiffuse, glm::vec3 keySpecular, glm::vec3 fillPosition,
                                     glm::vec3 fillDiffuse, glm::vec3 fillSpecular) {
    Light key = gl0();
    key.position = glm::vec4(keyDirection, 0.0f);
    key.ambient = {0.12f, 0.12f, 0.12f, 1.0f};
    key.diffuse = glm::vec4(keyDiffuse, 1.0f);
    key.specular = glm::vec4(keySpecular, 1.0f);
    Light fill;
    fill.enabled = true;
    fill.position = glm::vec4(fillPosition, 1.0f);
    fill.diffuse = glm::vec4(fillDiffuse, 1.0f);
    fill.specular = glm::vec4(fillSpecular, 1.0f);
    return {key, fill};
}

inline glm::mat4 T(float x, float y, float z) { return glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)); }
inline glm::mat4 R(float deg, glm::vec3 axis) { return glm::rotate(glm::mat4(1.0f), glm::radians(deg), axis); }
inline glm::mat4 R(float deg, float x, float y, float z) { return R(deg, glm::vec3(x, y, z)); }
inline Mesh moved(Mesh m, const glm::mat4& xf) {
    geometry::transform(m, xf);
    return m;
}

}  // namespace lockstep::core::models::common
