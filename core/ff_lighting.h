// core/ff_lighting.h — the CPU half of Mesa's fixed-function vertex lighting (ffvertex_prog.c).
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
#include <cstdint>

#include <glm/glm.hpp>

#include "core/frame.h"

namespace lockstep::core {

// Bits of FFUniforms::flags.x
enum FFFlag : std::int32_t {
    kFFLighting = 1 << 0,      // GL_LIGHTING
    kFFTwoSide = 1 << 1,       // GL_LIGHT_MODEL_TWO_SIDE
    kFFLocalViewer = 1 << 2,   // GL_LIGHT_MODEL_LOCAL_VIEWER
    kFFNormalize = 1 << 3,     // GL_NORMALIZE
    kFFRescale = 1 << 4,       // normals multiplied by params.z (Mesa's STATE_NORMAL_SCALE)
    kFFEyeSpace = 1 << 5,      // Mesa's _NeedEyeCoords: normals transformed (else lit in object space)
    kFFShininessZero = 1 << 6, // Mesa's material_shininess_is_zero key: degenerate LIT
    kFFVertexColor = 1 << 7,   // lighting off: take the mesh's per-vertex colour (else `color`)
    kFFAlphaTest = 1 << 8,     // alpha test on; func in flags.z, 8-bit reference in flags.w
    kFFFlat = 1 << 9,          // GL_FLAT (informational; the pipeline picks flat varyings)
};

// Bits of FFLight::kind.x
enum FFLightFlag : std::int32_t {
    kFFLightPositional = 1 << 0,  // w != 0 (Mesa: !light_eyepos3_is_zero)
    kFFLightSpot = 1 << 1,        // cutoff != 180
    kFFLightAttenuated = 1 << 2,  // attenuation != (1, 0, 0)
};

struct FFLight {
    glm::vec4 position;     // positional: eye-space position / w (Mesa's _Position); directional: normalised direction (STATE_LIGHT_POSITION_NORMALIZED)
    glm::vec4 halfVector;   // directional, no local viewer: normalize(normalize(P) + eyeZ) (STATE_LIGHT_HALF_VECTOR)
    glm::vec4 spot;         // xyz: normalised spot direction (_NormSpotDirection), w: cos cutoff (_CosCutoff)
    glm::vec4 attenuation;  // constant, linear, quadratic, spot exponent (STATE_ATTENUATION)
    glm::vec4 ambient[2];   // light x material, front / back (STATE_LIGHTPROD)
    glm::vec4 diffuse[2];
    glm::vec4 specular[2];
    glm::ivec4 kind;        // x: FFLightFlag bits
};

constexpr int kFFMaxLights = 8;

struct FFUniforms {
    glm::mat4 mvp;                // projection * modelview, Mesa's _ModelProjectMatrix (matmul4)
    glm::mat4 modelview;
    glm::vec4 normalRows[3];      // rows of the normal matrix (Mesa's STATE_MODELVIEW_MATRIX_INVTRANS rows 0..2)
    glm::vec4 sceneColor[2];      // front/back: lightmodel ambient * material ambient + emission, a = diffuse a
    glm::vec4 params;             // x: front shininess, y: back shininess, z: normal scale, w: unused
    glm::ivec4 flags;             // x: FFFlag bits, y: number of lights, z: alpha func (CompareFunc), w: alpha ref (0..255)
    glm::vec4 color;              // glColor when lighting is off and the mesh has no colours
    glm::mat4 texMatrix;          // GL_TEXTURE matrix (Frame::textureMatrix evaluated like Mesa's stack)
    glm::vec4 viewport;           // viewport transform: xy translate, zw scale (window = ndc * scale + translate)
    glm::vec4 rasterViewport;     // the same for the Vulkan viewport the draw is recorded with (= viewport unless
                                  // backend_vk widens it so wide points reach past GL's viewport, see vk_backend.cpp)
    FFLight lights[kFFMaxLights]; // enabled lights, compacted, in GL index order
};

// Computes every constant for one draw of `frame`, using core::drawMatrices and core::eyeLight.
FFUniforms ffUniforms(const Frame& frame, const Draw& draw);
// Same, with matrices the caller already has (core::drawMatrices(frame, draw)).
FFUniforms ffUniforms(const Frame& frame, const Draw& draw, const DrawMatrices& m);

// Mesa's _math_matrix_is_length_preserving for a modelview built by `ops` (flags tracked per op
// the way m_matrix.c does: rotate/translate keep it, any scale or a non-rigid loaded matrix breaks it).
bool ffLengthPreserving(const Ops& ops);

// Mesa's 8-bit alpha reference: roundEven(clamp(ref) * 255).
int ffAlphaRef8(float ref);

// llvmpipe's legacy (non-sprite) GL point size: the float size snapped to 1/256 and rounded to a
// whole pixel, at least 1 (lp_setup_point.c).
int ffLegacyPointSize(float size);

}  // namespace lockstep::core
