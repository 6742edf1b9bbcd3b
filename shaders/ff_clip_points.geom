#version 450
// shaders/ff_clip_points.geom — glPolygonMode(GL_POINT): the stages of Mesa 22.3's draw module that
// llvmpipe runs for point-mode triangles (draw_pipe_validate.c: clip -> cull -> twoside -> offset ->
// flatshade -> unfilled), replayed per triangle in its float arithmetic.
//
// GL clips a point-mode triangle at the exact view volume before its unfilled stage, and a vertex
// made where an edge comes back into the volume takes the outside vertex's edge flag, so GL draws a
// point there (on the window's edge); lavapipe clips point-mode triangles against its guard band,
// so without this stage those points are missing. Every value is `precise` (no FMA contraction,
// no dot()) and written in the order of Mesa's C code:
//   do_clip_tri   planes in bit order (x > w, x + w < 0, y > w, y + w < 0, z + w < 0, z > w, the
//                 vertex shader's clip mask), dp = dot4(clip position, plane); Sutherland-Hodgman
//                 with t = dp / (dp - dp_prev) or -dp_prev / (dp - dp_prev), whichever is smaller,
//                 interp(): LINTERP(t, out, in) = out + t * (in - out) on the clip position and
//                 every varying, window = pos * (1 / w) * scale + translate; a NaN or infinite
//                 distance drops the triangle;
//   emit_poly     the fan (inlist[i-1], inlist[i], inlist[0]) with edge_first / middle / last;
//   cull_tri      det = ex * fy - ey * fx from window coordinates, det == 0 counts as back;
//   twoside_tri   the back colour when det * sign < 0;
//   offset_tri    z += units * mrd * 2 + max(|dz/dx|, |dz/dy|) * factor from this triangle's
//                 window coordinates, saturated (kOffset: the stage runs; core decides the draw's
//                 factors, zero when its first triangle's mode is not offset, and a zero-area
//                 triangle's NaN is kept as Mesa keeps it);
//   flatshade     every vertex takes the provoking vertex's colour (the original v2);
//   unfilled      the polygon mode by det >= 0; a point at v0, v1, v2 when the triangle's edge
//                 flag and the vertex's edge flag are both set.
// The window coordinates of the original vertices are the vertex stage's (draw_llvm: fmuladd,
// fused on an FMA CPU: viewportMad below; an unfused replay was one D24 step off in the offset
// slope at some points), those of new vertices interp()'s (C, unfused). lavapipe maps the point this
// stage emits through its own viewport (the C one of draw_pt_post_vs), which cannot reproduce a
// fused result, so the point is emitted at w = 1 under a depth range [0, 1] with clip z in [0, w]
// (the pipeline's depthClipControl is off): window z is then exactly GL's, and x, y land within
// 0.01 px of the centre of the 1/256 cell GL's coordinate snaps to (llvmpipe's subpixel_snap),
// under a Vulkan viewport that covers the target with a margin (u.pointsViewport).
//
// FF_GS_LINES (ff_clip_lines_geom): the same stages for glPolygonMode(GL_LINE) of draws that need
// clipping under a viewport smaller than the target. GL clips at the view volume and then draws
// each edge at its full width, past the viewport's edge; lavapipe cuts it at its viewport. So the
// edges Mesa's unfilled stage draws ((v2, v0), (v0, v1), (v1, v2) where the triangle's and the
// vertex's edge flags are set) are emitted here, at w = 1 under the Vulkan viewport
// [-S, S] x [-S, S] (u.pointsViewport = (0, 0, S, S), S a power of two): x / S is exact and
// lavapipe maps it back with x * S + 0, so the window coordinates are GL's floats. At w = 1
// lavapipe cannot make GL's perspective correction, so it is replayed: every smooth varying is
// written noperspective as value * (1 / w), the value llvmpipe's line setup takes
// (perspective_coef), with 1 / w itself in vOow, and ff.frag's FF_PERSP_REPLAY variant multiplies
// by rcp(vOow) as llvmpipe's interpolation does (lp_bld_interp.c).
#extension GL_GOOGLE_include_directive : require
#include "ff_common.glsl"

layout(triangles) in;
#ifdef FF_GS_LINES
layout(line_strip, max_vertices = 18) out;  // at most one line per edge of the clipped polygon (9)
#else
layout(points, max_vertices = 12) out;
#endif

layout(location = 0) in vec4 gFront[];
#ifdef FF_TWO_SIDE
layout(location = 1) in vec4 gBack[];
#endif
#ifdef FF_TEXTURED
layout(location = 2) in vec4 gTexcoord[];
#endif
#ifdef FF_EDGE_FLAGS
layout(location = 3) in vec3 gCorner[];
layout(location = 4) flat in uint gInternal[];
#endif
in gl_PerVertex { vec4 gl_Position; float gl_PointSize; } gl_in[];

#ifdef FF_GS_LINES
#define FF_SMOOTH noperspective
layout(location = 5) noperspective out float vOow;
#else
#define FF_SMOOTH
#endif
#ifdef FF_FLAT
#define FF_INTERP flat
#else
#define FF_INTERP FF_SMOOTH
#endif
layout(location = 0) FF_INTERP out vec4 vFront;
#ifdef FF_TWO_SIDE
layout(location = 1) FF_INTERP out vec4 vBack;
#endif
#ifdef FF_TEXTURED
layout(location = 2) FF_SMOOTH out vec4 vTexcoord;
#endif
out gl_PerVertex { vec4 gl_Position; float gl_PointSize; };

layout(constant_id = FF_SPEC_POINT_SIZE) const int kPointSize = 1;
layout(constant_id = FF_SPEC_GS_CULL) const int kCull = 0;
layout(constant_id = FF_SPEC_GS_FACES) const int kFaces = 3;
layout(constant_id = FF_SPEC_GS_FRONT_CCW) const bool kFrontCCW = false;
layout(constant_id = FF_SPEC_GS_TWO_SIDE) const bool kTwoSideStage = false;
layout(constant_id = FF_SPEC_GS_OFFSET) const bool kOffset = false;
layout(constant_id = FF_SPEC_GS_FUSED) const bool kFusedViewport = false;

// At most 3 + 6 vertices after six planes; the pool holds the 3 originals and 2 per plane.
const int kMaxList = 12;
const int kPool = 16;
vec4 P[kPool];   // clip position
vec3 W[kPool];   // GL's window coordinates
float O[kPool];  // GL's window w, 1 / clip w
vec4 F[kPool];   // front colour
vec4 B[kPool];   // back colour
vec4 T[kPool];   // texture coordinate
bool EF[kPool];  // the vertex's edge flag

uint clipMask(vec4 c) {  // draw_llvm generate_clipmask (no guard band)
    uint m = 0u;
    precise float xw = c.x + c.w, yw = c.y + c.w, zw = c.z + c.w;
    if (c.x > c.w) m |= 1u;
    if (0.0 > xw) m |= 2u;
    if (c.y > c.w) m |= 4u;
    if (0.0 > yw) m |= 8u;
    if (0.0 > zw) m |= 16u;
    if (c.z > c.w) m |= 32u;
    return m;
}

float clipDist(vec4 c, int plane) {  // dot4(clip_pos, draw->plane[p]), left to right
    const vec4 planes[6] = vec4[6](vec4(-1, 0, 0, 1), vec4(1, 0, 0, 1), vec4(0, -1, 0, 1), vec4(0, 1, 0, 1), vec4(0, 0, 1, 1), vec4(0, 0, -1, 1));
    const vec4 p = planes[plane];
    precise float d = c.x * p.x + c.y * p.y;
    d = d + c.z * p.z;
    d = d + c.w * p.w;
    return d;
}

vec4 linterp(float t, vec4 o, vec4 i) {
    precise vec4 r = o + t * (i - o);
    return r;
}

// interp(): dst = out + t * (in - out) for the position and each varying, then the window coordinates.
void interp(int dst, float t, int o, int i) {
    P[dst] = linterp(t, P[o], P[i]);
    precise float oow = 1.0 / P[dst].w;
    precise vec3 win = P[dst].xyz * oow;
    win = win * vec3(u.viewport.zw, u.viewportDepth.x) + vec3(u.viewport.xy, u.viewportDepth.y);
    W[dst] = win;
    O[dst] = oow;
#ifndef FF_FLAT
    F[dst] = linterp(t, F[o], F[i]);
    B[dst] = linterp(t, B[o], B[i]);
#endif
    T[dst] = linterp(t, T[o], T[i]);
}

// The point of vertex v: its GL window position snapped like llvmpipe's point setup (and nudged
// like ff.vert's nudgedPoint), placed through the Vulkan viewport u.pointsViewport at w = 1.
void emitPoint(int v, float z, vec4 front) {
    if (any(greaterThan(abs(W[v].xy), vec2(1.0e6)))) return;  // far outside (and no int overflow below)
    ivec2 fx = ivec2(roundEven(W[v].xy * 256.0));
    const int edge = (kPointSize & 1) != 0 ? 0 : 128;
    fx += ivec2(equal(fx & 255, ivec2(edge)));
    precise vec2 snapped = vec2(fx) / 256.0;
    precise vec2 ndc = (snapped - u.pointsViewport.xy) / u.pointsViewport.zw;
    if (any(greaterThan(abs(ndc), vec2(0.999)))) return;  // beyond the margin: no pixel of it is in the target
    gl_Position = vec4(ndc, clamp(z, 0.0, 1.0), 1.0);
    gl_PointSize = float(kPointSize);
    // llvmpipe's point setup premultiplies a perspective varying by the point's 1 / w and its
    // fragment stage multiplies by rcp(1 / w) (point_persp_coeff, lp_bld_interp.c): GL's point
    // takes value * oow * (1 / oow), a rounding off the value (1 LSB at some). At w = 1 lavapipe's
    // leaves it as it is, so the rounding is made here. Flat varyings are constant: no rounding.
    precise float rw = 1.0 / O[v];
#ifdef FF_FLAT
    const vec4 c = front;
#else
    precise vec4 c = front * O[v];
    c = c * rw;
#endif
    vFront = c;
#ifdef FF_TWO_SIDE
    vBack = c;  // gl_FrontFacing is true for points: the colour is chosen here
#endif
#ifdef FF_TEXTURED
    precise vec4 t = T[v] * O[v];
    t = t * rw;
    vTexcoord = t;
#endif
    EmitVertex();
    EndPrimitive();
}

// The line (a, b) of the unfilled stage, at GL's window coordinates through the Vulkan viewport
// [-S, S]^2 (u.pointsViewport = (0, 0, S, S)), its varyings premultiplied by 1 / w (FF_GS_LINES).
void emitVertex(int v, float z, vec4 colour) {
    precise vec2 ndc = W[v].xy / u.pointsViewport.zw;
    // GL's z as it is (the pipeline clamps depth instead of clipping it); a zero-area triangle's
    // NaN (at all three vertices) becomes 0 as llvmpipe stores it
    gl_Position = vec4(ndc, isnan(z) ? 0.0 : z, 1.0);
    gl_PointSize = 1.0;
#ifdef FF_FLAT
    const vec4 c = colour;
#else
    precise vec4 c = colour * O[v];
#endif
    vFront = c;
#ifdef FF_TWO_SIDE
    vBack = c;  // the colour is chosen here
#endif
#ifdef FF_TEXTURED
    precise vec4 t = T[v] * O[v];
    vTexcoord = t;
#endif
#ifdef FF_GS_LINES
    vOow = O[v];
#endif
    EmitVertex();
}
void emitLine(int a, float za, vec4 ca, int b, float zb, vec4 cb) {
    if (any(greaterThan(abs(vec4(W[a].xy, W[b].xy)), u.pointsViewport.zwzw))) return;  // not within the viewport (planDraw makes it cover GL's)
    emitVertex(a, za, ca);
    emitVertex(b, zb, cb);
    EndPrimitive();
}

// The vertex stage's viewport mapping, a * b + c by lp_build_fmuladd: llvm.fmuladd, one rounding
// where gallivm enables FMA (kFusedViewport), else a product and a sum. GLSL's fma() cannot give
// the fused one here: llvmpipe lowers ffma to a multiply and an add (lower_ffma32). So it is done
// in double: the product of two floats is exact, the sum is rounded to odd (TwoSum's error says
// which way), and rounding that to float is the single rounding of a * b + c.
float viewportMad(float a, float b, float c) {
    if (!kFusedViewport) {
        precise float p = a * b;
        precise float r = p + c;
        return r;
    }
    precise double p = double(a) * double(b);
    precise double s = p + double(c);
    precise double bb = s - p;
    precise double err = (p - (s - bb)) + (double(c) - bb);
    uvec2 bits = unpackDouble2x32(s);  // x: the low word
    if (err != 0.0 && (bits.x & 1u) == 0u) {  // inexact and even: the odd neighbour on err's side
        if ((err > 0.0) == (s > 0.0)) bits.x += 1u;  // away from zero (an even word has no carry)
        else if (bits.x == 0u) { bits.x = 0xffffffffu; bits.y -= 1u; }
        else bits.x -= 1u;
    }
    return float(packDouble2x32(bits));
}

// cull -> twoside -> flatshade -> unfilled for one triangle (v0, v1, v2) with header flags `flags`.
void triangle(int v0, int v1, int v2, uint flags) {
    precise float ex = W[v0].x - W[v2].x, ey = W[v0].y - W[v2].y;
    precise float fx = W[v1].x - W[v2].x, fy = W[v1].y - W[v2].y;
    precise float a = ex * fy, b = ey * fx;
    precise float det = a - b;
    if (det != 0.0) {
        const bool ccw = det < 0.0;
        const int face = ccw == kFrontCCW ? 1 : 2;
        if ((face & kCull) != 0) return;
    } else if ((2 & kCull) != 0) {
        return;
    }
    // unfilled: mode[det >= 0], mode[0] the front mode when front_ccw
    const bool modeFront = kFrontCCW ? !(det >= 0.0) : (det >= 0.0);
    if ((kFaces & (modeFront ? 1 : 2)) == 0) return;
    const bool backColour = kTwoSideStage && (kFrontCCW ? det > 0.0 : det < 0.0);
    const int vs[3] = int[3](v0, v1, v2);
    float z[3] = float[3](W[v0].z, W[v1].z, W[v2].z);
    if (kOffset) {  // do_offset_tri on this triangle's copies of the vertices
        precise float invDet = 1.0 / det;
        precise float ez = W[v0].z - W[v2].z, fz = W[v1].z - W[v2].z;
        precise float a0 = ey * fz, a1 = ez * fy, b0 = ez * fx, b1 = ex * fz;
        precise float oa = a0 - a1, ob = b0 - b1;
        precise float dzdx = abs(oa * invDet), dzdy = abs(ob * invDet);
        precise float mult = (dzdx > dzdy ? dzdx : dzdy) * u.viewportDepth.w;
        precise float zoffset = u.viewportDepth.z + mult;
        for (int k = 0; k < 3; ++k) {
            precise float o = z[k] + zoffset;
            z[k] = o < 0.0 ? 0.0 : (o > 1.0 ? 1.0 : o);  // SATURATE
        }
    }
#ifdef FF_GS_LINES
    // lines(): (v2, v0), (v0, v1), (v1, v2), each where its first vertex's flags are set
    for (int j = 0; j < 3; ++j) {
        const int k = (j + 2) % 3, k1 = (k + 1) % 3;
        if ((flags & (1u << k)) == 0u || !EF[vs[k]]) continue;
#ifdef FF_FLAT
        const int c = 2, c1 = 2;  // the provoking vertex of the original triangle
#else
        const int c = vs[k], c1 = vs[k1];
#endif
        emitLine(vs[k], z[k], backColour ? B[c] : F[c], vs[k1], z[k1], backColour ? B[c1] : F[c1]);
    }
#else
    for (int k = 0; k < 3; ++k) {
        if ((flags & (1u << k)) == 0u || !EF[vs[k]]) continue;
#ifdef FF_FLAT
        const int c = 2;  // the provoking vertex of the original triangle
#else
        const int c = vs[k];
#endif
        emitPoint(vs[k], z[k], backColour ? B[c] : F[c]);
    }
#endif
}

void main() {
    uint edges = 7u;  // header flags: bit k = edge from v[k] to v[k+1] is a polygon edge
#ifdef FF_EDGE_FLAGS
    // gInternal bit k: the edge opposite corner k is a split diagonal; edge k -> k+1 is opposite k+2
    const uint internal = gInternal[0];
    edges = ((internal & 4u) != 0u ? 0u : 1u) | ((internal & 1u) != 0u ? 0u : 2u) | ((internal & 2u) != 0u ? 0u : 4u);
#endif
    uint mask0 = 0u, mask1 = 63u;
    for (int i = 0; i < 3; ++i) {
        P[i] = gl_in[i].gl_Position;
        // the vertex stage's viewport mapping: x * (1 / w), then fmuladd with scale and translate
        precise float oow = 1.0 / P[i].w;
        precise vec3 s = P[i].xyz * oow;
        W[i] = vec3(viewportMad(s.x, u.viewport.z, u.viewport.x), viewportMad(s.y, u.viewport.w, u.viewport.y),
                    viewportMad(s.z, u.viewportDepth.x, u.viewportDepth.y));
        O[i] = oow;  // draw_llvm: 1 / w by a division
        F[i] = gFront[i];
#ifdef FF_TWO_SIDE
        B[i] = gBack[i];
#else
        B[i] = gFront[i];
#endif
#ifdef FF_TEXTURED
        T[i] = gTexcoord[i];
#else
        T[i] = vec4(0.0);
#endif
        EF[i] = true;
        const uint m = clipMask(P[i]);
        mask0 |= m;
        mask1 &= m;
    }
    if (mask0 == 0u) {  // clip_tri: nothing to clip
        triangle(0, 1, 2, edges);
        return;
    }
    if (mask1 != 0u) return;  // every vertex outside one plane

    int inl[kMaxList], outl[kMaxList];
    bool inE[kMaxList], outE[kMaxList];
    inl[0] = 0; inl[1] = 1; inl[2] = 2;
    inE[0] = (edges & 1u) != 0u; inE[1] = (edges & 2u) != 0u; inE[2] = (edges & 4u) != 0u;
    int n = 3, pool = 3;
    for (int plane = 0; plane < 6; ++plane) {
        if ((mask0 & (1u << plane)) == 0u) continue;
        if (n < 3) break;
        int prev = inl[0];
        bool prevE = inE[0];
        float dpPrev = clipDist(P[prev], plane);
        if (isinf(dpPrev) || isnan(dpPrev)) return;
        inl[n] = inl[0];
        inE[n] = inE[0];
        int outCount = 0;
        for (int i = 1; i <= n; ++i) {
            const int v = inl[i];
            const bool vE = inE[i];
            const float dp = clipDist(P[v], plane);
            if (isinf(dp) || isnan(dp)) return;
            bool differentSign;
            if (dpPrev >= 0.0) {
                outE[outCount] = prevE;
                outl[outCount++] = prev;
                differentSign = dp < 0.0;
            } else {
                differentSign = !(dp < 0.0);
            }
            if (differentSign) {
                if (pool >= kPool || outCount >= kMaxList - 1) return;
                const int nv = pool++;
                outl[outCount] = nv;
                precise float denom = dp - dpPrev;
                if (dp < 0.0) {  // going out
                    if (-dp < dpPrev) {
                        precise float t = dp / denom;
                        interp(nv, t, v, prev);
                    } else {
                        precise float t = -dpPrev / denom;
                        interp(nv, t, prev, v);
                    }
                    outE[outCount] = prevE;
                    EF[nv] = false;
                } else {  // coming back in: the outside vertex's edge flag
                    if (-dpPrev < dp) {
                        precise float t = -dpPrev / denom;
                        interp(nv, t, prev, v);
                    } else {
                        precise float t = dp / denom;
                        interp(nv, t, v, prev);
                    }
                    EF[nv] = EF[prev];
                    outE[outCount] = prevE;
                }
                outCount++;
            }
            prev = v;
            prevE = vE;
            dpPrev = dp;
        }
        for (int i = 0; i < outCount; ++i) { inl[i] = outl[i]; inE[i] = outE[i]; }
        n = outCount;
    }
    if (n < 3) return;
    // emit_poly, provoking vertex last: (inlist[i-1], inlist[i], inlist[0]); edge_first = FLAG_2,
    // edge_middle = FLAG_0, edge_last = FLAG_1
    for (int i = 2; i < n; ++i) {
        uint flags = i == 2 ? ((inE[0] ? 4u : 0u) | 1u) : 1u;
        if (!inE[i - 1]) flags &= ~1u;
        if (i == n - 1 && inE[i]) flags |= 2u;
        triangle(inl[i - 1], inl[i], inl[0], flags);
    }
}
