// backend_gl/gl_api.h — the one table every GL and GLU call of backend_gl goes through.
//
// No GL library is linked at build time (see gl_context.h): the entry points are loaded at run
// time from the implementation the context belongs to (OSMesaGetProcAddress / eglGetProcAddress
// for gl*, dlsym on libGLU.so.1 for glu*) into GlFunctions, and called through the thin wrappers
// of class Gl. The wrappers are also the single place where calls are recorded: with a
// core::Trace attached, each call appends one TraceCall in the manual's spelling, e.g.
// "glRotated(30, 0, 1, 0)", "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)", with its result
// (glGetString's string, glGetError's error, the names glGen* created, glCheckFramebufferStatus's
// status, glGet*'s values). Per-vertex calls between glBegin and glEnd (glVertex4f, glNormal3f,
// glColor4f, glTexCoord2f, glArrayElement) are summarised just before "glEnd()" as
// "glVertex4f x N" (repeat = N), in order of first use. GLU calls are followed by depth-1 calls:
// what libGLU passed to GL (gluPerspective -> glMultMatrixd, gluLookAt -> glMultMatrixf +
// glTranslated, gluOrtho2D -> glOrtho). State calls (glEnable, glMaterialfv, glBindTexture ...)
// that set a value the same state already got in this frame (see newFrame) are marked redundant. Numbers print in
// the shortest form that reads back to the same value; client-memory pointers print as "client",
// buffer-object offsets as "(void*)N", so traces are reproducible across runs.
//
// Internal header of backend_gl (it includes the GL headers; gl_backend.h does not).
#pragma once
#define GL_GLEXT_PROTOTYPES 1  // prototypes only, for decltype: nothing here is linked
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>

#include <array>
#include <map>
#include <string>
#include <string_view>

#include "core/status.h"
#include "core/trace.h"

namespace lockstep::backend_gl {

// Entry points loaded by name "gl" + N. FBO entry points are loaded separately, with the suffix
// chosen by GlFunctions::loadFbo ("" for GL 3.0 / ARB_framebuffer_object, "EXT" otherwise).
#define LOCKSTEP_GL_CORE_FUNCS(X)                                                                \
    X(GetString) X(GetError) X(GetIntegerv) X(GetFloatv) X(GetDoublev) X(Enable) X(Disable) X(Viewport)          \
    X(DepthRange) X(ClearColor) X(ClearDepth) X(Clear) X(MatrixMode) X(LoadIdentity) X(Frustum)    \
    X(Ortho) X(LoadMatrixd) X(MultMatrixd) X(Translated) X(Rotated) X(Scaled) X(PushMatrix)        \
    X(PopMatrix) X(LightModelfv) X(LightModeli) X(Lightfv) X(Lightf) X(DepthFunc) X(DepthMask)     \
    X(CullFace) X(FrontFace) X(ShadeModel) X(BlendFunc) X(AlphaFunc) X(PointSize) X(LineWidth)     \
    X(PolygonMode) X(Color4fv) X(Color4f) X(Normal3f) X(TexCoord2f) X(Vertex4f) X(Materialfv)      \
    X(Materialf) X(Begin) X(End) X(ArrayElement) X(EnableClientState) X(DisableClientState)        \
    X(VertexPointer) X(NormalPointer) X(ColorPointer) X(TexCoordPointer) X(DrawArrays)             \
    X(DrawElements) X(Finish) X(Flush) X(ReadPixels) X(PixelStorei) X(GenBuffers) X(BindBuffer)             \
    X(BufferData) X(DeleteBuffers) X(GenTextures) X(BindTexture) X(TexImage2D) X(TexParameteri)   \
    X(TexEnvi) X(DeleteTextures) X(PolygonOffset)
#define LOCKSTEP_GL_FBO_FUNCS(X)                                                                 \
    X(GenFramebuffers) X(BindFramebuffer) X(GenRenderbuffers) X(BindRenderbuffer)                  \
    X(RenderbufferStorage) X(FramebufferRenderbuffer) X(CheckFramebufferStatus)                    \
    X(DeleteFramebuffers) X(DeleteRenderbuffers)
#define LOCKSTEP_GLU_FUNCS(X) X(Perspective) X(LookAt) X(Ortho2D)

// Looks up one gl* entry point by its full name; returns null when unknown.
using GlProcLoader = void* (*)(void* user, const char* name);

struct GlFunctions {
#define LOCKSTEP_X(n) decltype(&::gl##n) n = nullptr;
    LOCKSTEP_GL_CORE_FUNCS(LOCKSTEP_X)
    LOCKSTEP_GL_FBO_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
#define LOCKSTEP_X(n) decltype(&::glu##n) glu##n = nullptr;
    LOCKSTEP_GLU_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X

    // Loads every core gl* entry point and the GLU ones (dlsym on gluHandle). Fails naming the
    // first missing entry point.
    core::Status loadCore(GlProcLoader proc, void* user, void* gluHandle);
    // Loads the FBO entry points as "gl" + name + suffix (suffix "" or "EXT").
    core::Status loadFbo(GlProcLoader proc, void* user, const char* suffix);
};

// Argument tags that tell the trace formatter how to print a value.
struct En { GLenum v; };                          // a GL enum: "GL_TRIANGLES"
struct Mode { GLenum v; };                        // a primitive mode (0..9 collide with GL_ZERO ...)
struct Factor { GLenum v; };                      // a blend factor (GL_ZERO, GL_ONE, GL_SRC_ALPHA ...)
struct Bits { GLbitfield v; };                    // glClear mask: "GL_COLOR_BUFFER_BIT | ..."
struct Bool { GLboolean v; };                     // "GL_TRUE" / "GL_FALSE"
struct Fv { const GLfloat* p; int n; };           // "{0.1, 0.2, 0.3, 1}"
struct Dv { const GLdouble* p; int n; };
struct Uv { const GLuint* p; int n; };
struct Txt { std::string s; };                    // printed verbatim

const char* glEnumName(GLenum e);                 // "GL_LIGHTING", or null when not in the table
std::string glErrorName(GLenum e);                // "GL_INVALID_ENUM", "0x1234" when unknown

std::string traceArg(double v);
std::string traceArg(float v);
std::string traceArg(int v);
std::string traceArg(unsigned v);
std::string traceArg(long v);
std::string traceArg(const En& a);
std::string traceArg(const Mode& a);
std::string traceArg(const Factor& a);
std::string traceArg(const Bits& a);
std::string traceArg(const Bool& a);
std::string traceArg(const Fv& a);
std::string traceArg(const Dv& a);
std::string traceArg(const Uv& a);
std::string traceArg(const Txt& a);

// The wrappers: same names as GL without the prefix (gl.Rotated(...) calls glRotated). Nothing
// here checks errors; callers use GetError where the backend's contract asks for it.
class Gl {
public:
    GlFunctions fn;                    // loaded by the backend after the context is current
    const char* fboSuffix = "";        // "" or "EXT": how the FBO calls are named in the trace

    void setTrace(core::Trace* t) { trace_ = t; }
    core::Trace* trace() const { return trace_; }

    const GLubyte* GetString(GLenum n) {
        core::TraceCall* c = rec("glGetString", En{n});
        const GLubyte* r = fn.GetString(n);
        if (c) c->result = r ? std::string(reinterpret_cast<const char*>(r)) : "NULL";
        return r;
    }
    GLenum GetError() {
        core::TraceCall* c = rec("glGetError");
        const GLenum e = fn.GetError();
        if (c) c->result = glErrorName(e);
        return e;
    }
    void GetIntegerv(GLenum n, GLint* p) {
        core::TraceCall* c = rec("glGetIntegerv", En{n}, Txt{"params"});
        fn.GetIntegerv(n, p);
        if (c) c->result = n == GL_MAX_VIEWPORT_DIMS ? traceArg(p[0]) + ", " + traceArg(p[1]) : traceArg(p[0]);
    }
    void GetFloatv(GLenum n, GLfloat* p) {
        core::TraceCall* c = rec("glGetFloatv", En{n}, Txt{"params"});
        fn.GetFloatv(n, p);
        const bool matrix = n == GL_MODELVIEW_MATRIX || n == GL_PROJECTION_MATRIX || n == GL_TEXTURE_MATRIX;
        if (c) c->result = matrix ? traceArg(Fv{p, 16}) : traceArg(p[0]);
    }
    void GetDoublev(GLenum n, GLdouble* p) {
        core::TraceCall* c = rec("glGetDoublev", En{n}, Txt{"params"});
        fn.GetDoublev(n, p);
        const bool matrix = n == GL_MODELVIEW_MATRIX || n == GL_PROJECTION_MATRIX || n == GL_TEXTURE_MATRIX;
        if (c) c->result = matrix ? traceArg(Dv{p, 16}) : traceArg(p[0]);
    }
    void Enable(GLenum c) { cap(rec("glEnable", En{c}), c, true); fn.Enable(c); }
    void Disable(GLenum c) { cap(rec("glDisable", En{c}), c, false); fn.Disable(c); }
    void Viewport(GLint x, GLint y, GLsizei w, GLsizei h) { st(rec("glViewport", x, y, w, h)); fn.Viewport(x, y, w, h); }
    void DepthRange(GLclampd n, GLclampd f) { st(rec("glDepthRange", n, f)); fn.DepthRange(n, f); }
    void ClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) { st(rec("glClearColor", r, g, b, a)); fn.ClearColor(r, g, b, a); }
    void ClearDepth(GLclampd d) { st(rec("glClearDepth", d)); fn.ClearDepth(d); }
    void Clear(GLbitfield m) { rec("glClear", Bits{m}); fn.Clear(m); }
    void MatrixMode(GLenum m) { st(rec("glMatrixMode", En{m})); fn.MatrixMode(m); }
    void LoadIdentity() { rec("glLoadIdentity"); fn.LoadIdentity(); }
    void Frustum(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) { rec("glFrustum", l, r, b, t, n, f); fn.Frustum(l, r, b, t, n, f); }
    void Ortho(GLdouble l, GLdouble r, GLdouble b, GLdouble t, GLdouble n, GLdouble f) { rec("glOrtho", l, r, b, t, n, f); fn.Ortho(l, r, b, t, n, f); }
    void LoadMatrixd(const GLdouble* m) { rec("glLoadMatrixd", Dv{m, 16}); fn.LoadMatrixd(m); }
    void MultMatrixd(const GLdouble* m) { rec("glMultMatrixd", Dv{m, 16}); fn.MultMatrixd(m); }
    void Translated(GLdouble x, GLdouble y, GLdouble z) { rec("glTranslated", x, y, z); fn.Translated(x, y, z); }
    void Rotated(GLdouble a, GLdouble x, GLdouble y, GLdouble z) { rec("glRotated", a, x, y, z); fn.Rotated(a, x, y, z); }
    void Scaled(GLdouble x, GLdouble y, GLdouble z) { rec("glScaled", x, y, z); fn.Scaled(x, y, z); }
    void PushMatrix() { rec("glPushMatrix"); fn.PushMatrix(); }
    void PopMatrix() { rec("glPopMatrix"); fn.PopMatrix(); }
    void LightModelfv(GLenum p, const GLfloat* v) { if (core::TraceCall* c = rec("glLightModelfv", En{p}, Fv{v, 4})) { st(c, "lm " + traceArg(En{p})); } fn.LightModelfv(p, v); }
    void LightModeli(GLenum p, GLint v) { if (core::TraceCall* c = rec("glLightModeli", En{p}, v)) { st(c, "lm " + traceArg(En{p})); } fn.LightModeli(p, v); }
    // GL_POSITION and GL_SPOT_DIRECTION are transformed by the current modelview: never marked redundant.
    void Lightfv(GLenum l, GLenum p, const GLfloat* v) {
        core::TraceCall* c = rec("glLightfv", En{l}, En{p}, Fv{v, p == GL_SPOT_DIRECTION ? 3 : 4});
        if (c && p != GL_POSITION && p != GL_SPOT_DIRECTION) st(c, "light " + traceArg(En{l}) + " " + traceArg(En{p}));
        fn.Lightfv(l, p, v);
    }
    void Lightf(GLenum l, GLenum p, GLfloat v) { if (core::TraceCall* c = rec("glLightf", En{l}, En{p}, v)) { st(c, "light " + traceArg(En{l}) + " " + traceArg(En{p})); } fn.Lightf(l, p, v); }
    void DepthFunc(GLenum f) { st(rec("glDepthFunc", En{f})); fn.DepthFunc(f); }
    void DepthMask(GLboolean m) { st(rec("glDepthMask", Bool{m})); fn.DepthMask(m); }
    void CullFace(GLenum m) { st(rec("glCullFace", En{m})); fn.CullFace(m); }
    void FrontFace(GLenum m) { st(rec("glFrontFace", En{m})); fn.FrontFace(m); }
    void ShadeModel(GLenum m) { st(rec("glShadeModel", En{m})); fn.ShadeModel(m); }
    void BlendFunc(GLenum s, GLenum d) { st(rec("glBlendFunc", Factor{s}, Factor{d})); fn.BlendFunc(s, d); }
    void AlphaFunc(GLenum f, GLclampf r) { st(rec("glAlphaFunc", En{f}, r)); fn.AlphaFunc(f, r); }
    void PointSize(GLfloat s) { st(rec("glPointSize", s)); fn.PointSize(s); }
    void LineWidth(GLfloat w) { st(rec("glLineWidth", w)); fn.LineWidth(w); }
    void PolygonMode(GLenum f, GLenum m) { if (core::TraceCall* c = rec("glPolygonMode", En{f}, En{m})) { faces(c, f, "polygon mode", traceArg(En{m})); } fn.PolygonMode(f, m); }
    void Color4fv(const GLfloat* v) { if (core::TraceCall* c = rec("glColor4fv", Fv{v, 4})) { st(c, "current colour", traceArg(Fv{v, 4})); } fn.Color4fv(v); }
    void Color4f(GLfloat r, GLfloat g, GLfloat b, GLfloat a) { vtx(1, "glColor4f", r, g, b, a); fn.Color4f(r, g, b, a); }
    void Normal3f(GLfloat x, GLfloat y, GLfloat z) { vtx(0, "glNormal3f", x, y, z); fn.Normal3f(x, y, z); }
    void TexCoord2f(GLfloat s, GLfloat t) { vtx(2, "glTexCoord2f", s, t); fn.TexCoord2f(s, t); }
    void Vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { vtx(3, "glVertex4f", x, y, z, w); fn.Vertex4f(x, y, z, w); }
    void ArrayElement(GLint i) { vtx(4, "glArrayElement", i); fn.ArrayElement(i); }
    void Materialfv(GLenum f, GLenum p, const GLfloat* v) {
        if (core::TraceCall* c = rec("glMaterialfv", En{f}, En{p}, Fv{v, 4})) { faces(c, f, "material " + traceArg(En{p}), traceArg(Fv{v, 4})); }
        fn.Materialfv(f, p, v);
    }
    void Materialf(GLenum f, GLenum p, GLfloat v) { if (core::TraceCall* c = rec("glMaterialf", En{f}, En{p}, v)) { faces(c, f, "material " + traceArg(En{p}), traceArg(v)); } fn.Materialf(f, p, v); }
    void Begin(GLenum m) { rec("glBegin", Mode{m}); beginSummary(); fn.Begin(m); }
    void End() { endSummary(); rec("glEnd"); fn.End(); }
    void EnableClientState(GLenum a) { clientArray(rec("glEnableClientState", En{a}), a, true); fn.EnableClientState(a); }
    void DisableClientState(GLenum a) { clientArray(rec("glDisableClientState", En{a}), a, false); fn.DisableClientState(a); }
    void VertexPointer(GLint n, GLenum t, GLsizei s, const void* p) { rec("glVertexPointer", n, En{t}, s, ptrArg(arrayBuffer_, p)); fn.VertexPointer(n, t, s, p); }
    void NormalPointer(GLenum t, GLsizei s, const void* p) { rec("glNormalPointer", En{t}, s, ptrArg(arrayBuffer_, p)); fn.NormalPointer(t, s, p); }
    void ColorPointer(GLint n, GLenum t, GLsizei s, const void* p) { rec("glColorPointer", n, En{t}, s, ptrArg(arrayBuffer_, p)); fn.ColorPointer(n, t, s, p); }
    void TexCoordPointer(GLint n, GLenum t, GLsizei s, const void* p) { rec("glTexCoordPointer", n, En{t}, s, ptrArg(arrayBuffer_, p)); fn.TexCoordPointer(n, t, s, p); }
    void DrawArrays(GLenum m, GLint first, GLsizei n) { rec("glDrawArrays", Mode{m}, first, n); arraysDrawn(); fn.DrawArrays(m, first, n); }
    void DrawElements(GLenum m, GLsizei n, GLenum t, const void* p) { rec("glDrawElements", Mode{m}, n, En{t}, ptrArg(elementBuffer_, p)); arraysDrawn(); fn.DrawElements(m, n, t, p); }
    void Finish() { rec("glFinish"); fn.Finish(); }
    void Flush() { rec("glFlush"); fn.Flush(); }
    void ReadPixels(GLint x, GLint y, GLsizei w, GLsizei h, GLenum f, GLenum t, void* p) { rec("glReadPixels", x, y, w, h, En{f}, En{t}, Txt{"pixels"}); fn.ReadPixels(x, y, w, h, f, t, p); }
    void PixelStorei(GLenum p, GLint v) { if (core::TraceCall* c = rec("glPixelStorei", En{p}, v)) { st(c, "pixel store " + traceArg(En{p})); } fn.PixelStorei(p, v); }
    void GenBuffers(GLsizei n, GLuint* b) { fn.GenBuffers(n, b); created(rec("glGenBuffers", n, Uv{b, n}), b, n); }
    void BindBuffer(GLenum t, GLuint b);
    void BufferData(GLenum t, GLsizeiptr n, const void* d, GLenum u) { rec("glBufferData", En{t}, long(n), Txt{"data"}, En{u}); fn.BufferData(t, n, d, u); }
    void DeleteBuffers(GLsizei n, const GLuint* b) { rec("glDeleteBuffers", n, Uv{b, n}); forget("buffer binding "); fn.DeleteBuffers(n, b); }
    void GenTextures(GLsizei n, GLuint* t) { fn.GenTextures(n, t); created(rec("glGenTextures", n, Uv{t, n}), t, n); }
    void BindTexture(GLenum target, GLuint t) { if (core::TraceCall* c = rec("glBindTexture", En{target}, t)) { st(c, "texture binding " + traceArg(En{target})); } fn.BindTexture(target, t); }
    void TexImage2D(GLenum target, GLint level, GLint internal, GLsizei w, GLsizei h, GLint border, GLenum f, GLenum t, const void* p) {
        rec("glTexImage2D", En{target}, level, En{GLenum(internal)}, w, h, border, En{f}, En{t}, Txt{"pixels"});
        fn.TexImage2D(target, level, internal, w, h, border, f, t, p);
    }
    void TexParameteri(GLenum target, GLenum p, GLint v) { rec("glTexParameteri", En{target}, En{p}, En{GLenum(v)}); fn.TexParameteri(target, p, v); }
    void TexEnvi(GLenum target, GLenum p, GLint v) { if (core::TraceCall* c = rec("glTexEnvi", En{target}, En{p}, En{GLenum(v)})) { st(c, "tex env " + traceArg(En{p})); } fn.TexEnvi(target, p, v); }
    void DeleteTextures(GLsizei n, const GLuint* t) { rec("glDeleteTextures", n, Uv{t, n}); forget("texture binding "); fn.DeleteTextures(n, t); }
    void PolygonOffset(GLfloat factor, GLfloat units) { st(rec("glPolygonOffset", factor, units)); fn.PolygonOffset(factor, units); }
    void GenFramebuffers(GLsizei n, GLuint* f) { fn.GenFramebuffers(n, f); created(rec(fbo("glGenFramebuffers"), n, Uv{f, n}), f, n); }
    void BindFramebuffer(GLenum t, GLuint f) { if (core::TraceCall* c = rec(fbo("glBindFramebuffer"), En{t}, f)) { st(c, "framebuffer binding"); } fn.BindFramebuffer(t, f); }
    void GenRenderbuffers(GLsizei n, GLuint* r) { fn.GenRenderbuffers(n, r); created(rec(fbo("glGenRenderbuffers"), n, Uv{r, n}), r, n); }
    void BindRenderbuffer(GLenum t, GLuint r) { if (core::TraceCall* c = rec(fbo("glBindRenderbuffer"), En{t}, r)) { st(c, "renderbuffer binding"); } fn.BindRenderbuffer(t, r); }
    void RenderbufferStorage(GLenum t, GLenum f, GLsizei w, GLsizei h) { rec(fbo("glRenderbufferStorage"), En{t}, En{f}, w, h); fn.RenderbufferStorage(t, f, w, h); }
    void FramebufferRenderbuffer(GLenum t, GLenum a, GLenum rt, GLuint r) { rec(fbo("glFramebufferRenderbuffer"), En{t}, En{a}, En{rt}, r); fn.FramebufferRenderbuffer(t, a, rt, r); }
    GLenum CheckFramebufferStatus(GLenum t) {
        core::TraceCall* c = rec(fbo("glCheckFramebufferStatus"), En{t});
        const GLenum r = fn.CheckFramebufferStatus(t);
        if (c) c->result = traceArg(En{r});
        return r;
    }
    void DeleteFramebuffers(GLsizei n, const GLuint* f) { rec(fbo("glDeleteFramebuffers"), n, Uv{f, n}); forget("framebuffer binding"); fn.DeleteFramebuffers(n, f); }
    void DeleteRenderbuffers(GLsizei n, const GLuint* r) { rec(fbo("glDeleteRenderbuffers"), n, Uv{r, n}); forget("renderbuffer binding"); fn.DeleteRenderbuffers(n, r); }
    // The GLU calls, each followed in the trace by the depth-1 calls libGLU makes on its behalf,
    // with the values GL receives (gl_api.cpp computes them the way Mesa's libGLU does).
    void Perspective(GLdouble fovy, GLdouble aspect, GLdouble n, GLdouble f) {
        rec("gluPerspective", fovy, aspect, n, f);
        receivedPerspective(fovy, aspect, n, f);
        fn.gluPerspective(fovy, aspect, n, f);
    }
    void LookAt(GLdouble ex, GLdouble ey, GLdouble ez, GLdouble cx, GLdouble cy, GLdouble cz, GLdouble ux, GLdouble uy, GLdouble uz) {
        rec("gluLookAt", ex, ey, ez, cx, cy, cz, ux, uy, uz);
        receivedLookAt(ex, ey, ez, cx, cy, cz, ux, uy, uz);
        fn.gluLookAt(ex, ey, ez, cx, cy, cz, ux, uy, uz);
    }
    void Ortho2D(GLdouble l, GLdouble r, GLdouble b, GLdouble t) {
        rec("gluOrtho2D", l, r, b, t);
        if (trace_) trace_->addReceived("glOrtho(" + traceArg(l) + ", " + traceArg(r) + ", " + traceArg(b) + ", " + traceArg(t) + ", -1, 1)");
        fn.gluOrtho2D(l, r, b, t);
    }

    // Starts a frame for redundancy marking: a state call is redundant when it sets the value the
    // same state already got earlier in the same frame (GL's own state before it is not assumed).
    void newFrame() { shadow_.clear(); }

private:
    template <class... A>
    core::TraceCall* rec(std::string_view name, const A&... a) {  // no string is built without a trace
        if (!trace_) return nullptr;
        std::string line = std::string(name) + "(";
        if constexpr (sizeof...(A) > 0) {
            bool first = true;
            ((line += (first ? "" : ", ") + traceArg(a), first = false), ...);
        }
        return &trace_->add(line + ")", {}, std::string(name));
    }
    template <class... A>
    void vtx(int slot, const char* name, const A&... a) {
        if (!trace_) return;
        if (!inBegin_) {
            core::TraceCall* c = rec(name, a...);
            if (slot < 3) st(c, kCurrent[slot]);
            return;
        }
        if (counts_[slot]++ == 0) order_[used_++] = slot;
    }
    // Redundancy: `key` names one piece of GL state, `value` what the call sets it to (default:
    // the call's text). Marks `c` redundant when the state already holds that value.
    void st(core::TraceCall* c, const std::string& key = {}, const std::string& value = {});
    void cap(core::TraceCall* c, GLenum capability, bool on) { if (c) st(c, "capability " + traceArg(En{capability}), on ? "on" : "off"); }
    void faces(core::TraceCall* c, GLenum face, const std::string& key, const std::string& value);
    void clientArray(core::TraceCall* c, GLenum array, bool on);
    void arraysDrawn();                         // the enabled arrays leave their current attributes undefined
    void forget(const std::string& keyPrefix);  // deleting objects resets bindings
    void created(core::TraceCall* c, const GLuint* names, GLsizei n);
    void receivedPerspective(GLdouble fovy, GLdouble aspect, GLdouble n, GLdouble f);
    void receivedLookAt(GLdouble ex, GLdouble ey, GLdouble ez, GLdouble cx, GLdouble cy, GLdouble cz, GLdouble ux, GLdouble uy, GLdouble uz);
    static constexpr const char* kCurrent[3] = {"current normal", "current colour", "current texcoord"};
    void beginSummary();
    void endSummary();
    std::string fbo(const char* name) const { return std::string(name) + fboSuffix; }
    static Txt ptrArg(GLuint bound, const void* p);

    core::Trace* trace_ = nullptr;
    GLuint arrayBuffer_ = 0, elementBuffer_ = 0;  // bindings, so pointers print as offsets
    bool inBegin_ = false;
    std::array<int, 5> counts_{};                  // Normal3f, Color4f, TexCoord2f, Vertex4f, ArrayElement
    std::array<int, 5> order_{};
    int used_ = 0;
    unsigned arrays_ = 0;                          // enabled client arrays: 1 normal, 2 colour, 4 texcoord
    std::map<std::string, std::string> shadow_;    // state key -> value set in this frame
};

}  // namespace lockstep::backend_gl
