// backend_vk's primitive conversion (CPU only): GL modes Vulkan lacks, split the way llvmpipe
// splits them, with GL's edge flags for the split diagonals.
#include <gtest/gtest.h>

#include "core/ff/primitives.h"

using lockstep::core::ff::convertPrimitives;
using lockstep::core::ff::Topology;
using lockstep::core::Mesh;
using lockstep::core::Prim;

namespace {

Mesh mesh(Prim mode, std::size_t n, std::vector<std::uint32_t> indices = {}) {
    Mesh m;
    m.mode = mode;
    for (std::size_t i = 0; i < n; ++i) m.positions.push_back({float(i), 0, 0, 1});
    m.indices = std::move(indices);
    return m;
}

using Tris = std::vector<std::uint32_t>;
using Masks = std::vector<std::uint8_t>;

TEST(VkTopology, QuadsSplitByPathWithTheDiagonalMarkedInternal) {
    // Plain stream, smooth: (0,1,2),(0,2,3); the diagonal 0-2 is opposite corner 1 in the first
    // triangle (bit 1) and opposite corner 2 in the second (bit 2).
    auto p = convertPrimitives(mesh(Prim::Quads, 4), false, false);
    EXPECT_EQ(p.topology, Topology::TriangleList);
    EXPECT_EQ(p.indices, (Tris{0, 1, 2, 0, 2, 3}));
    EXPECT_EQ(p.internalEdges, (Masks{2, 4}));
    // Indexed (glDrawElements): (0,1,3),(1,2,3), diagonal 1-3: opposite corner 0 in the first
    // (bit 0), opposite corner 1 in the second (bit 1). Indices are followed, flags are by position.
    p = convertPrimitives(mesh(Prim::Quads, 8, {4, 5, 6, 7, 0, 1, 2, 3}), false, true);
    EXPECT_EQ(p.indices, (Tris{4, 5, 7, 5, 6, 7, 0, 1, 3, 1, 2, 3}));
    EXPECT_EQ(p.internalEdges, (Masks{1, 2, 1, 2}));
}

TEST(VkTopology, QuadStripQuadsKeepRungsAndRails) {
    // Two quads (0,1,3,2) and (2,3,5,4), flat: (0,1,3),(2,0,3) then (2,3,5),(4,2,5); the diagonals
    // 0-3 and 2-5 are internal, the shared rung 2-3 is a boundary edge of both quads.
    auto p = convertPrimitives(mesh(Prim::QuadStrip, 6), true, false);
    EXPECT_EQ(p.indices, (Tris{0, 1, 3, 2, 0, 3, 2, 3, 5, 4, 2, 5}));
    EXPECT_EQ(p.internalEdges, (Masks{2, 1, 2, 1}));
}

TEST(VkTopology, QuadStripTriangleOrderFollowsTheDrawModulePath) {
    // The emit path (llvmpipe's setup draws the strip) gives (0,1,3) then (2,0,3) for every
    // submission, smooth or flat, indexed or not; a chunk on the pipeline path gives the draw
    // module's decomposition, (2,0,3) then (0,1,3). Only overlapping triangles tell them apart.
    const Tris setup{0, 1, 3, 2, 0, 3};
    EXPECT_EQ(convertPrimitives(mesh(Prim::QuadStrip, 4), false, false).indices, setup);
    EXPECT_EQ(convertPrimitives(mesh(Prim::QuadStrip, 4), false, true).indices, setup);
    lockstep::core::ff::SplitRules piped;
    piped.pipelineChunks = {true};
    EXPECT_EQ(convertPrimitives(mesh(Prim::QuadStrip, 4), piped).indices, (Tris{2, 0, 3, 0, 1, 3}));
    piped.indexedPath = true;
    EXPECT_EQ(convertPrimitives(mesh(Prim::QuadStrip, 4, {0, 1, 2, 3}), piped).indices, (Tris{2, 0, 3, 0, 1, 3}));
}

TEST(VkTopology, PolygonFanMarksEveryEdgeFromVertexZeroButTheSides) {
    // Hexagon: (1,2,0),(2,3,0),(3,4,0),(4,5,0). Sides 1-2 ... 4-5 and 0-1, 5-0 are boundary edges.
    auto p = convertPrimitives(mesh(Prim::Polygon, 6), false, false);
    EXPECT_EQ(p.indices, (Tris{1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0}));
    // corner 0 = i+1, corner 1 = i+2, corner 2 = 0: bit 0 = edge (i+2)-0, bit 1 = edge 0-(i+1).
    EXPECT_EQ(p.internalEdges, (Masks{1, 3, 3, 2}));
    // A triangle as GL_POLYGON has no internal edge.
    EXPECT_EQ(convertPrimitives(mesh(Prim::Polygon, 3), false, false).internalEdges, (Masks{0}));
}

TEST(VkTopology, ModesVulkanHasCarryNoEdgeFlags) {
    for (Prim m : {Prim::Triangles, Prim::TriangleStrip, Prim::TriangleFan, Prim::Lines, Prim::LineLoop, Prim::Points})
        EXPECT_TRUE(convertPrimitives(mesh(m, 6), false, false).internalEdges.empty()) << int(m);
}

}  // namespace
