// core/animation.h — keyframe clips (glTF / 3DS) and procedural drivers (the built-in models).
//
// A Node's animated transform comes from Node::animate (core/scene.h). Keyframed models bind a
// Clip to their nodes with bindClip(); procedural models write a lambda using the drivers below
// and the scene's controls. Everything is a pure function of time and controls: evaluation is
// deterministic.
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/math.h"

namespace lockstep::core {
struct Scene;
struct Node;
}

namespace lockstep::core::anim {

enum class Interp { Step, Linear, CubicSpline };
enum class Path { Translation, Rotation, Scale };

// One animated property of one node. Rotation values are quaternions (x, y, z, w), others use xyz.
// CubicSpline stores three values per key: in-tangent, value, out-tangent (glTF's layout).
struct Channel {
    std::string node;
    Path path = Path::Translation;
    Interp interp = Interp::Linear;
    std::vector<float> times;        // seconds, strictly increasing
    std::vector<glm::vec4> values;   // times.size() values (x3 for CubicSpline)

    // Value at time t (clamped to the first/last key outside the range). LINEAR rotations slerp
    // (shortest arc); CUBICSPLINE rotations are normalised after the Hermite blend, as glTF says.
    glm::vec4 sample(double t) const;
    double duration() const { return times.empty() ? 0.0 : times.back(); }
};

struct Clip {
    std::string name;
    std::vector<Channel> channels;
    double duration() const;
};

// Translation, rotation (quaternion) and scale of a node, glTF's TRS.
struct Trs {
    glm::vec3 t{0.0f};
    glm::quat r{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
    glm::vec3 s{1.0f};
};
// T * R * S as GL ops: glTranslated, glRotated (axis-angle of the quaternion; none for identity),
// glScaled (none for 1,1,1). Both backends then see the same ops.
Ops trsOps(const Trs& trs);

// Replaces the animate() of every node the clip names: the channels override the node's rest TRS
// (`rest` gives it per node name; nodes without an entry use identity) and loop every
// clip.duration() seconds when `loop` is set. Returns the names of channels whose node is missing.
std::vector<std::string> bindClip(Scene& scene, const Clip& clip, const std::vector<std::pair<std::string, Trs>>& rest, bool loop = true);

// --- procedural drivers: plain functions of time, for Node::animate lambdas ---

// value = start + rate * t
inline double constantRate(double t, double rate, double start = 0.0) { return start + rate * t; }
// centre + amplitude * sin(2 pi (t / period + phase))
double oscillate(double t, double amplitude, double period, double phase = 0.0, double centre = 0.0);
// Triangle wave from a to b and back, one round trip per period.
double pingPong(double t, double a, double b, double period);
// Like pingPong but eased (cosine), resting briefly at each end: doors, lids, drawers.
double easedPingPong(double t, double a, double b, double period);
// A point on a circle in the xz plane (y = 0), counter-clockwise seen from +y, one turn per period.
glm::dvec3 circle(double t, double radius, double period, double phase = 0.0);
// Heading in degrees about +y of the tangent of circle() at t (for a car following the track).
double circleHeading(double t, double period, double phase = 0.0);
// Rolling without slipping: wheel rotation in degrees for a distance travelled.
inline double rollAngle(double distance, double radius) { return -distance / radius * 180.0 / 3.14159265358979323846; }

}  // namespace lockstep::core::anim
