// tests/test_3ds.cpp — core::io::import3ds on the shared 3DS samples and on broken files made here.
#include <gtest/gtest.h>

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "core/io/load.h"
#include "core/scene.h"
#include "tests/testdata.h"

// assimp 5.2.5 leaks some of its 3DS parser's nodes when an import fails (inside libassimp, not
// here); with LOCKSTEP_SANITIZE the leak checker would fail the tests that feed it broken files.
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so"; }

namespace fs = std::filesystem;
using lockstep::core::Mat4;
using lockstep::core::Node;
using lockstep::core::Scene;
using lockstep::core::Status;
using lockstep::core::io::import3ds;

namespace {

std::string sample(const std::string& name) { return lockstep::tests::testdataDir() + "/3ds/" + name; }

std::vector<std::uint8_t> readBytes(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void writeBytes(const fs::path& p, const std::vector<std::uint8_t>& d) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(d.data()), std::streamsize(d.size()));
}

// A fresh empty folder under the system temp dir, removed at the end of the test.
struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& tag) {
        path = fs::temp_directory_path() / ("lockstep-3ds-" + tag + "-" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { std::error_code ec; fs::remove_all(path, ec); }
};

void meshNodes(const Node& n, std::vector<const Node*>& out) {
    if (n.mesh) out.push_back(&n);
    for (const Node& c : n.children) meshNodes(c, out);
}
// CPU seconds of this process: a hang (an endless loop) shows here, a busy shared machine does not.
double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

std::vector<const Node*> meshNodes(const Scene& s) { std::vector<const Node*> v; meshNodes(s.root, v); return v; }

bool anyAnimated(const Node& n) {
    if (n.animate) return true;
    for (const Node& c : n.children) if (anyAnimated(c)) return true;
    return false;
}

std::size_t distinctMaterials(const Scene& s) {
    std::set<std::tuple<float, float, float, float, float, float, float, const void*>> seen;
    for (const Node* n : meshNodes(s))
        seen.insert({n->front.diffuse.r, n->front.diffuse.g, n->front.diffuse.b, n->front.diffuse.a, n->front.ambient.r, n->front.ambient.g,
                     n->front.specular.r, n->texture.get()});
    return seen.size();
}

// The import either succeeds or fails with a message that names the file; never crashes or hangs.
void expectLoadsOrNamedRefusal(const std::string& path, const std::string& what) {
    Scene s;
    const double t0 = cpuSeconds();
    const Status st = import3ds(path, s);
    const double seconds = cpuSeconds() - t0;
    EXPECT_LT(seconds, 2.0) << what << ": import took " << seconds << " s of CPU";
    if (!st.ok()) {
        EXPECT_NE(st.message().find(path), std::string::npos) << what << ": message does not name the file: " << st.message();
    } else {
        EXPECT_FALSE(meshNodes(s).empty()) << what << ": loaded but has nothing to draw";
        lockstep::core::Frame f = lockstep::core::evaluate(s, s.duration * 0.5);
        EXPECT_FALSE(f.draws.empty()) << what;
    }
}

// --- a minimal 3DS writer, for files the samples do not cover ---
struct ChunkWriter {
    std::vector<std::uint8_t> d;
    std::vector<std::size_t> open;
    void u16(unsigned v) { d.push_back(std::uint8_t(v)); d.push_back(std::uint8_t(v >> 8)); }
    void u32(std::uint32_t v) { for (int i = 0; i < 4; i++) d.push_back(std::uint8_t(v >> (8 * i))); }
    void f32(float f) { std::uint32_t u; std::memcpy(&u, &f, 4); u32(u); }
    void str(const std::string& s) { d.insert(d.end(), s.begin(), s.end()); d.push_back(0); }
    void begin(unsigned id) { open.push_back(d.size()); u16(id); u32(0); }
    void end() {
        const std::size_t at = open.back();
        open.pop_back();
        const std::uint32_t len = std::uint32_t(d.size() - at);
        for (int i = 0; i < 4; i++) d[at + 2 + i] = std::uint8_t(len >> (8 * i));
    }
};

// One triangle object "tri" (vertex x of the first corner = x0) and a keyframer chain of `depth`
// object nodes, each the child of the previous one (all showing "tri").
std::vector<std::uint8_t> makeTriangleFile(int depth, float x0 = 0.0f) {
    ChunkWriter w;
    w.begin(0x4D4D);
    w.begin(0x0002); w.u32(3); w.end();
    w.begin(0x3D3D);
    w.begin(0x4000); w.str("tri");
    w.begin(0x4100);
    w.begin(0x4110); w.u16(3);
    w.f32(x0); w.f32(0); w.f32(0);
    w.f32(1); w.f32(0); w.f32(0);
    w.f32(0); w.f32(1); w.f32(0);
    w.end();
    w.begin(0x4120); w.u16(1); w.u16(0); w.u16(1); w.u16(2); w.u16(0); w.end();
    w.end();
    w.end();
    w.end();
    if (depth > 0) {
        w.begin(0xB000);
        for (int i = 0; i < depth; i++) {
            w.begin(0xB002);
            w.begin(0xB030); w.u16(unsigned(i)); w.end();
            w.begin(0xB010); w.str("tri"); w.u16(0); w.u16(0); w.u16(i == 0 ? 0xFFFF : unsigned(i - 1)); w.end();
            w.end();
        }
        w.end();
    }
    w.end();
    return w.d;
}

// Offset of the first chunk with `id` (a plain byte search that checks the chunk fits), or npos.
std::size_t findChunk(const std::vector<std::uint8_t>& d, unsigned id) {
    for (std::size_t o = 0; o + 6 <= d.size(); o++) {
        if (d[o] != (id & 0xFF) || d[o + 1] != (id >> 8)) continue;
        const std::uint32_t len = std::uint32_t(d[o + 2]) | (std::uint32_t(d[o + 3]) << 8) | (std::uint32_t(d[o + 4]) << 16) | (std::uint32_t(d[o + 5]) << 24);
        if (len >= 6 && o + len <= d.size()) return o;
    }
    return std::string::npos;
}

const char* const kSamples[] = {"RotatingCube.3DS", "CameraRollAnim.3ds", "TargetCameraAnim.3ds", "cubes_with_alpha.3DS",
                                "test1.3ds", "fels.3ds", "cube_with_diffuse_texture.3DS"};

}  // namespace

// ------------------------------------------------------------------------------------------------
// The samples

TEST(Import3ds, EverySampleLoadsWithTheReadmeCounts) {
    LOCKSTEP_REQUIRE_TESTDATA();
    struct Expect { const char* file; std::size_t meshes, materials; };
    const Expect expect[] = {{"RotatingCube.3DS", 1, 1}, {"CameraRollAnim.3ds", 1, 1}, {"TargetCameraAnim.3ds", 1, 1}, {"cubes_with_alpha.3DS", 5, 5},
                             {"test1.3ds", 9, 3}, {"fels.3ds", 1, 1}, {"cube_with_diffuse_texture.3DS", 1, 1}};
    std::set<std::string> seen;
    for (const Expect& e : expect) {
        SCOPED_TRACE(e.file);
        Scene s;
        const Status st = import3ds(sample(e.file), s);
        ASSERT_TRUE(st.ok()) << st.message();
        EXPECT_EQ(s.name, fs::path(e.file).stem().string());
        EXPECT_EQ(meshNodes(s).size(), e.meshes);
        EXPECT_EQ(distinctMaterials(s), e.materials);
        EXPECT_NE(s.description.find(std::to_string(e.materials) + " materials"), std::string::npos) << s.description;
        EXPECT_FALSE(s.lights.empty());
        EXPECT_GT(s.camera.zFar, s.camera.zNear);
        EXPECT_GT(s.camera.zNear, 0.0);
        EXPECT_GT(glm::length(s.camera.center - s.camera.eye), 0.0);
        const lockstep::core::Frame f = lockstep::core::evaluate(s, 0.0);
        EXPECT_EQ(f.draws.size(), e.meshes);
        for (const auto& d : f.draws) EXPECT_LE(d.chain.size(), 31u);
        seen.insert(e.file);
    }
    // Every .3ds in the folder is in the table above (a new sample needs its expected counts).
    for (const auto& entry : fs::directory_iterator(lockstep::tests::testdataDir() + "/3ds")) {
        std::string ext = entry.path().extension().string();
        for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (ext == ".3ds") {
            EXPECT_TRUE(seen.count(entry.path().filename().string())) << entry.path() << " has no expected counts";
        }
    }
}

TEST(Import3ds, CubesWithAlphaHasOneTransparentMaterialAndAMissingTexture) {
    LOCKSTEP_REQUIRE_TESTDATA();
    Scene s;
    const Status st = import3ds(sample("cubes_with_alpha.3DS"), s);
    ASSERT_TRUE(st.ok()) << st.message();
    int blended = 0;
    for (const Node* n : meshNodes(s)) {
        EXPECT_EQ(n->texture, nullptr) << n->name;  // BERETTA_.JPG is missing: untextured
        if (!n->state.blend) { EXPECT_FLOAT_EQ(n->front.diffuse.a, 1.0f); continue; }
        blended++;
        EXPECT_NEAR(n->front.diffuse.a, 0.83f, 1e-5f) << n->name;  // 17 % transparency
        EXPECT_FALSE(n->state.depthMask);
    }
    EXPECT_EQ(blended, 1);
    EXPECT_NE(s.description.find("BERETTA_.JPG"), std::string::npos) << s.description;
    // The blended draw goes last.
    const lockstep::core::Frame f = lockstep::core::evaluate(s, 0.0);
    ASSERT_FALSE(f.draws.empty());
    EXPECT_TRUE(f.draws.back().state.blend);
}

TEST(Import3ds, Test1FindsItsUpperCaseTexturesCaseInsensitively) {
    LOCKSTEP_REQUIRE_TESTDATA();
    Scene s;
    const Status st = import3ds(sample("test1.3ds"), s);
    ASSERT_TRUE(st.ok()) << st.message();
    std::set<std::string> names;
    std::set<const void*> textures;
    for (const Node* n : meshNodes(s)) {
        ASSERT_NE(n->texture, nullptr) << n->name;
        EXPECT_FALSE(n->mesh->texcoords.empty());
        EXPECT_EQ(n->texture->rgba.size(), std::size_t(n->texture->width) * n->texture->height * 4);
        names.insert(n->texture->name);
        textures.insert(n->texture.get());
    }
    EXPECT_EQ(names, (std::set<std::string>{"CWALL02.jpg", "IMAGE1.jpg", "IMAGE2.jpg"}));
    EXPECT_EQ(textures.size(), 3u);  // shared between the meshes that use the same material
    for (const Node* n : meshNodes(s)) {
        if (n->texture->name == "IMAGE1.jpg") { EXPECT_EQ(n->texture->width, 400); EXPECT_EQ(n->texture->height, 300); }
        if (n->texture->name == "CWALL02.jpg") { EXPECT_EQ(n->texture->width, 800); EXPECT_EQ(n->texture->height, 446); }
    }
    EXPECT_FALSE(anyAnimated(s.root));  // one key per track: static
    Scene c;
    ASSERT_TRUE(import3ds(sample("cube_with_diffuse_texture.3DS"), c).ok());
    const auto cn = meshNodes(c);
    ASSERT_EQ(cn.size(), 1u);
    ASSERT_NE(cn[0]->texture, nullptr);
    EXPECT_EQ(cn[0]->texture->name, "test.png");
    EXPECT_EQ(cn[0]->texture->width, 512);
}

TEST(Import3ds, RotatingCubeAnimates) {
    LOCKSTEP_REQUIRE_TESTDATA();
    Scene s;
    const Status st = import3ds(sample("RotatingCube.3DS"), s);
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_NEAR(s.duration, 181.0 / 30.0, 1e-4);  // last key frame 181 at the default 30 fps
    Mat4 a, b;
    ASSERT_TRUE(lockstep::core::worldTransform(s, "Box01", 0.0, {}, a));
    ASSERT_TRUE(lockstep::core::worldTransform(s, "Box01", s.duration * 0.5, {}, b));
    float diff = 0;
    for (int c = 0; c < 3; c++) for (int r = 0; r < 3; r++) diff = std::max(diff, std::fabs(a[c][r] - b[c][r]));
    EXPECT_GT(diff, 0.1f) << "rotation at t = 0 and at mid-clip are the same";
    // The two frames differ as drawn too.
    const auto f0 = lockstep::core::evaluate(s, 0.0), f1 = lockstep::core::evaluate(s, s.duration * 0.5);
    ASSERT_EQ(f0.draws.size(), 1u);
    EXPECT_NE(lockstep::core::describe(f0.draws[0].chain.back().ops.at(1)), lockstep::core::describe(f1.draws[0].chain.back().ops.at(1)));
}

TEST(Import3ds, TargetCameraAnimCameraMoves) {
    LOCKSTEP_REQUIRE_TESTDATA();
    Scene s;
    const Status st = import3ds(sample("TargetCameraAnim.3ds"), s);
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_NE(s.description.find("file camera"), std::string::npos) << s.description;
    Mat4 a, b;
    ASSERT_TRUE(lockstep::core::worldTransform(s, "Camera01", 0.0, {}, a));
    ASSERT_TRUE(lockstep::core::worldTransform(s, "Camera01", 1.0, {}, b));  // key at frame 30
    EXPECT_GT(glm::length(glm::vec3(a[3]) - glm::vec3(b[3])), 10.0f);
    // Scene.camera is frame 0: eye = the camera node's world position (z-up file turned y-up).
    EXPECT_NEAR(s.camera.eye.x, a[3].x, 1e-3);
    EXPECT_NEAR(s.camera.eye.y, a[3].y, 1e-3);
    EXPECT_NEAR(s.camera.eye.z, a[3].z, 1e-3);
    // The target track (dropped by assimp) is a node of its own.
    Mat4 t0, t1;
    ASSERT_TRUE(lockstep::core::worldTransform(s, "Camera01.Target", 0.0, {}, t0));
    EXPECT_NEAR(s.camera.center.x, t0[3].x, 1e-3);
    EXPECT_NEAR(s.camera.center.y, t0[3].y, 1e-3);
    EXPECT_NEAR(s.camera.center.z, t0[3].z, 1e-3);
    EXPECT_TRUE(lockstep::core::worldTransform(s, "Camera01.Target", 2.5, {}, t1));
    // The rendered view follows the keyframer: gluLookAt's eye moves with the camera node.
    const auto v0 = lockstep::core::evaluate(s, 0.0, {}, 64, 64).view.at(0), v1 = lockstep::core::evaluate(s, 1.0, {}, 64, 64).view.at(0);
    EXPECT_NEAR(v0.v[0], s.camera.eye.x, 1e-9);
    EXPECT_NEAR(v0.v[1], s.camera.eye.y, 1e-9);
    EXPECT_NEAR(glm::length(glm::dvec3(v1.v[0], v1.v[1], v1.v[2]) - glm::dvec3(b[3])), 0.0, 1e-3);
    Scene r;
    ASSERT_TRUE(import3ds(sample("CameraRollAnim.3ds"), r).ok());
    ASSERT_TRUE(lockstep::core::worldTransform(r, "Camera01", 0.0, {}, a));
    ASSERT_TRUE(lockstep::core::worldTransform(r, "Camera01", r.duration * 0.5, {}, b));  // (at t = duration the loop is back at 0)
    float diff = 0;
    for (int c = 0; c < 3; c++) for (int k = 0; k < 3; k++) diff = std::max(diff, std::fabs(a[c][k] - b[c][k]));
    EXPECT_GT(diff, 0.1f) << "the roll track does not turn the camera node";
}

// Fraction of the scene's vertices inside the clip volume at `time` (all draws, GL's -w..w box).
double insideFraction(const Scene& s, double time) {
    const auto f = lockstep::core::evaluate(s, time, {}, 64, 64);
    std::size_t in = 0, all = 0;
    for (const auto& d : f.draws) {
        const auto m = lockstep::core::drawMatrices(f, d);
        for (const glm::vec4& p : d.mesh->positions) {
            const glm::vec4 c = m.mvp * p;
            all++;
            if (c.w > 0 && std::fabs(c.x) <= c.w && std::fabs(c.y) <= c.w && std::fabs(c.z) <= c.w) in++;
        }
    }
    return all ? double(in) / double(all) : 0.0;
}

// The view's up vector (gluLookAt's third argument) at `time`.
glm::dvec3 viewUp(const Scene& s, double time, glm::dvec3* dir = nullptr) {
    const auto v = lockstep::core::evaluate(s, time, {}, 64, 64).view.at(0);
    if (dir) *dir = glm::normalize(glm::dvec3(v.v[3] - v.v[0], v.v[4] - v.v[1], v.v[5] - v.v[2]));
    return glm::dvec3(v.v[6], v.v[7], v.v[8]);
}

TEST(Import3ds, CameraRollAnimSeesTheBoxAndRolls) {
    LOCKSTEP_REQUIRE_TESTDATA();
    Scene s;
    ASSERT_TRUE(import3ds(sample("CameraRollAnim.3ds"), s).ok());
    // The camera looks straight at the box: every vertex is inside the clip volume all clip long
    // (near/far follow the bounding sphere; they were once left at the defaults, which clipped it all).
    for (int k = 0; k <= 8; k++) EXPECT_DOUBLE_EQ(insideFraction(s, s.duration * k / 8.0), 1.0) << "t = " << s.duration * k / 8.0;
    // Roll keys: frame 0 -0.0532 deg, frame 120 -77.305 deg; at frame 60 (2 s) linear gives -38.679 deg.
    EXPECT_NEAR(s.duration, 4.0, 1e-6);
    glm::dvec3 d0, d1;
    const glm::dvec3 u0 = viewUp(s, 0.0, &d0), u1 = viewUp(s, 2.0, &d1);
    EXPECT_NEAR(glm::length(d0 - d1), 0.0, 1e-9) << "the camera and its target do not move in this file";
    const double turned = std::atan2(glm::dot(glm::cross(u0, u1), d0), glm::dot(u0, u1)) * 180.0 / 3.14159265358979323846;
    // lib3ds_matrix_camera's convention: the up vector turns by -roll about the view direction
    // (the picture by +roll, clockwise), so a roll going negative turns up right-handed.
    EXPECT_NEAR(turned, -(-38.679 - -0.0532), 0.01);
    const glm::dvec3 u3 = viewUp(s, 3.0);
    EXPECT_NEAR(std::atan2(glm::dot(glm::cross(u0, u3), d0), glm::dot(u0, u3)) * 180.0 / 3.14159265358979323846, -(-77.305 + 0.0532) * 0.75, 0.01);
    // The loop: at t = duration the roll is back at frame 0's.
    EXPECT_NEAR(glm::length(viewUp(s, s.duration) - u0), 0.0, 1e-9);
    // FOV track (one key, 45 deg), horizontal as in 3D Studio: gluPerspective's fovy is 45 at a
    // square target and 2 atan(tan(22.5 deg) / 2) = 23.4018 deg at 2:1.
    EXPECT_DOUBLE_EQ(lockstep::core::evaluate(s, 1.0, {}, 64, 64).projection.at(0).v[0], 45.0);
    EXPECT_NEAR(lockstep::core::evaluate(s, 1.0, {}, 128, 64).projection.at(0).v[0], 23.4018, 1e-4);
    EXPECT_NEAR(lockstep::core::evaluate(s, 1.0, {}, 128, 64).projection.at(0).v[1], 2.0, 1e-12);
}

TEST(Import3ds, TargetCameraAnimKeepsTheBoxInView) {
    LOCKSTEP_REQUIRE_TESTDATA();
    Scene s;
    ASSERT_TRUE(import3ds(sample("TargetCameraAnim.3ds"), s).ok());
    // As authored, the camera sits level with the box's base and aims past its left edge, so frame 0
    // shows one corner (measured: 9 of 24 vertices inside); as the camera rises and the target
    // slides, part of the box stays in view.
    for (int k = 0; k <= 8; k++) EXPECT_GT(insideFraction(s, s.duration * k / 8.0), 0.0) << "t = " << s.duration * k / 8.0;
}

TEST(Import3ds, FelsIsStatic) {
    LOCKSTEP_REQUIRE_TESTDATA();
    Scene s;
    const Status st = import3ds(sample("fels.3ds"), s);
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_FALSE(anyAnimated(s.root));
    EXPECT_DOUBLE_EQ(s.duration, 1.0);
    const auto n = meshNodes(s);
    ASSERT_EQ(n.size(), 1u);
    EXPECT_GT(n[0]->mesh->indices.size(), 3u * 700);  // 768 triangles
    EXPECT_EQ(n[0]->mesh->normals.size(), n[0]->mesh->positions.size());
    EXPECT_GT(n[0]->front.shininess, 0.0f);  // Phong material: 40 % -> 51.2
    EXPECT_NEAR(n[0]->front.shininess, 40.0f / 100.0f * 128.0f, 1e-3f);
    EXPECT_NE(s.description.find("default camera"), std::string::npos);
}

// ------------------------------------------------------------------------------------------------
// Files made here

TEST(Import3ds, SyntheticTriangleLoadsAndDeepHierarchiesAreRefused) {
    TempDir dir("synthetic");
    const fs::path ok = dir.path / "tri.3ds";
    writeBytes(ok, makeTriangleFile(3));
    Scene s;
    Status st = import3ds(ok.string(), s);
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_EQ(meshNodes(s).size(), 3u);

    const fs::path deep = dir.path / "deep.3ds";
    writeBytes(deep, makeTriangleFile(40));
    st = import3ds(deep.string(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find(deep.string()), std::string::npos) << st.message();
    EXPECT_NE(st.message().find("deep"), std::string::npos) << st.message();

    const fs::path nan = dir.path / "nan.3ds";
    writeBytes(nan, makeTriangleFile(1, std::nanf("")));
    st = import3ds(nan.string(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("finite"), std::string::npos) << st.message();
    EXPECT_NE(st.message().find(nan.string()), std::string::npos) << st.message();

    const fs::path inf = dir.path / "inf.3ds";
    writeBytes(inf, makeTriangleFile(0, INFINITY));
    st = import3ds(inf.string(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("finite"), std::string::npos) << st.message();
}

TEST(Import3ds, EmptyDirectoryMissingAndNotA3dsAreRefusedByName) {
    TempDir dir("basic");
    Scene s;
    s.name = "untouched";
    const fs::path empty = dir.path / "empty.3ds";
    writeBytes(empty, {});
    Status st = import3ds(empty.string(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find(empty.string()), std::string::npos) << st.message();

    const fs::path folder = dir.path / "x.3ds";
    fs::create_directories(folder);
    st = import3ds(folder.string(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find(folder.string()), std::string::npos) << st.message();
    EXPECT_NE(st.message().find("not a regular file"), std::string::npos) << st.message();

    st = import3ds((dir.path / "missing.3ds").string(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("not found"), std::string::npos) << st.message();

    const fs::path text = dir.path / "text.3ds";
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";  // OBJ text: another importer must not take it
    writeBytes(text, std::vector<std::uint8_t>(obj.begin(), obj.end()));
    st = import3ds(text.string(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("not a 3DS file"), std::string::npos) << st.message();
    EXPECT_EQ(s.name, "untouched");  // filled only on success
}

TEST(Import3ds, HugeHeaderLengthAndHugeKeyCountsAreHandled) {
    LOCKSTEP_REQUIRE_TESTDATA();
    TempDir dir("huge");
    std::vector<std::uint8_t> d = readBytes(sample("RotatingCube.3DS"));
    ASSERT_GT(d.size(), 100u);
    auto huge = d;
    huge[2] = 0xF0; huge[3] = 0xFF; huge[4] = 0xFF; huge[5] = 0xFF;
    writeBytes(dir.path / "huge.3ds", huge);
    expectLoadsOrNamedRefusal((dir.path / "huge.3ds").string(), "huge main chunk length");
    // The rotation track's key count set to 4 billion: refused before assimp reserves for it.
    const std::size_t rot = findChunk(d, 0xB021);
    ASSERT_NE(rot, std::string::npos);
    auto keys = d;
    keys[rot + 6 + 10] = 0x00; keys[rot + 6 + 11] = 0x00; keys[rot + 6 + 12] = 0x00; keys[rot + 6 + 13] = 0xF0;
    writeBytes(dir.path / "keys.3ds", keys);
    Scene s;
    const Status st = import3ds((dir.path / "keys.3ds").string(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.message().find("0xB021 at offset " + std::to_string(rot)), std::string::npos) << st.message();
}

TEST(Import3ds, TruncatedCopiesLoadOrAreRefused) {
    LOCKSTEP_REQUIRE_TESTDATA();
    TempDir dir("trunc");
    for (const char* name : kSamples) {
        const std::vector<std::uint8_t> d = readBytes(sample(name));
        ASSERT_FALSE(d.empty()) << name;
        std::vector<std::size_t> lengths;
        for (std::size_t n = 0; n < 64 && n < d.size(); n++) lengths.push_back(n);
        for (std::size_t n = 64; n < d.size(); n += std::max<std::size_t>(1, d.size() / 50)) lengths.push_back(n);
        lengths.push_back(d.size() - 1);
        for (std::size_t n : lengths) {
            const fs::path p = dir.path / "t.3ds";
            writeBytes(p, std::vector<std::uint8_t>(d.begin(), d.begin() + std::ptrdiff_t(n)));
            expectLoadsOrNamedRefusal(p.string(), std::string(name) + " cut to " + std::to_string(n) + " bytes");
        }
    }
}

TEST(Import3ds, TexturePathsOutsideTheFolderAreRefused) {
    LOCKSTEP_REQUIRE_TESTDATA();
    TempDir dir("texpath");
    const fs::path inner = dir.path / "model";
    fs::create_directories(inner);
    fs::copy_file(sample("test.png"), dir.path / "T.PNG");           // one level up: must not be used
    fs::copy_file(sample("test.png"), dir.path / "outside.png");
    std::vector<std::uint8_t> d = readBytes(sample("cube_with_diffuse_texture.3DS"));
    const std::string from = "TEST.PNG";
    auto it = std::search(d.begin(), d.end(), from.begin(), from.end());
    ASSERT_NE(it, d.end());
    const std::size_t at = std::size_t(it - d.begin());
    struct Case { std::string name; bool symlink; };
    for (const Case& c : {Case{"../T.PNG", false}, Case{"/T.PNG\0\0", false}, Case{"..\\T.PNG", false}, Case{"LINK.PNG", true}}) {
        SCOPED_TRACE(c.name);
        auto m = d;
        std::string repl = c.name;
        repl.resize(from.size(), '\0');
        std::copy(repl.begin(), repl.end(), m.begin() + std::ptrdiff_t(at));
        const fs::path p = inner / "cube.3ds";
        writeBytes(p, m);
        std::error_code ec;
        fs::remove(inner / "LINK.PNG", ec);
        if (c.symlink) fs::create_symlink(dir.path / "outside.png", inner / "LINK.PNG");
        Scene s;
        const Status st = import3ds(p.string(), s);
        ASSERT_TRUE(st.ok()) << st.message();  // a refused texture is skipped, the model still loads
        const auto n = meshNodes(s);
        ASSERT_EQ(n.size(), 1u);
        EXPECT_EQ(n[0]->texture, nullptr);
        EXPECT_NE(s.description.find("untextured"), std::string::npos) << s.description;
    }
    // Sanity: the same file with its texture in its folder does get it (so the cases above can fail).
    fs::copy_file(sample("test.png"), inner / "test.png");
    writeBytes(inner / "cube.3ds", d);
    Scene s;
    ASSERT_TRUE(import3ds((inner / "cube.3ds").string(), s).ok());
    ASSERT_EQ(meshNodes(s).size(), 1u);
    EXPECT_NE(meshNodes(s)[0]->texture, nullptr);
}

TEST(Import3ds, SeededMutationsNeverCrash) {
    LOCKSTEP_REQUIRE_TESTDATA();
    TempDir dir("fuzz");  // textures are not copied: loads that survive exercise the missing-texture path
    const auto start = std::chrono::steady_clock::now();
    const double cpu0 = cpuSeconds();
    int loaded = 0, refused = 0;
    for (const char* name : kSamples) {
        const std::vector<std::uint8_t> d = readBytes(sample(name));
        for (unsigned seed = 1; seed <= 200; seed++) {
            std::mt19937 rng(seed * 7919u + unsigned(d.size()));
            auto m = d;
            const int kind = int(seed % 4);
            const int edits = 1 + int(rng() % 8);
            for (int e = 0; e < edits && !m.empty(); e++) {
                const std::size_t at = rng() % m.size();
                switch (kind) {
                    case 0: m[at] ^= std::uint8_t(1u << (rng() % 8)); break;                 // bit flip
                    case 1: m[at] = std::uint8_t(rng()); break;                               // random byte
                    case 2: {                                                                 // a 32-bit field set to an extreme
                        const std::uint32_t v = (rng() % 2) ? 0xFFFFFFFFu : (rng() % 3 ? 0u : 0x7FFFFFFFu);
                        for (int i = 0; i < 4 && at + i < m.size(); i++) m[at + i] = std::uint8_t(v >> (8 * i));
                        break;
                    }
                    default: m.erase(m.begin() + std::ptrdiff_t(at), m.begin() + std::ptrdiff_t(std::min(m.size(), at + 1 + rng() % 16)));  // deletion
                }
            }
            const fs::path p = dir.path / "m.3ds";
            writeBytes(p, m);
            Scene s;
            const Status st = import3ds(p.string(), s);
            if (st.ok()) {
                loaded++;
                (void)lockstep::core::evaluate(s, s.duration * 0.37);
            } else {
                refused++;
                EXPECT_NE(st.message().find(p.string()), std::string::npos) << name << " seed " << seed << ": " << st.message();
            }
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = cpuSeconds() - cpu0;
    EXPECT_EQ(loaded + refused, 200 * int(std::size(kSamples)));
    EXPECT_GT(refused, 0);  // the mutations do break files
    EXPECT_GT(loaded, 0);   // and some survive (so the loaded path is exercised too)
    EXPECT_LT(cpu, 5.0);
    std::printf("[ 3ds fuzz ] %d loaded, %d refused in %.2f s CPU (%.2f s wall)\n", loaded, refused, cpu, seconds);
}
