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
    rec("glBindBuffer", En{t}, b);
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
        for (int k = 0; k < used_; ++k)
            trace_->add(std::string(names[order_[k]]) + " x " + std::to_string(counts_[order_[k]]));
    inBegin_ = false;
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
        N(GL_POLYGON_OFFSET_FILL), N(GL_POLYGON_OFFSET_LINE), N(GL_POLYGON_OFFSET_POINT),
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
