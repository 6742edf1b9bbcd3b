// Parity: every case rendered by backend_gl and backend_vk; colour and depth compared.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/image.h"
#include "tests/backends.h"
#include "tests/parity_cases.h"

using namespace lockstep;

namespace {

const std::vector<tests::ParityCase>& allCases() {
    static const std::vector<tests::ParityCase> cases = tests::parityCases();
    return cases;
}

std::size_t coveredPixels(const core::Image& im, const glm::vec4& clear) {
    std::size_t n = 0;
    for (std::size_t p = 0; p < im.rgba.size() / 4; p++)
        for (int c = 0; c < 4; c++)
            if (std::abs(int(im.rgba[p * 4 + c]) - int(std::lround(clear[c] * 255))) > 2) { n++; break; }
    return n;
}

void writeFailureImages(const std::string& name, const core::Image& gl, const core::Image& vk, const core::Tolerance& tol) {
    const std::string dir = std::string(LOCKSTEP_TEST_OUTPUT) + "/" + tests::backends().glDriver + "/" + name;
    std::filesystem::create_directories(dir);
    core::writeColorPng(gl, dir + "/gl.png");
    core::writeColorPng(vk, dir + "/vk.png");
    core::writeDiffPng(gl, vk, dir + "/diff.png");
    core::writeErrorMaskPng(gl, vk, tol, dir + "/mask.png");
    core::writeDepthPng(gl, dir + "/gl-depth.png");
    core::writeDepthPng(vk, dir + "/vk-depth.png");
    ADD_FAILURE() << "images written to " << dir;
}

class Parity : public ::testing::TestWithParam<std::size_t> {};

TEST_P(Parity, ColourAndDepthAgree) {
    const tests::ParityCase& c = allCases()[GetParam()];
    auto& b = tests::backends();
    ASSERT_TRUE(b.glStatus.ok()) << b.glStatus.message();
    ASSERT_TRUE(b.vkStatus.ok()) << b.vkStatus.message();
    core::Image gl, vk;
    const core::Status gs = b.gl->render(c.frame, gl);
    ASSERT_TRUE(gs.ok()) << "GL: " << gs.message();
    const std::size_t before = b.vk->validationMessageCount();
    const core::Status vs = b.vk->render(c.frame, vk);
    ASSERT_TRUE(vs.ok()) << "VK: " << vs.message();
    EXPECT_EQ(b.vk->validationMessageCount(), before) << "validation layer messages:\n"
        << [&] { std::string s; for (auto& m : b.vk->validationMessages()) s += m + "\n"; return s; }();

    SCOPED_TRACE(c.name + ": " + c.what + " | tolerance " + c.tolerance.describe() +
                 (c.toleranceWhy.empty() ? "" : " (" + c.toleranceWhy + ")"));
    const core::Comparison cmp = core::compare(gl, vk, c.tolerance);
    EXPECT_TRUE(cmp.colorPass) << cmp.summary();
    EXPECT_TRUE(cmp.depthPass) << cmp.summary();
    if (c.tolerance.channelLsb == 0 && c.tolerance.pixelBudget == 0 && !c.tolerance.edgeAware) {
        EXPECT_TRUE(cmp.colorExact()) << cmp.summary();
    }

    // Both could be wrong the same way: check what the picture must contain.
    EXPECT_GE(coveredPixels(gl, c.frame.clearColor), std::size_t(c.minCovered)) << "GL drew too little";
    if (c.minCovered == 0) {
        EXPECT_EQ(coveredPixels(gl, c.frame.clearColor), 0u) << "GL drew something";
    }
    for (const tests::Probe& p : c.probes)
        for (const core::Image* im : {&gl, &vk}) {
            const std::uint8_t* px = im->pixel(p.x, p.y);
            for (int ch = 0; ch < 4; ch++)
                EXPECT_NEAR(px[ch], p.rgba[ch], p.tolerance) << (im == &gl ? "GL" : "VK") << " probe (" << p.x << "," << p.y << ") channel " << ch;
        }
    if (::testing::Test::HasFailure()) writeFailureImages(c.name, gl, vk, c.tolerance);
}

INSTANTIATE_TEST_SUITE_P(Cases, Parity, ::testing::Range<std::size_t>(0, allCases().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& info) { return allCases()[info.param].name; });

// All five GL submission paths give the same GL image (and so must the Vulkan side: see the cases).
TEST(GlPaths, AllSubmissionPathsGiveIdenticalImages) {
    auto& b = tests::backends();
    ASSERT_TRUE(b.glStatus.ok()) << b.glStatus.message();
    std::vector<std::pair<std::string, core::Image>> images;
    for (const auto& c : allCases()) {
        if (c.name.rfind("submission_", 0) != 0) continue;
        core::Image im;
        ASSERT_TRUE(b.gl->render(c.frame, im).ok());
        images.emplace_back(c.name, im);
    }
    ASSERT_EQ(images.size(), 5u);
    for (std::size_t i = 1; i < images.size(); i++) {
        const core::Comparison cmp = core::compare(images[0].second, images[i].second, {});
        EXPECT_TRUE(cmp.colorExact() && cmp.depthExact()) << images[0].first << " vs " << images[i].first << ": " << cmp.summary();
    }
}

}  // namespace
