// glTF import (sample files, malformed files built here) and export -> import round trips.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <unistd.h>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/geometry.h"
#include "core/io/gltf.h"
#include "core/io/gltf_lockstep_json.h"
#include "core/io/load.h"
#include "core/models.h"
#include "tests/testdata.h"

using namespace lockstep;
using namespace lockstep::core;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string gltfDir() { return tests::testdataDir() + "/gltf"; }

fs::path tempDir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / ("lockstep-gltf-test-" + std::to_string(::getpid())) / name;
    fs::create_directories(d);
    return d;
}

// Local transform of the draw's chain level `level`, in core's math.
Mat4 levelMatrix(const Frame& f, const std::string& draw, std::size_t level) {
    for (const Draw& d : f.draws)
        if (d.name == draw && level < d.chain.size()) return matrixOf(d.chain[level].ops);
    ADD_FAILURE() << "no draw " << draw << " with chain level " << level;
    return Mat4(1.0f);
}

void expectNear(const Mat4& a, const glm::mat4& b, float eps, const std::string& what) {
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) EXPECT_NEAR(a[c][r], b[c][r], eps) << what << " [" << c << "][" << r << "]";
}

glm::mat4 rotationDeg(float deg, glm::vec3 axis) { return glm::rotate(glm::mat4(1.0f), glm::radians(deg), axis); }

// ------------------------------------------------------------------ sample files

struct SampleFile {
    std::string path;
    int nodes, meshes, anims;
    std::size_t draws;  // after the mapping (one draw per mesh-bearing node of the default scene)
};

std::vector<SampleFile> sampleFiles() {
    std::vector<SampleFile> v = {
        {"BoxAnimated/BoxAnimated.gltf", 4, 2, 1, 2},
        {"AnimatedTriangle/AnimatedTriangle.gltf", 1, 1, 1, 1},
        {"BoxVertexColors/BoxVertexColors.gltf", 4, 1, 0, 1},
        {"MeshPrimitiveModes/MeshPrimitiveModes.gltf", 7, 7, 0, 7},
        {"SimpleMeshes/SimpleMeshes.gltf", 2, 1, 0, 2},
        {"TriangleWithoutIndices/TriangleWithoutIndices.gltf", 1, 1, 0, 1},
        {"MultipleScenes/MultipleScenes.gltf", 2, 2, 0, 1},
        {"SimpleSparseAccessor/SimpleSparseAccessor.gltf", 1, 1, 0, 1},
        {"BoxTextured/BoxTextured.gltf", 3, 1, 0, 1},
        {"Duck/Duck.gltf", 3, 1, 0, 1},
    };
    for (int i = 0; i <= 15; i++) {
        char name[64];
        std::snprintf(name, sizeof name, "AssetGenerator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf", i);
        v.push_back({name, 1, 1, 0, 1});
    }
    return v;
}

Scene load(const std::string& rel, const io::GltfImportOptions& opt = {}) {
    Scene s;
    const Status st = io::importGltf(gltfDir() + "/" + rel, s, opt);
    EXPECT_TRUE(st.ok()) << st.message();
    return s;
}

TEST(GltfImport, EverySampleFileLoadsWithItsCounts) {
    LOCKSTEP_REQUIRE_TESTDATA();
    for (const SampleFile& f : sampleFiles()) {
        SCOPED_TRACE(f.path);
        Scene s;
        const Status st = io::loadModel(gltfDir() + "/" + f.path, s);  // through the dispatcher
        ASSERT_TRUE(st.ok()) << st.message();
        EXPECT_EQ(s.name, fs::path(f.path).stem().string());
        EXPECT_NE(s.description.find(std::to_string(f.nodes) + " nodes, " + std::to_string(f.meshes) + " meshes, " + std::to_string(f.anims) + " animations"), std::string::npos) << s.description;
        const Frame fr = evaluate(s, 0.0);
        EXPECT_EQ(fr.draws.size(), f.draws);
        for (const Draw& d : fr.draws) {
            EXPECT_GT(d.mesh->vertexCount(), 0u);
            EXPECT_LE(d.chain.size(), 31u);
        }
        EXPECT_EQ(s.duration, f.anims ? s.duration : 1.0);
        EXPECT_FALSE(s.lights.empty());
    }
}

TEST(GltfImport, SparseAccessorSubstitutesPositions) {
    LOCKSTEP_REQUIRE_TESTDATA();
    io::GltfImportOptions opt;
    opt.computeFlatNormals = false;  // keep the 14 indexed vertices as they are in the file
    const Scene s = load("SimpleSparseAccessor/SimpleSparseAccessor.gltf", opt);
    const Frame f = evaluate(s, 0.0);
    ASSERT_EQ(f.draws.size(), 1u);
    const Mesh& m = *f.draws[0].mesh;
    ASSERT_EQ(m.positions.size(), 14u);
    EXPECT_EQ(m.positions[8], glm::vec4(1, 2, 0, 1));   // sparse index 8  -> (1, 2, 0)
    EXPECT_EQ(m.positions[10], glm::vec4(3, 3, 0, 1));  // sparse index 10 -> (3, 3, 0)
    EXPECT_EQ(m.positions[12], glm::vec4(5, 4, 0, 1));  // sparse index 12 -> (5, 4, 0)
    EXPECT_EQ(m.positions[7], glm::vec4(0, 1, 0, 1));   // untouched base values
    EXPECT_EQ(m.positions[9], glm::vec4(2, 1, 0, 1));
    EXPECT_EQ(m.positions[13], glm::vec4(6, 1, 0, 1));
    EXPECT_FALSE(m.indices.empty());
}

TEST(GltfImport, MultipleScenesPicksTheDefaultSceneOne) {
    LOCKSTEP_REQUIRE_TESTDATA();
    io::GltfImportOptions opt;
    opt.computeFlatNormals = false;
    const Scene s = load("MultipleScenes/MultipleScenes.gltf", opt);
    const Frame f = evaluate(s, 0.0);
    ASSERT_EQ(f.draws.size(), 1u);
    EXPECT_EQ(f.draws[0].name, "node1");             // scene 1 = nodes[1], the square
    EXPECT_EQ(f.draws[0].mesh->positions.size(), 4u);  // scene 0's triangle has 3
}

TEST(GltfImport, MeshPrimitiveModesKeepEveryMode) {
    LOCKSTEP_REQUIRE_TESTDATA();
    const Scene s = load("MeshPrimitiveModes/MeshPrimitiveModes.gltf");
    const Frame f = evaluate(s, 0.0);
    ASSERT_EQ(f.draws.size(), 7u);
    const Prim want[] = {Prim::Points, Prim::Lines, Prim::LineLoop, Prim::LineStrip, Prim::Triangles, Prim::TriangleStrip, Prim::TriangleFan};
    for (std::size_t i = 0; i < 7; i++) {
        EXPECT_EQ(f.draws[i].mesh->mode, want[i]) << i;
        const bool tri = i >= 4;
        EXPECT_EQ(f.draws[i].mesh->normals.empty(), !tri) << "triangle modes get computed normals";
        EXPECT_EQ(f.draws[i].state.lighting, tri) << "points and lines without normals are drawn unlit";
    }
    EXPECT_FALSE(f.draws[0].mesh->indices.empty());  // u16 indices kept for points
    // Generated normals of the planar strip and fan face +z (counter-clockwise seen from +z).
    for (const glm::vec3& n : f.draws[5].mesh->normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f);
    for (const glm::vec3& n : f.draws[6].mesh->normals) EXPECT_NEAR(n.z, 1.0f, 1e-6f);
}

TEST(GltfImport, IndexTypesU8U16U32) {
    LOCKSTEP_REQUIRE_TESTDATA();
    io::GltfImportOptions opt;
    opt.computeFlatNormals = false;
    for (const char* n : {"13", "14", "15"}) {  // TRIANGLES with u32, u8, u16 indices
        const Scene s = load(std::string("AssetGenerator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_") + n + ".gltf", opt);
        const Frame f = evaluate(s, 0.0);
        ASSERT_EQ(f.draws.size(), 1u);
        EXPECT_EQ(f.draws[0].mesh->mode, Prim::Triangles);
        EXPECT_EQ(f.draws[0].mesh->indices.size(), 6u) << n;
        for (std::uint32_t i : f.draws[0].mesh->indices) EXPECT_LT(i, f.draws[0].mesh->positions.size());
    }
}

TEST(GltfImport, BoxAnimatedChannelsAtHandComputedTimes) {
    LOCKSTEP_REQUIRE_TESTDATA();
    const Scene s = load("BoxAnimated/BoxAnimated.gltf");
    EXPECT_NEAR(s.duration, 3.708329916, 1e-6);
    // node0 (translation, keys 0 / 1.25 / 2.5 / 3.7083: y 0, 2.52, 2.52, 0) is chain level 1 of
    // node2's draw; node2 (rotation, keys 1.25 / 2.5: identity -> 180 deg about x) is level 3.
    auto ty = [&](double t) { return levelMatrix(evaluate(s, t), "node2", 1)[3][1]; };
    EXPECT_NEAR(ty(0.0), 0.0f, 1e-6f);
    EXPECT_NEAR(ty(0.625), 1.26f, 1e-5f);                               // halfway to 2.52
    EXPECT_NEAR(ty(2.0), 2.52f, 1e-5f);
    EXPECT_NEAR(ty(3.0), 2.52f * (1.0f - 0.5f / 1.208329916f), 1e-5f);  // on the way back
    auto rot = [&](double t) { return levelMatrix(evaluate(s, t), "node2", 3); };
    expectNear(rot(0.5), glm::mat4(1.0f), 1e-6f, "before the first key: clamped to it");
    expectNear(rot(1.875), rotationDeg(90.0f, {1, 0, 0}), 1e-5f, "slerp halfway: 90 deg about x");
    expectNear(rot(1.5625), rotationDeg(45.0f, {1, 0, 0}), 1e-5f, "slerp a quarter: 45 deg");
    expectNear(rot(3.0), rotationDeg(180.0f, {1, 0, 0}), 1e-5f, "after the last key");
    // The two channels have different durations but share one loop of 3.708 s.
    EXPECT_NEAR(levelMatrix(evaluate(s, 3.708329916 + 0.625), "node2", 1)[3][1], 1.26f, 1e-4f);
}

TEST(GltfImport, AnimatedTriangleRotationAtKeyTimes) {
    LOCKSTEP_REQUIRE_TESTDATA();
    const Scene s = load("AnimatedTriangle/AnimatedTriangle.gltf");
    EXPECT_DOUBLE_EQ(s.duration, 1.0);
    const struct { double t; float deg; } keys[] = {{0.0, 0}, {0.25, 90}, {0.5, 180}, {0.75, 270}, {0.125, 45}, {0.375, 135}};
    for (const auto& k : keys) expectNear(levelMatrix(evaluate(s, k.t), "node0", 1), rotationDeg(k.deg, {0, 0, 1}), 2e-4f, "t=" + std::to_string(k.t));
}

TEST(GltfImport, MaterialsTexturesCameraAndVertexColours) {
    LOCKSTEP_REQUIRE_TESTDATA();
    {
        const Scene s = load("BoxTextured/BoxTextured.gltf");
        const Frame f = evaluate(s, 0.0);
        ASSERT_EQ(f.draws.size(), 1u);
        ASSERT_TRUE(f.draws[0].texture);
        EXPECT_EQ(f.draws[0].texture->width, 211);
        EXPECT_EQ(f.draws[0].texture->height, 211);
        // The file's minFilter is 9986 = NEAREST_MIPMAP_LINEAR (the testdata README says LINEAR_MIPMAP_LINEAR):
        // without mipmaps the within-level filter NEAREST remains. magFilter 9729 = LINEAR.
        EXPECT_EQ(f.draws[0].texture->minFilter, Texture::Filter::Nearest);
        EXPECT_EQ(f.draws[0].texture->magFilter, Texture::Filter::Linear);
        EXPECT_EQ(f.draws[0].texture->wrapS, Texture::Wrap::Repeat);
        EXPECT_EQ(f.draws[0].mesh->texcoords.size(), f.draws[0].mesh->positions.size());
        EXPECT_EQ(f.draws[0].state.cull, CullMode::Back);
        EXPECT_EQ(f.draws[0].chain[1].ops.size(), 1u);  // node matrix -> glMultMatrixd
        EXPECT_EQ(f.draws[0].chain[1].ops[0].kind, OpKind::MultMatrix);
    }
    {
        const Scene s = load("BoxAnimated/BoxAnimated.gltf");
        const Frame f = evaluate(s, 0.0);
        ASSERT_EQ(f.draws.size(), 2u);
        // baseColorFactor -> diffuse, ambient = diffuse, metallic 0 -> specular 0.04 * (1 - roughness)
        const Material& m = f.draws[0].front;
        EXPECT_EQ(m.ambient, m.diffuse);
        EXPECT_EQ(m.emission, glm::vec4(0, 0, 0, 1));
    }
    {
        const Scene s = load("Duck/Duck.gltf");
        EXPECT_NEAR(s.camera.fovy, 0.6605925 * 180.0 / M_PI, 1e-3);  // the file's yfov
        EXPECT_DOUBLE_EQ(s.camera.zNear, 1.0);
        EXPECT_DOUBLE_EQ(s.camera.zFar, 10000.0);
        const Frame f = evaluate(s, 0.0);
        EXPECT_EQ(f.draws[0].mesh->positions.size(), 2399u);
        EXPECT_EQ(f.draws[0].mesh->indices.size(), 4212u * 3u);
        EXPECT_TRUE(f.draws[0].state.normalize);  // the node's 0.01 scale must not dim the lighting
    }
    {
        const Scene s = load("BoxVertexColors/BoxVertexColors.gltf");
        const Frame f = evaluate(s, 0.0);
        ASSERT_EQ(f.draws.size(), 1u);
        EXPECT_EQ(f.draws[0].mesh->colors.size(), f.draws[0].mesh->positions.size());
        EXPECT_FALSE(f.draws[0].state.lighting);  // vertex colours are shown unlit (docs/gltf-mapping.md)
    }
}

// ------------------------------------------------------------------ files built here

std::string b64(const std::vector<std::uint8_t>& in) {
    static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < in.size(); i += 3) {
        unsigned v = unsigned(in[i]) << 16;
        if (i + 1 < in.size()) v |= unsigned(in[i + 1]) << 8;
        if (i + 2 < in.size()) v |= in[i + 2];
        out += t[v >> 18];
        out += t[(v >> 12) & 63];
        out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
        out += i + 2 < in.size() ? t[v & 63] : '=';
    }
    return out;
}

// A valid one-triangle file that each test then breaks in one place.
struct TestFile {
    json doc;
    std::vector<std::uint8_t> bin;
    template <typename T>
    int view(const std::vector<T>& v) {
        while (bin.size() % 4) bin.push_back(0);
        doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", v.size() * sizeof(T)}});
        const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
        bin.insert(bin.end(), p, p + v.size() * sizeof(T));
        return int(doc["bufferViews"].size()) - 1;
    }
    template <typename T>
    int accessor(const std::vector<T>& v, int componentType, const char* type, int comps, bool normalized = false) {
        json a = {{"bufferView", view(v)}, {"componentType", componentType}, {"count", v.size() / std::size_t(comps)}, {"type", type}};
        if (normalized) a["normalized"] = true;
        doc["accessors"].push_back(a);
        return int(doc["accessors"].size()) - 1;
    }
    TestFile() {
        doc = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", json::array({{{"nodes", {0}}}})},
               {"nodes", json::array({{{"name", "tri"}, {"mesh", 0}}})}, {"bufferViews", json::array()}, {"accessors", json::array()}};
        const int pos = accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, 5126, "VEC3", 3);
        const int idx = accessor(std::vector<std::uint16_t>{0, 1, 2}, 5123, "SCALAR", 1);
        doc["meshes"] = json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}})}}});
    }
    std::string write(const fs::path& dir, const std::string& name) {
        if (!doc.contains("buffers")) doc["buffers"] = json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + b64(bin)}}});
        const fs::path p = dir / name;
        std::ofstream(p) << doc.dump(1);
        return p.string();
    }
};

struct Bad {
    std::string name;
    std::function<void(TestFile&, const fs::path& dir)> breakIt;
    std::vector<std::string> expect;  // substrings of the message besides the file's path
};

TEST(GltfImport, MalformedFilesAreRefusedWithFileAndPlace) {
    const fs::path dir = tempDir("bad");
    std::ofstream(dir.parent_path() / "outside.bin") << std::string(44, '\0');
    fs::create_directories(dir / "subdir");
    const std::vector<Bad> cases = {
        {"index-out-of-range.gltf", [](TestFile& f, const fs::path&) { std::uint16_t* ix = reinterpret_cast<std::uint16_t*>(f.bin.data() + 36); ix[2] = 7; },
         {"accessors[1]", "meshes[0].primitives[0].indices", "index 7", "out of range (3 vertices)"}},
        {"accessor-past-end.gltf", [](TestFile& f, const fs::path&) { f.doc["accessors"][0]["count"] = 4; },
         {"accessors[0]", "POSITION", "run past the end of bufferViews[0]"}},
        {"accessor-offset-past-end.gltf", [](TestFile& f, const fs::path&) { f.doc["accessors"][0]["byteOffset"] = 4; },
         {"accessors[0]", "run past the end"}},
        {"view-past-buffer.gltf", [](TestFile& f, const fs::path&) { f.doc["bufferViews"][0]["byteLength"] = 400; },
         {"bufferViews[0]", "exceeds buffers[0]"}},
        {"bad-stride.gltf", [](TestFile& f, const fs::path&) { f.doc["bufferViews"][0]["byteStride"] = 8; },
         {"accessors[0]", "byteStride 8", "smaller than the element size 12"}},
        {"bad-type.gltf", [](TestFile& f, const fs::path&) { f.doc["accessors"][0]["type"] = "VEC2"; },
         {"accessors[0]", "VEC2 FLOAT is not allowed"}},
        {"cycle.gltf", [](TestFile& f, const fs::path&) {
             f.doc["nodes"].push_back({{"name", "a"}, {"children", {2}}});
             f.doc["nodes"].push_back({{"name", "b"}, {"children", {1}}});
         }, {"nodes[", "cycle"}},
        {"self-child.gltf", [](TestFile& f, const fs::path&) { f.doc["nodes"][0]["children"] = {0}; }, {"nodes[0].children[0]", "its own child"}},
        {"child-missing.gltf", [](TestFile& f, const fs::path&) { f.doc["nodes"][0]["children"] = {9}; }, {"nodes[0].children[0]", "node 9 does not exist"}},
        {"two-parents.gltf", [](TestFile& f, const fs::path&) {
             f.doc["nodes"].push_back({{"children", {3}}});
             f.doc["nodes"].push_back({{"children", {3}}});
             f.doc["nodes"].push_back(json::object());
         }, {"nodes[2].children", "already has the parent nodes[1]"}},
        {"too-deep.gltf", [](TestFile& f, const fs::path&) {
             for (int i = 1; i <= 40; i++) f.doc["nodes"].push_back({{"children", {i + 1}}});
             f.doc["nodes"].push_back({{"mesh", 0}});
             f.doc["scenes"][0]["nodes"] = {1};
         }, {"nodes[", "levels deep", "at most 31"}},
        {"dotdot-uri.gltf", [](TestFile& f, const fs::path&) { f.doc["buffers"] = json::array({{{"byteLength", 44}, {"uri", "../outside.bin"}}}); },
         {"buffers[0].uri", "'../outside.bin'", "outside the model's folder"}},
        {"dotdot-hidden-uri.gltf", [](TestFile& f, const fs::path&) { f.doc["buffers"] = json::array({{{"byteLength", 44}, {"uri", "subdir/..%2F..%2Foutside.bin"}}}); },
         {"buffers[0].uri", "outside the model's folder"}},
        {"absolute-uri.gltf", [](TestFile& f, const fs::path&) { f.doc["buffers"] = json::array({{{"byteLength", 44}, {"uri", "/etc/passwd"}}}); },
         {"buffers[0].uri", "absolute path"}},
        {"file-scheme-uri.gltf", [](TestFile& f, const fs::path&) { f.doc["buffers"] = json::array({{{"byteLength", 44}, {"uri", "file:///etc/passwd"}}}); },
         {"buffers[0].uri", "scheme"}},
        {"directory-uri.gltf", [](TestFile& f, const fs::path&) { f.doc["buffers"] = json::array({{{"byteLength", 44}, {"uri", "subdir"}}}); },
         {"buffers[0].uri", "names a directory"}},
        {"missing-uri.gltf", [](TestFile& f, const fs::path&) { f.doc["buffers"] = json::array({{{"byteLength", 44}, {"uri", "nothere.bin"}}}); },
         {"buffers[0].uri", "does not exist"}},
        {"image-dotdot-uri.gltf", [](TestFile& f, const fs::path&) { f.doc["images"] = json::array({{{"uri", "../outside.bin"}}}); },
         {"images[0].uri", "outside the model's folder"}},
        {"inf-in-matrix.gltf", [](TestFile& f, const fs::path& d) {
             std::string text = f.write(d, "inf-in-matrix.gltf");
             std::string s = f.doc.dump();
             s.replace(s.find("\"mesh\":0"), 8, "\"mesh\":0,\"matrix\":[1e999,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]");
             std::ofstream(text) << s;
         }, {"not valid JSON", "1e999"}},
        {"nan-in-positions.gltf", [](TestFile& f, const fs::path&) { const float nan = std::nanf(""); std::memcpy(f.bin.data() + 12, &nan, 4); },
         {"accessors[0]", "POSITION", "element 1 component 0 is NaN"}},
        {"inf-in-positions.gltf", [](TestFile& f, const fs::path&) { const float inf = INFINITY; std::memcpy(f.bin.data() + 20, &inf, 4); },
         {"accessors[0]", "element 1 component 2 is infinite"}},
        {"huge-count.gltf", [](TestFile& f, const fs::path&) { f.doc["accessors"][0]["count"] = 4000000000000ull; },
         {"accessors[0]", "count", "limit"}},
        {"huge-count-in-limit.gltf", [](TestFile& f, const fs::path&) { f.doc["accessors"][0]["count"] = 16000000; },
         {"accessors[0]", "run past the end"}},
        {"empty-mesh.gltf", [](TestFile& f, const fs::path&) { f.doc["meshes"][0]["primitives"] = json::array(); },
         {"meshes[0].primitives", "empty"}},
        {"zero-count.gltf", [](TestFile& f, const fs::path&) { f.doc["accessors"][0]["count"] = 0; },
         {"accessors[0]", "is 0"}},
        {"no-position.gltf", [](TestFile& f, const fs::path&) { f.doc["meshes"][0]["primitives"][0]["attributes"] = {{"NORMAL", 0}}; },
         {"meshes[0].primitives[0].attributes", "no POSITION"}},
        {"bad-mode.gltf", [](TestFile& f, const fs::path&) { f.doc["meshes"][0]["primitives"][0]["mode"] = 9; },
         {"meshes[0].primitives[0].mode", "9 is not in 0..6"}},
        {"bad-scene.gltf", [](TestFile& f, const fs::path&) { f.doc["scene"] = 3; }, {"scene", "scene 3 does not exist"}},
        {"bad-mesh-ref.gltf", [](TestFile& f, const fs::path&) { f.doc["nodes"][0]["mesh"] = 5; }, {"nodes[0].mesh", "mesh 5 does not exist"}},
        {"anim-decreasing.gltf", [](TestFile& f, const fs::path&) {
             const int in = f.accessor(std::vector<float>{0, 1, 0.5f}, 5126, "SCALAR", 1);
             const int out = f.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 2, 0, 0}, 5126, "VEC3", 3);
             f.doc["animations"] = json::array({{{"samplers", json::array({{{"input", in}, {"output", out}}})}, {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})}}});
         }, {"animations[0].samplers[0].input", "time[2]", "is not greater than time[1]"}},
        {"anim-mismatch.gltf", [](TestFile& f, const fs::path&) {
             const int in = f.accessor(std::vector<float>{0, 1, 2}, 5126, "SCALAR", 1);
             const int out = f.accessor(std::vector<float>{0, 0, 0, 1, 0, 0}, 5126, "VEC3", 3);
             f.doc["animations"] = json::array({{{"samplers", json::array({{{"input", in}, {"output", out}}})}, {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})}}});
         }, {"animations[0].samplers[0]", "output has 2 values for 3 input times"}},
        {"anim-nan.gltf", [](TestFile& f, const fs::path&) {
             const int in = f.accessor(std::vector<float>{0, 1}, 5126, "SCALAR", 1);
             const int out = f.accessor(std::vector<float>{0, 0, 0, std::nanf(""), 0, 0}, 5126, "VEC3", 3);
             f.doc["animations"] = json::array({{{"samplers", json::array({{{"input", in}, {"output", out}}})}, {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})}}});
         }, {"animations[0].samplers[0].output", "NaN"}},
        {"not-json.gltf", [](TestFile&, const fs::path& d) { std::ofstream(d / "not-json.gltf") << "this is not JSON at all {"; },
         {"not valid JSON"}},
        {"json-array.gltf", [](TestFile&, const fs::path& d) { std::ofstream(d / "json-array.gltf") << "[1, 2, 3]"; },
         {"a glTF file is a JSON object starting with"}},
    };
    const std::set<std::string> writesItself = {"inf-in-matrix.gltf", "not-json.gltf", "json-array.gltf"};
    for (const Bad& c : cases) {
        SCOPED_TRACE(c.name);
        TestFile f;
        std::string path = (dir / c.name).string();
        if (writesItself.count(c.name)) c.breakIt(f, dir);
        else {
            c.breakIt(f, dir);
            path = f.write(dir, c.name);
        }
        Scene out;
        out.name = "untouched";
        const Status st = io::importGltf(path, out);
        ASSERT_FALSE(st.ok());
        EXPECT_NE(st.message().find(path), std::string::npos) << st.message();
        for (const std::string& e : c.expect) EXPECT_NE(st.message().find(e), std::string::npos) << "want '" << e << "' in: " << st.message();
        EXPECT_EQ(out.name, "untouched") << "output is filled only on success";
    }
    // The unbroken file loads (so each case above fails for its own reason).
    TestFile ok;
    Scene s;
    const Status st = io::importGltf(ok.write(dir, "valid.gltf"), s);
    EXPECT_TRUE(st.ok()) << st.message();
    EXPECT_EQ(evaluate(s, 0).draws.size(), 1u);
}

TEST(GltfImport, TruncatedAndBrokenGlb) {
    const fs::path dir = tempDir("glb");
    Scene scene = models::deskFan();
    const std::string good = (dir / "fan.glb").string();
    ASSERT_TRUE(io::exportGltf(scene, good).ok());
    std::ifstream in(good, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1000u);
    const struct { std::string name, content, expect; } cases[] = {
        {"half.glb", bytes.substr(0, bytes.size() / 2), "truncated"},
        {"header-only.glb", bytes.substr(0, 12), "truncated"},
        {"eight.glb", bytes.substr(0, 8), "truncated"},
        {"bad-version.glb", std::string("glTF") + std::string("\x01\0\0\0", 4) + bytes.substr(8), "version 1"},
        {"json-cut.glb", bytes.substr(0, 40), "truncated"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const std::string p = (dir / c.name).string();
        std::ofstream(p, std::ios::binary) << c.content;
        Scene out;
        const Status st = io::importGltf(p, out);
        ASSERT_FALSE(st.ok());
        EXPECT_NE(st.message().find(p), std::string::npos) << st.message();
        EXPECT_NE(st.message().find("GLB"), std::string::npos) << st.message();
        EXPECT_NE(st.message().find(c.expect), std::string::npos) << st.message();
    }
    Scene out;
    const Status st = io::importGltf((dir / "missing.gltf").string(), out);
    EXPECT_FALSE(st.ok());
    EXPECT_NE(st.message().find("file not found"), std::string::npos) << st.message();
}

TEST(GltfImport, NormalisedIntegerQuaternionsStepAndCubicSpline) {
    const fs::path dir = tempDir("anim");
    TestFile f;
    f.doc["nodes"][0]["rotation"] = {0, 0, 0, 1};
    f.doc["nodes"].push_back({{"name", "mover"}, {"mesh", 0}});
    f.doc["nodes"].push_back({{"name", "bytes"}, {"mesh", 0}});
    f.doc["scenes"][0]["nodes"] = {0, 1, 2};
    const int t2 = f.accessor(std::vector<float>{0, 1}, 5126, "SCALAR", 1);
    // i16 normalised: (0, 0, 0, 32767) = identity, (0, 0, 32767, 0) = 180 deg about z; STEP.
    const int r16 = f.accessor(std::vector<std::int16_t>{0, 0, 0, 32767, 0, 0, 32767, 0}, 5122, "VEC4", 4, true);
    // i8 normalised, LINEAR: identity -> 90 deg about z as (0, 0, 90, 90) / 127 (not unit length: normalised by the TRS).
    const int r8 = f.accessor(std::vector<std::int8_t>{0, 0, 0, 127, 0, 0, 90, 90}, 5120, "VEC4", 4, true);
    // CUBICSPLINE translation: (in, value, out) per key, tangents 0: x 0 -> 1, Hermite midpoint 0.5.
    const int cs = f.accessor(std::vector<float>{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}, 5126, "VEC3", 3);
    f.doc["animations"] = json::array({{{"samplers", json::array({{{"input", t2}, {"output", r16}, {"interpolation", "STEP"}},
                                                                  {{"input", t2}, {"output", cs}, {"interpolation", "CUBICSPLINE"}},
                                                                  {{"input", t2}, {"output", r8}}})},
                                        {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}},
                                                                  {{"sampler", 1}, {"target", {{"node", 1}, {"path", "translation"}}}},
                                                                  {{"sampler", 2}, {"target", {{"node", 2}, {"path", "rotation"}}}}})}}});
    Scene s;
    const Status st = io::importGltf(f.write(dir, "anim.gltf"), s);
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_DOUBLE_EQ(s.duration, 1.0);
    expectNear(levelMatrix(evaluate(s, 0.5), "tri", 1), glm::mat4(1.0f), 1e-6f, "STEP holds the first key");
    expectNear(levelMatrix(evaluate(s, 0.999), "tri", 1), glm::mat4(1.0f), 1e-6f, "STEP until the next key");
    EXPECT_NEAR(levelMatrix(evaluate(s, 0.5), "mover", 1)[3][0], 0.5f, 1e-6f);
    EXPECT_NEAR(levelMatrix(evaluate(s, 0.25), "mover", 1)[3][0], 0.15625f, 1e-6f);  // 3u^2 - 2u^3
    expectNear(levelMatrix(evaluate(s, 0.99999), "bytes", 1), rotationDeg(90.0f, {0, 0, 1}), 1e-3f, "i8 quaternion");
}

// ------------------------------------------------------------------ export -> import

void expectSameMesh(const Mesh& a, const Mesh& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.mode, b.mode);
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_EQ(a.normals, b.normals);
    EXPECT_EQ(a.colors, b.colors);
    EXPECT_EQ(a.texcoords, b.texcoords);
    EXPECT_EQ(a.indices, b.indices);
}
void expectSameMaterial(const Material& a, const Material& b) {
    EXPECT_EQ(a.ambient, b.ambient);
    EXPECT_EQ(a.diffuse, b.diffuse);
    EXPECT_EQ(a.specular, b.specular);
    EXPECT_EQ(a.emission, b.emission);
    EXPECT_EQ(a.shininess, b.shininess);
}
void expectSameOps(const Ops& a, const Ops& b, const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t i = 0; i < a.size(); i++) {
        EXPECT_EQ(a[i].kind, b[i].kind) << what;
        EXPECT_EQ(a[i].v, b[i].v) << what << ": " << describe(a[i]) << " vs " << describe(b[i]);
    }
}
void expectSameState(const RenderState& a, const RenderState& b) {
    EXPECT_EQ(io::lsjson::state(a).dump(), io::lsjson::state(b).dump());  // every field, bit-exact doubles
}

// Same draws (names, chains, ops, meshes, materials, state, textures), camera, lights and clear colour.
void expectSameFrame(const Frame& a, const Frame& b) {
    expectSameOps(a.projection, b.projection, "projection");
    expectSameOps(a.view, b.view, "view");
    EXPECT_EQ(a.clearColor, b.clearColor);
    EXPECT_EQ(a.lightModel.ambient, b.lightModel.ambient);
    EXPECT_EQ(a.lightModel.twoSide, b.lightModel.twoSide);
    EXPECT_EQ(a.lightModel.localViewer, b.lightModel.localViewer);
    for (std::size_t i = 0; i < a.lights.size(); i++)
        EXPECT_EQ(io::lsjson::light(a.lights[i]).dump(), io::lsjson::light(b.lights[i]).dump()) << "light " << i;
    ASSERT_EQ(a.draws.size(), b.draws.size());
    for (std::size_t i = 0; i < a.draws.size(); i++) {
        const Draw& x = a.draws[i];
        const Draw& y = b.draws[i];
        SCOPED_TRACE("draw " + std::to_string(i) + " " + x.name);
        EXPECT_EQ(x.name, y.name);
        ASSERT_EQ(x.chain.size(), y.chain.size());
        for (std::size_t l = 0; l < x.chain.size(); l++) {
            EXPECT_EQ(x.chain[l].node, y.chain[l].node);
            expectSameOps(x.chain[l].ops, y.chain[l].ops, "chain level " + std::to_string(l) + " " + x.chain[l].node);
        }
        expectSameMesh(*x.mesh, *y.mesh);
        expectSameMaterial(x.front, y.front);
        expectSameMaterial(x.back, y.back);
        expectSameState(x.state, y.state);
        EXPECT_EQ(x.submission, y.submission);
        EXPECT_EQ(x.texEnv, y.texEnv);
        ASSERT_EQ(bool(x.texture), bool(y.texture));
        if (x.texture) {
            EXPECT_EQ(x.texture->width, y.texture->width);
            EXPECT_EQ(x.texture->height, y.texture->height);
            EXPECT_EQ(x.texture->rgba, y.texture->rgba);
            EXPECT_EQ(x.texture->name, y.texture->name);
            EXPECT_EQ(x.texture->minFilter, y.texture->minFilter);
            EXPECT_EQ(x.texture->magFilter, y.texture->magFilter);
            EXPECT_EQ(x.texture->wrapS, y.texture->wrapS);
            EXPECT_EQ(x.texture->wrapT, y.texture->wrapT);
        }
    }
}

void roundTrip(const Scene& scene, const std::string& label) {
    const fs::path dir = tempDir("roundtrip");
    const std::vector<double> times = io::exportSampleTimes(scene);
    const std::size_t n = times.size() - 1;
    const double at[3] = {times[0], times[n / 3], times[std::min(n, (2 * n) / 3 + 1)]};
    for (const char* ext : {".gltf", ".glb"}) {
        SCOPED_TRACE(label + ext);
        const std::string p = (dir / (label + ext)).string();
        const Status st = io::exportGltf(scene, p);
        ASSERT_TRUE(st.ok()) << st.message();
        EXPECT_FALSE(fs::exists(p + ".partial"));
        Scene back;
        const Status si = io::importGltf(p, back);
        ASSERT_TRUE(si.ok()) << si.message();
        EXPECT_EQ(back.name, scene.name);
        EXPECT_EQ(back.description, scene.description);
        EXPECT_EQ(back.duration, scene.duration);
        ASSERT_EQ(back.controls.size(), scene.controls.size());
        for (std::size_t i = 0; i < scene.controls.size(); i++) {
            EXPECT_EQ(back.controls[i].name, scene.controls[i].name);
            EXPECT_EQ(back.controls[i].min, scene.controls[i].min);
            EXPECT_EQ(back.controls[i].max, scene.controls[i].max);
            EXPECT_EQ(back.controls[i].initial, scene.controls[i].initial);
        }
        for (double t : at) {
            SCOPED_TRACE("t=" + std::to_string(t));
            expectSameFrame(evaluate(scene, t), evaluate(back, t));
        }
        // Without the extras the file is still plain glTF that loads (standard nodes, TRS animation).
        io::GltfImportOptions plain;
        plain.useLockstepExtras = false;
        Scene std;
        const Status sp = io::importGltf(p, std, plain);
        ASSERT_TRUE(sp.ok()) << sp.message();
        std::size_t drawn = 0;  // plain glTF has no empty meshes
        for (const Draw& d : evaluate(scene, at[1]).draws) drawn += d.mesh->positions.empty() ? 0 : 1;
        EXPECT_EQ(evaluate(std, at[1]).draws.size(), drawn);
    }
}

TEST(GltfExport, EveryBuiltinModelRoundTripsExactly) {
    for (const ModelInfo& m : builtinModels()) {
        SCOPED_TRACE(m.name);
        roundTrip(m.build(), m.name);
    }
}

// A scene with what the built-ins may not have yet: GL-only modes, homogeneous positions, colours,
// a texture, a separate back material, blending, alpha test, shared meshes, procedural animation.
TEST(GltfExport, GlOnlyModesTexturesAndStateRoundTripExactly) {
    Scene s;
    s.name = "kitchen-sink";
    s.description = "export test";
    s.duration = 2.0;
    s.lightModel.twoSide = true;
    s.controls = {{"spin", "spin rate", "deg/s", 0, 360, 90, 10, "Left", "Right"}};
    Light l = gl0();
    l.position = {1, 2, 3, 1};
    l.spotCutoff = 30;
    s.lights = {l};
    s.root.name = "root";
    s.root.ops = {Op::scale(1.5, 1.5, 1.5)};
    auto quads = geometry::box({1, 1, 1}, Prim::Quads);
    quads.colors.assign(quads.positions.size(), glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
    auto qm = finish(quads);
    Node a;
    a.name = "quads";
    a.mesh = qm;
    a.ops = {Op::translate(1, 0, 0), Op::rotate(33, 0, 1, 0)};
    a.animate = [](const EvalContext& c) { return Ops{Op::rotate(c.control("spin") * c.time, 0, 0, 1), Op::translate(0, std::sin(c.time), 0)}; };
    a.state.blend = true;
    a.state.depthMask = false;
    a.front.diffuse = {0.5f, 0.6f, 0.7f, 0.25f};
    a.separateBack = true;
    a.back.diffuse = {0.9f, 0.1f, 0.1f, 1.0f};
    a.submission = Submission::Immediate;
    Node shared;
    shared.name = "quads-again";
    shared.mesh = qm;
    shared.ops = {Op::multMatrix({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, 0.2, 0.3, 1})};
    shared.state.alphaTest = true;
    shared.state.alphaFunc = CompareFunc::Greater;
    shared.state.alphaRef = 0.3f;
    shared.state.shadeModel = ShadeModel::Flat;
    Mesh strip = geometry::cylinder(0.3f, 1.0f, 7, false, true, Prim::QuadStrip);
    strip.indices.clear();
    for (std::size_t i = 0; i < strip.positions.size(); i++) strip.indices.push_back(std::uint32_t(i));
    Node b;
    b.name = "strip";
    b.mesh = finish(strip);
    b.submission = Submission::DrawElements;
    Mesh poly = geometry::disk(0, 0.5f, 9, false, Prim::Polygon);
    for (glm::vec4& p : poly.positions) p *= 2.0f;  // w = 2
    poly.texcoords.assign(poly.positions.size(), glm::vec2(0.25f, 0.75f));
    Node c;
    c.name = "polygon";
    c.mesh = finish(poly);
    Texture t;
    t.name = "checker";
    t.width = 3;
    t.height = 2;
    for (int i = 0; i < 6; i++) t.rgba.insert(t.rgba.end(), {std::uint8_t(i * 40), std::uint8_t(255 - i), std::uint8_t(i), std::uint8_t(128 + i)});
    t.minFilter = Texture::Filter::Nearest;
    t.wrapT = Texture::Wrap::MirroredRepeat;
    c.texture = finishTexture(t);
    c.texEnv = TexEnv::Decal;
    c.state.cull = CullMode::Front;
    c.front.shininess = 77.5f;
    c.front.emission = {0.1f, 0, 0, 1};
    Node lines;
    lines.name = "lines";
    Mesh lm;
    lm.mode = Prim::LineLoop;
    lm.positions = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}};
    lines.mesh = finish(lm);
    lines.state.lighting = false;
    Node empty;
    empty.name = "empty-mesh";
    empty.mesh = finish(Mesh{});
    b.add(std::move(c));
    a.add(std::move(b));
    s.root.add(std::move(a));
    s.root.add(std::move(shared));
    s.root.add(std::move(lines));
    s.root.add(std::move(empty));
    roundTrip(s, "kitchen-sink");
}

TEST(GltfExport, RefusesUnknownExtensionAndLeavesNoPartialFile) {
    const fs::path dir = tempDir("export");
    const Scene s = models::deskFan();
    Status st = io::exportGltf(s, (dir / "fan.obj").string());
    EXPECT_FALSE(st.ok());
    EXPECT_NE(st.message().find(".gltf or .glb"), std::string::npos);
    st = io::exportGltf(s, (dir / "no-such-dir" / "fan.gltf").string());
    EXPECT_FALSE(st.ok());
    EXPECT_FALSE(fs::exists(dir / "no-such-dir"));
}

TEST(GltfExport, SampledTrsChannelsMatchTheDriversForOtherViewers) {
    // Without Lockstep's extras the sampled LINEAR TRS reproduces the drivers' local matrices at the samples.
    const fs::path dir = tempDir("trs");
    const Scene s = models::deskFan();
    const std::string p = (dir / "fan.gltf").string();
    ASSERT_TRUE(io::exportGltf(s, p).ok());
    io::GltfImportOptions plain;
    plain.useLockstepExtras = false;
    Scene back;
    ASSERT_TRUE(io::importGltf(p, back, plain).ok());
    const std::vector<double> times = io::exportSampleTimes(s);
    for (std::size_t k : {std::size_t(1), times.size() / 2, times.size() - 2}) {
        const Frame a = evaluate(s, times[k]), b = evaluate(back, times[k]);
        ASSERT_EQ(a.draws.size(), b.draws.size());
        for (std::size_t i = 0; i < a.draws.size(); i++) {
            Ops oa, ob;
            for (const NodeXform& l : a.draws[i].chain) oa.insert(oa.end(), l.ops.begin(), l.ops.end());
            for (const NodeXform& l : b.draws[i].chain) ob.insert(ob.end(), l.ops.begin(), l.ops.end());
            expectNear(matrixOf(oa), matrixOf(ob), 2e-4f, a.draws[i].name + " t=" + std::to_string(times[k]));
        }
    }
}

}  // namespace
