// A frame cut into several submissions (backend_vk's record(): each its own render pass, the first
// clearing, the others loading, triangle lists split between two triangles) renders the same
// colour and depth, bit for bit, as the same frame in one submission: every built-in model at random
// times and control values, and generated frames of every feature the fuzzer knows.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "backend_vk/vk_backend.h"
#include "core/fuzz/fuzz_case.h"
#include "core/image.h"
#include "core/io/case_file.h"
#include "core/models.h"
#include "core/scene.h"
#include "core/trace.h"

using namespace lockstep;

namespace {

constexpr int kSize = 96;

struct Vk {
    std::unique_ptr<backend_vk::VkBackend> b;
    core::Status status;
};

Vk& vk() {
    static Vk v = [] {
        Vk r;
        backend_vk::VkOptions o;
        o.validation = true;
        r.status = backend_vk::createVkBackend(o, r.b);
        return r;
    }();
    return v;
}

// Renders `f` in one submission, then cut automatically, in 3 and in 7; every image must equal the
// first. Returns the automatic submission count.
std::size_t expectSame(const core::Frame& f) {
    backend_vk::VkBackend& b = *vk().b;
    core::Image ref;
    b.setSubmissions(1);
    core::Status s = b.render(f, ref);
    EXPECT_TRUE(s.ok()) << s.message();
    if (!s.ok()) return 0;
    EXPECT_EQ(b.lastSubmissionCount(), 1u);
    std::size_t automatic = 0;
    for (int n : {0, 3, 7}) {
        core::Image im;
        const std::size_t before = b.validationMessageCount();
        b.setSubmissions(n);
        s = b.render(f, im);
        EXPECT_TRUE(s.ok()) << s.message();
        if (!s.ok()) continue;
        EXPECT_EQ(b.validationMessageCount(), before) << (b.validationMessages().empty() ? "" : b.validationMessages().back());
        const core::Comparison c = core::compare(ref, im, core::Tolerance{});
        EXPECT_TRUE(c.pass()) << b.lastSubmissionCount() << " submissions: " << c.summary();
        if (n == 0) automatic = b.lastSubmissionCount();
        else EXPECT_LE(b.lastSubmissionCount(), std::size_t(n));
    }
    b.setSubmissions(0);
    return automatic;
}

// The first model at 0.4 of its loop, and the index of its draw with the most vertices: the
// frames the tests below build on.
core::Frame firstModelFrame() {
    const core::Scene scene = core::builtinModels()[0].build();
    return core::evaluate(scene, 0.4 * scene.duration, {}, kSize, kSize);
}

std::size_t largestDraw(const core::Frame& f) {
    std::size_t largest = 0;
    for (std::size_t i = 0; i < f.draws.size(); ++i)
        if (f.draws[i].mesh->vertexCount() > f.draws[largest].mesh->vertexCount()) largest = i;
    return largest;
}

// Renders `f` in 1, 2, 3 and 7 submissions (at least two when cut), under validation; each image
// must equal `want`.
void expectCutsRenderAs(const core::Frame& f, const core::Image& want) {
    backend_vk::VkBackend& vb = *vk().b;
    for (int n : {1, 2, 3, 7}) {
        SCOPED_TRACE(std::to_string(n) + " submissions, " + std::to_string(f.draws.size()) + " draws");
        core::Image im;
        const std::size_t before = vb.validationMessageCount();
        vb.setSubmissions(n);
        ASSERT_TRUE(vb.render(f, im).ok());
        EXPECT_EQ(vb.validationMessageCount(), before) << (vb.validationMessages().empty() ? "" : vb.validationMessages().back());
        EXPECT_GE(vb.lastSubmissionCount(), std::size_t(n > 1 ? 2 : 1));
        const core::Comparison c = core::compare(want, im, core::Tolerance{});
        EXPECT_TRUE(c.pass()) << c.summary();
    }
    vb.setSubmissions(0);
}

TEST(VkSubmissions, EveryModelAtRandomTimesAndControls) {
    ASSERT_TRUE(vk().status.ok()) << vk().status.message();
    std::mt19937_64 rng(20261225);
    for (const core::ModelInfo& info : core::builtinModels()) {
        const core::Scene scene = info.build();
        for (int k = 0; k < 3; ++k) {
            const double t = std::uniform_real_distribution<double>(0.0, scene.duration)(rng);
            core::ControlValues values;
            for (const core::Control& c : scene.controls) values[c.name] = std::uniform_real_distribution<double>(c.min, c.max)(rng);
            SCOPED_TRACE(info.name + " at t=" + std::to_string(t));
            const core::Frame f = core::evaluate(scene, t, values, kSize, kSize);
            // Cut in two or not by their size (TheCutDependsOnTheFrameAndTheRasterThreads).
            const std::size_t automatic = expectSame(f);
            EXPECT_TRUE(automatic == 1 || automatic == 2) << automatic;
            if (HasFailure()) return;
        }
    }
}

TEST(VkSubmissions, GeneratedFrames) {
    ASSERT_TRUE(vk().status.ok()) << vk().status.message();
    std::size_t cut = 0, whole = 0;
    for (std::uint64_t i = 0; i < 60; ++i) {
        const core::fuzz::Generated g = core::fuzz::generateCase(20261225, i, 0.0);
        core::io::Case c;
        const core::Status s = core::io::parseCase(g.doc.dump(), "generated.json", c);
        ASSERT_TRUE(s.ok()) << s.message();
        c.frame.width = c.frame.height = kSize;
        SCOPED_TRACE("generated frame " + std::to_string(i) + ": " + g.doc.dump().substr(0, 400));
        (expectSame(c.frame) > 1 ? cut : whole)++;
        if (HasFailure()) return;
    }
    // Small frames stay in one submission by default; the forced counts cut them all.
    EXPECT_GT(whole, 0u);
}

// A single triangle list is split between two of its triangles: two submissions, not one.
TEST(VkSubmissions, OneLargeDrawIsSplit) {
    ASSERT_TRUE(vk().status.ok()) << vk().status.message();
    core::Frame f = firstModelFrame();
    ASSERT_FALSE(f.draws.empty());
    f.draws = {f.draws[largestDraw(f)]};
    expectSame(f);
    vk().b->setSubmissions(7);
    core::Image im;
    ASSERT_TRUE(vk().b->render(f, im).ok());
    EXPECT_EQ(vk().b->lastSubmissionCount(), 7u) << "a draw of " << f.draws[0].mesh->vertexCount() << " vertices was not split";
}


// A pass that cannot be split (an unfilled polygon mode) past two cuts at once, then one that can:
// the cuts fall between whole passes, never inside a triangle.
TEST(VkSubmissions, AnUnsplittablePassPastSeveralCuts) {
    ASSERT_TRUE(vk().status.ok()) << vk().status.message();
    const core::Frame whole = firstModelFrame();
    const std::size_t largest = largestDraw(whole);
    core::Frame f = whole;
    core::Draw lines = whole.draws[largest];
    lines.state.polygonFront = lines.state.polygonBack = core::PolygonMode::Line;
    core::Draw small = whole.draws[largest];
    f.draws = {lines, lines, small};
    for (int n : {3, 4, 5, 7}) {
        SCOPED_TRACE(std::to_string(n) + " submissions");
        backend_vk::VkBackend& b = *vk().b;
        core::Image ref, im;
        b.setSubmissions(1);
        ASSERT_TRUE(b.render(f, ref).ok());
        b.setSubmissions(n);
        ASSERT_TRUE(b.render(f, im).ok());
        b.setSubmissions(0);
        EXPECT_TRUE(core::compare(ref, im, core::Tolerance{}).pass()) << core::compare(ref, im, core::Tolerance{}).summary();
    }
}


std::shared_ptr<const core::Texture> solid(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    core::Texture t;
    t.name = "solid";
    t.width = t.height = 2;
    for (int i = 0; i < 4; ++i) t.rgba.insert(t.rgba.end(), {r, g, b, 255});
    return core::finishTexture(std::move(t));
}

// backend_vk binds set 1 (the texture) only when it changes, and every command buffer of a cut
// frame starts with nothing bound: the same draw textured A, untextured, A again, then B, with
// depth testing off, must leave exactly the picture of the last draw alone, in one submission and
// cut in 2 to 7 (the large draw straddles the cuts). A stale texture set would show A or none.
TEST(VkSubmissions, TextureSetsRebindWhenTheyChangeAndInEverySubmission) {
    ASSERT_TRUE(vk().status.ok()) << vk().status.message();
    const core::Frame whole = firstModelFrame();
    core::Draw d = whole.draws[largestDraw(whole)];
    d.state.depthTest = false;
    d.texEnv = core::TexEnv::Replace;
    const auto a = solid(250, 20, 20), b = solid(20, 20, 250);
    core::Draw da = d, none = d, db = d;
    da.texture = a;
    none.texture = nullptr;
    db.texture = b;
    for (const auto& order : {std::vector<core::Draw>{da, none, da, db}, std::vector<core::Draw>{db, da, none}}) {
        core::Frame f = whole, last = whole;
        f.draws = order;
        last.draws = {order.back()};
        core::Image want;
        vk().b->setSubmissions(1);
        ASSERT_TRUE(vk().b->render(last, want).ok());
        expectCutsRenderAs(f, want);
    }
}


// Set 2 (the fragment stage's flags and colour) is bound again only when those bytes change, and
// in every command buffer: two draws of one mesh, depth testing off, alpha 0.5, the first passing
// its alpha test (GL_GREATER 0.25), the second, in another colour, failing its own (GL_GREATER
// 0.75), must leave the picture of the first alone, in either order and cut in 1 to 7. A stale
// reference would let the second draw through, or stop the first.
TEST(VkSubmissions, FragmentConstantsRebindWhenTheyChange) {
    ASSERT_TRUE(vk().status.ok()) << vk().status.message();
    const core::Frame whole = firstModelFrame();
    core::Draw d = whole.draws[largestDraw(whole)];
    d.state.depthTest = false;
    d.state.alphaTest = true;
    d.state.alphaFunc = core::CompareFunc::Greater;
    d.front.diffuse.a = d.back.diffuse.a = 0.5f;
    core::Draw pass = d, fail = d;
    pass.state.alphaRef = 0.25f;
    pass.front.emission = pass.back.emission = {0.9f, 0.1f, 0.1f, 1.0f};
    fail.state.alphaRef = 0.75f;
    fail.front.emission = fail.back.emission = {0.1f, 0.1f, 0.9f, 1.0f};
    backend_vk::VkBackend& vb = *vk().b;
    core::Frame alone = whole;
    alone.draws = {pass};
    core::Image want, blank;
    vb.setSubmissions(1);
    ASSERT_TRUE(vb.render(alone, want).ok());
    alone.draws = {};
    ASSERT_TRUE(vb.render(alone, blank).ok());
    ASSERT_FALSE(core::compare(blank, want, core::Tolerance{}).pass()) << "the passing draw left nothing";
    for (const auto& order : {std::vector<core::Draw>{pass, fail}, std::vector<core::Draw>{fail, pass}, std::vector<core::Draw>{pass, fail, pass, fail}}) {
        core::Frame f = whole;
        f.draws = order;
        expectCutsRenderAs(f, want);
    }
}

// Where the render pass's clear is rasterised (backend_vk::ClearScene): with the draws, the frame's
// first pipeline is bound before the render pass begins (so that lavapipe does not flush the clear
// as a scene of its own); apart, inside it. Either way, in one submission or cut, and for a frame
// of the clear alone, the pixels are the same. Auto is with the draws.
TEST(VkSubmissions, TheClearWithTheDrawsOrApartRendersTheSame) {
    ASSERT_TRUE(vk().status.ok()) << vk().status.message();
    backend_vk::VkBackend& b = *vk().b;
    core::Frame clearOnly = firstModelFrame();
    clearOnly.draws.clear();
    for (const core::Frame& f : {firstModelFrame(), clearOnly}) {
        core::Image ref;
        b.setClearScene(backend_vk::ClearScene::Apart);
        b.setSubmissions(1);
        ASSERT_TRUE(b.render(f, ref).ok());
        for (backend_vk::ClearScene where : {backend_vk::ClearScene::Apart, backend_vk::ClearScene::WithDraws})
            for (int n : {1, 3}) {
                core::Trace trace;
                core::Image im;
                b.setClearScene(where);
                b.setSubmissions(n);
                b.setTrace(&trace);
                const std::size_t before = b.validationMessageCount();
                const core::Status s = b.render(f, im);
                b.setTrace(nullptr);
                ASSERT_TRUE(s.ok()) << s.message();
                EXPECT_EQ(b.validationMessageCount(), before) << (b.validationMessages().empty() ? "" : b.validationMessages().back());
                EXPECT_EQ(b.lastClearScene(), where);
                const core::Comparison c = core::compare(ref, im, core::Tolerance{});
                EXPECT_TRUE(c.pass()) << (where == backend_vk::ClearScene::Apart ? "apart, " : "with the draws, ") << n
                                      << " submission(s): " << c.summary();
                std::size_t bind = trace.calls.size(), begin = trace.calls.size();
                for (std::size_t i = trace.calls.size(); i-- > 0;) {
                    if (trace.calls[i].phase != core::TracePhase::Frame) continue;
                    if (trace.calls[i].name == "vkCmdBindPipeline") bind = i;
                    if (trace.calls[i].name == "vkCmdBeginRenderPass") begin = i;
                }
                ASSERT_LT(begin, trace.calls.size()) << "no vkCmdBeginRenderPass traced";
                if (f.draws.empty()) EXPECT_EQ(bind, trace.calls.size()) << "a pipeline bound for a frame without draws";
                else if (where == backend_vk::ClearScene::WithDraws) EXPECT_LT(bind, begin);
                else EXPECT_GT(bind, begin);
            }
    }
    b.setClearScene(backend_vk::ClearScene::Auto);
    b.setSubmissions(0);
    core::Image im;
    ASSERT_TRUE(b.render(firstModelFrame(), im).ok());
    EXPECT_EQ(b.lastClearScene(), backend_vk::ClearScene::WithDraws);
}

// The index counts of the vkCmdDrawIndexed calls of each submission of a traced frame.
std::vector<std::vector<std::uint64_t>> drawsPerSubmission(const core::Trace& trace) {
    std::vector<std::vector<std::uint64_t>> out(1);
    for (const core::TraceCall& c : trace.calls) {
        if (c.phase != core::TracePhase::Frame) continue;
        if (c.name == "vkCmdDrawIndexed") {
            const std::size_t comma = c.text.find(", ");
            EXPECT_NE(comma, std::string::npos) << c.text;
            if (comma != std::string::npos) out.back().push_back(std::stoull(c.text.substr(comma + 2)));
        } else if (c.name == "vkQueueSubmit") {
            out.emplace_back();
        }
    }
    if (out.back().empty()) out.pop_back();
    return out;
}

// The automatic cut: two submissions for a frame of at least splitIndices() indices, one below;
// the threshold from LP_NUM_THREADS and the cores (kSplitIndices with a core free for the binning,
// kSplitIndicesAllCores without, never with no raster threads). Every model, as drawn.
TEST(VkSubmissions, TheCutDependsOnTheFrameAndTheRasterThreads) {
    ASSERT_TRUE(vk().status.ok()) << vk().status.message();
    backend_vk::VkBackend& b = *vk().b;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const char* threads = std::getenv("LP_NUM_THREADS");
    const unsigned raster = threads && *threads ? unsigned(std::stoul(threads)) : cores;
    EXPECT_EQ(b.splitIndices(), raster == 0 ? UINT64_MAX : raster < cores ? backend_vk::kSplitIndices : backend_vk::kSplitIndicesAllCores)
        << raster << " raster threads, " << cores << " cores";
    b.setSubmissions(0);
    std::size_t cut = 0, whole = 0;
    for (const core::ModelInfo& info : core::builtinModels()) {
        const core::Scene scene = info.build();
        const core::Frame f = core::evaluate(scene, 0.3 * scene.duration, {}, kSize, kSize);
        core::Trace trace;
        b.setTrace(&trace);
        const core::Status drawn = b.draw(f);
        b.setTrace(nullptr);
        ASSERT_TRUE(drawn.ok()) << drawn.message();
        const auto subs = drawsPerSubmission(trace);
        std::uint64_t total = 0;
        for (const auto& sub : subs)
            for (std::uint64_t c : sub) total += c;
        EXPECT_EQ(subs.size(), total >= b.splitIndices() ? 2u : 1u) << info.name << ": " << total << " indices";
        EXPECT_EQ(b.lastSubmissionCount(), subs.size()) << info.name;
        (subs.size() > 1 ? cut : whole)++;
    }
    // The 25 models span both thresholds: 3422 to 25152 indices at 0.3 of their loops.
    if (b.splitIndices() != UINT64_MAX) {
        EXPECT_GT(cut, 0u);
    }
    if (b.splitIndices() != backend_vk::kSplitIndices) {
        EXPECT_GT(whole, 0u);
    }
}

// A cut frame's first submission holds a tenth of its indices (backend_vk::kFirstShare): it ends
// with the draw that reaches the tenth (split there when it is a triangle list), and the other
// submissions share the rest evenly. Every model, with the share as it is, with equal shares and
// with a third first, renders the same.
TEST(VkSubmissions, TheFirstSubmissionHoldsATenthOfTheIndices) {
    ASSERT_TRUE(vk().status.ok()) << vk().status.message();
    backend_vk::VkBackend& b = *vk().b;
    std::mt19937_64 rng(25122026);
    for (const core::ModelInfo& info : core::builtinModels()) {
        const core::Scene scene = info.build();
        const double t = std::uniform_real_distribution<double>(0.0, scene.duration)(rng);
        SCOPED_TRACE(info.name + " at t=" + std::to_string(t));
        const core::Frame f = core::evaluate(scene, t, {}, kSize, kSize);
        core::Image ref;
        b.setSubmissions(1);
        ASSERT_TRUE(b.render(f, ref).ok());
        for (int n : {2, 4}) {
            core::Trace trace;
            core::Image im;
            b.setSubmissions(n);
            b.setTrace(&trace);
            const core::Status drawn = b.draw(f);
            b.setTrace(nullptr);
            ASSERT_TRUE(drawn.ok()) << drawn.message();
            ASSERT_TRUE(b.readback(im).ok());
            EXPECT_TRUE(core::compare(ref, im, core::Tolerance{}).pass()) << n << " submissions";
            const auto subs = drawsPerSubmission(trace);
            ASSERT_EQ(subs.size(), std::size_t(n)) << "submissions traced";
            std::uint64_t total = 0, first = 0;
            for (std::size_t k = 0; k < subs.size(); ++k)
                for (std::uint64_t c : subs[k]) {
                    total += c;
                    if (k == 0) first += c;
                }
            const auto target = std::uint64_t(double(total) * backend_vk::kFirstShare);
            // It reaches the tenth, less than a triangle short when a list was split there...
            EXPECT_GE(first + 2, target) << first << " of " << total << " indices first";
            // ...and not with a draw to spare.
            EXPECT_LT(first - subs[0].back(), target) << first << " of " << total << " indices first";
            if (n == 2) {
                EXPECT_LT(first, total / 4) << "the first submission is not the small one";
            }
        }
        for (double share : {0.0, 1.0 / 3.0}) {
            core::Image im;
            b.setSubmissions(2);
            b.setFirstShare(share);
            ASSERT_TRUE(b.render(f, im).ok());
            EXPECT_TRUE(core::compare(ref, im, core::Tolerance{}).pass()) << "first share " << share;
        }
        b.setFirstShare(backend_vk::kFirstShare);
        if (HasFailure()) break;
    }
    b.setSubmissions(0);
}

}  // namespace
