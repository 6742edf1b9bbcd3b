// core/ff/lighting.h — the CPU half of Mesa's fixed-function vertex lighting (ffvertex_prog.c).
//
// Mesa 22 turns fixed-function T&L into a vertex program whose constants (STATE_LIGHTPROD,
// STATE_LIGHTMODEL_SCENECOLOR, STATE_LIGHT_POSITION_NORMALIZED, STATE_LIGHT_HALF_VECTOR, ...)
// are computed on the CPU in float. ffUniforms() computes the same constants, in the same
// arithmetic order, so that shaders/ff.vert (which replays the program's instructions) rounds
// exactly like llvmpipe running Mesa's program.
//
// The struct is laid out for std140 (only vec4 / mat4 / ivec4 members) and is uploaded as is.
// No GL, Vulkan or window headers here.
#pragma once
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "core/ff/shader_interface.h"
#include "core/frame.h"

namespace lockstep::core {

// Bits of FFUniforms::flags.x (values: core/ff/shader_interface.h, shared with the shaders)
enum FFFlag : std::int32_t {
    kFFLighting = FF_FLAG_LIGHTING,
    kFFTwoSide = FF_FLAG_TWO_SIDE,
    kFFLocalViewer = FF_FLAG_LOCAL_VIEWER,
    kFFNormalize = FF_FLAG_NORMALIZE,
    kFFRescale = FF_FLAG_RESCALE,
    kFFEyeSpace = FF_FLAG_EYE_SPACE,
    kFFShininessZero = FF_FLAG_SHININESS_ZERO,
    kFFVertexColor = FF_FLAG_VERTEX_COLOR,
    kFFAlphaTest = FF_FLAG_ALPHA_TEST,
    kFFFlat = FF_FLAG_FLAT,
};

// Bits of FFLight::kind.x
enum FFLightFlag : std::int32_t {
    kFFLightPositional = FF_LIGHT_POSITIONAL,
    kFFLightSpot = FF_LIGHT_SPOT,
    kFFLightAttenuated = FF_LIGHT_ATTENUATED,
};

constexpr int kFFMaxLights = FF_MAX_LIGHTS;

// The std140 block of shaders/ff_common.glsl, expanded from the same member list
// (FF_LIGHT_MEMBERS / FF_BLOCK_MEMBERS in core/ff/shader_interface.h, which documents each member).
namespace ffglsl {
using vec4 = glm::vec4;
using ivec4 = glm::ivec4;
using mat4 = glm::mat4;
}  // namespace ffglsl
#define LOCKSTEP_FF_V(type, name) ffglsl::type name;
#define LOCKSTEP_FF_A(type, name, n) ffglsl::type name[n];
struct FFLight {
    FF_LIGHT_MEMBERS(LOCKSTEP_FF_V, LOCKSTEP_FF_A)
};
namespace ffglsl { using FFLight = core::FFLight; }
struct FFUniforms {
    FF_BLOCK_MEMBERS(LOCKSTEP_FF_V, LOCKSTEP_FF_A)
};
#undef LOCKSTEP_FF_V
#undef LOCKSTEP_FF_A
static_assert(sizeof(FFLight) == 11 * 16, "FFLight must have std140's layout (vec4s only)");
static_assert(sizeof(FFUniforms) == (3 * 4 + 3 + 2 + 1 + 1 + 1 + 1 + 1 + 1 + 1) * 16 + kFFMaxLights * sizeof(FFLight), "FFUniforms must have std140's layout");
// The part of FFUniforms the fragment stage reads (ff_common.glsl's FFFragmentBlock): flags, then
// color, from this offset.
constexpr std::size_t kFFFragmentOffset = offsetof(FFUniforms, flags), kFFFragmentSize = 32;
static_assert(offsetof(FFUniforms, color) == kFFFragmentOffset + 16 && kFFFragmentOffset % 16 == 0,
              "the fragment stage's block is flags then color, 16-byte aligned");

// Computes every constant for one draw of `frame`, using core::drawMatrices and core::eyeLight.
FFUniforms ffUniforms(const Frame& frame, const Draw& draw);
// Same, with matrices the caller already has (core::drawMatrices(frame, draw)).
FFUniforms ffUniforms(const Frame& frame, const Draw& draw, const DrawMatrices& m);

// Mesa's 8-bit alpha reference: roundEven(clamp(ref) * 255).
int ffAlphaRef8(float ref);

// llvmpipe's legacy (non-sprite) GL point size: the float size snapped to 1/256 and rounded to a
// whole pixel, at least 1 (lp_setup_point.c).
int ffLegacyPointSize(float size);

}  // namespace lockstep::core
