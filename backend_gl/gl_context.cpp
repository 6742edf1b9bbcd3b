// backend_gl/gl_context.cpp — OSMesa and EGL surfaceless contexts, loaded with dlopen.
#include "backend_gl/gl_context.h"

#include <dlfcn.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

namespace lockstep::backend_gl {
namespace {

using core::Status;

enum class Kind { OSMesa, Egl };

Kind kindOf(GlDriver d) { return d == GlDriver::OSMesa || d == GlDriver::Softpipe ? Kind::OSMesa : Kind::Egl; }

// The one-per-process record of what has been loaded.
struct Loaded {
    bool loaded = false;
    GlDriver driver = GlDriver::OSMesa;
    void* gl = nullptr;   // libOSMesa.so.8 or libEGL.so.1
    void* glu = nullptr;  // libGLU.so.1
};

std::mutex& loadedMutex() {
    static std::mutex m;
    return m;
}
Loaded& loadedRecord() {
    static Loaded l;
    return l;
}

std::string dlerr() {
    const char* e = dlerror();
    return e ? e : "unknown dlopen error";
}

bool isLoaded(const char* lib) {
    void* h = dlopen(lib, RTLD_NOW | RTLD_NOLOAD);
    if (h) dlclose(h);  // drops only the reference RTLD_NOLOAD just took
    return h != nullptr;
}

Status conflict(GlDriver want, GlDriver have) {
    std::string why;
    if (kindOf(want) != kindOf(have))
        why = "libGLU.so.1's gl* references are bound to " +
              std::string(kindOf(have) == Kind::OSMesa ? "libOSMesa.so.8" : "glvnd's libOpenGL.so.0 (EGL)") +
              ", and OSMesa and glvnd cannot both serve GL calls in one process";
    else if (kindOf(want) == Kind::OSMesa)
        why = "OSMesa reads GALLIUM_DRIVER once, when it creates its screen";
    else
        why = "Mesa's EGL chooses its driver (MESA_LOADER_DRIVER_OVERRIDE) once, when the display is initialised";
    return Status::error(std::string("backend_gl: cannot create a '") + glDriverName(want) + "' context: this process already loaded the '" +
                         glDriverName(have) + "' GL driver; " + why + ". Use one GL driver per process.");
}

// Loads the driver's libraries once per process; fills `out` with the handles.
Status loadLibraries(GlDriver driver, Loaded& out) {
    std::lock_guard<std::mutex> lock(loadedMutex());
    Loaded& rec = loadedRecord();
    if (rec.loaded) {
        if (rec.driver != driver) return conflict(driver, rec.driver);
        out = rec;
        return {};
    }
    const char* name = glDriverName(driver);
    if (kindOf(driver) == Kind::OSMesa) {
        if (isLoaded("libGLU.so.1") || isLoaded("libOpenGL.so.0") || isLoaded("libGL.so.1"))
            return Status::error(std::string("backend_gl: cannot create an '") + name +
                                 "' context: libGLU/libOpenGL/libGL is already loaded in this process (linked or opened by "
                                 "someone else), so GLU would not call OSMesa. Do not link GL libraries with lockstep_gl.");
        if (driver == GlDriver::Softpipe) setenv("GALLIUM_DRIVER", "softpipe", 1);
        dlerror();
        void* gl = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL);
        if (!gl) return Status::error(std::string("backend_gl: ") + name + ": dlopen(libOSMesa.so.8) failed: " + dlerr());
        rec.loaded = true;  // OSMesa is in the process now, whatever happens next
        rec.driver = driver;
        rec.gl = gl;
    } else {
        if (isLoaded("libOSMesa.so.8"))
            return Status::error(std::string("backend_gl: cannot create an '") + name +
                                 "' context: libOSMesa.so.8 is already loaded in this process and exports the gl* symbols GLU would bind to.");
        if (driver == GlDriver::Zink) {
            setenv("MESA_LOADER_DRIVER_OVERRIDE", "zink", 1);
            setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
        }
        dlerror();
        void* gl = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
        if (!gl) return Status::error(std::string("backend_gl: ") + name + ": dlopen(libEGL.so.1) failed: " + dlerr());
        rec.loaded = true;
        rec.driver = driver;
        rec.gl = gl;
    }
    dlerror();
    rec.glu = dlopen("libGLU.so.1", RTLD_NOW | RTLD_LOCAL);
    if (!rec.glu) return Status::error(std::string("backend_gl: ") + name + ": dlopen(libGLU.so.1) failed: " + dlerr());
    out = rec;
    return {};
}

template <class F>
Status sym(void* lib, const char* libName, const char* name, F& f) {
    f = reinterpret_cast<F>(dlsym(lib, name));
    if (!f) return Status::error(std::string("backend_gl: ") + name + " not found in " + libName);
    return {};
}

// Records one context call (no-op without a trace).
void note(core::Trace* t, std::string text, std::string result = {}) {
    if (t) t->add(std::move(text), std::move(result));
}
std::string quoted(const char* s) { return s ? "\"" + std::string(s) + "\"" : "NULL"; }
const char* eglBool(EGLBoolean b) { return b ? "EGL_TRUE" : "EGL_FALSE"; }

bool hasWord(const char* list, const char* word) {
    if (!list) return false;
    const std::size_t n = std::strlen(word);
    for (const char* p = list; (p = std::strstr(p, word)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// --- OSMesa -------------------------------------------------------------------------------------

class OsMesaContext final : public GlContext {
public:
    Status init(const Loaded& libs) {
        glu_ = libs.glu;
        LOCKSTEP_TRY(sym(libs.gl, "libOSMesa.so.8", "OSMesaCreateContextExt", create_));
        LOCKSTEP_TRY(sym(libs.gl, "libOSMesa.so.8", "OSMesaMakeCurrent", makeCurrent_));
        LOCKSTEP_TRY(sym(libs.gl, "libOSMesa.so.8", "OSMesaGetCurrentContext", current_));
        LOCKSTEP_TRY(sym(libs.gl, "libOSMesa.so.8", "OSMesaDestroyContext", destroy_));
        LOCKSTEP_TRY(sym(libs.gl, "libOSMesa.so.8", "OSMesaGetProcAddress", getProc_));
        lib_ = libs.gl;
        ctx_ = create_(OSMESA_RGBA, 24, 8, 0, nullptr);
        note(trace, "OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL)", ctx_ ? "OSMesaContext" : "NULL");
        if (!ctx_) return Status::error("backend_gl: OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL) failed");
        dummy_.assign(std::size_t(kDummy) * kDummy * 4, 0);
        return makeCurrent();
    }
    ~OsMesaContext() override {
        if (ctx_) destroy_(ctx_);
    }
    Status makeCurrent() override {
        const OSMesaContext cur = current_();
        note(trace, "OSMesaGetCurrentContext()", cur == ctx_ ? "this context" : cur ? "another context" : "NULL");
        if (cur == ctx_) return {};
        const GLboolean ok = makeCurrent_(ctx_, dummy_.data(), GL_UNSIGNED_BYTE, kDummy, kDummy);
        note(trace, "OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, " + std::to_string(kDummy) + ", " + std::to_string(kDummy) + ")",
             ok ? "GL_TRUE" : "GL_FALSE");
        if (!ok) return Status::error("backend_gl: OSMesaMakeCurrent failed");
        return {};
    }
    void* proc(const char* name) const override {
        void* p = reinterpret_cast<void*>(getProc_(name));
        note(trace, "OSMesaGetProcAddress(" + quoted(name) + ")", p ? "non-null" : "NULL");
        return p ? p : dlsym(lib_, name);
    }
    void* glu() const override { return glu_; }

private:
    static constexpr int kDummy = 16;  // OSMesa needs a buffer; images come from the FBO
    decltype(&::OSMesaCreateContextExt) create_ = nullptr;
    decltype(&::OSMesaMakeCurrent) makeCurrent_ = nullptr;
    decltype(&::OSMesaGetCurrentContext) current_ = nullptr;
    decltype(&::OSMesaDestroyContext) destroy_ = nullptr;
    decltype(&::OSMesaGetProcAddress) getProc_ = nullptr;
    void* lib_ = nullptr;
    void* glu_ = nullptr;
    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> dummy_;
};

GlWindowTarget& pendingWindow() {
    static GlWindowTarget t;
    return t;
}
GlContext*& liveWindowContext() {
    static GlContext* c = nullptr;
    return c;
}

// --- EGL surfaceless, or on an X11 window ------------------------------------------------------------------------------

class EglContext final : public GlContext {
public:
    Status init(const Loaded& libs) {
        glu_ = libs.glu;
        const char* L = "libEGL.so.1";
        LOCKSTEP_TRY(sym(libs.gl, L, "eglGetProcAddress", getProc_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglGetError", getError_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglQueryString", queryString_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglGetDisplay", getDisplay_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglInitialize", initialize_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglBindAPI", bindApi_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglChooseConfig", chooseConfig_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglCreateContext", createContext_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglDestroyContext", destroyContext_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglMakeCurrent", makeCurrent_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglGetCurrentContext", currentContext_));
        window_ = pendingWindow();
        pendingWindow() = {};
        if (window_.x11Display) return initWindow(L, libs);

        // Display: surfaceless platform when the client extension is there, else the default display.
        const char* clientExt = queryString_(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        note(trace, "eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)", quoted(clientExt));
        std::string tried;
        if (hasWord(clientExt, "EGL_MESA_platform_surfaceless")) {
            auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(proc("eglGetPlatformDisplayEXT"));
            if (getPlatformDisplay) {
                dpy_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
                note(trace, "eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL)",
                     dpy_ == EGL_NO_DISPLAY ? "EGL_NO_DISPLAY" : "EGLDisplay");
                if (dpy_ != EGL_NO_DISPLAY && !initialize(dpy_)) {
                    tried = "surfaceless display: eglInitialize failed (" + eglError() + "); ";
                    dpy_ = EGL_NO_DISPLAY;
                }
            }
        } else {
            tried = "EGL_MESA_platform_surfaceless not offered; ";
        }
        if (dpy_ == EGL_NO_DISPLAY) {
            dpy_ = getDisplay_(EGL_DEFAULT_DISPLAY);
            note(trace, "eglGetDisplay(EGL_DEFAULT_DISPLAY)", dpy_ == EGL_NO_DISPLAY ? "EGL_NO_DISPLAY" : "EGLDisplay");
            if (dpy_ == EGL_NO_DISPLAY || !initialize(dpy_))
                return Status::error("backend_gl: EGL: no display (" + tried + "EGL_DEFAULT_DISPLAY: " + eglError() + ")");
        }
        const char* ext = queryString_(dpy_, EGL_EXTENSIONS);
        note(trace, "eglQueryString(dpy, EGL_EXTENSIONS)", quoted(ext));
        if (!hasWord(ext, "EGL_KHR_surfaceless_context"))
            return Status::error("backend_gl: EGL: EGL_KHR_surfaceless_context is missing; cannot make a context current without a surface");
        const EGLBoolean bound = bindApi_(EGL_OPENGL_API);
        note(trace, "eglBindAPI(EGL_OPENGL_API)", eglBool(bound));
        if (!bound) return Status::error("backend_gl: EGL: eglBindAPI(EGL_OPENGL_API) failed: " + eglError());

        // The config matters only for a default framebuffer, which is never used.
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig config = EGL_NO_CONFIG_KHR;
        EGLint count = 0;
        const EGLBoolean chose = chooseConfig_(dpy_, configAttribs, &config, 1, &count);
        note(trace, "eglChooseConfig(dpy, {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE}, &config, 1, &count)",
             std::string(eglBool(chose)) + ", count " + std::to_string(count));
        if (!chose || count < 1) {
            if (!hasWord(ext, "EGL_KHR_no_config_context"))
                return Status::error("backend_gl: EGL: no config with EGL_OPENGL_BIT: " + eglError());
            config = EGL_NO_CONFIG_KHR;
        }
        const bool createContext = (major_ > 1 || minor_ >= 5) || hasWord(ext, "EGL_KHR_create_context");
        const EGLint compat[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
        const EGLint none[] = {EGL_NONE};
        const std::string configText = config == EGL_NO_CONFIG_KHR ? "EGL_NO_CONFIG_KHR" : "config";
        const std::string compatText = "{EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE}";
        ctx_ = createContext_(dpy_, config, EGL_NO_CONTEXT, createContext ? compat : none);
        note(trace, "eglCreateContext(dpy, " + configText + ", EGL_NO_CONTEXT, " + (createContext ? compatText : "{EGL_NONE}") + ")",
             ctx_ == EGL_NO_CONTEXT ? "EGL_NO_CONTEXT" : "EGLContext");
        if (ctx_ == EGL_NO_CONTEXT && createContext) {
            ctx_ = createContext_(dpy_, config, EGL_NO_CONTEXT, none);
            note(trace, "eglCreateContext(dpy, " + configText + ", EGL_NO_CONTEXT, {EGL_NONE})", ctx_ == EGL_NO_CONTEXT ? "EGL_NO_CONTEXT" : "EGLContext");
        }
        if (ctx_ == EGL_NO_CONTEXT) return Status::error("backend_gl: EGL: eglCreateContext (desktop GL, compatibility) failed: " + eglError());
        return makeCurrent();
    }
    ~EglContext() override {
        if (ctx_ != EGL_NO_CONTEXT) {
            if (currentContext_() == ctx_) makeCurrent_(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            destroyContext_(dpy_, ctx_);
        }
        if (surface_ != EGL_NO_SURFACE) destroySurface_(dpy_, surface_);
        if (liveWindowContext() == this) liveWindowContext() = nullptr;
    }
    Status makeCurrent() override {
        const EGLContext cur = currentContext_();
        note(trace, "eglGetCurrentContext()", cur == ctx_ ? "this context" : cur == EGL_NO_CONTEXT ? "EGL_NO_CONTEXT" : "another context");
        if (cur == ctx_) return {};
        const EGLBoolean made = makeCurrent_(dpy_, surface_, surface_, ctx_);
        const std::string surf = surface_ == EGL_NO_SURFACE ? "EGL_NO_SURFACE" : "surface";
        note(trace, "eglMakeCurrent(dpy, " + surf + ", " + surf + ", ctx)", eglBool(made));
        if (!made)
            return Status::error(std::string("backend_gl: EGL: eglMakeCurrent(") + (surface_ == EGL_NO_SURFACE ? "EGL_NO_SURFACE" : "window surface") +
                                 ") failed: " + eglError());
        return {};
    }
    Status swapBuffers() override {
        if (surface_ == EGL_NO_SURFACE) return GlContext::swapBuffers();
        if (!swap_(dpy_, surface_)) return Status::error("backend_gl: EGL: eglSwapBuffers failed: " + eglError());
        return {};
    }
    std::string windowInfo() const override { return info_; }
    void* proc(const char* name) const override {
        void* p = reinterpret_cast<void*>(getProc_(name));
        note(trace, "eglGetProcAddress(" + quoted(name) + ")", p ? "non-null" : "NULL");
        return p;
    }
    void* glu() const override { return glu_; }

private:
    // The §1 set-up on an X11 window: pixel format, context, make current, swap interval.
    Status initWindow(const char* L, const Loaded& libs) {
        (void)libs;
        LOCKSTEP_TRY(sym(libs.gl, L, "eglCreateWindowSurface", createWindowSurface_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglDestroySurface", destroySurface_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglSwapBuffers", swap_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglSwapInterval", swapInterval_));
        LOCKSTEP_TRY(sym(libs.gl, L, "eglGetConfigAttrib", getConfigAttrib_));
        const char* clientExt = queryString_(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!hasWord(clientExt, "EGL_EXT_platform_x11") && !hasWord(clientExt, "EGL_KHR_platform_x11"))
            return Status::error("backend_gl: EGL: neither EGL_EXT_platform_x11 nor EGL_KHR_platform_x11 is offered; cannot draw into an X11 window");
        auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(getProc_("eglGetPlatformDisplayEXT"));
        if (!getPlatformDisplay) return Status::error("backend_gl: EGL: eglGetPlatformDisplayEXT not found");
        dpy_ = getPlatformDisplay(EGL_PLATFORM_X11_KHR, window_.x11Display, nullptr);
        if (dpy_ == EGL_NO_DISPLAY || !initialize_(dpy_, &major_, &minor_))
            return Status::error("backend_gl: EGL: X11 display: eglInitialize failed: " + eglError());
        if (!bindApi_(EGL_OPENGL_API)) return Status::error("backend_gl: EGL: eglBindAPI(EGL_OPENGL_API) failed: " + eglError());
        // §1: window-drawable, GL-capable, RGBA8, 24-bit depth, 8-bit stencil (EGL window surfaces are double-buffered).
        const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8,
                                  EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 0, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!chooseConfig_(dpy_, attribs, &config, 1, &count) || count < 1)
            return Status::error("backend_gl: EGL: no window config with RGBA8, 24-bit depth and 8-bit stencil: " + eglError());
        const EGLint surfAttribs[] = {EGL_RENDER_BUFFER, EGL_BACK_BUFFER, EGL_NONE};
        surface_ = createWindowSurface_(dpy_, config, EGLNativeWindowType(window_.x11Window), surfAttribs);
        if (surface_ == EGL_NO_SURFACE) return Status::error("backend_gl: EGL: eglCreateWindowSurface failed: " + eglError());
        const EGLint none[] = {EGL_NONE};
        ctx_ = createContext_(dpy_, config, EGL_NO_CONTEXT, none);  // no attributes: the compatibility profile
        if (ctx_ == EGL_NO_CONTEXT) return Status::error("backend_gl: EGL: eglCreateContext (window, desktop GL) failed: " + eglError());
        LOCKSTEP_TRY(makeCurrent());
        const bool swapOk = swapInterval_(dpy_, 1);
        EGLint v[8] = {};
        const EGLint names[] = {EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_ALPHA_SIZE, EGL_DEPTH_SIZE, EGL_STENCIL_SIZE,
                                EGL_MIN_SWAP_INTERVAL, EGL_MAX_SWAP_INTERVAL};
        for (int i = 0; i < 8; i++) getConfigAttrib_(dpy_, config, names[i], &v[i]);
        char b[512];
        std::snprintf(b, sizeof b,
                      "EGL %d.%d (X11 platform)\nEGL vendor %s\nEGL client APIs %s\npixel format R%dG%dB%dA%d, depth %d, stencil %d, double-buffered\n"
                      "swap interval 1 %s (config allows %d..%d)\n",
                      int(major_), int(minor_), queryString_(dpy_, EGL_VENDOR), queryString_(dpy_, EGL_CLIENT_APIS), v[0], v[1], v[2], v[3],
                      v[4], v[5], swapOk ? "set" : "refused", v[6], v[7]);
        info_ = b;
        liveWindowContext() = this;
        return {};
    }
    bool initialize(EGLDisplay d) {
        const EGLBoolean ok = initialize_(d, &major_, &minor_);
        note(trace, "eglInitialize(dpy, &major, &minor)", std::string(eglBool(ok)) + (ok ? " (" + std::to_string(major_) + "." + std::to_string(minor_) + ")" : ""));
        return ok;
    }
    std::string eglError() const {
        char b[32];
        const EGLint e = getError_();
        std::snprintf(b, sizeof b, "EGL error 0x%04X", unsigned(e));
        note(trace, "eglGetError()", b + 10);
        return b;
    }
    decltype(&::eglGetProcAddress) getProc_ = nullptr;
    decltype(&::eglGetError) getError_ = nullptr;
    decltype(&::eglQueryString) queryString_ = nullptr;
    decltype(&::eglGetDisplay) getDisplay_ = nullptr;
    decltype(&::eglInitialize) initialize_ = nullptr;
    decltype(&::eglBindAPI) bindApi_ = nullptr;
    decltype(&::eglChooseConfig) chooseConfig_ = nullptr;
    decltype(&::eglCreateContext) createContext_ = nullptr;
    decltype(&::eglDestroyContext) destroyContext_ = nullptr;
    decltype(&::eglMakeCurrent) makeCurrent_ = nullptr;
    decltype(&::eglGetCurrentContext) currentContext_ = nullptr;
    decltype(&::eglCreateWindowSurface) createWindowSurface_ = nullptr;
    decltype(&::eglDestroySurface) destroySurface_ = nullptr;
    decltype(&::eglSwapBuffers) swap_ = nullptr;
    decltype(&::eglSwapInterval) swapInterval_ = nullptr;
    decltype(&::eglGetConfigAttrib) getConfigAttrib_ = nullptr;
    GlWindowTarget window_;
    EGLSurface surface_ = EGL_NO_SURFACE;
    std::string info_;
    void* glu_ = nullptr;
    EGLDisplay dpy_ = EGL_NO_DISPLAY;
    EGLContext ctx_ = EGL_NO_CONTEXT;
    EGLint major_ = 0, minor_ = 0;
};

}  // namespace

void setGlWindowTarget(const GlWindowTarget& target) { pendingWindow() = target; }
GlContext* glWindowContext() { return liveWindowContext(); }

Status createGlContext(GlDriver driver, std::unique_ptr<GlContext>& out, core::Trace* trace) {
    Loaded libs;
    LOCKSTEP_TRY(loadLibraries(driver, libs));
    if (kindOf(driver) == Kind::OSMesa) {
        auto ctx = std::make_unique<OsMesaContext>();
        ctx->trace = trace;
        LOCKSTEP_TRY(ctx->init(libs));
        out = std::move(ctx);
    } else {
        auto ctx = std::make_unique<EglContext>();
        ctx->trace = trace;
        LOCKSTEP_TRY(ctx->init(libs));
        out = std::move(ctx);
    }
    return {};
}

}  // namespace lockstep::backend_gl
