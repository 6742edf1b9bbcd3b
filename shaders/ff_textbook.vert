#version 450
// shaders/ff_textbook.vert — the GL 2.1 fixed-function vertex stage written the way the
// specification (section 2.14.1, "Lighting") and the lab manual (SEED.md §3) state it: plain
// GLSL, dot(), normalize(), pow(), no `precise`, no Mesa instruction order. It is the readable
// twin of ff.vert, which replays Mesa's program op for op so that lavapipe rounds exactly like
// llvmpipe; the difference between the two images is the lesson of why bit-exactness needs
// Mesa's order of operations.
//
// Interface: the same inputs, outputs, uniform block (ff_common.glsl) and specialisation
// constants (FF_SPEC_* of core/ff/shader_interface.h) as ff.vert, and the same build-time variants (FF_FLAT,
// FF_TWO_SIDE, FF_TEXTURED, FF_EDGE_FLAGS, FF_CLIP_VIEWPORT), so a pipeline can take either
// module. The uniforms are ff.vert's: light x material products and the scene colour come
// precomputed (core/ff/lighting.cpp), and when Mesa lights in object space (kEye false: only
// directional lights, no local viewer, a length-preserving modelview) the light and spot
// directions arrive in object space; this shader turns them back into eye space and always
// lights in eye space, as the specification describes.
//
// Selected with `--shader textbook` (render, conform, agreement): VkOptions::shader.
//
// The equation, per vertex, for the front colour (the back one uses -n and the back material):
//
//   c = e_cm + a_cm * a_cs
//     + sum over enabled lights i of  att_i * spot_i * ( a_cm * a_cli
//                                                      + max(n . VP_i, 0) * d_cm * d_cli
//                                                      + f_i * max(n . h_i, 0)^s_rm * s_cm * s_cli )
//   alpha = the diffuse alpha of the material;  c clamped to [0, 1]
//
//   VP_i   unit vector from the vertex to the light (directional light: its direction)
//   h_i    normalize(VP_i + (0, 0, 1)), or normalize(VP_i - normalize(eye position)) with a local viewer
//   f_i    1 if n . VP_i > 0, else 0 (no highlight on a face turned away from the light)
//   att_i  1 / (k_c + k_l * d + k_q * d^2) for a positional light at distance d, else 1
//   spot_i max(-VP_i . s_i, 0)^s_exp inside the cone (-VP_i . s_i >= cos cutoff), 0 outside; 1 if not a spot
#extension GL_GOOGLE_include_directive : require
#include "ff_common.glsl"

layout(location = 0) in vec4 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec2 inTexcoord;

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
layout(location = 4) in vec3 inCorner;
layout(location = 5) in uint inInternal;
layout(location = 3) out vec3 vCorner;
layout(location = 4) flat out uint vInternal;
#endif

// The same constants as ff.vert (backend_vk fills them from FFUniforms). kPositionForm only
// chooses ff.vert's instruction order; here the position is simply mvp * v.
layout(constant_id = FF_SPEC_POSITION_FORM) const int kPositionForm = 0;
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
layout(constant_id = FF_SPEC_EYE) const bool kEye = false;          // the constants are in eye space (else object space)
layout(constant_id = FF_SPEC_TWO_SIDE) const bool kTwo = false;          // GL_LIGHT_MODEL_TWO_SIDE
layout(constant_id = FF_SPEC_LOCAL_VIEWER) const bool kLocal = false;        // GL_LIGHT_MODEL_LOCAL_VIEWER
layout(constant_id = FF_SPEC_NORMALIZE) const bool kNorm = false;         // GL_NORMALIZE
layout(constant_id = FF_SPEC_RESCALE) const bool kResc = false;         // scale normals by u.params.z (GL_RESCALE_NORMAL)
layout(constant_id = FF_SPEC_SHININESS_ZERO) const bool kShinZero = false;     // every shininess is 0 (unused: pow(x, 0) = 1 is written out)
layout(constant_id = FF_SPEC_VERTEX_COLOR) const bool kVertColor = false;    // lighting off: per-vertex colours
layout(constant_id = FF_SPEC_TEX_MATRIX) const bool kTexMatrix = false;    // the texture matrix is not identity
layout(constant_id = FF_SPEC_POINT_SIZE) const int kPointSize = 0;         // > 0: a legacy GL point of this integer size
layout(constant_id = FF_SPEC_POLYGON_POINTS) const bool kPolygonPoints = false; // the points are glPolygonMode(GL_POINT) vertices

#ifdef FF_CLIP_VIEWPORT
out gl_PerVertex { vec4 gl_Position; float gl_PointSize; float gl_ClipDistance[4]; };
#else
out gl_PerVertex { vec4 gl_Position; float gl_PointSize; };
#endif

int lightKind(int i) {
    return i == 0 ? kKind0 : i == 1 ? kKind1 : i == 2 ? kKind2 : i == 3 ? kKind3 : i == 4 ? kKind4 : i == 5 ? kKind5 : i == 6 ? kKind6 : kKind7;
}

// Object-space directions back to eye space (only used when kEye is false, where the modelview
// is a rotation plus translation, so its upper 3x3 is the rotation).
vec3 toEye(vec3 v) { return kEye ? v : mat3(u.modelview) * v; }

// One side's colour: `side` 0 front (normal n), 1 back (normal -n, back material products).
vec4 lightSide(int side, vec3 n, vec3 eye) {
    const float shininess = side == 0 ? u.params.x : u.params.y;
    vec3 c = u.sceneColor[side].rgb;                   // e_cm + a_cm * a_cs
    for (int i = 0; i < kNumLights; ++i) {
        const int kind = lightKind(i);
        const bool positional = (kind & kPositional) != 0;
        const FFLight L = u.lights[i];

        vec3 VP;                                       // vertex -> light, unit length
        float att = 1.0;
        if (positional) {
            const vec3 d = L.position.xyz - eye;
            const float dist = length(d);
            VP = d / dist;
            if ((kind & kAttenuated) != 0) att = 1.0 / (L.attenuation.x + L.attenuation.y * dist + L.attenuation.z * dist * dist);
        } else {
            VP = normalize(toEye(L.position.xyz));
        }

        float spot = 1.0;
        if ((kind & kSpot) != 0) {
            const float cosAngle = dot(-VP, normalize(toEye(L.spot.xyz)));
            spot = cosAngle >= L.spot.w ? pow(max(cosAngle, 0.0), L.attenuation.w) : 0.0;
        }

        const vec3 h = kLocal ? normalize(VP - normalize(eye)) : normalize(VP + vec3(0.0, 0.0, 1.0));
        const float nDotVP = max(dot(n, VP), 0.0);
        const float nDotH = max(dot(n, h), 0.0);
        const float f = nDotVP > 0.0 ? 1.0 : 0.0;
        const float highlight = shininess == 0.0 ? 1.0 : pow(nDotH, shininess);

        c += att * spot * (L.ambient[side].rgb + nDotVP * L.diffuse[side].rgb + f * highlight * L.specular[side].rgb);
    }
    return clamp(vec4(c, u.sceneColor[side].a), 0.0, 1.0);
}

// Legacy GL points, as in ff.vert but written plainly: integer size, centre snapped to 1/256 pixel.
vec4 legacyPoint(vec4 clip) {
    const vec2 win = clip.xy / clip.w * u.viewport.zw + u.viewport.xy;
    const int n = kPointSize;
    const ivec2 fx = ivec2(roundEven(win * 256.0));
    ivec2 p0;
    if (n == 1) p0 = fx >> 8;
    else if ((n & 1) != 0) p0 = (fx >> 8) - (n - 1) / 2;
    else p0 = ((fx + 128) >> 8) - n / 2;
    const vec2 centre = vec2(p0) + 0.5 * float(n);
    return vec4((centre - u.rasterViewport.xy) / u.rasterViewport.zw * clip.w, clip.zw);
}

vec4 nudgedPoint(vec4 clip) {
    const vec2 win = clip.xy / clip.w * u.viewport.zw + u.viewport.xy;
    const ivec2 fx = ivec2(roundEven(win * 256.0));
    const bvec2 onEdge = equal(fx & 255, ivec2((kPointSize & 1) != 0 ? 0 : 128));
    if (!any(onEdge)) return clip;
    const vec2 moved = (vec2(fx) + vec2(onEdge)) / 256.0;
    return vec4((moved - u.viewport.xy) / u.viewport.zw * clip.w, clip.zw);
}

bool outsideClipVolume(vec4 c) { return any(greaterThan(abs(c.xyz), vec3(c.w))); }

void main() {
#ifdef FF_CURRENT_COLOR
    vCurrent = u.color;
#endif
    const vec4 clip = u.mvp * inPosition;                 // object -> clip: projection * modelview
    if (kPointSize > 0 && kPolygonPoints) {
        gl_Position = nudgedPoint(clip);
        gl_PointSize = float(kPointSize);
    } else if (kPointSize > 0) {
        gl_Position = outsideClipVolume(clip) ? vec4(0.0, 0.0, 2.0, 1.0) : legacyPoint(clip);
        gl_PointSize = float(kPointSize);
    } else {
        gl_Position = clip;
        gl_PointSize = 1.0;
    }
#ifdef FF_CLIP_VIEWPORT
    gl_ClipDistance[0] = clip.w - clip.x;
    gl_ClipDistance[1] = clip.x + clip.w;
    gl_ClipDistance[2] = clip.w - clip.y;
    gl_ClipDistance[3] = clip.y + clip.w;
    gl_Position = vec4(clip.xy * (u.viewport.zw / u.rasterViewport.zw), clip.zw);
#endif
#ifdef FF_EDGE_FLAGS
    vCorner = inCorner;
    vInternal = inInternal;
#endif
#ifdef FF_TEXTURED
    const vec4 tc = vec4(inTexcoord, 0.0, 1.0);           // glTexCoord2f: (s, t, 0, 1)
    vTexcoord = kTexMatrix ? u.texMatrix * tc : tc;
#endif

    if (!kLit) {                                          // lighting off: glColor, clamped
        const vec4 c = clamp(kVertColor ? inColor : u.color, 0.0, 1.0);
        vFront = c;
#ifdef FF_TWO_SIDE
        vBack = c;
#endif
        return;
    }

    // The normal in eye space: the inverse transpose of the modelview's upper 3x3 (rows in
    // u.normalRows), then GL_NORMALIZE or GL_RESCALE_NORMAL.
    vec3 n = inNormal * mat3(u.normalRows[0].xyz, u.normalRows[1].xyz, u.normalRows[2].xyz);  // row i . normal
    if (kNorm) n = normalize(n);
    else if (kResc) n *= u.params.z;
    const vec3 eye = (u.modelview * inPosition).xyz;      // the vertex in eye space

    vFront = lightSide(0, n, eye);
#ifdef FF_TWO_SIDE
    vBack = kTwo ? lightSide(1, -n, eye) : vFront;
#endif
}
