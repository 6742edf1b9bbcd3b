// core/mesh.cpp
#include "core/mesh.h"

#include <atomic>

namespace lockstep::core {

const char* primName(Prim p) {
    switch (p) {
        case Prim::Points: return "GL_POINTS";
        case Prim::Lines: return "GL_LINES";
        case Prim::LineLoop: return "GL_LINE_LOOP";
        case Prim::LineStrip: return "GL_LINE_STRIP";
        case Prim::Triangles: return "GL_TRIANGLES";
        case Prim::TriangleStrip: return "GL_TRIANGLE_STRIP";
        case Prim::TriangleFan: return "GL_TRIANGLE_FAN";
        case Prim::Quads: return "GL_QUADS";
        case Prim::QuadStrip: return "GL_QUAD_STRIP";
        case Prim::Polygon: return "GL_POLYGON";
    }
    return "?";
}

MeshId newMeshId() {
    static std::atomic<MeshId> next{1};
    return next++;
}

std::shared_ptr<const Mesh> finish(Mesh m) {
    m.id = newMeshId();
    return std::make_shared<const Mesh>(std::move(m));
}

}  // namespace lockstep::core
