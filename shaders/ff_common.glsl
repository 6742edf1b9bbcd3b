// shaders/ff_common.glsl — the per-draw block shared by ff.vert and ff.frag (core/ff/lighting.h, std140).
// The block's members and the flag bits are defined once, for C++ and GLSL, in
// core/ff/shader_interface.h (which documents each member).
#include "core/ff/shader_interface.h"
#define FF_V(type, name) type name;
#define FF_A(type, name, n) type name[n];
struct FFLight {
    FF_LIGHT_MEMBERS(FF_V, FF_A)
};

#ifdef FF_FRAGMENT_BLOCK
// The fragment stage reads only flags (its alpha test) and color, two neighbouring members of the
// same per-draw constants: set 2 gives them to it alone (core::kFFFragmentOffset, 32 bytes), and
// backend_vk binds it again only when they change (docs/design-notes.md, "The fragment stage's
// constants in a set of their own").
layout(std140, set = 2, binding = 0) uniform FFFragmentBlock {
    ivec4 flags;
    vec4 color;
} u;
#else
layout(std140, set = 0, binding = 0) uniform FFBlock {
    FF_BLOCK_MEMBERS(FF_V, FF_A)
} u;
#endif

const int kLighting = FF_FLAG_LIGHTING, kTwoSide = FF_FLAG_TWO_SIDE, kLocalViewer = FF_FLAG_LOCAL_VIEWER,
          kNormalize = FF_FLAG_NORMALIZE, kRescale = FF_FLAG_RESCALE, kEyeSpace = FF_FLAG_EYE_SPACE,
          kShininessZero = FF_FLAG_SHININESS_ZERO, kVertexColor = FF_FLAG_VERTEX_COLOR, kAlphaTest = FF_FLAG_ALPHA_TEST;
const int kPositional = FF_LIGHT_POSITIONAL, kSpot = FF_LIGHT_SPOT, kAttenuated = FF_LIGHT_ATTENUATED;
