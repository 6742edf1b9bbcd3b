// app/cmd_digest.cpp — `lockstep digest`: one line per render with a hash of each backend's colour
// and depth buffers, for checking that a change of code leaves every render byte-identical.
//
//   lockstep digest [CASES...] [--model-times N] [--fuzz N] [--seed S] [--gl-driver D] [--out FILE]
//
// Renders every case under CASES (default tests/cases), every built-in model at N times spread
// over its loop (off any regular grid) and at its control extremes, and N generated fuzz frames.
// Each line is "<name>\t<gl hash>\t<vk hash>" (FNV-1a 64 of the RGBA bytes then the depth floats;
// "error: ..." when a backend refused the frame). Two digests of the same build inputs compare
// with `diff`; docs/design-notes.md shows how the backend re-cut was checked this way.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/fuzz/fuzz_case.h"
#include "core/image.h"
#include "core/io/case_file.h"
#include "core/models.h"

namespace lockstep::app {

namespace {

struct DigestArgs {
    std::vector<std::string> paths;
    int modelTimes = 12;
    int fuzz = 200;
    std::uint64_t seed = 7;
    std::string glDriver = "osmesa";
    std::string out;
};

std::uint64_t fnv(const void* data, std::size_t n, std::uint64_t h) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; i++) { h ^= p[i]; h *= 1099511628211ull; }
    return h;
}

std::string digestOf(const core::Image& img) {
    std::uint64_t h = 14695981039346656037ull;
    h = fnv(img.rgba.data(), img.rgba.size(), h);
    h = fnv(img.depth.data(), img.depth.size() * sizeof(float), h);
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

struct Renderer {
    std::unique_ptr<backend_gl::GlBackend> gl;
    std::unique_ptr<backend_vk::VkBackend> vk;
    std::string line(const std::string& name, const core::Frame& f) {
        core::Image a, b;
        std::string out = name;
        core::Status s = gl->render(f, a);
        out += "\t" + (s ? digestOf(a) : "error: " + s.message());
        s = vk->render(f, b);
        out += "\t" + (s ? digestOf(b) : "error: " + s.message());
        return out + "\n";
    }
};

int run(const DigestArgs& a) {
    backend_gl::GlDriver driver;
    if (core::Status s = backend_gl::parseGlDriver(a.glDriver, driver); !s) {
        std::fprintf(stderr, "lockstep digest: %s\n", s.message().c_str());
        return kBadInput;
    }
    Renderer r;
    if (core::Status s = backend_gl::createGlBackend(driver, r.gl); !s) { std::fprintf(stderr, "lockstep digest: GL: %s\n", s.message().c_str()); return kFailure; }
    if (core::Status s = backend_vk::createVkBackend({}, r.vk); !s) { std::fprintf(stderr, "lockstep digest: Vulkan: %s\n", s.message().c_str()); return kFailure; }

    std::string text;
    std::vector<std::string> files;
    if (core::Status s = core::io::findCaseFiles(a.paths.empty() ? std::vector<std::string>{"tests/cases"} : a.paths, files); !s) {
        std::fprintf(stderr, "lockstep digest: %s\n", s.message().c_str());
        return kBadInput;
    }
    for (const std::string& file : files) {
        core::io::Case c;
        if (core::Status s = core::io::loadCase(file, c); !s) { std::fprintf(stderr, "lockstep digest: %s\n", s.message().c_str()); return kBadInput; }
        text += r.line("case " + c.name, c.frame);
    }
    for (const core::ModelInfo& m : core::builtinModels()) {
        const core::Scene scene = m.build();
        const double loop = scene.duration > 0 ? scene.duration : 10.0;
        double x = std::fmod(0.377 * m.variant, 1.0);
        for (int i = 0; i < a.modelTimes; i++) {
            x = std::fmod(x + 0.6180339887498949, 1.0);
            char name[96];
            std::snprintf(name, sizeof name, "model %s t=%.6f", m.name.c_str(), x * 1.2 * loop);
            text += r.line(name, core::evaluate(scene, x * 1.2 * loop));
        }
        core::ControlValues lo, hi;
        for (const core::Control& c : scene.controls) { lo[c.name] = c.min; hi[c.name] = c.max; }
        text += r.line("model " + m.name + " controls=min", core::evaluate(scene, 0.3 * loop, lo));
        text += r.line("model " + m.name + " controls=max", core::evaluate(scene, 0.7 * loop, hi));
    }
    for (int i = 0; i < a.fuzz; i++) {
        core::fuzz::Generated g = core::fuzz::generateCase(a.seed, std::uint64_t(i));
        core::io::Case c;
        const std::string name = "fuzz " + std::to_string(a.seed) + "/" + std::to_string(i);
        if (core::Status s = core::io::parseCase(g.doc.dump(), name, c); !s) { text += name + "\tinvalid: " + s.message() + "\n"; continue; }
        text += r.line(name, c.frame);
        if (i % 48 == 47) {  // fresh backends now and then keep memory flat, as `lockstep fuzz` does
            r.vk.reset(); r.gl.reset();
            if (core::Status s = backend_gl::createGlBackend(driver, r.gl); !s) { std::fprintf(stderr, "lockstep digest: GL: %s\n", s.message().c_str()); return kFailure; }
            if (core::Status s = backend_vk::createVkBackend({}, r.vk); !s) { std::fprintf(stderr, "lockstep digest: Vulkan: %s\n", s.message().c_str()); return kFailure; }
        }
    }
    if (a.out.empty()) { std::fputs(text.c_str(), stdout); return kOk; }
    if (core::Status s = core::writeFileWhole(a.out, text); !s) { std::fprintf(stderr, "lockstep digest: %s\n", s.message().c_str()); return kOutput; }
    std::printf("digest %s: %zu cases, %zu models x %d frames, %d fuzz frames\n", a.out.c_str(), files.size(), core::builtinModels().size(),
                a.modelTimes + 2, a.fuzz);
    return kOk;
}

}  // namespace

void addDigest(CLI::App& app, int& result) {
    auto args = std::make_shared<DigestArgs>();
    CLI::App* cmd = app.add_subcommand("digest", "hash every render of the cases, the models and fuzz frames (to check a change is byte-identical)");
    cmd->add_option("cases", args->paths, "case files or folders (default tests/cases)");
    cmd->add_option("--model-times", args->modelTimes, "frames per model over its loop (plus the control extremes)")->check(CLI::Range(0, 1000));
    cmd->add_option("--fuzz", args->fuzz, "generated fuzz frames")->check(CLI::Range(0, 100000));
    cmd->add_option("--seed", args->seed, "fuzz seed");
    cmd->add_option("--gl-driver", args->glDriver, "osmesa, egl, softpipe, zink");
    cmd->add_option("--out", args->out, "write the digest here (whole or not at all) instead of stdout");
    cmd->callback([args, &result] { result = run(*args); });
}

}  // namespace lockstep::app
