// bench/bench_frame.cpp — the baseline: one frame of the demo desk fan at 512x512 per backend,
// render only (draw + wait) and render + readback. Median of 15 repetitions by default.
// Record LP_NUM_THREADS: llvmpipe and lavapipe rasterise on that many threads.
#include <cstdlib>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/demo.h"
#include "core/scene.h"

using namespace lockstep;

namespace {

const core::Frame& demoFrame() {
    static const core::Frame f = core::evaluate(core::deskFan(), 1.0, {}, 512, 512);
    return f;
}

core::Backend* glBackend() {
    static std::unique_ptr<backend_gl::GlBackend> b;
    static bool tried = false;
    if (!tried) {
        tried = true;
        const char* env = std::getenv("LOCKSTEP_GL_DRIVER");
        backend_gl::GlDriver d = backend_gl::GlDriver::OSMesa;
        if (env && *env && !backend_gl::parseGlDriver(env, d)) return nullptr;
        if (!backend_gl::createGlBackend(d, b)) b.reset();
    }
    return b.get();
}

core::Backend* vkBackend() {
    static std::unique_ptr<backend_vk::VkBackend> b;
    static bool tried = false;
    if (!tried) {
        tried = true;
        if (!backend_vk::createVkBackend({}, b)) b.reset();
    }
    return b.get();
}

void run(benchmark::State& state, core::Backend* b, bool readback) {
    if (!b) { state.SkipWithError("backend unavailable"); return; }
    core::Image im;
    if (!b->render(demoFrame(), im)) { state.SkipWithError("render failed"); return; }  // warm: uploads, pipelines
    for (auto _ : state) {
        core::Status s = b->draw(demoFrame());
        if (s && readback) s = b->readback(im);
        if (!s) { state.SkipWithError(s.message().c_str()); return; }
        benchmark::DoNotOptimize(im.rgba.data());
    }
    state.SetLabel(std::string(b->device().renderer));
}

void BM_GlRender(benchmark::State& s) { run(s, glBackend(), false); }
void BM_GlRenderReadback(benchmark::State& s) { run(s, glBackend(), true); }
void BM_VkRender(benchmark::State& s) { run(s, vkBackend(), false); }
void BM_VkRenderReadback(benchmark::State& s) { run(s, vkBackend(), true); }

#define LOCKSTEP_BENCH(fn) BENCHMARK(fn)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(15)->ReportAggregatesOnly(true)
LOCKSTEP_BENCH(BM_GlRender);
LOCKSTEP_BENCH(BM_GlRenderReadback);
LOCKSTEP_BENCH(BM_VkRender);
LOCKSTEP_BENCH(BM_VkRenderReadback);

}  // namespace

int main(int argc, char** argv) {
    const char* threads = std::getenv("LP_NUM_THREADS");
    benchmark::AddCustomContext("LP_NUM_THREADS", threads ? threads : "unset (Mesa default: one per core)");
    benchmark::AddCustomContext("frame", "desk fan, t = 1 s, 512x512, " + std::to_string(demoFrame().draws.size()) + " draws");
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
