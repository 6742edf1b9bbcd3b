// shaders/shaders.cpp — the one translation unit that embeds the generated SPIR-V headers.
#include "shaders/shaders.h"

#include <iterator>

#include "ff_frag.h"
#include "ff_vert.h"

namespace lockstep::shaders {

SpirvBlob ffVertSpirv() { return {ff_vert, std::size(ff_vert)}; }
SpirvBlob ffFragSpirv() { return {ff_frag, std::size(ff_frag)}; }

}  // namespace lockstep::shaders
