// core/scene.h — what a model *is*: a node tree with materials, lights, a camera and controls.
//
// core::evaluate(scene, time, controls) turns it into a Frame. Animation, controls, dependent
// objects and transparency sorting are decided there, once, for both backends.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/frame.h"
#include "core/status.h"

namespace lockstep::core {

// A named degree of freedom a user (or the viewer, or a test) drives.
struct Control {
    std::string name;         // "sweep"
    std::string description;  // "head oscillation amplitude"
    std::string unit;         // "deg", "rpm", "m"
    double min = 0.0, max = 1.0, initial = 0.0;
    double rate = 1.0;        // units per second when a key is held
    std::string keyDown, keyUp;  // key names for the viewer, e.g. "Left" / "Right"
    double clamp(double v) const { return v != v ? initial : (v < min ? min : (v > max ? max : v)); }  // NaN: initial
};
using ControlValues = std::map<std::string, double>;

// What a driver sees while the frame is evaluated.
struct EvalContext {
    double time = 0.0;                       // seconds
    const std::vector<Control>* controls = nullptr;
    const ControlValues* values = nullptr;
    // The control's value: the user's value clamped to the range, else its initial value.
    double control(const std::string& name) const;
};

// Produces the animated part of a node's local transform for one moment.
using OpsDriver = std::function<Ops(const EvalContext&)>;

struct Node {
    std::string name;
    Ops ops;                          // static part of the local transform (applied first)
    OpsDriver animate;                // optional: ops appended after `ops` at evaluation time
    std::shared_ptr<const Mesh> mesh; // optional
    Material front, back;             // back: only with two-sided lighting; defaults to front
    bool separateBack = false;        // false: back = front
    RenderState state;
    Submission submission = Submission::BufferObject;
    std::shared_ptr<const Texture> texture;  // optional base-colour texture (Mesh::texcoords)
    TexEnv texEnv = TexEnv::Modulate;
    std::vector<Node> children;

    Node& add(Node child) { children.push_back(std::move(child)); return children.back(); }
};

struct Camera {  // gluPerspective(fovy, width/height, near, far) + gluLookAt(eye, center, up)
    double fovy = 35.0, zNear = 0.5, zFar = 50.0;
    // The file gave a horizontal field of view (3D Studio's): `fovy` holds it, and evaluate()
    // passes gluPerspective 2 atan(tan(fovy / 2) / aspect), the vertical angle for the target.
    bool horizontalFov = false;
    glm::dvec3 eye{0, 0, 5}, center{0, 0, 0}, up{0, 1, 0};
};

struct Scene {
    std::string name;         // "desk-fan"
    std::string description;  // one line
    Node root;
    Camera camera;
    // Optional: an animated camera (e.g. a 3DS target camera), evaluated instead of `camera`.
    std::function<Camera(const Scene&, const EvalContext&)> cameraDriver;
    LightModel lightModel;
    std::vector<Light> lights;  // at most 8; Light::modelview empty = specified in world space (after the view)
    glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
    std::vector<Control> controls;
    double duration = 10.0;     // seconds of the characteristic animation loop
};

// Checks user-given control values before they reach a Frame: an unknown name or a value that is
// not finite (NaN, infinity) is an error naming the control; a value outside [min, max] is
// clamped in `values` with a warning that says to what. (evaluate() clamps too, silently.)
Status checkControls(const Scene& scene, ControlValues& values, std::vector<std::string>& warnings);

// Builds the Frame of `scene` at `time` with `values` for its controls (clamped to their ranges).
// Lights with an empty modelview are placed in world space (specified under the view ops).
// Draws come in tree order; blended draws go last, sorted back to front by eye-space depth.
Frame evaluate(const Scene& scene, double time, const ControlValues& values = {}, int width = 512, int height = 512);

// World (camera-independent) transform of the named node at `time`: the product of the chain's
// ops from the root, in core's math. Returns false if no node has that name.
bool worldTransform(const Scene& scene, const std::string& node, double time, const ControlValues& values, Mat4& out);

}  // namespace lockstep::core
