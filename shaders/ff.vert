#version 450
// shaders/ff.vert — Mesa's fixed-function vertex program (ffvertex_prog.c) replayed instruction by
// instruction: every MAD is a separate multiply and add, every DP3/DP4 the multiplies and adds NIR
// lowers it to, RSQ is inversesqrt(), RCP is 1/x, so the NIR that lavapipe compiles matches the NIR
// llvmpipe compiles from Mesa's program, op for op. Mesa's program reaches llvmpipe with nothing
// fused (prog_to_nir does not mark it exact, so NIR's inexact rewrites do apply to it, and the one
// that matters, frcp(frsq(a)) -> fsqrt(a), is written out by hand below); SPIR-V arithmetic is contractible, and lavapipe fuses a*b+c into an FMA (also
// inside dot()), which moves a result by an ulp and, now and then, a colour by one LSB. Hence
// `precise` on every value (glslang then decorates each multiply and add NoContraction, which NIR
// keeps exact) and no dot(): glslang leaves OpDot undecorated, and an inexact fdot gets fused.
// The constants come precomputed from core/ff/lighting.cpp.
//
// Like Mesa, which generates one program per fixed-function state key (ffvertex_prog.c
// make_state_key), every piece of state the key holds is a specialisation constant here: lighting,
// the number of lights and each light's kind, eye/object space, two-side, local viewer,
// normalize/rescale, shininess zero, vertex colours, texturing. The light loop is unrolled by hand
// (one call per light, guarded by a constant), so llvmpipe runs straight-line code instead of every
// branch under a mask. backend_vk builds the key from the same FFUniforms the shader reads.
//
// ---- The lighting equation this program computes, and where each term is ----------------------
// GL 2.1 (spec 2.14.1; the manual's I = Ia*Ka + Id*Kd*max(cos theta, 0) + Is*Ks*max(cos delta, 0)^p,
// SEED.md §3, with GL's emission, global ambient, attenuation and spot terms added), per vertex:
//
//   c = e_cm + a_cm*a_cs                                            u.sceneColor[side]: col0 / bfc0 start in main()
//     + sum_i  att_i * spot_i * ( a_cm*a_cli                        u.lights[i].ambient[side]  (shade(): l.x * ...)
//                               + max(n.VP_i, 0) * d_cm*d_cli        lit(d).y * u.lights[i].diffuse[side]
//                               + f_i * max(n.h_i, 0)^s_rm * s_cm*s_cli )   lit(d).z * u.lights[i].specular[side]
//   alpha = d_cm.a (u.sceneColor[side].a, kept as alpha0 / alpha1);  c clamped to [0, 1] (front / back)
//
//   the products a_cm*a_cli, d_cm*d_cli, s_cm*s_cli and e_cm + a_cm*a_cs are computed on the CPU in
//       float, as Mesa's STATE_LIGHTPROD / STATE_LIGHTMODEL_SCENECOLOR are (core/ff/lighting.cpp);
//   n     get_transformed_normal in main(): dp3 with u.normalRows (inverse transpose of the
//         modelview; skipped when kEye is false and Mesa lights in object space), then normalize3
//         (GL_NORMALIZE, kNorm) or * u.params.z (kResc);
//   VP_i  light(): positional: P - eye (SUB), dp3 (DP3), inversesqrt (RSQ), * (MUL) = normalize;
//         directional: u.lights[i].position.xyz, normalised on the CPU;
//   h_i   light() halfv: normalize3(VP - normalize3(eye)) with a local viewer (kLocal); else the
//         CPU's u.lights[i].halfVector for a directional light, normalize3(VP + (0,0,1)) for a positional one;
//   n.VP_i, n.h_i  dots.x = dp3(n, VP), dots.y = dp3(n, halfv); dots.w = s_rm (u.params.x);
//   max(., 0), f_i, ^s_rm  lit() (OPCODE_LIT): y = max(n.VP, 0); z = 0 when n.VP <= 0 (f_i = 0),
//         else pow(max(n.h, 0), s_rm); with every shininess 0 (kShinZero) z = (n.VP > 0);
//   spot_i  light(): (cos cutoff < -VP.s ? 1 : 0) * pow(|-VP.s|, s_exp)   (u.lights[i].spot, attenuation.w);
//   att_i   light(): 1 / dp3((k_c, k_l, k_q), (1, d, d*d)) with d = sqrt(VP.VP) (attenuation.xyz);
//   att_i * spot_i  shade(): lit(d) * att scales the ambient (l.x), diffuse (l.y) and specular (l.z) weights;
//   back side (kTwo)  shade(side 1): -dots.xywz negates n.VP and n.h (normal -n) and moves the
//         negated back shininess (dots.z = -u.params.y) into w; back products [1].
// The same equation written plainly, without Mesa's order of operations: shaders/ff_textbook.vert.
#extension GL_GOOGLE_include_directive : require
#include "ff_common.glsl"

layout(location = 0) in vec4 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec2 inTexcoord;

// The outputs match ff.frag's variant (FF_FLAT, FF_TWO_SIDE, FF_TEXTURED, FF_EDGE_FLAGS; see there why they are
// build-time variants and not specialisation constants).
#ifdef FF_FLAT
#define FF_INTERP flat
#else
#define FF_INTERP
#endif
#ifdef FF_CURRENT_COLOR
// FF_CURRENT_COLOR (lighting off, no colour array): the colour is the current colour, u.color
// (saturated on the CPU as Mesa's state variable), passed on unchanged as one flat output; the
// lighting's vFront is a private variable, its writes dead. ff.frag's matching form says why.
#undef FF_TWO_SIDE
vec4 vFront;
layout(location = 0) flat out vec4 vCurrent;
#else
layout(location = 0) FF_INTERP out vec4 vFront;
#endif
#ifdef FF_TWO_SIDE
layout(location = 1) FF_INTERP out vec4 vBack;
#endif
#ifdef FF_TEXTURED
layout(location = 2) out vec4 vTexcoord;
#endif
#ifdef FF_EDGE_FLAGS
// glPolygonMode GL_LINE / GL_POINT on split quads and polygons (see ff.frag): each triangle has its
// own three corners, numbered by a one-hot coordinate, and carries its internal-edge mask.
layout(location = 4) in vec3 inCorner;
layout(location = 5) in uint inInternal;
layout(location = 3) out vec3 vCorner;
layout(location = 4) flat out uint vInternal;
#endif

// 0: Mesa's transposed form (MUL + 3 MAD by columns, used when the driver does not ask for DP4);
// 1: four DP4 with the rows; 2: GLSL's matrix * vector.
layout(constant_id = FF_SPEC_POSITION_FORM) const int kPositionForm = 0;
// The state key (backend_vk fills it from FFUniforms: flags.x bits, flags.y, lights[i].kind.x).
layout(constant_id = FF_SPEC_LIT) const bool kLit = false;          // GL_LIGHTING
layout(constant_id = FF_SPEC_NUM_LIGHTS) const int kNumLights = 0;         // enabled lights, compacted
layout(constant_id = FF_SPEC_KIND0 + 0) const int kKind0 = 0;             // FFLight::kind.x of light slot 0 ..
layout(constant_id = FF_SPEC_KIND0 + 1) const int kKind1 = 0;
layout(constant_id = FF_SPEC_KIND0 + 2) const int kKind2 = 0;
layout(constant_id = FF_SPEC_KIND0 + 3) const int kKind3 = 0;
layout(constant_id = FF_SPEC_KIND0 + 4) const int kKind4 = 0;
layout(constant_id = FF_SPEC_KIND0 + 5) const int kKind5 = 0;
layout(constant_id = FF_SPEC_KIND0 + 6) const int kKind6 = 0;
layout(constant_id = FF_SPEC_KIND0 + 7) const int kKind7 = 0;            // .. slot 7
layout(constant_id = FF_SPEC_EYE) const bool kEye = false;          // _NeedEyeCoords
layout(constant_id = FF_SPEC_TWO_SIDE) const bool kTwo = false;          // two-sided lighting
layout(constant_id = FF_SPEC_LOCAL_VIEWER) const bool kLocal = false;        // local viewer
layout(constant_id = FF_SPEC_NORMALIZE) const bool kNorm = false;         // GL_NORMALIZE
layout(constant_id = FF_SPEC_RESCALE) const bool kResc = false;         // normal scale (Mesa's rescale branch)
layout(constant_id = FF_SPEC_SHININESS_ZERO) const bool kShinZero = false;     // material_shininess_is_zero
layout(constant_id = FF_SPEC_VERTEX_COLOR) const bool kVertColor = false;    // lighting off: per-vertex colours
layout(constant_id = FF_SPEC_TEX_MATRIX) const bool kTexMatrix = false;    // texture matrix not identity (Mesa's texmat_enabled)
layout(constant_id = FF_SPEC_POINT_SIZE) const int kPointSize = 0;         // > 0: legacy GL point of this integer size
layout(constant_id = FF_SPEC_POLYGON_POINTS) const bool kPolygonPoints = false; // the points are glPolygonMode(GL_POINT) vertices
layout(constant_id = FF_SPEC_FUSED_VIEWPORT) const bool kFusedViewport = false; // the draw module's a * b + c is fused

#ifdef FF_CLIP_VIEWPORT
// Wide lines reach past GL's viewport (GL clips the segment, then draws its full width, and does
// not scissor), while lavapipe cuts every primitive at the Vulkan viewport. backend_vk records them
// under a Vulkan viewport 2^k times GL's around the same centre (rasterViewport), so x and y are
// scaled by 2^-k here, which is exact, and the window coordinates come out bit for bit the same;
// the segment is clipped at GL's view volume by four clip distances equal to the draw module's
// plane distances (w - x, w + x, w - y, w + y), so the clipped endpoints are the same too.
out gl_PerVertex { vec4 gl_Position; float gl_PointSize; float gl_ClipDistance[4]; };
#else
out gl_PerVertex { vec4 gl_Position; float gl_PointSize; };
#endif

// DP3 / DP4 as NIR lowers Mesa's exact fdot: products from the last component down, summed in that order.
float dp3(vec3 a, vec3 b) {
    precise float r = a.z * b.z + a.y * b.y;
    r = r + a.x * b.x;
    return r;
}
float dp4(vec4 a, vec4 b) {
    precise float r = a.w * b.w + a.z * b.z;
    r = r + a.y * b.y;
    r = r + a.x * b.x;
    return r;
}

vec4 transformPoint(mat4 m, vec4 v) {
    if (kPositionForm == 0) {
        precise vec4 t = m[0] * v.x;   // MUL
        t = v.y * m[1] + t;            // MAD, unfused
        t = v.z * m[2] + t;
        t = v.w * m[3] + t;
        return t;
    } else if (kPositionForm == 1) {
        mat4 r = transpose(m);
        precise vec4 t = vec4(dp4(v, r[0]), dp4(v, r[1]), dp4(v, r[2]), dp4(v, r[3]));
        return t;
    }
    precise vec4 t = m * v;
    return t;
}

vec3 normalize3(vec3 v) {  // DP3, RSQ, MUL
    precise vec3 r = v * inversesqrt(dp3(v, v));
    return r;
}

// GL's vertex colour clamp as llvmpipe runs it: the draw module clamps the COLOR/BCOLOR outputs
// (draw_llvm.c do_clamp_vertex_color, clamp_vertex_color on in compatibility GL) with
// lp_build_clamp = max(min(a, 1), 0) on SSE/AVX minps/maxps, which return their second operand
// when one is NaN: a NaN channel becomes 1, not 0 (a specular power that overflows to infinity
// times a zero specular product gives one). lavapipe clamps nothing, so the shader does it.
vec4 clampVertexColor(vec4 c) { return mix(clamp(c, 0.0, 1.0), vec4(1.0), isnan(c)); }

vec4 lit(vec4 d) {  // OPCODE_LIT
    precise float w = max(min(d.w, 128.0), -128.0);
    precise float p = pow(max(d.y, 0.0), w);
    precise vec4 r = vec4(1.0, max(d.x, 0.0), (0.0 >= d.x) ? 0.0 : p, 1.0);
    return r;
}

// One light's contribution to one side (0 front, 1 back); `kind` and `i` are constants at every call.
vec4 shade(const int i, const int side, const bool hasAtt, const float att, const vec4 dots, vec4 c) {
    // back face: negate and swap z/w (the negated back shininess becomes positive in w)
    precise vec4 d = side == 0 ? dots : -dots.xywz;
    precise vec4 l;
    precise vec4 r = c;
    if (hasAtt) {
        l = lit(d) * att;
        r = l.x * u.lights[i].ambient[side] + r;  // MAD, unfused
    } else if (!kShinZero) {
        l = lit(d);
        r = u.lights[i].ambient[side] + r;
    } else {
        l = max(vec4(0.0, 0.0, 0.0, 1.0), d);
        l.z = (0.0 < d.z) ? 1.0 : 0.0;
        r = u.lights[i].ambient[side] + r;
    }
    r = l.y * u.lights[i].diffuse[side] + r;
    r = l.z * u.lights[i].specular[side] + r;
    return r;
}

// Light i (slot in u.lights) of kind `kind`, added to col0 / bfc0 (ffvertex_prog build_lighting's loop body).
void light(const int i, const int kind, const vec3 n, const vec4 eye, inout vec4 dots, inout vec4 col0, inout vec4 bfc0) {
    const bool positional = (kind & kPositional) != 0;
    precise vec3 VP;
    precise float dist = 0.0, dd = 0.0;
    if (positional) {
        VP = u.lights[i].position.xyz - eye.xyz;   // SUB
        dd = dp3(VP, VP);                          // DP3
        dist = inversesqrt(dd);                    // RSQ
        VP = VP * dist;                            // MUL
    } else {
        VP = u.lights[i].position.xyz;
    }

    // calculate_light_attenuation
    bool hasAtt = false;
    precise float att = 0.0;
    if ((kind & kSpot) != 0) {
        precise float spot = dp3(-VP, u.lights[i].spot.xyz);
        float slt = (u.lights[i].spot.w < spot) ? 1.0 : 0.0;
        spot = pow(abs(spot), u.lights[i].attenuation.w);
        att = slt * spot;
        hasAtt = true;
    }
    if ((kind & kAttenuated) != 0 && positional) {
        // RCP dist.yz of the RSQ above: Mesa's program is not exact NIR, so nir_opt_algebraic's
        // inexact rule frcp(frsq(a)) -> fsqrt(a) rewrites it (gallivm does not lower fsqrt), and
        // llvmpipe computes the distance as sqrt(VP.VP). `precise` blocks that rule here, so the
        // shader writes the sqrt itself (1 LSB at rare pixels of attenuated lights otherwise).
        precise float dy = sqrt(dd);
        precise float dx = dist * dy;              // MUL dist.xz, dist.y
        precise float dz = dy * dy;
        precise float d = dp3(u.lights[i].attenuation.xyz, vec3(dx, dy, dz));  // DP3
        if (hasAtt) att = (1.0 / d) * att;
        else att = 1.0 / d;
        hasAtt = true;
    }

    precise vec3 halfv = vec3(0.0);
    if (!kShinZero) {
        if (kLocal) {
            precise vec3 eyeHat = normalize3(eye.xyz);
            halfv = normalize3(VP - eyeHat);
        } else if (!positional) {
            halfv = u.lights[i].halfVector.xyz;
        } else {
            halfv = normalize3(VP + vec3(0.0, 0.0, 1.0));
        }
    }

    if (kShinZero) {
        dots = vec4(dp3(n, VP));
    } else {
        dots.x = dp3(n, VP);
        dots.y = dp3(n, halfv);
    }

    col0 = shade(i, 0, hasAtt, att, dots, col0);
    if (kTwo) bfc0 = shade(i, 1, hasAtt, att, dots, bfc0);
}

// a * b + c with one rounding, as the draw module's viewport mapping computes it where gallivm
// enables FMA (lp_build_fmuladd: llvm.fmuladd; kFusedViewport, DeviceLimits::fusedViewport), else
// a product and a sum. GLSL's fma() cannot give it: llvmpipe lowers ffma to a multiply and an add.
// Float only (ff.vert may not need shaderFloat64): Dekker's exact product p + e, TwoSum of c and p
// (th + tl), tl + e rounded to odd, then one rounding to nearest: Boldo and Melquiond's emulated
// FMA. tests/test_fused_mad.cpp runs the same steps in C++ against std::fma on 12 million inputs,
// window mappings and cancellations among them. Outside |a|, |b| < 1e30 the split could
// overflow; no point inside the clip volume gets there, so that falls back to the unfused form.
float fusedMad(float a, float b, float c) {
    precise float p = a * b;
    if (!kFusedViewport || !(abs(a) < 1e30 && abs(b) < 1e30)) {
        precise float r = p + c;
        return r;
    }
    precise float ca = 4097.0 * a;
    precise float ah = ca - (ca - a);
    precise float al = a - ah;
    precise float cb = 4097.0 * b;
    precise float bh = cb - (cb - b);
    precise float bl = b - bh;
    precise float e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;  // a * b = p + e exactly
    precise float th = c + p;
    precise float bb = th - p;
    precise float tl = (p - (th - bb)) + (c - bb);                   // c + p = th + tl exactly
    precise float v = tl + e;
    precise float b2 = v - tl;
    precise float err = (tl - (v - b2)) + (e - b2);                  // tl + e = v + err exactly
    uint bits = floatBitsToUint(v);
    if (err != 0.0 && (bits & 1u) == 0u) {                            // round tl + e to odd
        if (v == 0.0) bits = err > 0.0 ? 1u : 0x80000001u;
        else bits = ((err > 0.0) == (v > 0.0)) ? bits + 1u : bits - 1u;
    }
    precise float z = th + uintBitsToFloat(bits);
    return z;
}

// GL's window x, y of a vertex from its normalised device coordinates.
vec2 viewportMap(vec2 ndc) {
    return vec2(fusedMad(ndc.x, u.viewport.z, u.viewport.x), fusedMad(ndc.y, u.viewport.w, u.viewport.y));
}

// Legacy GL points (llvmpipe lp_setup_point.c, non-sprite rules): the size is an integer and the
// square's pixels follow from the centre snapped to 1/256 pixel. Vulkan rasterises a point as a
// square of gl_PointSize around the position, so the position is moved to the centre of GL's
// pixel square [x0, x0 + size) in window space; clip z and w stay, so depth is unchanged.
vec4 legacyPoint(vec4 clip) {
    precise float invW = 1.0 / clip.w;
    precise vec2 ndc = clip.xy * invW;
    const vec2 win = viewportMap(ndc);                          // draw module: x * (1/w) * scale + translate
    const int n = kPointSize;
    ivec2 fx = ivec2(roundEven(win * 256.0));                 // subpixel_snap (FIXED_ORDER 8)
    ivec2 p0;
    if (n == 1) p0 = fx >> 8;
    else if ((n & 1) != 0) p0 = (fx >> 8) - (n - 1) / 2;
    else p0 = ((fx + 128) >> 8) - n / 2;
    vec2 centre = vec2(p0) + 0.5 * float(n);                  // edges on pixel boundaries, centres inside
    // Back to clip space through the Vulkan viewport of the draw: GL does not cut a wide point at
    // the edge of its viewport, lavapipe cuts every primitive at the Vulkan one, so backend_vk
    // records wide points under a viewport that covers the target (rasterViewport) and the square
    // lands on the same pixels.
    precise vec2 back = (centre - u.rasterViewport.xy) / u.rasterViewport.zw * clip.w;
    return vec4(back, clip.zw);
}

// Points of glPolygonMode(GL_POINT): the vertices still decide facing (culling) and the polygon
// offset slope, so they may not move to the square's centre. Vulkan's square and GL's legacy one
// cover the same pixels except when the snapped position lies exactly on a pixel edge (odd sizes)
// or a pixel centre (even sizes), where Vulkan's square is one pixel to the left (below); only then
// is the vertex nudged by 1/256 pixel. Every other vertex keeps its exact position.
vec4 nudgedPoint(vec4 clip) {
    precise float invW = 1.0 / clip.w;
    precise vec2 ndc = clip.xy * invW;
    const vec2 win = viewportMap(ndc);
    const ivec2 fx = ivec2(roundEven(win * 256.0));
    const int edge = (kPointSize & 1) != 0 ? 0 : 128;
    const bvec2 onEdge = equal(fx & 255, ivec2(edge));
    if (!any(onEdge)) return clip;
    vec2 moved = (vec2(fx) + vec2(onEdge)) / 256.0;
    precise vec2 back = (moved - u.viewport.xy) / u.viewport.zw * clip.w;
    return vec4(back, clip.zw);
}

// GL clips a point by its vertex (Mesa's draw module: w - x < 0, w + x < 0, ... for x, y, z): a
// point whose centre is outside the clip volume is gone, however wide. Vulkan clips wide points
// against the window instead, so lavapipe draws the part of the square that reaches into it.
bool outsideClipVolume(vec4 c) {
    return c.w - c.x < 0.0 || c.w + c.x < 0.0 || c.w - c.y < 0.0 || c.w + c.y < 0.0 || c.w - c.z < 0.0 || c.w + c.z < 0.0;
}

void main() {
#ifdef FF_CURRENT_COLOR
    vCurrent = u.color;
#endif
    precise vec4 pos = transformPoint(u.mvp, inPosition);  // precise inside
    if (kPointSize > 0 && kPolygonPoints) {
        gl_Position = nudgedPoint(pos);
        gl_PointSize = float(kPointSize);
    } else if (kPointSize > 0) {
        // A clipped GL point goes beyond the far plane, where lavapipe discards it too.
        gl_Position = outsideClipVolume(pos) ? vec4(0.0, 0.0, 2.0, 1.0) : legacyPoint(pos);
        gl_PointSize = float(kPointSize);
    } else {
        gl_Position = pos;
        gl_PointSize = 1.0;
    }
#ifdef FF_CLIP_VIEWPORT
    gl_ClipDistance[0] = pos.w - pos.x;
    gl_ClipDistance[1] = pos.x + pos.w;
    gl_ClipDistance[2] = pos.w - pos.y;
    gl_ClipDistance[3] = pos.y + pos.w;
    gl_Position = vec4(pos.xy * (u.viewport.zw / u.rasterViewport.zw), pos.zw);
#endif
#ifdef FF_EDGE_FLAGS
    vCorner = inCorner;
    vInternal = inInternal;
#endif
#ifdef FF_TEXTURED
    precise vec4 tc = vec4(inTexcoord, 0.0, 1.0);        // glTexCoord2f: (s, t, 0, 1)
    if (kTexMatrix) tc = transformPoint(u.texMatrix, tc);  // MUL + 3 MAD by columns, like the position
    vTexcoord = tc;
#endif

    // (Lighting off without vertex colours: Mesa's fragment program reads the current colour
    // itself, and so does ff.frag; the output below is then unused.)
    if (!kLit) {
        vec4 c = kVertColor ? inColor : u.color;
        c = clamp(c, 0.0, 1.0);
        vFront = c;
#ifdef FF_TWO_SIDE
        vBack = c;
#endif
        return;
    }

    // get_transformed_normal
    precise vec3 n = inNormal;
    if (kEye) n = vec3(dp3(n, u.normalRows[0].xyz), dp3(n, u.normalRows[1].xyz), dp3(n, u.normalRows[2].xyz));
    if (kNorm) n = normalize3(n);
    else if (kResc) n = n * u.params.z;

    precise vec4 eye = vec4(0.0);
    if (kEye) eye = transformPoint(u.modelview, inPosition);

    precise vec4 dots = vec4(0.0);
    if (!kShinZero) {
        dots.w = u.params.x;
        if (kTwo) dots.z = -u.params.y;
    }
    precise vec4 col0 = u.sceneColor[0];
    precise vec4 bfc0 = u.sceneColor[1];
    const float alpha0 = col0.a, alpha1 = bfc0.a;

    if (kNumLights > 0) light(0, kKind0, n, eye, dots, col0, bfc0);
    if (kNumLights > 1) light(1, kKind1, n, eye, dots, col0, bfc0);
    if (kNumLights > 2) light(2, kKind2, n, eye, dots, col0, bfc0);
    if (kNumLights > 3) light(3, kKind3, n, eye, dots, col0, bfc0);
    if (kNumLights > 4) light(4, kKind4, n, eye, dots, col0, bfc0);
    if (kNumLights > 5) light(5, kKind5, n, eye, dots, col0, bfc0);
    if (kNumLights > 6) light(6, kKind6, n, eye, dots, col0, bfc0);
    if (kNumLights > 7) light(7, kKind7, n, eye, dots, col0, bfc0);

    precise vec4 front = clampVertexColor(vec4(col0.rgb, alpha0));
    precise vec4 back = kTwo ? clampVertexColor(vec4(bfc0.rgb, alpha1)) : front;
    vFront = front;
#ifdef FF_TWO_SIDE
    vBack = back;
#endif
}
