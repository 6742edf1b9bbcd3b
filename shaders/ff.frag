#version 450
// shaders/ff.frag — fixed-function fragment stage: primary colour (front or back by the
// primitive's facing when two-sided lighting is on), flat or smooth, then llvmpipe's 8-bit alpha test.
#extension GL_GOOGLE_include_directive : require
#include "ff_common.glsl"

layout(location = 0) in vec4 vFront;
layout(location = 1) in vec4 vBack;
layout(location = 2) flat in vec4 fFront;
layout(location = 3) flat in vec4 fBack;
layout(location = 0) out vec4 outColor;

layout(constant_id = 1) const bool kFlat = false;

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
    const bool useBack = (u.flags.x & kTwoSide) != 0 && !gl_FrontFacing;
    vec4 c = kFlat ? (useBack ? fBack : fFront) : (useBack ? vBack : vFront);
    if ((u.flags.x & kAlphaTest) != 0) {
        int a8 = int(roundEven(clamp(c.a, 0.0, 1.0) * 255.0));
        if (!alphaPasses(a8, u.flags.w, u.flags.z)) discard;
    }
    outColor = c;
}
