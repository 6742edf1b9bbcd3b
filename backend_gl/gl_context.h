// backend_gl/gl_context.h — GL contexts: OSMesa, EGL surfaceless, or EGL on an X11 window.
//
// One GL implementation per process. libGLU.so.1 is linked against glvnd's libOpenGL.so.0, while
// libOSMesa.so.8 exports its own gl* symbols; GLU's gl* references are bound once, when GLU is
// loaded. So the first context decides for the whole process:
//   OSMesa (drivers osmesa, softpipe): dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL), then
//     libGLU.so.1, whose gl* references then bind to OSMesa;
//   EGL (drivers egl, zink): dlopen("libEGL.so.1"), then libGLU.so.1, which goes through glvnd
//     to whichever EGL context is current.
// The libraries stay loaded for the life of the process (never dlclosed; the EGL display is
// never terminated, other contexts of the process may share it). Asking for a different driver
// afterwards is an error that says why — also between osmesa and softpipe (GALLIUM_DRIVER is read
// once, when OSMesa creates its screen) and between egl and zink (the driver is chosen once, when
// the display is initialised). The environment is set before loading, process-wide:
//   softpipe: GALLIUM_DRIVER=softpipe;  zink: MESA_LOADER_DRIVER_OVERRIDE=zink, LIBGL_ALWAYS_SOFTWARE=1.
// (setenv is not thread-safe: create the first GL backend before starting other threads.)
//
// Window contexts (`lockstep view --backend gl`, see gl_window.h): after setGlWindowTarget(), the
// next EGL context the process creates is made on the X11 platform display
// (eglGetPlatformDisplayEXT(EGL_PLATFORM_X11_KHR)) with a window surface of the manual's §1
// pixel format (window-drawable, OpenGL, double-buffered RGBA8, 24-bit depth, 8-bit stencil),
// made current with that surface, and eglSwapInterval(1) is asked for. It is still the 'egl'
// driver (libEGL.so.1 + glvnd), so the one-library-per-process rule is unchanged; the backend's
// FBO is blitted to the window's back buffer by gl_window.cpp.
#pragma once
#include <memory>
#include <string>

#include "backend_gl/gl_backend.h"
#include "core/status.h"

namespace lockstep::backend_gl {

class GlContext {
public:
    virtual ~GlContext() = default;
    // Makes this context current on the calling thread (a no-op when it already is).
    virtual core::Status makeCurrent() = 0;
    // gl* entry point by name (OSMesaGetProcAddress / eglGetProcAddress); null when unknown.
    virtual void* proc(const char* name) const = 0;
    // dlopen handle of libGLU.so.1, bound to this context's implementation.
    virtual void* glu() const = 0;
    // Window contexts only: eglSwapBuffers; an error for the offscreen kinds.
    virtual core::Status swapBuffers() { return core::Status::error("backend_gl: swapBuffers on a context without a window"); }
    // Window contexts only: what the §1 set-up got, one "name value" per line (EGL version,
    // vendor, client APIs, the config's sizes, swap interval); empty for the offscreen kinds.
    virtual std::string windowInfo() const { return {}; }

    // Where the context's own calls (OSMesa* / egl*: creation, eglGetProcAddress, the
    // eglGetCurrentContext check of makeCurrent) are recorded; null records nothing. Not owned.
    core::Trace* trace = nullptr;
};

struct GlWindowTarget {
    void* x11Display = nullptr;      // Display*
    unsigned long x11Window = 0;     // Window (an XID)
};
// The window the next EGL context is created for (cleared when that context is made). Not
// thread-safe; call it before createGlBackend(GlDriver::Egl).
void setGlWindowTarget(const GlWindowTarget& target);
// The live window context of the process (the last one made), or null.
GlContext* glWindowContext();

// Loads the driver's libraries (once per process), creates a context and makes it current,
// recording the offscreen context's creation calls into `trace` when one is given.
core::Status createGlContext(GlDriver driver, std::unique_ptr<GlContext>& out, core::Trace* trace = nullptr);

}  // namespace lockstep::backend_gl
