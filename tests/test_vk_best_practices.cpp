// The Vulkan backend under the Khronos layer's best-practices checks: every conformance case and
// every model (several off-grid times and sizes, so targets and textures are made and freed many
// times) give no best-practices or performance warning and no validation message. The layer's
// four notes on the special-use extensions Lockstep needs (two glemulation, cadsupport, debugging) must arrive (proof that the checks were
// on) and are counted apart (backend_vk/vk_context.cpp lists them with the reason).
#include <cstdlib>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "backend_vk/vk_backend.h"
#include "core/io/case_file.h"
#include "core/models.h"

using namespace lockstep;

namespace {

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& m : v) s += m.substr(0, 400) + "\n";
    return s;
}

std::unique_ptr<backend_vk::VkBackend> bestPracticesBackend() {
    // Read by the layer at instance creation.
    setenv("VK_LAYER_ENABLES", "VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT", 1);
    std::unique_ptr<backend_vk::VkBackend> vk;
    backend_vk::VkOptions opt;
    opt.validation = true;
    const core::Status s = backend_vk::createVkBackend(opt, vk);
    EXPECT_TRUE(s.ok()) << s.message();
    return vk;
}

}  // namespace

TEST(VkBestPractices, EveryCaseAndModelGivesNoAdvice) {
    auto vk = bestPracticesBackend();
    ASSERT_TRUE(vk);
    EXPECT_EQ(vk->expectedValidationNotes(), 4u) << "the best-practices checks were not on";

    std::vector<std::string> files;
    ASSERT_TRUE(core::io::findCaseFiles({LOCKSTEP_SOURCE_DIR "/tests/cases"}, files).ok());
    ASSERT_GT(files.size(), 200u);
    core::Image img;
    for (const std::string& f : files) {
        core::io::Case c;
        ASSERT_TRUE(core::io::loadCase(f, c).ok()) << f;
        const core::Status s = vk->render(c.frame, img);
        ASSERT_TRUE(s.ok()) << f << ": " << s.message();
        ASSERT_TRUE(vk->validationAdvice().empty()) << f << ":\n" << joined(vk->validationAdvice());
        ASSERT_EQ(vk->validationMessageCount(), 0u) << f << ":\n" << joined(vk->validationMessages());
    }
    std::mt19937 rng(20261217);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int sizes[] = {64, 131, 512};
    for (const core::ModelInfo& info : core::builtinModels()) {
        const core::Scene scene = info.build();
        for (int i = 0; i < 3; ++i) {
            const double t = u(rng) * scene.duration;
            const core::Frame f = core::evaluate(scene, t, {}, sizes[i], sizes[(i + 1) % 3]);
            const core::Status s = vk->render(f, img);
            ASSERT_TRUE(s.ok()) << info.name << " t=" << t << ": " << s.message();
            ASSERT_TRUE(vk->validationAdvice().empty()) << info.name << " t=" << t << ":\n" << joined(vk->validationAdvice());
            ASSERT_EQ(vk->validationMessageCount(), 0u) << info.name << ":\n" << joined(vk->validationMessages());
        }
    }
    EXPECT_EQ(vk->expectedValidationNotes(), 4u);
}
