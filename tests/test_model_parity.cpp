// Parity for the 25 built-in models: four moments of the animation and both control extremes.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/image.h"
#include "core/models.h"
#include "tests/backends.h"

using namespace lockstep;

namespace {

constexpr int kSize = 128;

struct ModelFrame {
    std::string label;
    core::ControlValues values;
    double time;
};

std::vector<ModelFrame> framesOf(const core::Scene& s) {
    std::vector<ModelFrame> out;
    for (double f : {0.0, 0.3, 0.55, 0.8}) out.push_back({"t=" + std::to_string(f * s.duration).substr(0, 5), {}, f * s.duration});
    core::ControlValues lo, hi;
    for (const core::Control& c : s.controls) { lo[c.name] = c.min; hi[c.name] = c.max; }
    out.push_back({"controls at min", lo, 0.37 * s.duration});
    out.push_back({"controls at max", hi, 0.37 * s.duration});
    return out;
}

class ModelParity : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ModelParity, FourTimesAndControlExtremes) {
    const core::ModelInfo& info = core::builtinModels()[GetParam()];
    auto& b = tests::backends();
    ASSERT_TRUE(b.glStatus.ok()) << b.glStatus.message();
    ASSERT_TRUE(b.vkStatus.ok()) << b.vkStatus.message();
    const core::Scene scene = info.build();
    const core::Tolerance tol;  // exact: colour and depth bit for bit
    for (const ModelFrame& mf : framesOf(scene)) {
        SCOPED_TRACE(info.name + " " + mf.label);
        const core::Frame f = core::evaluate(scene, mf.time, mf.values, kSize, kSize);
        core::Image gl, vk;
        core::Status s = b.gl->render(f, gl);
        ASSERT_TRUE(s.ok()) << "GL: " << s.message();
        const std::size_t before = b.vk->validationMessageCount();
        s = b.vk->render(f, vk);
        ASSERT_TRUE(s.ok()) << "VK: " << s.message();
        EXPECT_EQ(b.vk->validationMessageCount(), before);
        const core::Comparison cmp = core::compare(gl, vk, tol);
        EXPECT_TRUE(cmp.pass()) << cmp.summary();
        if (!cmp.pass()) {
            std::string label = mf.label;
            for (char& c : label) if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
            const std::string dir = std::string(LOCKSTEP_TEST_OUTPUT) + "/" + b.glDriver + "/model-" + info.name + "-" + label;
            std::filesystem::create_directories(dir);
            core::writeSideBySidePng(gl, vk, dir + "/side-by-side.png");
            core::writeErrorMaskPng(gl, vk, tol, dir + "/mask.png");
            ADD_FAILURE() << "images in " << dir;
        }
    }
}

// GlBackend::setMidFrameFlush (the bench's `+flush` configurations) changes when llvmpipe starts
// rasterising, not what: the same pixels as the manual's frame, and as Vulkan's.
TEST(ModelParityFlush, MidFrameFlushRendersTheSamePixels) {
    auto& b = tests::backends();
    ASSERT_TRUE(b.glStatus.ok()) << b.glStatus.message();
    ASSERT_TRUE(b.vkStatus.ok()) << b.vkStatus.message();
    const auto& models = core::builtinModels();
    for (std::size_t m = 0; m < models.size(); m += 4) {
        const core::Scene scene = models[m].build();
        const double t = 0.61 * scene.duration;
        SCOPED_TRACE(models[m].name);
        const core::Frame f = core::evaluate(scene, t, {}, kSize, kSize);
        core::Image plain, flushed, vk;
        ASSERT_TRUE(b.gl->render(f, plain).ok());
        b.gl->setMidFrameFlush(true);
        const core::Status s = b.gl->render(f, flushed);
        b.gl->setMidFrameFlush(false);
        ASSERT_TRUE(s.ok()) << s.message();
        ASSERT_TRUE(b.vk->render(f, vk).ok());
        EXPECT_TRUE(core::compare(plain, flushed, core::Tolerance{}).pass()) << core::compare(plain, flushed, core::Tolerance{}).summary();
        EXPECT_TRUE(core::compare(flushed, vk, core::Tolerance{}).pass()) << core::compare(flushed, vk, core::Tolerance{}).summary();
    }
}

INSTANTIATE_TEST_SUITE_P(Builtin, ModelParity, ::testing::Range<std::size_t>(0, 25),
                         [](const ::testing::TestParamInfo<std::size_t>& i) {
                             std::string n = core::builtinModels()[i.param].name;
                             for (char& c : n) if (c == '-') c = '_';
                             return n;
                         });

}  // namespace
