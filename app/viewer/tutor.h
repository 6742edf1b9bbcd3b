// app/viewer/tutor.h — the tutor panel (Dear ImGui), in the spirit of Nate Robins' OpenGL tutors.
//
// For the selected node it shows the GL calls the frame makes for it as code (projection,
// glLoadMatrixd(C), glLightfv(GL_LIGHTi, GL_POSITION, ...) under the modelview they are given
// in, glPushMatrix + the node chain's glTranslated / glRotated / glScaled, glMaterialfv ...),
// each numeric argument draggable with a one-line explanation, and beside it what Vulkan does for
// the same state (the modelview / normal matrix core computes, the eye-space light position in
// the uniform block, the pipeline key). Toggles swap the order of two calls (light position before
// or after gluLookAt; translate before or after rotate). Every change goes through ViewState's
// drag*/toggle* functions, so both backends get it in the same Frame.
//
// This file lays the panel out; ImGui's own backends (GLFW for input, OpenGL2 in the GL window,
// Vulkan in the presenter's swapchain) feed and draw it: app/viewer/tutor_window.h. No GL, Vulkan
// or window headers here.
#pragma once
#include <memory>
#include <string>

#include "app/viewer/view_state.h"
#include "core/image.h"

struct ImDrawData;
struct ImGuiContext;

namespace lockstep::app::viewer {

struct TutorInfo {
    std::string backend;                 // "gl", "vk", "split"
    std::string glRenderer, vkRenderer;  // empty when that backend is not running
    double glMs = 0, vkMs = 0;           // last frame's draw + readback (or present) time
    std::string agreement;               // split: the frame's agreement line
};

class Tutor {
public:
    Tutor();
    ~Tutor();
    Tutor(const Tutor&) = delete;
    Tutor& operator=(const Tutor&) = delete;

    // Lays out the panel for `frame` at window pixels x..x+w, 0..h (changes go to `state`) and ends
    // ImGui's frame. The platform and renderer backends' NewFrame come first (TutorWindow::newFrame).
    void layout(ViewState& state, const core::Frame& frame, const TutorInfo& info, int x, int w, int h);
    ImDrawData* drawData() const;  // what layout() made, for the renderer backend
    ImGuiContext* context() const;
    bool wantsMouse() const;  // the pointer is over a widget (don't orbit)
    int selected = -1;        // index into frame.draws; -1: the first node that has a glRotated of its own

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace lockstep::app::viewer
