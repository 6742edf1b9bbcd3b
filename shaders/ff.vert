#version 450
// shaders/ff.vert — Mesa's fixed-function vertex program (ffvertex_prog.c) replayed instruction by
// instruction: every MAD is fma(), every DP3/DP4 is dot(), RSQ is inversesqrt(), RCP is 1/x, so the
// NIR that lavapipe compiles matches the NIR llvmpipe compiles from Mesa's program, op for op.
// The constants come precomputed from core/ff_lighting.cpp.
#extension GL_GOOGLE_include_directive : require
#include "ff_common.glsl"

layout(location = 0) in vec4 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inColor;

layout(location = 0) out vec4 vFront;
layout(location = 1) out vec4 vBack;
layout(location = 2) flat out vec4 fFront;
layout(location = 3) flat out vec4 fBack;

// 0: Mesa's transposed form (MUL + 3 MAD by columns, used when the driver does not ask for DP4);
// 1: four DP4 with the rows; 2: GLSL's matrix * vector.
layout(constant_id = 0) const int kPositionForm = 0;

out gl_PerVertex { vec4 gl_Position; float gl_PointSize; };

vec4 transformPoint(mat4 m, vec4 v) {
    if (kPositionForm == 0) {
        vec4 t = m[0] * v.x;           // MUL
        t = fma(vec4(v.y), m[1], t);   // MAD
        t = fma(vec4(v.z), m[2], t);
        return fma(vec4(v.w), m[3], t);
    } else if (kPositionForm == 1) {
        mat4 r = transpose(m);
        return vec4(dot(v, r[0]), dot(v, r[1]), dot(v, r[2]), dot(v, r[3]));
    }
    return m * v;
}

vec3 normalize3(vec3 v) { return v * inversesqrt(dot(v, v)); }  // DP3, RSQ, MUL

vec4 lit(vec4 d) {  // OPCODE_LIT
    float w = max(min(d.w, 128.0), -128.0);
    float p = pow(max(d.y, 0.0), w);
    return vec4(1.0, max(d.x, 0.0), (0.0 >= d.x) ? 0.0 : p, 1.0);
}

void main() {
    gl_Position = transformPoint(u.mvp, inPosition);
    gl_PointSize = 1.0;
    const int fl = u.flags.x;

    if ((fl & kLighting) == 0) {
        vec4 c = (fl & kVertexColor) != 0 ? inColor : u.color;
        c = clamp(c, 0.0, 1.0);
        vFront = c; vBack = c; fFront = c; fBack = c;
        return;
    }

    const bool twoSide = (fl & kTwoSide) != 0;
    const bool shinZero = (fl & kShininessZero) != 0;
    const bool eyeSpace = (fl & kEyeSpace) != 0;

    // get_transformed_normal
    vec3 n = inNormal;
    if (eyeSpace) n = vec3(dot(n, u.normalRows[0].xyz), dot(n, u.normalRows[1].xyz), dot(n, u.normalRows[2].xyz));
    if ((fl & kNormalize) != 0) n = normalize3(n);
    else if ((fl & kRescale) != 0) n = n * u.params.z;

    vec4 eye = vec4(0.0);
    if (eyeSpace) eye = transformPoint(u.modelview, inPosition);

    vec4 dots = vec4(0.0);
    if (!shinZero) {
        dots.w = u.params.x;
        if (twoSide) dots.z = -u.params.y;
    }
    vec4 col0 = u.sceneColor[0];
    vec4 bfc0 = u.sceneColor[1];
    const float alpha0 = col0.a, alpha1 = bfc0.a;

    for (int i = 0; i < u.flags.y; ++i) {
        const int kind = u.lights[i].kind.x;
        const bool positional = (kind & kPositional) != 0;
        vec3 VP;
        float dist = 0.0;
        if (positional) {
            VP = u.lights[i].position.xyz - eye.xyz;   // SUB
            dist = inversesqrt(dot(VP, VP));           // DP3, RSQ
            VP = VP * dist;                            // MUL
        } else {
            VP = u.lights[i].position.xyz;
        }

        // calculate_light_attenuation
        bool hasAtt = false;
        float att = 0.0;
        if ((kind & kSpot) != 0) {
            float spot = dot(-VP, u.lights[i].spot.xyz);
            float slt = (u.lights[i].spot.w < spot) ? 1.0 : 0.0;
            spot = pow(abs(spot), u.lights[i].attenuation.w);
            att = slt * spot;
            hasAtt = true;
        }
        if ((kind & kAttenuated) != 0 && positional) {
            float dy = 1.0 / dist;                     // RCP dist.yz
            float dx = dist * dy;                      // MUL dist.xz, dist.y
            float dz = dy * dy;
            float d = dot(u.lights[i].attenuation.xyz, vec3(dx, dy, dz));  // DP3
            if (hasAtt) att = (1.0 / d) * att;
            else att = 1.0 / d;
            hasAtt = true;
        }

        vec3 halfv = vec3(0.0);
        if (!shinZero) {
            if ((fl & kLocalViewer) != 0) {
                vec3 eyeHat = normalize3(eye.xyz);
                halfv = normalize3(VP - eyeHat);
            } else if (!positional) {
                halfv = u.lights[i].halfVector.xyz;
            } else {
                halfv = normalize3(VP + vec3(0.0, 0.0, 1.0));
            }
        }

        if (shinZero) {
            dots = vec4(dot(n, VP));
        } else {
            dots.x = dot(n, VP);
            dots.y = dot(n, halfv);
        }

        for (int side = 0; side < (twoSide ? 2 : 1); ++side) {
            // back face: negate and swap z/w (the negated back shininess becomes positive in w)
            vec4 d = side == 0 ? dots : -dots.xywz;
            vec4 l;
            vec4 c = side == 0 ? col0 : bfc0;
            if (hasAtt) {
                l = lit(d) * att;
                c = fma(vec4(l.x), u.lights[i].ambient[side], c);
            } else if (!shinZero) {
                l = lit(d);
                c = u.lights[i].ambient[side] + c;
            } else {
                l = max(vec4(0.0, 0.0, 0.0, 1.0), d);
                l.z = (0.0 < d.z) ? 1.0 : 0.0;
                c = u.lights[i].ambient[side] + c;
            }
            c = fma(vec4(l.y), u.lights[i].diffuse[side], c);
            c = fma(vec4(l.z), u.lights[i].specular[side], c);
            if (side == 0) col0 = c; else bfc0 = c;
        }
    }

    vec4 front = clamp(vec4(col0.rgb, alpha0), 0.0, 1.0);
    vec4 back = twoSide ? clamp(vec4(bfc0.rgb, alpha1), 0.0, 1.0) : front;
    vFront = front; vBack = back; fFront = front; fBack = back;
}
