// core/ff/primitives.h — GL primitive modes as the topologies both APIs share + index lists (llvmpipe's decomposition).
//
// GL modes Vulkan has natively (points, lines, strips, triangles, fans) keep their topology, so that
// lavapipe decomposes them with the same gallium code llvmpipe uses. The others are rewritten as
// lists in the vertex order Mesa's draw module (llvmpipe) emits, with the provoking vertex LAST:
//   line loop   -> line list (i, i+1) ..., closing (n-1, 0)
//   quads       -> (0,1,2),(0,2,3) for non-indexed smooth submissions; (0,1,3),(1,2,3) when indexed
//                  or flat (measured on llvmpipe, see DESIGN.md)
//   quad strip  -> each quad (2i, 2i+1, 2i+3, 2i+2) split along 2i..2i+3, 2i+3 last in both triangles:
//                  (2i, 2i+1, 2i+3), (2i+2, 2i, 2i+3) as llvmpipe's setup draws a strip (lp_setup_vbuf.c),
//                  or (2i+2, 2i, 2i+3), (2i, 2i+1, 2i+3) in chunks on the pipeline path (the draw
//                  module's decomposition); the order shows where a folded quad's triangles overlap
//   polygon     -> (i+1, i+2, 0): GL's provoking vertex for polygons is the first one
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/mesh.h"

namespace lockstep::core::ff {

enum class Topology { PointList, LineList, LineStrip, TriangleList, TriangleStrip, TriangleFan };

struct PrimitiveList {
    Topology topology = Topology::TriangleList;
    std::vector<std::uint32_t> indices;  // into the mesh's vertex arrays (positions[i] ...)
    // GL's edge flags for the triangles that quads, quad strips and polygons were split into: per
    // triangle, bit k set = the edge opposite corner k is internal (a split diagonal, not an edge of
    // the GL polygon), so glPolygonMode GL_LINE / GL_POINT must not draw it. Empty when every edge
    // is a boundary edge (every other mode).
    std::vector<std::uint8_t> internalEdges;
};

// How llvmpipe's draw module treats the draw, which decides how GL_QUADS / GL_QUAD_STRIP are split:
struct SplitRules {
    bool flat = false;         // GL_FLAT (any constant-interpolated input)
    bool indexedPath = false;  // GL submits with indices (glDrawElements / indexed buffer objects)
    // Per chunk of the draw (kQuadsPerChunk quads of GL_QUADS, kStripQuadsPerChunk of a strip):
    // true when the chunk takes the draw module's pipeline path (a vertex of the chunk outside
    // the clip volume, or an unfilled polygon mode), where quads split along v1-v3 and quad strips
    // use the pipeline's triangle order. Empty: no chunk does.
    std::vector<bool> pipelineChunks;
    // Strips and fans as triangle lists in the draw module's decomposition order (for draws that
    // are recorded one primitive at a time).
    bool asList = false;
};
constexpr std::size_t kQuadsPerChunk = 1024;       // draw_pt_vsplit: 4096 vertices of GL_QUADS per segment
constexpr std::size_t kStripQuadsPerChunk = 2047;  // 4096 vertices of a quad strip (segments share 2)

PrimitiveList convertPrimitives(const Mesh& mesh, const SplitRules& rules);
// The old entry point: no chunk on the pipeline path, native strips and fans.
inline PrimitiveList convertPrimitives(const Mesh& mesh, bool flat, bool indexedPath) {
    SplitRules r;
    r.flat = flat;
    r.indexedPath = indexedPath;
    return convertPrimitives(mesh, r);
}

bool isLineTopology(Topology t);
bool isPointTopology(Topology t);

}  // namespace lockstep::core::ff
