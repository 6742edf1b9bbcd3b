// core/mesh.h — geometry in GL's own terms: a primitive mode, per-vertex arrays, optional indices.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lockstep::core {

// GL's primitive modes (glBegin / glDrawArrays), in GL's order.
enum class Prim { Points, Lines, LineLoop, LineStrip, Triangles, TriangleStrip, TriangleFan, Quads, QuadStrip, Polygon };
const char* primName(Prim p);  // "GL_TRIANGLES", ...

using MeshId = std::uint64_t;

struct Mesh {
    MeshId id = 0;                     // unique per distinct content; backends cache GPU buffers by it
    std::string name;
    Prim mode = Prim::Triangles;
    std::vector<glm::vec4> positions;  // x, y, z, w (glVertex4f)
    std::vector<glm::vec3> normals;    // empty, or one per position (glNormal3f)
    std::vector<glm::vec4> colors;     // empty, or one per position (glColor4f, used with lighting off)
    std::vector<glm::vec2> texcoords;  // empty, or one per position
    std::vector<std::uint32_t> indices;  // empty = draw positions in order

    std::size_t vertexCount() const { return indices.empty() ? positions.size() : indices.size(); }
};

// Gives a mesh a fresh id; call after building or changing its content.
MeshId newMeshId();
std::shared_ptr<const Mesh> finish(Mesh m);  // assigns an id and freezes the mesh

}  // namespace lockstep::core
