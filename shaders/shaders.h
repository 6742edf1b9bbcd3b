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

SpirvBlob ffVertSpirv();  // ff.vert: Mesa's fixed-function vertex program (ffvertex_prog.c)
SpirvBlob ffFragSpirv();  // ff.frag: colour select, flat/smooth, 8-bit alpha test

}  // namespace lockstep::shaders
