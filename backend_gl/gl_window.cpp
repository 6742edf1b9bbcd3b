// backend_gl/gl_window.cpp — the window context's present: blit, read back, swap.
#include "backend_gl/gl_window.h"

#include <cstdio>
#include <cstring>
#include <vector>

#include "backend_gl/gl_api.h"

namespace lockstep::backend_gl {

using core::Status;

struct GlWindow::Fns {
    decltype(&::glGetIntegerv) getIntegerv = nullptr;
    PFNGLBINDFRAMEBUFFERPROC bindFramebuffer = nullptr;
    PFNGLBLITFRAMEBUFFERPROC blitFramebuffer = nullptr;
    decltype(&::glReadBuffer) readBuffer = nullptr;
    decltype(&::glReadPixels) readPixels = nullptr;
    decltype(&::glPixelStorei) pixelStorei = nullptr;
    decltype(&::glGetError) getError = nullptr;
    decltype(&::glGetString) getString = nullptr;
    decltype(&::glPushAttrib) pushAttrib = nullptr;
    decltype(&::glPopAttrib) popAttrib = nullptr;
    decltype(&::glDisable) disable = nullptr;
    decltype(&::glClearColor) clearColor = nullptr;
    decltype(&::glClear) clear = nullptr;
};

namespace {
template <class F>
Status load(GlContext* ctx, const char* name, F& f) {
    f = reinterpret_cast<F>(ctx->proc(name));
    if (!f) return Status::error(std::string("backend_gl: window: ") + name + " not found");
    return {};
}
}  // namespace

GlWindow::~GlWindow() = default;

Status GlWindow::create(const GlWindowTarget& target, std::unique_ptr<GlWindow>& window, std::unique_ptr<GlBackend>& backend) {
    if (!target.x11Display || !target.x11Window) return Status::error("backend_gl: window: no X11 display/window given");
    setGlWindowTarget(target);
    Status s = createGlBackend(GlDriver::Egl, backend);
    setGlWindowTarget({});
    LOCKSTEP_TRY(s);
    std::unique_ptr<GlWindow> w(new GlWindow);
    w->ctx_ = glWindowContext();
    if (!w->ctx_) return Status::error("backend_gl: window: the GL backend did not get the window context (an EGL context already existed?)");
    w->fn_ = std::make_unique<Fns>();
    Fns& f = *w->fn_;
    LOCKSTEP_TRY(load(w->ctx_, "glGetIntegerv", f.getIntegerv));
    LOCKSTEP_TRY(load(w->ctx_, "glBindFramebuffer", f.bindFramebuffer));
    LOCKSTEP_TRY(load(w->ctx_, "glBlitFramebuffer", f.blitFramebuffer));
    LOCKSTEP_TRY(load(w->ctx_, "glReadBuffer", f.readBuffer));
    LOCKSTEP_TRY(load(w->ctx_, "glReadPixels", f.readPixels));
    LOCKSTEP_TRY(load(w->ctx_, "glPixelStorei", f.pixelStorei));
    LOCKSTEP_TRY(load(w->ctx_, "glGetError", f.getError));
    LOCKSTEP_TRY(load(w->ctx_, "glGetString", f.getString));
    LOCKSTEP_TRY(load(w->ctx_, "glPushAttrib", f.pushAttrib));
    LOCKSTEP_TRY(load(w->ctx_, "glPopAttrib", f.popAttrib));
    LOCKSTEP_TRY(load(w->ctx_, "glDisable", f.disable));
    LOCKSTEP_TRY(load(w->ctx_, "glClearColor", f.clearColor));
    LOCKSTEP_TRY(load(w->ctx_, "glClear", f.clear));
    window = std::move(w);
    return {};
}

Status GlWindow::present(int w, int h, int winW, int winH, const std::function<void()>& overlay, core::Image* shot) {
    LOCKSTEP_TRY(ctx_->makeCurrent());
    Fns& f = *fn_;
    GLint fbo = 0;
    f.getIntegerv(GL_FRAMEBUFFER_BINDING, &fbo);  // the backend's target, bound by its draw()
    if (fbo == 0) return Status::error("backend_gl: window: present() before the backend drew a frame");
    f.bindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(fbo));
    f.bindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    if (w < winW || h < winH) {  // the rest of the window black (the back buffer is undefined after a swap)
        f.pushAttrib(GL_COLOR_BUFFER_BIT | GL_SCISSOR_BIT | GL_ENABLE_BIT);  // backend_gl's clear colour and scissor stay
        f.disable(GL_SCISSOR_TEST);
        f.clearColor(0, 0, 0, 1);
        f.clear(GL_COLOR_BUFFER_BIT);
        f.popAttrib();
    }
    f.blitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    if (overlay) overlay();  // into the back buffer (draw framebuffer 0), with this context current
    if (shot) {
        std::vector<std::uint8_t> rgba(std::size_t(winW) * winH * 4);
        f.bindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        f.readBuffer(GL_BACK);
        f.pixelStorei(GL_PACK_ALIGNMENT, 1);
        f.readPixels(0, 0, winW, winH, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
        shot->resize(winW, winH);
        const std::size_t row = std::size_t(winW) * 4;
        for (int y = 0; y < winH; y++) std::memcpy(&shot->rgba[std::size_t(y) * row], &rgba[std::size_t(winH - 1 - y) * row], row);
    }
    f.bindFramebuffer(GL_FRAMEBUFFER, GLuint(fbo));
    if (const GLenum e = f.getError(); e != GL_NO_ERROR) {
        char b[96];
        std::snprintf(b, sizeof b, "backend_gl: window: blit/read of %dx%d failed with GL error 0x%04X", w, h, unsigned(e));
        return Status::error(b);
    }
    return ctx_->swapBuffers();
}

std::string GlWindow::info() const {
    std::string s = ctx_->windowInfo();
    auto str = [&](GLenum e) { const char* p = reinterpret_cast<const char*>(fn_->getString(e)); return std::string(p ? p : "?"); };
    s += "GL_VENDOR " + str(GL_VENDOR) + "\nGL_RENDERER " + str(GL_RENDERER) + "\nGL_VERSION " + str(GL_VERSION) + "\n";
    return s;
}

}  // namespace lockstep::backend_gl
