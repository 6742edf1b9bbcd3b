// backend_gl/gl_api.cpp — loading the function table and formatting trace lines.
#include "backend_gl/gl_api.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace lockstep::backend_gl {

core::Status GlFunctions::loadCore(GlProcLoader proc, void* user, void* gluHandle) {
#define LOCKSTEP_X(n)                                                                          \
    n = reinterpret_cast<decltype(n)>(proc(user, "gl" #n));                                    \
    if (!n) return core::Status::error("backend_gl: GL entry point gl" #n " not found");
    LOCKSTEP_GL_CORE_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
#define LOCKSTEP_X(n)                                                                          \
    glu##n = reinterpret_cast<decltype(glu##n)>(dlsym(gluHandle, "glu" #n));                   \
    if (!glu##n) return core::Status::error("backend_gl: glu" #n " not found in libGLU.so.1");
    LOCKSTEP_GLU_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
    return {};
}

core::Status GlFunctions::loadFbo(GlProcLoader proc, void* user, const char* suffix) {
    std::string name;
#define LOCKSTEP_X(n)                                                                          \
    name = std::string("gl" #n) + suffix;                                                      \
    n = reinterpret_cast<decltype(n)>(proc(user, name.c_str()));                               \
    if (!n) return core::Status::error("backend_gl: FBO entry point " + name + " not found");
    LOCKSTEP_GL_FBO_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
    return {};
}

void Gl::BindBuffer(GLenum t, GLuint b) {
    st(rec("glBindBuffer", En{t}, b), "buffer binding " + traceArg(En{t}));
    if (t == GL_ARRAY_BUFFER) arrayBuffer_ = b;
    if (t == GL_ELEMENT_ARRAY_BUFFER) elementBuffer_ = b;
    fn.BindBuffer(t, b);
}

Txt Gl::ptrArg(GLuint bound, const void* p) {
    if (!bound) return Txt{"client"};
    return Txt{"(void*)" + std::to_string(reinterpret_cast<std::uintptr_t>(p))};
}

void Gl::beginSummary() {
    inBegin_ = true;
    counts_.fill(0);
    used_ = 0;
}

void Gl::endSummary() {
    static const char* const names[5] = {"glNormal3f", "glColor4f", "glTexCoord2f", "glVertex4f", "glArrayElement"};
    if (trace_)
        for (int k = 0; k < used_; ++k) {
            const int slot = order_[k];
            core::TraceCall& c = trace_->add(std::string(names[slot]) + " x " + std::to_string(counts_[slot]), {}, names[slot]);
            c.repeat = counts_[slot];
            if (slot < 3) shadow_.erase(kCurrent[slot]);  // the last vertex's value is current now
            if (slot == 4) arraysDrawn();
        }
    inBegin_ = false;
}

void Gl::st(core::TraceCall* c, const std::string& key, const std::string& value) {
    if (!c) return;
    const std::string k = key.empty() ? c->name : key;
    const std::string v = value.empty() ? c->text.substr(c->name.size()) : value;
    auto it = shadow_.find(k);
    c->redundant = it != shadow_.end() && it->second == v;
    shadow_[k] = v;
}

void Gl::faces(core::TraceCall* c, GLenum face, const std::string& key, const std::string& value) {
    if (!c) return;
    bool redundant = true;
    for (GLenum f : {GLenum(GL_FRONT), GLenum(GL_BACK)}) {
        if (face != f && face != GL_FRONT_AND_BACK) continue;
        const std::string k = key + " " + traceArg(En{f});
        auto it = shadow_.find(k);
        redundant = redundant && it != shadow_.end() && it->second == value;
        shadow_[k] = value;
    }
    c->redundant = redundant;
}

void Gl::clientArray(core::TraceCall* c, GLenum array, bool on) {
    if (!c) return;
    st(c, "client array " + traceArg(En{array}), on ? "on" : "off");
    const unsigned bit = array == GL_NORMAL_ARRAY ? 1u : array == GL_COLOR_ARRAY ? 2u : array == GL_TEXTURE_COORD_ARRAY ? 4u : 0u;
    arrays_ = on ? (arrays_ | bit) : (arrays_ & ~bit);
}

void Gl::arraysDrawn() {
    for (int slot = 0; slot < 3; ++slot)
        if (arrays_ & (1u << slot)) shadow_.erase(kCurrent[slot]);
}

void Gl::forget(const std::string& keyPrefix) {
    for (auto it = shadow_.begin(); it != shadow_.end();)
        it = it->first.compare(0, keyPrefix.size(), keyPrefix) == 0 ? shadow_.erase(it) : std::next(it);
}

void Gl::created(core::TraceCall* c, const GLuint* names, GLsizei n) {
    if (!c) return;
    for (GLsizei i = 0; i < n; ++i) c->result += (i ? ", " : "") + traceArg(names[i]);
}

// Mesa's libGLU (src/libutil/project.c), step for step in the same types: gluPerspective builds a
// GLdouble matrix and calls glMultMatrixd, or returns without a call when zFar == zNear,
// sin(fovy / 2) == 0 or aspect == 0.
void Gl::receivedPerspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar) {
    if (!trace_) return;
    const double radians = fovy / 2 * 3.14159265358979323846 / 180;
    const double deltaZ = zFar - zNear;
    const double sine = ::sin(radians);
    if (deltaZ == 0 || sine == 0 || aspect == 0) return;
    const double cotangent = ::cos(radians) / sine;
    GLdouble m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(zFar + zNear) / deltaZ;
    m[11] = -1;
    m[14] = -2 * zNear * zFar / deltaZ;
    m[15] = 0;
    trace_->addReceived("glMultMatrixd(" + traceArg(Dv{m, 16}) + ")");
}

namespace {
// libGLU's normalize() and cross(), in float; sqrt in double as C's sqrt() of a float expression.
void gluNormalize(float v[3]) {
    const float r = float(::sqrt(double(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])));
    if (r == 0.0) return;
    v[0] /= r;
    v[1] /= r;
    v[2] /= r;
}
void gluCross(const float a[3], const float b[3], float out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}
}  // namespace

// gluLookAt: a GLfloat rotation built in float arithmetic, glMultMatrixf, then
// glTranslated(-eye) in double.
void Gl::receivedLookAt(GLdouble ex, GLdouble ey, GLdouble ez, GLdouble cx, GLdouble cy, GLdouble cz, GLdouble ux, GLdouble uy, GLdouble uz) {
    if (!trace_) return;
    float forward[3] = {float(cx - ex), float(cy - ey), float(cz - ez)};
    float up[3] = {float(ux), float(uy), float(uz)};
    float side[3];
    gluNormalize(forward);
    gluCross(forward, up, side);
    gluNormalize(side);
    gluCross(side, forward, up);
    GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    m[0] = side[0];
    m[4] = side[1];
    m[8] = side[2];
    m[1] = up[0];
    m[5] = up[1];
    m[9] = up[2];
    m[2] = -forward[0];
    m[6] = -forward[1];
    m[10] = -forward[2];
    trace_->addReceived("glMultMatrixf(" + traceArg(Fv{m, 16}) + ")");
    trace_->addReceived("glTranslated(" + traceArg(-ex) + ", " + traceArg(-ey) + ", " + traceArg(-ez) + ")");
}

const char* glEnumName(GLenum e) {
    struct Name { GLenum e; const char* s; };
    static const Name names[] = {
#define N(x) {x, #x}
        N(GL_VENDOR), N(GL_RENDERER), N(GL_VERSION), N(GL_EXTENSIONS),
        N(GL_DEPTH_TEST), N(GL_CULL_FACE), N(GL_LIGHTING), N(GL_NORMALIZE), N(GL_RESCALE_NORMAL),
        N(GL_BLEND), N(GL_ALPHA_TEST), N(GL_DITHER), N(GL_COLOR_MATERIAL),
        N(GL_LIGHT0), N(GL_LIGHT1), N(GL_LIGHT2), N(GL_LIGHT3), N(GL_LIGHT4), N(GL_LIGHT5), N(GL_LIGHT6), N(GL_LIGHT7),
        N(GL_AMBIENT), N(GL_DIFFUSE), N(GL_SPECULAR), N(GL_POSITION), N(GL_SPOT_DIRECTION), N(GL_SPOT_EXPONENT),
        N(GL_SPOT_CUTOFF), N(GL_CONSTANT_ATTENUATION), N(GL_LINEAR_ATTENUATION), N(GL_QUADRATIC_ATTENUATION),
        N(GL_EMISSION), N(GL_SHININESS), N(GL_AMBIENT_AND_DIFFUSE),
        N(GL_LIGHT_MODEL_AMBIENT), N(GL_LIGHT_MODEL_LOCAL_VIEWER), N(GL_LIGHT_MODEL_TWO_SIDE),
        N(GL_MODELVIEW), N(GL_PROJECTION), N(GL_MODELVIEW_MATRIX), N(GL_PROJECTION_MATRIX),
        N(GL_MAX_MODELVIEW_STACK_DEPTH), N(GL_MODELVIEW_STACK_DEPTH), N(GL_MAX_VIEWPORT_DIMS),
        N(GL_MAX_RENDERBUFFER_SIZE),
        N(GL_NEVER), N(GL_LESS), N(GL_EQUAL), N(GL_LEQUAL), N(GL_GREATER), N(GL_NOTEQUAL), N(GL_GEQUAL), N(GL_ALWAYS),
        N(GL_FRONT), N(GL_BACK), N(GL_FRONT_AND_BACK), N(GL_CW), N(GL_CCW), N(GL_FLAT), N(GL_SMOOTH),
        N(GL_POINT), N(GL_LINE), N(GL_FILL),
        N(GL_VERTEX_ARRAY), N(GL_NORMAL_ARRAY), N(GL_COLOR_ARRAY), N(GL_TEXTURE_COORD_ARRAY),
        N(GL_FLOAT), N(GL_UNSIGNED_INT), N(GL_UNSIGNED_BYTE), N(GL_RGBA), N(GL_DEPTH_COMPONENT),
        N(GL_PACK_ALIGNMENT), N(GL_ARRAY_BUFFER), N(GL_ELEMENT_ARRAY_BUFFER), N(GL_STATIC_DRAW), N(GL_STREAM_DRAW),
        N(GL_FRAMEBUFFER), N(GL_RENDERBUFFER), N(GL_RGBA8), N(GL_DEPTH24_STENCIL8),
        N(GL_COLOR_ATTACHMENT0), N(GL_DEPTH_ATTACHMENT), N(GL_STENCIL_ATTACHMENT),
        N(GL_TEXTURE), N(GL_TEXTURE_2D), N(GL_TEXTURE_MIN_FILTER), N(GL_TEXTURE_MAG_FILTER), N(GL_TEXTURE_WRAP_S),
        N(GL_TEXTURE_WRAP_T), N(GL_NEAREST), N(GL_LINEAR), N(GL_REPEAT), N(GL_CLAMP_TO_EDGE), N(GL_MIRRORED_REPEAT),
        N(GL_TEXTURE_ENV), N(GL_TEXTURE_ENV_MODE), N(GL_MODULATE), N(GL_REPLACE), N(GL_DECAL), N(GL_UNPACK_ALIGNMENT),
        N(GL_POLYGON_OFFSET_FILL), N(GL_POLYGON_OFFSET_LINE), N(GL_POLYGON_OFFSET_POINT), N(GL_TEXTURE_MATRIX),
        N(GL_FRAMEBUFFER_COMPLETE), N(GL_FRAMEBUFFER_UNSUPPORTED), N(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT),
        N(GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT), N(GL_FRAMEBUFFER_INCOMPLETE_DIMENSIONS_EXT),
        N(GL_FRAMEBUFFER_INCOMPLETE_FORMATS_EXT), N(GL_FRAMEBUFFER_UNDEFINED),
#undef N
    };
    for (const Name& n : names)
        if (n.e == e) return n.s;
    return nullptr;
}

std::string glErrorName(GLenum e) {
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    default: {
        char b[16];
        std::snprintf(b, sizeof b, "0x%04X", e);
        return b;
    }
    }
}

// Shortest "%g" that reads back as the same value; plain digits (no exponent) for |v| in [1e-5, 1e15).
template <class T>
static std::string shortest(T v, int maxDigits) {
    char b[48];
    int p = 1;
    for (; p < maxDigits; ++p) {
        std::snprintf(b, sizeof b, "%.*g", p, double(v));
        if (T(std::strtod(b, nullptr)) == v) break;
    }
    const double a = std::fabs(double(v));
    if (a >= 1.0 && a < 1e15) p = std::max(p, int(std::floor(std::log10(a))) + 1);
    std::snprintf(b, sizeof b, "%.*g", p, double(v));
    return b;
}

std::string traceArg(double v) { return shortest(v, 17); }
std::string traceArg(float v) { return shortest(v, 9); }

std::string traceArg(int v) { return std::to_string(v); }
std::string traceArg(unsigned v) { return std::to_string(v); }
std::string traceArg(long v) { return std::to_string(v); }

std::string traceArg(const En& a) {
    if (const char* s = glEnumName(a.v)) return s;
    char b[16];
    std::snprintf(b, sizeof b, "0x%04X", a.v);
    return b;
}

std::string traceArg(const Mode& a) {
    static const char* const names[] = {"GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
                                        "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"};
    return a.v < 10 ? names[a.v] : traceArg(En{a.v});
}

std::string traceArg(const Factor& a) {
    switch (a.v) {
    case GL_ZERO: return "GL_ZERO";
    case GL_ONE: return "GL_ONE";
    case GL_SRC_ALPHA: return "GL_SRC_ALPHA";
    case GL_ONE_MINUS_SRC_ALPHA: return "GL_ONE_MINUS_SRC_ALPHA";
    case GL_DST_ALPHA: return "GL_DST_ALPHA";
    case GL_ONE_MINUS_DST_ALPHA: return "GL_ONE_MINUS_DST_ALPHA";
    case GL_SRC_COLOR: return "GL_SRC_COLOR";
    case GL_ONE_MINUS_SRC_COLOR: return "GL_ONE_MINUS_SRC_COLOR";
    case GL_DST_COLOR: return "GL_DST_COLOR";
    case GL_ONE_MINUS_DST_COLOR: return "GL_ONE_MINUS_DST_COLOR";
    default: return traceArg(En{a.v});
    }
}

std::string traceArg(const Bits& a) {
    static const struct { GLbitfield bit; const char* s; } bits[] = {
        {GL_COLOR_BUFFER_BIT, "GL_COLOR_BUFFER_BIT"}, {GL_DEPTH_BUFFER_BIT, "GL_DEPTH_BUFFER_BIT"},
        {GL_STENCIL_BUFFER_BIT, "GL_STENCIL_BUFFER_BIT"}};
    std::string out;
    GLbitfield rest = a.v;
    for (const auto& b : bits)
        if (a.v & b.bit) {
            out += (out.empty() ? "" : " | ") + std::string(b.s);
            rest &= ~b.bit;
        }
    if (rest || out.empty()) out += (out.empty() ? "" : " | ") + traceArg(unsigned(rest));
    return out;
}

std::string traceArg(const Bool& a) { return a.v ? "GL_TRUE" : "GL_FALSE"; }

template <class T>
static std::string list(const T* p, int n) {
    std::string out = "{";
    for (int i = 0; i < n; ++i) out += (i ? ", " : "") + traceArg(p[i]);
    return out + "}";
}

std::string traceArg(const Fv& a) { return list(a.p, a.n); }
std::string traceArg(const Dv& a) { return list(a.p, a.n); }
std::string traceArg(const Uv& a) { return list(a.p, a.n); }
std::string traceArg(const Txt& a) { return a.s; }

}  // namespace lockstep::backend_gl
