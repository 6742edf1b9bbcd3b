// backend_gl/gl_context.h — GL contexts without a window: OSMesa, or EGL surfaceless.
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
#pragma once
#include <memory>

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
};

// Loads the driver's libraries (once per process), creates a context and makes it current.
core::Status createGlContext(GlDriver driver, std::unique_ptr<GlContext>& out);

}  // namespace lockstep::backend_gl
