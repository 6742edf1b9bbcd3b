#version 450
// shaders/ff.frag — fixed-function fragment stage: primary colour (front or back by the
// primitive's facing when two-sided lighting is on), flat or smooth, the texture environment of
// Mesa's fixed-function fragment program (ff_fragment_shader.cpp, as its NIR reaches llvmpipe),
// then llvmpipe's 8-bit alpha test. Like the vertex stage, the state is specialised.
#extension GL_GOOGLE_include_directive : require
#define FF_FRAGMENT_BLOCK 1  // set 2: flags and color only (ff_common.glsl)
#include "ff_common.glsl"

// The interface is chosen at build time (shaders/CMakeLists.txt compiles 16 variants of each
// stage): lavapipe sets up plane equations for every declared fragment input, used or not, and
// keeps every vertex output, so a specialisation constant that only makes an input dead still
// costs per triangle and per vertex. FF_FLAT: flat colours; FF_TWO_SIDE: a back colour too;
// FF_TEXTURED: the texture coordinate; FF_EDGE_FLAGS: GL's edge flags for split quads and polygons.
// FF_PERSP_REPLAY (ff_frag_persp): the GL_LINE passes of ff_clip_points.geom, drawn at w = 1, bring
// each smooth varying as value / w, noperspective, and 1 / w in vOow; llvmpipe's perspective
// interpolation (lp_bld_interp.c) is then replayed: the linear interpolant times rcp(the linearly
// interpolated 1 / w).
// FF_CURRENT_COLOR (ff_frag_current): lighting off and no colour array (kCurrentColor). Mesa's
// fragment program then reads the current colour, a uniform; this form takes it as one flat input
// from the vertex stage (the same float, so the same bits). Both were measured on the raster-bound
// workloads, where every fragment is such a draw (scripts/perf-profile.sh, bench/performance-notes.md):
// a smooth colour input (llvmpipe sets up and interpolates every declared input, dead or not) made
// the fragment code a third slower than GL's, and reading u.color here made it 1.3x GL's, which
// reads the same value from its own constant buffer (why lavapipe's read costs more was not found;
// gallivm builds a fragment shader's uniform-buffer load as a per-lane gather); a flat input costs
// one coefficient per triangle and a broadcast per quad. The colour variant bits mean nothing here.
#ifdef FF_CURRENT_COLOR
#undef FF_FLAT
#undef FF_TWO_SIDE
#ifdef FF_PERSP_REPLAY
#error "FF_CURRENT_COLOR is not made for the geometry-stage passes"
#endif
#endif
#ifdef FF_PERSP_REPLAY
#define FF_SMOOTH noperspective
layout(location = 5) noperspective in float vOow;
#else
#define FF_SMOOTH
#endif
#ifdef FF_FLAT
#define FF_INTERP flat
#else
#define FF_INTERP FF_SMOOTH
#endif
#ifndef FF_CURRENT_COLOR
layout(location = 0) FF_INTERP in vec4 vFront;
#else
layout(location = 0) flat in vec4 vCurrent;
#endif
#ifdef FF_TWO_SIDE
layout(location = 1) FF_INTERP in vec4 vBack;
#endif
#ifdef FF_TEXTURED
layout(location = 2) FF_SMOOTH in vec4 vTexcoord;
layout(set = 1, binding = 0) uniform sampler2D tex0;
#endif
#ifdef FF_EDGE_FLAGS
// Vulkan has no edge flags. GL draws a quad or polygon in GL_LINE mode as its boundary edges and in
// GL_POINT mode as its vertices, each once; lavapipe draws every edge and every corner of the
// triangles it was split into (the same unfilled stage of Mesa's draw module llvmpipe uses, with
// every edge flag set). So each triangle gets its own corners, numbered by a one-hot vCorner, and
// a flat mask of its internal edges (bit k: the edge opposite corner k is a split diagonal). Every
// fragment of the line along that edge interpolates vCorner[k] to exactly 0, with zero
// derivatives; a point sits on one corner exactly. kEdgePass: 1 in the GL_LINE pass, 2 in the
// GL_POINT pass.
layout(location = 3) in vec3 vCorner;
layout(location = 4) flat in uint vInternal;
layout(constant_id = FF_SPEC_EDGE_PASS) const int kEdgePass = 0;
#endif
layout(location = 0) out vec4 outColor;

layout(constant_id = FF_SPEC_CURRENT_COLOR) const bool kCurrentColor = false;  // lighting off, no colour array: Mesa reads glColor directly
layout(constant_id = FF_SPEC_ALPHA_FUNC) const int kAlphaFunc = -1;     // -1: no alpha test, else core::CompareFunc
layout(constant_id = FF_SPEC_TEX_ENV) const int kTexEnv = 0;         // FF_TEXTURED: 0 GL_MODULATE, 1 GL_REPLACE, 2 GL_DECAL
// FF_TWO_SIDE: the front colour whatever gl_FrontFacing says. Mesa's twoside stage gives a
// zero-area triangle the front colour, lavapipe's unfilled stage calls it back-facing (plan.cpp).
layout(constant_id = FF_SPEC_FRONT_ONLY) const bool kFrontOnly = false;

bool alphaPasses(int a, int ref, int func) {  // core::CompareFunc order
    switch (func) {
    case 0: return false;
    case 1: return a < ref;
    case 2: return a == ref;
    case 3: return a <= ref;
    case 4: return a > ref;
    case 5: return a != ref;
    case 6: return a >= ref;
    default: return true;
    }
}

void main() {
#ifdef FF_EDGE_FLAGS
    // Derivatives first, in uniform control flow. Along the line of an internal edge (opposite
    // corner k) vCorner[k] is 0 at every fragment and so are its derivatives, endpoints included;
    // a boundary line through the same corner has vCorner[k] == 0 only at that endpoint, and there
    // it still changes along the line.
    const vec3 ddx = dFdx(vCorner), ddy = dFdy(vCorner);
    for (int k = 0; k < 3; ++k) {
        const int k2 = (k + 2) % 3;
        // GL_LINE: drop the fragments of an internal edge.
        if (kEdgePass == 1 && (vInternal & (1u << k)) != 0u && vCorner[k] == 0.0 && ddx[k] == 0.0 && ddy[k] == 0.0) discard;
        // GL_POINT: GL draws corner k only if its edge to the next corner (opposite corner k2) is
        // a boundary edge, so each polygon vertex once.
        if (kEdgePass == 2 && vCorner[k] == 1.0 && (vInternal & (1u << k2)) != 0u) discard;
    }
#endif
#ifdef FF_PERSP_REPLAY
    precise float rw = 1.0 / vOow;
#ifdef FF_FLAT
    const vec4 front = vFront;
#else
    precise vec4 front = vFront * rw;
#endif
#elif !defined(FF_CURRENT_COLOR)
    const vec4 front = vFront;
#endif
#if defined(FF_CURRENT_COLOR)
    vec4 c = vCurrent;  // u.color, saturated on the CPU as Mesa's state variable (core/ff/lighting.cpp)
#elif defined(FF_TWO_SIDE)
#ifdef FF_PERSP_REPLAY
    vec4 c = front;  // the geometry stage chose the colour (its lines are front-facing)
#else
    vec4 c = (kFrontOnly || gl_FrontFacing) ? vFront : vBack;
#endif
#else
    // ff_fragment_shader.cpp get_gl_Color: with lighting off and no per-vertex colours Mesa's
    // fragment program uses the current colour (a uniform), not the interpolated one. GL clamps
    // that colour to [0, 1] before the texture environment (a glColor of 1.6 modulates like 1).
    vec4 c = kCurrentColor ? clamp(u.color, 0.0, 1.0) : front;
#endif
#ifdef FF_TEXTURED
    {
#ifdef FF_PERSP_REPLAY
        precise vec4 tc = vTexcoord * rw;
#else
        const vec4 tc = vTexcoord;
#endif
        // TXP: coord.xy * rcp(coord.w), then the 2D sample (frcp + fmul in Mesa's NIR).
        precise float q = 1.0 / tc.w;
        precise vec2 st = tc.xy * q;
        vec4 t = texture(tex0, st);
        if (kTexEnv == 0) {          // GL_MODULATE: texel * previous, per component
            c = t * c;
        } else if (kTexEnv == 1) {   // GL_REPLACE (GL_RGBA): the texel
            c = t;
        } else {                     // GL_DECAL (GL_RGBA): rgb = tex * a + prev * (1 - a), alpha = prev
            c = vec4(t.rgb * t.a + c.rgb * (1.0 - t.a), c.a);
        }
    }
#endif
    if (kAlphaFunc >= 0) {
        int a8 = int(roundEven(clamp(c.a, 0.0, 1.0) * 255.0));
        if (!alphaPasses(a8, u.flags.w, kAlphaFunc)) discard;
    }
    outColor = c;
}
