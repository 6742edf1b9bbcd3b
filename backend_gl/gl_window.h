// backend_gl/gl_window.h — backend_gl drawing into an X11 window (`lockstep view --backend gl`).
//
// The window itself belongs to the caller (GLFW with GLFW_CLIENT_API = GLFW_NO_API, so GLFW loads
// no GL library); this file gives it the manual's §1 GL set-up through EGL on the X11 platform
// (gl_context.h: double-buffered RGBA8, 24-bit depth, 8-bit stencil, eglSwapInterval(1)) and a
// GlBackend of driver 'egl' whose context is that window context. The backend still draws into
// its own FBO with the very calls of gl_backend.h; present() then copies the FBO to the window:
//   glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo); glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
//   glBlitFramebuffer(0,0,w,h, 0,0,w,h, GL_COLOR_BUFFER_BIT, GL_NEAREST); [read the back buffer]
//   eglSwapBuffers
// so the window shows exactly the pixels an offscreen render of the same Frame reads back.
// One GL driver per process: this is the 'egl' driver, so it cannot share a process with OSMesa.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "backend_gl/gl_backend.h"
#include "backend_gl/gl_context.h"
#include "core/image.h"
#include "core/status.h"

namespace lockstep::backend_gl {

class GlWindow {
public:
    // Creates the window context for `target` and a backend that draws with it.
    static core::Status create(const GlWindowTarget& target, std::unique_ptr<GlWindow>& window, std::unique_ptr<GlBackend>& backend);
    ~GlWindow();

    // After backend->draw() of a w x h frame: the rest of the winW x winH back buffer black, the
    // frame blitted to its lower-left corner; then `overlay` (optional: the tutor panel, drawn by
    // ImGui's OpenGL2 backend, which saves and restores the state it changes) draws into the back
    // buffer with this context current; read the whole back buffer into `shot` when not null
    // (colour only, rows top to bottom); swap.
    core::Status present(int w, int h, int winW, int winH, const std::function<void()>& overlay, core::Image* shot);
    // §1 as set up: the EGL lines of GlContext::windowInfo plus GL_VENDOR / RENDERER / VERSION
    // and the number of GL extensions.
    std::string info() const;

    struct Fns;
private:
    GlWindow() = default;
    GlContext* ctx_ = nullptr;
    std::unique_ptr<Fns> fn_;
};

}  // namespace lockstep::backend_gl
