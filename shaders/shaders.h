// shaders/shaders.h — SPIR-V of the fixed-function emulation shaders, embedded at build time.
#pragma once
#include <cstddef>
#include <cstdint>

#include "core/ff/shader_interface.h"

namespace lockstep::shaders {

struct SpirvBlob {
    const std::uint32_t* words;
    std::size_t count;  // in 32-bit words
    std::size_t bytes() const { return count * sizeof(std::uint32_t); }
};

// Interface variants of both stages (which varyings exist), OR-ed together.
// (values: core/ff/shader_interface.h, shared with the GLSL)
enum FFVariant : unsigned {
    kFFVariantFlat = FF_VARIANT_FLAT,
    kFFVariantTwoSide = FF_VARIANT_TWO_SIDE,
    kFFVariantTextured = FF_VARIANT_TEXTURED,
    kFFVariantEdgeFlags = FF_VARIANT_EDGE_FLAGS,
};
constexpr unsigned kFFVariantCount = FF_VARIANT_COUNT;

// Which vertex stage: Exact = ff.vert, Mesa's fixed-function vertex program (ffvertex_prog.c)
// replayed op for op; Textbook = ff_textbook.vert, the GL 2.1 equations written plainly.
enum class ShaderKind { Exact, Textbook };

SpirvBlob ffVertSpirv(unsigned variant, ShaderKind kind = ShaderKind::Exact);
SpirvBlob ffFragSpirv(unsigned variant);  // ff.frag: colour select, texture environment, 8-bit alpha test
// ff.frag and the vertex stages with FF_CURRENT_COLOR: lighting off and no colour array (the
// current colour, a uniform, and no colour varying); for the passes without a geometry stage or a
// widened viewport. llvmpipe sets up and interpolates every declared fragment input, dead or not.
SpirvBlob ffFragCurrentSpirv(unsigned variant);
SpirvBlob ffVertCurrentSpirv(unsigned variant, ShaderKind kind = ShaderKind::Exact);
// ff.vert with FF_CLIP_VIEWPORT for variants 0..7 (no edge flags): wide lines drawn under a
// Vulkan viewport wider than GL's by a power of two, clipped at GL's viewport by gl_ClipDistance.
constexpr unsigned kFFClipVariantCount = FF_CLIP_VARIANT_COUNT;
SpirvBlob ffVertClipSpirv(unsigned variant, ShaderKind kind = ShaderKind::Exact);

// ff_clip_points.geom: glPolygonMode(GL_POINT) of triangles that need clipping, Mesa's clip, cull,
// twoside, flatshade and unfilled stages (same interface variants as ff.vert's outputs).
SpirvBlob ffClipPointsGeomSpirv(unsigned variant);
// The same with FF_GS_LINES: glPolygonMode(GL_LINE) of triangles that need clipping, drawn past a
// viewport smaller than the target; and ff.frag with FF_PERSP_REPLAY, its fragment stage (variants
// 0..7: the geometry stage honours the edge flags).
SpirvBlob ffClipLinesGeomSpirv(unsigned variant);
constexpr unsigned kFFPerspVariantCount = 8;
SpirvBlob ffFragPerspSpirv(unsigned variant);

}  // namespace lockstep::shaders
