// core/ff/plan.h — API-neutral fixed-function planning, done once per draw, for both backends.
//
// GL decides a great deal that a Vulkan program must decide for itself: which diagonal a quad is
// split along (llvmpipe's draw module: indexed or not, flat or not, clipped or not), whether a
// draw with different front and back polygon modes is rasterised primitive by primitive, which
// filled triangles get polygon offset, how wide points and lines reach past a small viewport, and
// Mesa's fixed-function program key (the shader's specialisation). All of it is computed here from
// the Frame and the device's limits, with no API in sight; backend_vk turns a DrawPlan into
// pipelines and commands, and backend_gl checks the same draws with the same messages.
//
// Nothing here throws. No GL, Vulkan or window headers.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/ff/lighting.h"
#include "core/ff/primitives.h"
#include "core/ff/shader_interface.h"
#include "core/frame.h"
#include "core/status.h"

namespace lockstep::core::ff {

// --- checks shared by both backends (messages name the mesh or texture; the caller prefixes the
//     backend and the draw, e.g. "backend_vk: draw 3 'blade': ") ---
Status checkMesh(const Mesh& mesh);        // array sizes match positions, indices in range, GLsizei
Status checkTexture(const Texture& tex);   // non-empty, width * height * 4 bytes
std::string drawLabel(std::size_t index, const Draw& d);  // "draw 3 'blade'"

// GL's current attributes, used where a mesh has no array: backend_gl issues them before each
// draw (glNormal3f, glTexCoord2f), backend_vk fills the missing vertex arrays with them. A missing
// colour array is never read (the shaders take FFUniforms::color, the current colour).
inline const glm::vec3 kCurrentNormal{0.0f, 0.0f, 1.0f};   // GL's initial normal
inline const glm::vec2 kCurrentTexcoord{0.0f, 0.0f};       // a defined texcoord for every path
inline const glm::vec4 kUnreadColor{1.0f, 1.0f, 1.0f, 1.0f};

// What the rasteriser of the target device accepts (Vulkan: VkPhysicalDeviceLimits).
struct DeviceLimits {
    float maxPointSize = 1.0f;
    float minLineWidth = 1.0f, maxLineWidth = 1.0f;
    float maxViewport[2] = {0.0f, 0.0f};     // maxViewportDimensions
    float viewportBounds[2] = {0.0f, 0.0f};  // viewportBoundsRange
    bool clipPointsShader = false;           // geometryShader + its gl_PointSize + shaderFloat64: RasterPass::clipPoints possible
    bool clipLinesShader = false;            // those and depthClamp (GL draws an edge whose clipped end is a hair past the near plane): RasterPass::clipLines
    bool perVertexOffset = false;            // stippledBresenhamLines: RasterPass::perVertexOffset possible
    // The draw module's vertex stage maps to the viewport with llvm.fmuladd, which is one rounding
    // where gallivm enables FMA (a CPU that has it): the clip-points geometry shader must do the same.
    bool fusedViewport = false;
};

// --- Mesa's fixed-function program key, as the shaders' specialisation constants ---
// Dense slots; kSpecIds[slot] is the constant id of core/ff/shader_interface.h. Slots below
// kSpecVertexCount belong to ff.vert, the others to ff.frag.
enum SpecSlot : int {
    kSpecPositionForm, kSpecLit, kSpecNumLights, kSpecKind0, kSpecEye = kSpecKind0 + kFFMaxLights, kSpecTwoSide,
    kSpecLocalViewer, kSpecNormalize, kSpecRescale, kSpecShininessZero, kSpecVertexColor, kSpecTexMatrix, kSpecPointSize,
    kSpecPolygonPoints,
    kSpecVertexCount,
    kSpecCurrentColor = kSpecVertexCount, kSpecAlphaFunc, kSpecTexEnv, kSpecEdgePass, kSpecFrontOnly,
    kSpecCount
};
extern const std::array<std::uint32_t, kSpecCount> kSpecIds;
using FFKey = std::array<std::int32_t, kSpecCount>;

// One rasterisation of a draw: one polygon mode and cull mode (two passes when the front and back
// polygon modes differ), with its shader key.
struct RasterPass {
    PolygonMode mode = PolygonMode::Fill;   // Fill for point and line primitives
    CullMode cull = CullMode::None;
    const char* name = "";                  // "", " (front faces)", " (back faces)"
    bool depthBias = false;                 // the pass is drawn with depth bias: llvmpipe's rules, see plan.cpp
    float biasUnits = 0.0f, biasFactor = 0.0f;  // its constant and slope factors (glPolygonOffset's units and factor, or 0)
    // The filled triangles of a draw with an unfilled mode and polygon offset: GL offsets them per
    // vertex in the draw module's offset stage (float arithmetic on three vertices), not in
    // llvmpipe's triangle setup as it does in filled draws. A Vulkan pipeline has no such switch;
    // lavapipe takes its draw module's pipeline path (and the same offset stage) when line stipple
    // is on, which changes nothing else for triangles (backend_vk).
    bool perVertexOffset = false;
    bool edgeFlags = false;                 // GL_LINE / GL_POINT over split polygons: GL's edge flags
    // GL_POINT mode (where the device has the shader's features): the triangles go through
    // shaders/ff_clip_points.geom (Mesa's clip, cull, twoside, flatshade and unfilled stages), drawn
    // under DrawPlan::clipPointsViewport with clip z in [0, w]. gsKey: its specialisation constants.
    bool clipPoints = false;
    // GL_LINE mode of a draw that needs clipping under a viewport smaller than the target (where
    // the device has the shader's features): the same stages in its FF_GS_LINES form, which emits
    // the edges Mesa's unfilled stage draws at GL's window coordinates, under the Vulkan viewport
    // DrawPlan::clipPointsViewport = [-S, S]^2, so that a wide edge reaches past GL's viewport as
    // GL's does; the fragment stage replays GL's perspective correction (ff.frag FF_PERSP_REPLAY).
    bool clipLines = false;
    bool geometryStage() const { return clipPoints || clipLines; }
    // Draws only the draw's zero-area triangles (DrawPlan::zeroArea), in the mode and with the
    // colour Mesa gives them; every other pass of the draw leaves them out.
    bool zeroArea = false;
    std::array<std::int32_t, 6> gsKey{};    // FF_SPEC_GS_CULL, _FACES, _FRONT_CCW, _TWO_SIDE, _OFFSET, _FUSED
    float lineWidth = 1.0f;                 // the rasterised line width (1 unless lines are drawn)
    unsigned variant = 0;                   // FF_VARIANT_* bits: which shader modules
    FFKey key{};                            // specialisation constants
};

struct DrawPlan {
    std::size_t draw = 0;
    FFUniforms uniforms{};                  // the shaders' block (rasterViewport set when widened)
    SplitRules rules;                       // how its primitives are decomposed (core/ff/primitives.h)
    bool perPrimitive = false;              // record primitive by primitive, passes interleaved
    // The triangles zeroAreaTriangles() finds are drawn by the RasterPass with zeroArea set and by
    // the clip-points passes (which replay Mesa's rule themselves), by no other pass; with no
    // zero-area pass GL draws them filled (nothing) or as the geometry shader's points. Set only for
    // unfilled draws where Mesa's rule differs from lavapipe's (see plan.cpp); the list is then a
    // triangle list.
    bool zeroArea = false;
    bool clipViewport = false;              // FF_CLIP_VIEWPORT module: clip distances at GL's volume
    bool wideViewport = false;              // rasterise under `viewport` instead of the frame's
    float viewport[6] = {0, 0, 0, 0, 0, 1}; // x, y, width, height, min depth, max depth
    float clipPointsViewport[6] = {0, 0, 0, 0, 0, 1};  // for RasterPass::clipPoints and clipLines (uniforms.pointsViewport)
    std::vector<RasterPass> passes;
};

// Checks every draw against the limits (point size, line width) and its texture, before anything
// is drawn. Meshes are checked with checkMesh when a backend first uploads them (an index scan is
// too much to repeat every frame). Messages: "draw 3 'blade': point size 70 outside 1..64 (pointSizeRange)".
Status checkFrame(const Frame& frame, const DeviceLimits& limits);

// The plan of draw `index` of `frame`. `positionForm`: ff.vert's experimental position form (0).
DrawPlan planDraw(const Frame& frame, std::size_t index, const DeviceLimits& limits, int positionForm = 0);

// Which chunks of a GL_QUADS / GL_QUAD_STRIP draw take llvmpipe's draw-module pipeline path.
std::vector<bool> pipelineChunks(const Mesh& mesh, const FFUniforms& u, bool indexedPath, bool unfilled);

// Per triangle of a triangle list (`list` from convertPrimitives with SplitRules::asList): 1 when
// the triangle has zero area exactly on every implementation, two of its corners being one
// position (so their window coordinates are the same floats), with finite clip coordinates. One
// that needs clipping keeps that: Mesa's clipper interpolates an edge from its endpoint nearer the
// plane, with the same t for both directions, so the two edges from the repeated corner to a third
// one are cut at one point, and a piece cut by one plane again has two corners at one position
// (lavapipe runs the same clipper on the zero-area pass; a piece with three distinct collinear
// corners, possible when two planes cut, is left to the arithmetic). Empty when no triangle is.
std::vector<std::uint8_t> zeroAreaTriangles(const Mesh& mesh, const std::vector<std::uint32_t>& list, const FFUniforms& u);

// A vertex's clip position as ff.vert computes gl_Position (MUL + 3 MAD by columns, unfused).
glm::vec4 clipPosition(const FFUniforms& u, const glm::vec4& v);

}  // namespace lockstep::core::ff
