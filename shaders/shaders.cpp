// shaders/shaders.cpp — the one translation unit that embeds the generated SPIR-V headers.
#include "shaders/shaders.h"

#include <iterator>

#include "ff_frag_0.h"
#include "ff_frag_1.h"
#include "ff_frag_2.h"
#include "ff_frag_3.h"
#include "ff_frag_4.h"
#include "ff_frag_5.h"
#include "ff_frag_6.h"
#include "ff_frag_7.h"
#include "ff_frag_8.h"
#include "ff_frag_9.h"
#include "ff_frag_10.h"
#include "ff_frag_11.h"
#include "ff_frag_12.h"
#include "ff_frag_13.h"
#include "ff_frag_14.h"
#include "ff_frag_15.h"
#include "ff_vert_0.h"
#include "ff_vert_1.h"
#include "ff_vert_2.h"
#include "ff_vert_3.h"
#include "ff_vert_4.h"
#include "ff_vert_5.h"
#include "ff_vert_6.h"
#include "ff_vert_7.h"
#include "ff_vert_8.h"
#include "ff_vert_9.h"
#include "ff_vert_10.h"
#include "ff_vert_11.h"
#include "ff_vert_12.h"
#include "ff_vert_13.h"
#include "ff_vert_14.h"
#include "ff_vert_15.h"
#include "ff_vert_clip_0.h"
#include "ff_vert_clip_1.h"
#include "ff_vert_clip_2.h"
#include "ff_vert_clip_3.h"
#include "ff_vert_clip_4.h"
#include "ff_vert_clip_5.h"
#include "ff_vert_clip_6.h"
#include "ff_vert_clip_7.h"

namespace lockstep::shaders {

#define LOCKSTEP_BLOB(n) SpirvBlob{n, std::size(n)}

SpirvBlob ffVertSpirv(unsigned variant) {
    static const SpirvBlob blobs[kFFVariantCount] = {
        LOCKSTEP_BLOB(ff_vert_0), LOCKSTEP_BLOB(ff_vert_1), LOCKSTEP_BLOB(ff_vert_2), LOCKSTEP_BLOB(ff_vert_3),
        LOCKSTEP_BLOB(ff_vert_4), LOCKSTEP_BLOB(ff_vert_5), LOCKSTEP_BLOB(ff_vert_6), LOCKSTEP_BLOB(ff_vert_7),
        LOCKSTEP_BLOB(ff_vert_8), LOCKSTEP_BLOB(ff_vert_9), LOCKSTEP_BLOB(ff_vert_10), LOCKSTEP_BLOB(ff_vert_11),
        LOCKSTEP_BLOB(ff_vert_12), LOCKSTEP_BLOB(ff_vert_13), LOCKSTEP_BLOB(ff_vert_14), LOCKSTEP_BLOB(ff_vert_15)};
    return blobs[variant % kFFVariantCount];
}

SpirvBlob ffFragSpirv(unsigned variant) {
    static const SpirvBlob blobs[kFFVariantCount] = {
        LOCKSTEP_BLOB(ff_frag_0), LOCKSTEP_BLOB(ff_frag_1), LOCKSTEP_BLOB(ff_frag_2), LOCKSTEP_BLOB(ff_frag_3),
        LOCKSTEP_BLOB(ff_frag_4), LOCKSTEP_BLOB(ff_frag_5), LOCKSTEP_BLOB(ff_frag_6), LOCKSTEP_BLOB(ff_frag_7),
        LOCKSTEP_BLOB(ff_frag_8), LOCKSTEP_BLOB(ff_frag_9), LOCKSTEP_BLOB(ff_frag_10), LOCKSTEP_BLOB(ff_frag_11),
        LOCKSTEP_BLOB(ff_frag_12), LOCKSTEP_BLOB(ff_frag_13), LOCKSTEP_BLOB(ff_frag_14), LOCKSTEP_BLOB(ff_frag_15)};
    return blobs[variant % kFFVariantCount];
}

SpirvBlob ffVertClipSpirv(unsigned variant) {
    static const SpirvBlob blobs[kFFClipVariantCount] = {
        LOCKSTEP_BLOB(ff_vert_clip_0), LOCKSTEP_BLOB(ff_vert_clip_1), LOCKSTEP_BLOB(ff_vert_clip_2), LOCKSTEP_BLOB(ff_vert_clip_3),
        LOCKSTEP_BLOB(ff_vert_clip_4), LOCKSTEP_BLOB(ff_vert_clip_5), LOCKSTEP_BLOB(ff_vert_clip_6), LOCKSTEP_BLOB(ff_vert_clip_7)};
    return blobs[variant % kFFClipVariantCount];
}

}  // namespace lockstep::shaders
