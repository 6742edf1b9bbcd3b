// app/cmd_soak.cpp — `lockstep soak`: thousands of frames of an animated model in one process, memory sampled.
//
// Frame i is the model at t = i / fps on GL, Vulkan or both (compared exactly, as `anim` does; any
// difference is counted and fails the run, exit 1). Nothing is written but stdout (and --log). Every
// --sample frames the process's resident set (VmRSS, /proc/self/status) and glibc's heap in use
// (mallinfo2: arena + mmapped bytes) are sampled. Criterion (docs/robustness.md, "Soak"): the frames
// before --warmup are the warm-up (caches fill, the JIT compiles the shaders once); the samples after
// it are split into quarters, and the largest RSS of the last quarter may exceed the largest RSS of
// the first by at most --max-growth MiB. Growth beyond it exits 3 (the backends' memory grows).
// Peak RSS is VmHWM at the end of the run.
//
// Test hook (tests only): LOCKSTEP_SOAK_TEST_LEAK=KIB keeps KIB KiB more (allocated and written) after
// every frame, so the tests can show that a real growth fails the run. Never set otherwise.
#include <malloc.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "app/animation_run.h"
#include "app/commands.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/image.h"
#include "core/io/load.h"
#include "core/scene.h"

namespace lockstep::app {

namespace {

struct SoakArgs {
    AnimationOptions run{"desk-fan", 3000, 30, "128x128", "both", "osmesa"};
    int sample = 25;
    int warmup = -1;          // default: a tenth of the frames
    double maxGrowthMiB = 4;  // first-quarter max -> last-quarter max, after warm-up
    std::string log;          // CSV: frame,rss_kib,heap_kib
};

struct Sample {
    int frame = 0;
    long rssKiB = 0;
    long heapKiB = 0;
};

int fail(int code, const std::string& msg) {
    std::fprintf(stderr, "lockstep soak: %s\n", msg.c_str());
    return code;
}

// A "Name:   123 kB" line of /proc/self/status, in KiB (0 when absent).
long statusKiB(const char* name) {
    std::ifstream in("/proc/self/status");
    const std::size_t n = std::strlen(name);
    for (std::string line; std::getline(in, line);)
        if (line.compare(0, n, name) == 0 && line.size() > n && line[n] == ':') return std::atol(line.c_str() + n + 1);
    return 0;
}

double mib(long kib) { return kib / 1024.0; }

int run(const SoakArgs& a) {
    const int frames = a.run.frames;
    if (frames < 8 || frames > 1000000) return fail(kBadInput, "--frames " + std::to_string(frames) + ": expected 8..1000000");
    if (!(a.run.fps > 0 && a.run.fps <= 1000)) return fail(kBadInput, "--fps must be in (0, 1000]");
    if (a.sample < 1 || a.sample > frames) return fail(kBadInput, "--sample " + std::to_string(a.sample) + ": expected 1..--frames");
    const int warmup = a.warmup < 0 ? frames / 10 : a.warmup;
    if (warmup >= frames) return fail(kBadInput, "--warmup " + std::to_string(warmup) + ": must be below --frames");
    if ((frames - warmup) / a.sample < 8) return fail(kBadInput, "fewer than 8 samples after the warm-up: lower --sample or raise --frames");
    if (!(a.maxGrowthMiB >= 0)) return fail(kBadInput, "--max-growth must be >= 0 (MiB)");
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> log(nullptr, std::fclose);
    if (!a.log.empty()) {
        log.reset(std::fopen(a.log.c_str(), "w"));
        if (!log) return fail(kOutput, "--log '" + a.log + "': " + std::strerror(errno));
        std::fprintf(log.get(), "frame,rss_kib,heap_kib\n");
    }
    AnimationRun r;
    if (const int rc = openAnimationRun("soak", a.run, r); rc != kOk) return rc;
    std::printf("soak   %s: %d frames at %dx%d on %s (GL driver %s), %g fps of animation time; RSS every %d frames, warm-up %d frames\n",
                r.scene.name.c_str(), frames, r.width, r.height, a.run.backend.c_str(), a.run.glDriver.c_str(), a.run.fps, a.sample, warmup);
    std::fflush(stdout);

    const char* hook = std::getenv("LOCKSTEP_SOAK_TEST_LEAK");
    const std::size_t hookBytes = hook ? std::size_t(std::max(0L, std::atol(hook))) * 1024 : 0;
    std::vector<std::vector<unsigned char>> kept;
    if (hookBytes) std::printf("hook   LOCKSTEP_SOAK_TEST_LEAK: keeping %zu KiB more after every frame\n", hookBytes / 1024);
    std::vector<Sample> samples;
    std::size_t differing = 0;
    for (int i = 0; i < frames; i++) {
        const core::Frame frame = core::evaluate(r.scene, i / a.run.fps, {}, r.width, r.height);
        core::Image gi, vi;
        bool differ = false;
        if (core::Status s = r.render(frame, i, gi, vi, differ); !s) return fail(kFailure, s.message());
        if (differ) differing++;
        if (hookBytes) kept.emplace_back(hookBytes, static_cast<unsigned char>(i | 1));
        if ((i + 1) % a.sample == 0 || i + 1 == frames) {
            const struct mallinfo2 mi = ::mallinfo2();
            Sample s{i + 1, statusKiB("VmRSS"), long((mi.uordblks + mi.hblkhd) / 1024)};
            samples.push_back(s);
            if (log) std::fprintf(log.get(), "%d,%ld,%ld\n", s.frame, s.rssKiB, s.heapKiB);
        }
    }
    long peakKiB = statusKiB("VmHWM");
    for (const Sample& s : samples) peakKiB = std::max(peakKiB, s.rssKiB);
    if (log && std::fclose(log.release()) != 0) return fail(kOutput, "--log '" + a.log + "': " + std::strerror(errno));

    // Quarters of the samples after the warm-up.
    std::vector<Sample> steady;
    for (const Sample& s : samples)
        if (s.frame > warmup) steady.push_back(s);
    const std::size_t q = steady.size() / 4;
    auto maxOf = [](auto first, auto last, long Sample::*field) {
        long m = 0;
        for (auto it = first; it != last; ++it) m = std::max(m, (*it).*field);
        return m;
    };
    const long firstRss = maxOf(steady.begin(), steady.begin() + q, &Sample::rssKiB);
    const long lastRss = maxOf(steady.end() - q, steady.end(), &Sample::rssKiB);
    const long firstHeap = maxOf(steady.begin(), steady.begin() + q, &Sample::heapKiB);
    const long lastHeap = maxOf(steady.end() - q, steady.end(), &Sample::heapKiB);
    const double growth = mib(lastRss - firstRss);
    const bool flat = growth <= a.maxGrowthMiB;
    std::printf("rss    after warm-up: %.1f MiB; first quarter max %.1f MiB (frames %d..%d), last quarter max %.1f MiB (frames %d..%d)\n",
                mib(steady.front().rssKiB), mib(firstRss), steady.front().frame, steady[q - 1].frame, mib(lastRss), steady[steady.size() - q].frame,
                steady.back().frame);
    std::printf("heap   malloc in use: first quarter max %.1f MiB, last quarter max %.1f MiB (%+.2f MiB)\n", mib(firstHeap), mib(lastHeap),
                mib(lastHeap - firstHeap));
    std::printf("peak   RSS %.1f MiB (VmHWM)\n", mib(peakKiB));
    if (r.gl && r.vk) std::printf("compare %zu of %d frames differ between GL and Vulkan\n", differing, frames);
    std::printf("%s  RSS growth %+.2f MiB between the first and last quarter after warm-up (limit %.2f MiB)\n", flat ? "flat " : "GROWS", growth,
                a.maxGrowthMiB);
    if (differing) return fail(kMismatch, std::to_string(differing) + " frames differ between GL and Vulkan");
    if (!flat) {
        char msg[160];
        std::snprintf(msg, sizeof msg, "resident memory grew by %.2f MiB over the run (limit %.2f MiB)", growth, a.maxGrowthMiB);
        return fail(kFailure, msg);
    }
    return kOk;
}

}  // namespace

void addSoak(CLI::App& app, int& result) {
    auto args = std::make_shared<SoakArgs>();
    CLI::App* cmd = app.add_subcommand("soak", "Render thousands of frames of an animated model in one process; resident memory must stay flat");
    addAnimationOptions(cmd, args->run, "gl, vk, or both (compared exactly)");
    cmd->add_option("--sample", args->sample, "sample the resident set every N frames")->capture_default_str();
    cmd->add_option("--warmup", args->warmup, "frames not judged (default: a tenth of --frames)");
    cmd->add_option("--max-growth", args->maxGrowthMiB, "MiB the last quarter's peak RSS may exceed the first quarter's")->capture_default_str();
    cmd->add_option("--log", args->log, "write every sample (frame,rss_kib,heap_kib) to this CSV file");
    cmd->callback([args, &result] { result = run(*args); });
}

}  // namespace lockstep::app
