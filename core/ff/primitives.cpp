// core/ff/primitives.cpp — see primitives.h.
#include "core/ff/primitives.h"

namespace lockstep::core::ff {

bool isLineTopology(Topology t) { return t == Topology::LineList || t == Topology::LineStrip; }
bool isPointTopology(Topology t) { return t == Topology::PointList; }

PrimitiveList convertPrimitives(const Mesh& mesh, const SplitRules& rules) {
    const bool flat = rules.flat, indexedPath = rules.indexedPath;
    
    std::vector<std::uint32_t> s;  // the vertex sequence GL sees
    const std::size_t n = mesh.vertexCount();
    s.reserve(n);
    for (std::size_t i = 0; i < n; ++i) s.push_back(mesh.indices.empty() ? std::uint32_t(i) : mesh.indices[i]);

    PrimitiveList out;
    auto& o = out.indices;
    // The GL polygon being split: a quad's four sequence positions in edge order, or all n
    // positions of a GL_POLYGON (polygonN > 0); neither: nothing is being split.
    std::vector<std::size_t> cycle;
    std::size_t polygonN = 0;
    auto boundary = [&](std::size_t a, std::size_t b) {
        if (polygonN > 0) return a + 1 == b || b + 1 == a || (a == 0 && b == polygonN - 1) || (b == 0 && a == polygonN - 1);
        const std::size_t m = cycle.size();
        for (std::size_t k = 0; k < m; ++k)
            if ((cycle[k] == a && cycle[(k + 1) % m] == b) || (cycle[k] == b && cycle[(k + 1) % m] == a)) return true;
        return false;
    };
    auto tri = [&](std::size_t a, std::size_t b, std::size_t c) {
        o.push_back(s[a]); o.push_back(s[b]); o.push_back(s[c]);
        if (!cycle.empty() || polygonN > 0)
            out.internalEdges.push_back(std::uint8_t((boundary(b, c) ? 0 : 1) | (boundary(c, a) ? 0 : 2) | (boundary(a, b) ? 0 : 4)));
    };
    // One GL quad (v0 v1 v2 v3 in GL's order); `last` is GL's provoking vertex, which is v3 for
    // GL_QUADS and the quad strip's 2i+3 (passed as v2 there).
    // Whether quad number q (of GL_QUADS or of a strip) is in a chunk on the pipeline path.
    auto pipeline = [&](std::size_t q, bool stripQuad) {
        const std::size_t c = q / (stripQuad ? kStripQuadsPerChunk : kQuadsPerChunk);
        return c < rules.pipelineChunks.size() && rules.pipelineChunks[c];
    };
    auto quad = [&](std::size_t v0, std::size_t v1, std::size_t v2, std::size_t v3, bool stripQuad) {
        cycle = {v0, v1, v2, v3};
        const bool piped = pipeline(stripQuad ? v0 / 2 : v0 / 4, stripQuad);
        if (piped && stripQuad) {  // draw_decompose_tmp.h: (2i+2, 2i, 2i+3), (2i, 2i+1, 2i+3)
            tri(v3, v0, v2); tri(v0, v1, v2);
        } else if (piped) {        // draw_decompose_tmp.h: (0, 1, 3), (1, 2, 3)
            tri(v0, v1, v3); tri(v1, v2, v3);
        } else if (stripQuad) {    // lp_setup_vbuf.c: (2i, 2i+1, 2i+3), (2i+2, 2i, 2i+3), 2i+3 last in both
            tri(v0, v1, v2); tri(v3, v0, v2);
        } else if (!flat && !indexedPath) {
            tri(v0, v1, v2); tri(v0, v2, v3);
        } else {
            tri(v0, v1, v3); tri(v1, v2, v3);
        }
    };

    switch (mesh.mode) {
    case Prim::Points: out.topology = Topology::PointList; o = s; break;
    case Prim::Lines: out.topology = Topology::LineList; o.assign(s.begin(), s.begin() + (n / 2) * 2); break;
    case Prim::LineStrip: out.topology = Topology::LineStrip; if (n >= 2) o = s; break;
    case Prim::LineLoop:
        out.topology = Topology::LineList;
        if (n >= 2) {
            for (std::size_t i = 0; i + 1 < n; ++i) { o.push_back(s[i]); o.push_back(s[i + 1]); }
            o.push_back(s[n - 1]); o.push_back(s[0]);
        }
        break;
    case Prim::Triangles: out.topology = Topology::TriangleList; o.assign(s.begin(), s.begin() + (n / 3) * 3); break;
    case Prim::TriangleStrip:
        if (!rules.asList) { out.topology = Topology::TriangleStrip; if (n >= 3) o = s; break; }
        out.topology = Topology::TriangleList;  // draw_decompose_tmp.h, last vertex provoking
        for (std::size_t i = 0; i + 2 < n; ++i) tri(i + (i & 1), i + 1 - (i & 1), i + 2);
        break;
    case Prim::TriangleFan:
        if (!rules.asList) { out.topology = Topology::TriangleFan; if (n >= 3) o = s; break; }
        out.topology = Topology::TriangleList;
        for (std::size_t i = 0; i + 2 < n; ++i) tri(0, i + 1, i + 2);
        break;
    case Prim::Quads:
        out.topology = Topology::TriangleList;
        for (std::size_t i = 0; i + 3 < n; i += 4) quad(i, i + 1, i + 2, i + 3, false);
        break;
    case Prim::QuadStrip:
        out.topology = Topology::TriangleList;
        for (std::size_t i = 0; i + 3 < n; i += 2) quad(i, i + 1, i + 3, i + 2, true);
        break;
    case Prim::Polygon:
        out.topology = Topology::TriangleList;
        polygonN = n;
        for (std::size_t i = 0; i + 2 < n; ++i) tri(i + 1, i + 2, 0);
        break;
    }
    return out;
}

}  // namespace lockstep::core::ff
