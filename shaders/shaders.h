// shaders/shaders.h — SPIR-V of the fixed-function emulation shaders, embedded at build time.
#pragma once
#include <cstddef>
#include <cstdint>

namespace lockstep::shaders {

struct SpirvBlob {
    const std::uint32_t* words;
    std::size_t count;  // in 32-bit words
    std::size_t bytes() const { return count * sizeof(std::uint32_t); }
};

// Interface variants of both stages (which varyings exist), OR-ed together.
enum FFVariant : unsigned {
    kFFVariantFlat = 1u,      // FF_FLAT: the colours are flat varyings
    kFFVariantTwoSide = 2u,   // FF_TWO_SIDE: a back colour, picked by gl_FrontFacing
    kFFVariantTextured = 4u,  // FF_TEXTURED: texture coordinate + sampler (set 1)
    kFFVariantEdgeFlags = 8u, // FF_EDGE_FLAGS: corner coordinate + internal-edge mask (GL_LINE/GL_POINT on split polygons)
};
constexpr unsigned kFFVariantCount = 16;

SpirvBlob ffVertSpirv(unsigned variant);  // ff.vert: Mesa's fixed-function vertex program (ffvertex_prog.c)
SpirvBlob ffFragSpirv(unsigned variant);
// ff.vert with FF_CLIP_VIEWPORT for variants 0..7 (no edge flags): wide lines drawn under a
// Vulkan viewport wider than GL's by a power of two, clipped at GL's viewport by gl_ClipDistance.
constexpr unsigned kFFClipVariantCount = 8;
SpirvBlob ffVertClipSpirv(unsigned variant);  // ff.frag: colour select, texture environment, 8-bit alpha test

}  // namespace lockstep::shaders
