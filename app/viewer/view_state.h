// app/viewer/view_state.h — everything `lockstep view` controls, without a window.
//
// The window code (cmd_view.cpp) turns GLFW events into key names and calls key() / hold();
// scripts (script.h) call the same functions; frame() builds the Frame both backends draw.
// Nothing here includes a GL, Vulkan or window header, so the tests drive it directly.
//
// Frame = core::evaluate(scene, time, controls, w, h), then the viewer's changes:
//   projection  perspective: gluPerspective(fovy, w/h, near, far) of the scene's camera;
//               ortho: glOrtho(-h*a, h*a, -h, h, near, far) with h = tan(fovy/2) * distance to target;
//               zs: the manual's perspective with the eye at z = Zs (Zs = distance to the target):
//               glOrtho(-h*a, h*a, -h, h, 0, Zs); glMultMatrixd(P), P = {1,0,0,0, 0,1,0,0, 0,0,1,-1/Zs, 0,0,0,1},
//               h = tan(fovy/2) * Zs / 2 (the target plane keeps its size);
//   view        glLoadMatrixd(C), the camera matrix (camera.h); lights the scene fixes in the world
//               are specified under it (or, with lightBeforeLookAt, under the identity: they
//               then move with the camera), and blended draws are sorted again for the new eye;
//   state       lighting, each light, local viewer, two-sided, flat/smooth, culling, normalize
//               and transparency forced on or off for every draw when the user toggled them.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/viewer/camera.h"
#include "core/status.h"
#include "core/frame.h"
#include "core/scene.h"

namespace lockstep::app::viewer {

enum class Projection { Perspective, Ortho, Zs };
const char* projectionName(Projection p);  // "perspective", "ortho", "zs"

// One viewer key binding, for the help text, README and the tests.
struct Binding {
    std::string key;   // "J", "Ctrl+J", "Space", "1".."8", "F2" ...
    std::string what;  // "turn left about the camera's own y axis"
};

class ViewState {
public:
    explicit ViewState(core::Scene scene);
    // A conformance case (`lockstep view CASE.json`): its Frame as it is (projection, lights,
    // draws; no animation or controls), with the view replaced by [C] = the case's view matrix
    // so that the camera keys work; P (projection) does nothing.
    ViewState(const core::Frame& caseFrame, const std::string& name);

    const core::Scene& scene() const { return scene_; }
    core::Frame frame(int width, int height) const;

    // --- time ---
    double time = 0.0;      // seconds of the model's animation
    bool playing = true;
    double speed = 1.0;     // animation time per real second
    static constexpr double kStep = 1.0 / 30.0;  // one step (and one scripted frame) in seconds
    void advance(double dt) { if (playing) time += dt * speed; }

    // --- controls ---
    core::ControlValues controls;  // only the ones the user changed
    double control(const std::string& name) const;
    bool setControl(const std::string& name, double v);  // false: no such control (clamped to range)

    // --- camera ---
    CameraMatrix camera;
    glm::dvec3 target{0.0};  // the point the camera looked at first (orbit pivot)
    Projection projection = Projection::Perspective;
    void resetCamera();
    double moveStep() const;  // camera shift per key press: 1/20 of the start distance to the target
    static constexpr double kTurnStep = 5.0;  // degrees per key press

    // --- state toggles (nullopt: as the model says) ---
    std::optional<bool> lighting, localViewer, twoSide, flat, cull, normalize, transparency;
    std::array<std::optional<bool>, 8> lightOn;
    bool lightBeforeLookAt = false;  // tutor: world lights specified before gluLookAt (under identity)

    // A key press (a tap), named as in Binding::key; model control keys move their control by
    // rate * kStep. Returns false when the key means nothing here.
    bool key(const std::string& name);
    // A held key for `dt` seconds (only model control keys and camera keys repeat).
    bool hold(const std::string& name, double dt);
    // The model's control keys and the viewer's own keys, in that order.
    std::vector<Binding> bindings() const;

    // A one-line status for the window title / console.
    std::string status() const;

    // --- tutor: arguments dragged by hand, applied to every frame (script verbs `drag`, `swap`) ---
    // An argument of one of a node's own calls (its level of the chain, so every draw below the
    // node moves with it): `op` indexes the node's ops, `arg` the op's arguments (Op::v).
    struct OpEdit { std::string node; int op = 0, arg = 0; double value = 0; };
    // A material component of a drawn node (glMaterialfv on the front material): pname is
    // ambient, diffuse, specular, emission (component 0..3) or shininess (component 0).
    struct MaterialEdit { std::string node, pname; int component = 0; double value = 0; };
    // A light component: position, ambient, diffuse, specular (0..3), spot_direction (0..2).
    struct LightEdit { int light = 0; std::string pname; int component = 0; double value = 0; };
    std::vector<OpEdit> opEdits;
    std::vector<MaterialEdit> materialEdits;
    std::vector<LightEdit> lightEdits;
    // Nodes whose own level issues its glRotated before its glTranslated (or the other way round):
    // the first Translate and the first Rotate of the level trade places.
    std::vector<std::string> swapTranslateRotate;
    // Sets (or replaces) an edit. Errors name what does not exist in the current frame.
    core::Status dragOp(const std::string& node, int op, int arg, double value);
    core::Status dragMaterial(const std::string& node, const std::string& pname, int component, double value);
    core::Status dragLight(int light, const std::string& pname, int component, double value);
    void toggleSwap(const std::string& node);

private:
    core::Frame base(int width, int height) const;  // evaluate(), or the case's Frame
    core::Scene scene_;
    std::optional<core::Frame> case_;
    CameraMatrix start_;
    double distance_ = 1.0;
    bool cameraKey(const std::string& name, double amount);
    bool controlKey(const std::string& name, double dt);
};

// The viewer's own bindings (without the model's).
const std::vector<Binding>& viewerBindings();

}  // namespace lockstep::app::viewer
