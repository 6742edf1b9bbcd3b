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
    decltype(&::glDrawPixels) drawPixels = nullptr;
    PFNGLWINDOWPOS2IPROC windowPos2i = nullptr;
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
    LOCKSTEP_TRY(load(w->ctx_, "glDrawPixels", f.drawPixels));
    LOCKSTEP_TRY(load(w->ctx_, "glWindowPos2i", f.windowPos2i));
    window = std::move(w);
    return {};
}

Status GlWindow::present(int w, int h, int winW, int winH, const core::Image* overlay, int overlayX, core::Image* shot) {
    LOCKSTEP_TRY(ctx_->makeCurrent());
    Fns& f = *fn_;
    GLint fbo = 0;
    f.getIntegerv(GL_FRAMEBUFFER_BINDING, &fbo);  // the backend's target, bound by its draw()
    if (fbo == 0) return Status::error("backend_gl: window: present() before the backend drew a frame");
    f.bindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(fbo));
    f.bindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    f.blitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    if (overlay && overlay->width > 0 && overlay->height > 0) {
        const int ow = overlay->width, oh = overlay->height;
        std::vector<std::uint8_t> flipped(std::size_t(ow) * oh * 4);  // glDrawPixels goes bottom to top
        const std::size_t row = std::size_t(ow) * 4;
        for (int y = 0; y < oh; y++) std::memcpy(&flipped[std::size_t(y) * row], &overlay->rgba[std::size_t(oh - 1 - y) * row], row);
        f.pushAttrib(GL_ALL_ATTRIB_BITS);
        for (GLenum cap : {GL_DEPTH_TEST, GL_BLEND, GL_ALPHA_TEST, GL_TEXTURE_2D, GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_FOG})
            f.disable(cap);
        f.pixelStorei(GL_UNPACK_ALIGNMENT, 1);
        f.windowPos2i(overlayX, winH - oh);
        f.drawPixels(ow, oh, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
        f.popAttrib();
    }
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
