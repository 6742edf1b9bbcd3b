// Every model, all the time: each of the 25 built-in models at 44 moments spread over its loop
// (and past it) off any regular grid, plus each control at its minimum and at its maximum, at the
// default 512x512, held to exact agreement of colour and depth. Runs in its own process
// (ctest entries sweep.*) on the OSMesa GL driver, one test per model.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/diagnose.h"
#include "core/image.h"
#include "core/models.h"
#include "tests/backends.h"

using namespace lockstep;

namespace {

constexpr int kSize = 512;
constexpr int kTimes = 44;

struct SweepFrame {
    std::string label;
    core::ControlValues values;
    double time;
};

// Times from a low-discrepancy sequence (the golden-ratio additive recurrence) scaled to 1.3 loops,
// offset per model so that no two models share a grid, plus the control extremes at odd times.
std::vector<SweepFrame> sweepOf(const core::Scene& s, std::size_t model) {
    std::vector<SweepFrame> out;
    const double loop = s.duration > 0 ? s.duration : 10.0;
    double x = std::fmod(0.1234567 + 0.0731 * double(model), 1.0);
    for (int i = 0; i < kTimes; i++) {
        x = std::fmod(x + 0.6180339887498949, 1.0);
        const double t = x * 1.3 * loop;
        out.push_back({"t=" + std::to_string(t), {}, t});
    }
    int k = 0;
    for (const core::Control& c : s.controls) {
        for (const bool hi : {false, true}) {
            core::ControlValues v;
            v[c.name] = hi ? c.max : c.min;
            const double t = std::fmod(0.29 + 0.377 * ++k, 1.0) * loop;
            out.push_back({c.name + (hi ? "=max" : "=min") + " t=" + std::to_string(t), v, t});
        }
    }
    core::ControlValues lo, hi;
    for (const core::Control& c : s.controls) { lo[c.name] = c.min; hi[c.name] = c.max; }
    out.push_back({"all controls at min", lo, 0.613 * loop});
    out.push_back({"all controls at max", hi, 0.419 * loop});
    return out;
}

class ModelSweep : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ModelSweep, ExactAt512OverTheLoopAndAtControlExtremes) {
    const core::ModelInfo& info = core::builtinModels()[GetParam()];
    auto& b = tests::backends();
    ASSERT_TRUE(b.glStatus.ok()) << b.glStatus.message();
    ASSERT_TRUE(b.vkStatus.ok()) << b.vkStatus.message();
    const core::Scene scene = info.build();
    const std::vector<SweepFrame> frames = sweepOf(scene, GetParam());
    ASSERT_GE(frames.size(), std::size_t(kTimes + 2));
    int failures = 0;
    for (const SweepFrame& sf : frames) {
        const core::Frame f = core::evaluate(scene, sf.time, sf.values, kSize, kSize);
        core::Image gl, vk;
        core::Status s = b.gl->render(f, gl);
        ASSERT_TRUE(s.ok()) << info.name << " " << sf.label << ": GL: " << s.message();
        s = b.vk->render(f, vk);
        ASSERT_TRUE(s.ok()) << info.name << " " << sf.label << ": VK: " << s.message();
        const core::Comparison cmp = core::compare(gl, vk, core::Tolerance{});
        if (cmp.pass()) continue;
        if (++failures > 3) continue;  // name the first few in full
        ADD_FAILURE() << info.name << " " << sf.label << ":\n" << cmp.summary() << "\n"
                      << app::describeDisagreement(f, gl, vk, cmp, b.gl.get(), b.vk.get())
                      << "reproduce: lockstep render " << info.name << " --time " << sf.time;
    }
    EXPECT_EQ(failures, 0) << info.name << ": " << failures << " of " << frames.size() << " frames disagree";
}

INSTANTIATE_TEST_SUITE_P(All, ModelSweep, ::testing::Range<std::size_t>(0, 25), [](const auto& p) {
    std::string n = core::builtinModels()[p.param].name;
    for (char& c : n) if (c == '-') c = '_';
    return n;
});

}  // namespace
