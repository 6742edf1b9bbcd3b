// shaders/shaders.cpp — the one translation unit that embeds the generated SPIR-V headers.
#include "shaders/shaders.h"

#include <iterator>

#include "ff_spirv_all.h"  // every header shaders/CMakeLists.txt generates

namespace lockstep::shaders {

#define LOCKSTEP_BLOB(n) SpirvBlob{n, std::size(n)}
#define LOCKSTEP_8(p) LOCKSTEP_BLOB(p##_0), LOCKSTEP_BLOB(p##_1), LOCKSTEP_BLOB(p##_2), LOCKSTEP_BLOB(p##_3), \
                      LOCKSTEP_BLOB(p##_4), LOCKSTEP_BLOB(p##_5), LOCKSTEP_BLOB(p##_6), LOCKSTEP_BLOB(p##_7)
#define LOCKSTEP_16(p) LOCKSTEP_8(p), LOCKSTEP_BLOB(p##_8), LOCKSTEP_BLOB(p##_9), LOCKSTEP_BLOB(p##_10), LOCKSTEP_BLOB(p##_11), \
                       LOCKSTEP_BLOB(p##_12), LOCKSTEP_BLOB(p##_13), LOCKSTEP_BLOB(p##_14), LOCKSTEP_BLOB(p##_15)

namespace {

// Variant `variant` (mod `count`) of a vertex stage's exact or textbook table. Not
// `(cond ? textbook : exact)[i]`: GCC 12 with -fsanitize=undefined miscompiles that into variant 0
// for every i (docs/robustness.md, "Sanitizers").
SpirvBlob byKind(const SpirvBlob* exact, const SpirvBlob* textbook, ShaderKind kind, unsigned variant, unsigned count) {
    const SpirvBlob* table = kind == ShaderKind::Textbook ? textbook : exact;
    return table[variant % count];
}

}  // namespace

SpirvBlob ffVertSpirv(unsigned variant, ShaderKind kind) {
    static const SpirvBlob exact[kFFVariantCount] = {LOCKSTEP_16(ff_vert)};
    static const SpirvBlob textbook[kFFVariantCount] = {LOCKSTEP_16(ff_textbook_vert)};
    return byKind(exact, textbook, kind, variant, kFFVariantCount);
}

SpirvBlob ffFragSpirv(unsigned variant) {
    static const SpirvBlob blobs[kFFVariantCount] = {LOCKSTEP_16(ff_frag)};
    return blobs[variant % kFFVariantCount];
}

SpirvBlob ffVertCurrentSpirv(unsigned variant, ShaderKind kind) {
    static const SpirvBlob exact[kFFVariantCount] = {LOCKSTEP_16(ff_vert_current)};
    static const SpirvBlob textbook[kFFVariantCount] = {LOCKSTEP_16(ff_textbook_vert_current)};
    return byKind(exact, textbook, kind, variant, kFFVariantCount);
}

SpirvBlob ffFragCurrentSpirv(unsigned variant) {
    static const SpirvBlob blobs[kFFVariantCount] = {LOCKSTEP_16(ff_frag_current)};
    return blobs[variant % kFFVariantCount];
}

SpirvBlob ffVertClipSpirv(unsigned variant, ShaderKind kind) {
    static const SpirvBlob exact[kFFClipVariantCount] = {LOCKSTEP_16(ff_vert_clip)};
    static const SpirvBlob textbook[kFFClipVariantCount] = {LOCKSTEP_16(ff_textbook_vert_clip)};
    return byKind(exact, textbook, kind, variant, kFFClipVariantCount);
}

SpirvBlob ffClipPointsGeomSpirv(unsigned variant) {
    static const SpirvBlob blobs[kFFVariantCount] = {LOCKSTEP_16(ff_clip_points_geom)};
    return blobs[variant % kFFVariantCount];
}

SpirvBlob ffClipLinesGeomSpirv(unsigned variant) {
    static const SpirvBlob blobs[kFFVariantCount] = {LOCKSTEP_16(ff_clip_lines_geom)};
    return blobs[variant % kFFVariantCount];
}

SpirvBlob ffFragPerspSpirv(unsigned variant) {
    static const SpirvBlob blobs[kFFPerspVariantCount] = {LOCKSTEP_8(ff_frag_persp)};
    return blobs[variant % kFFPerspVariantCount];
}

}  // namespace lockstep::shaders
