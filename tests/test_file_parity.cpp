// Parity for the sample files: every .gltf in the testdata folder, imported and rendered on both
// backends at two moments of its animation.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "core/image.h"
#include "core/io/load.h"
#include "tests/backends.h"
#include "tests/testdata.h"

using namespace lockstep;
namespace fs = std::filesystem;

namespace {

constexpr int kSize = 128;

// Every .gltf under gltf/ and every .3ds / .3DS under 3ds/, relative to the testdata folder.
std::vector<std::string> sampleFiles() {
    std::vector<std::string> out;
    const fs::path root = tests::testdataDir();
    std::error_code ec;
    for (const char* sub : {"gltf", "3ds"}) {
        const fs::path dir = root / sub;
        if (!fs::is_directory(dir, ec)) continue;
        for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
            std::string ext = e.path().extension().string();
            for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
            if (e.is_regular_file() && (ext == ".gltf" || ext == ".3ds")) out.push_back(fs::relative(e.path(), root).string());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Stated tolerance: exact colour and depth for every file (measured: osmesa and egl llvmpipe vs
// lavapipe, 128x128, t = 0 and 0.37 * duration, 66 renders per driver, all 0 px). The three files
// whose primitives are POINTS on pixel boundaries (MeshPrimitiveModes, Mesh_PrimitiveMode_00/_07)
// once needed a budget; they are exact since point centres are snapped as llvmpipe snaps them.
core::Tolerance toleranceFor(const std::string&) { return core::Tolerance{}; }

TEST(FileParity, EverySampleFileAgreesOnBothBackends) {
    LOCKSTEP_REQUIRE_TESTDATA();
    const std::vector<std::string> files = sampleFiles();
    ASSERT_FALSE(files.empty()) << "no .gltf or .3ds files under " << tests::testdataDir();
    auto& b = tests::backends();
    ASSERT_TRUE(b.glStatus.ok()) << b.glStatus.message();
    ASSERT_TRUE(b.vkStatus.ok()) << b.vkStatus.message();
    for (const std::string& file : files) {
        const std::string path = tests::testdataDir() + "/" + file;
        core::Scene scene;
        const core::Status ls = core::io::loadModel(path, scene);
        ASSERT_TRUE(ls.ok()) << ls.message();
        const core::Tolerance tol = toleranceFor(file);
        for (double frac : {0.0, 0.37}) {
            const double t = frac * scene.duration;
            SCOPED_TRACE(file + " t=" + std::to_string(t));
            const core::Frame f = core::evaluate(scene, t, {}, kSize, kSize);
            ASSERT_FALSE(f.draws.empty());
            core::Image gl, vk;
            core::Status s = b.gl->render(f, gl);
            ASSERT_TRUE(s.ok()) << "GL: " << s.message();
            const std::size_t before = b.vk->validationMessageCount();
            s = b.vk->render(f, vk);
            ASSERT_TRUE(s.ok()) << "VK: " << s.message();
            EXPECT_EQ(b.vk->validationMessageCount(), before);
            const core::Comparison cmp = core::compare(gl, vk, tol);
            std::cout << "[ parity   ] " << b.glDriver << " " << file << " t=" << t << ": " << cmp.colorPixelsDiffering << " colour px, "
                      << cmp.depthPixelsDiffering << " depth px differ (tolerance " << tol.describe() << ")\n";
            EXPECT_TRUE(cmp.pass()) << cmp.summary();
            // Something was drawn: the backends agreeing on an empty picture proves nothing.
            std::size_t covered = 0;
            for (float d : gl.depth) covered += d < 1.0f ? 1 : 0;
            EXPECT_GT(covered, 0u) << "nothing visible";
            if (!cmp.pass()) {
                std::string label = file + "-t" + std::to_string(t);
                for (char& c : label) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                const std::string dir = std::string(LOCKSTEP_TEST_OUTPUT) + "/" + b.glDriver + "/file-" + label;
                std::filesystem::create_directories(dir);
                core::writeSideBySidePng(gl, vk, dir + "/side-by-side.png");
                core::writeErrorMaskPng(gl, vk, tol, dir + "/mask.png");
                ADD_FAILURE() << "images in " << dir;
            }
        }
    }
}

}  // namespace
