// app/cmd_trace.cpp — `lockstep trace`: every API call each backend makes for one frame.
//
// Renders the frame once per backend (draw + readback) with a core::Trace attached from the
// backend's creation on, so the set-up (context, device, FBO, uploads) is there as well as the
// frame; then prints it (app/trace_format.h). MODEL is a built-in model or a .gltf/.glb/.3ds file
// (as `lockstep render`), FILE.json or CASE a conformance case (a path, or a name under
// tests/cases such as "lighting/spot_cutoff_30"), whose own frame size is used.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/trace_format.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/image.h"
#include "core/io/case_file.h"
#include "core/io/load.h"
#include "core/models.h"
#include "core/scene.h"

namespace lockstep::app {

namespace {

struct TraceArgs {
    std::string source = "desk-fan";
    double time = 1.0;
    std::string size = "512x512";
    std::string format = "text";
    std::string out;
    std::string glDriver = "osmesa";
    std::string api = "both";
};

int fail(int code, const std::string& msg) {
    std::fprintf(stderr, "lockstep trace: %s\n", msg.c_str());
    return code;
}

bool endsWith(const std::string& s, const char* suffix) {
    const std::string x = suffix;
    return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

}  // namespace

std::string caseFileFor(const std::string& source) {
    if (endsWith(source, ".json")) return source;
#ifdef LOCKSTEP_SOURCE_DIR
    if (core::findModel(source)) return {};
    const std::string p = std::string(LOCKSTEP_SOURCE_DIR) + "/tests/cases/" + source + ".json";
    std::error_code ec;
    if (std::filesystem::is_regular_file(p, ec)) return p;
#endif
    return {};
}

namespace {

int run(const TraceArgs& a) {
    if (a.format != "text" && a.format != "json" && a.format != "html")
        return fail(kBadInput, "--format '" + a.format + "': expected text, json or html");
    const bool wantGl = a.api == "gl" || a.api == "both";
    const bool wantVk = a.api == "vk" || a.api == "both";
    if (!wantGl && !wantVk) return fail(kBadInput, "--api '" + a.api + "': expected gl, vk or both");
    backend_gl::GlDriver driver;
    if (!backend_gl::parseGlDriver(a.glDriver, driver))
        return fail(kBadInput, "--gl-driver '" + a.glDriver + "': expected osmesa, softpipe, egl or zink");
    if (!std::isfinite(a.time)) return fail(kBadInput, "--time: expected a finite number of seconds");
    int w = 0, h = 0, n = 0;
    if (std::sscanf(a.size.c_str(), "%dx%d%n", &w, &h, &n) != 2 || n != int(a.size.size()) || w <= 0 || h <= 0 || w > 8192 || h > 8192)
        return fail(kBadInput, "--size '" + a.size + "': expected WxH with 1..8192, e.g. 512x512");

    TraceReport report;
    report.source = a.source;
    core::Frame frame;
    if (const std::string file = caseFileFor(a.source); !file.empty()) {
        core::io::Case c;
        if (core::Status s = core::io::loadCase(file, c); !s) return fail(kBadInput, s.message());
        frame = c.frame;
        report.scene = c.name;
        report.time = 0;
    } else {
        core::Scene scene;
        if (core::Status s = core::io::loadModel(a.source, scene); !s) return fail(kBadInput, s.message());
        frame = core::evaluate(scene, a.time, {}, w, h);
        report.scene = scene.name;
        report.time = a.time;
    }
    report.width = frame.width;
    report.height = frame.height;
    report.draws = frame.draws.size();

    core::Trace glTrace, vkTrace;
    std::unique_ptr<backend_gl::GlBackend> gl;
    std::unique_ptr<backend_vk::VkBackend> vk;
    core::Image image;
    if (wantGl) {
        core::Status s = backend_gl::createGlBackend(driver, gl, &glTrace);  // traced from the context's creation on
        if (s) s = gl->render(frame, image);
        if (!s) return fail(kFailure, "GL backend: " + s.message());
        gl->setTrace(nullptr);
        report.apis.push_back(TracedApi{"gl", "OpenGL", gl->device(), &glTrace});
    }
    if (wantVk) {
        backend_vk::VkOptions opt;
        opt.trace = &vkTrace;  // traced from the instance's creation on (every call goes through backend_vk/vk_api)
        core::Status s = backend_vk::createVkBackend(opt, vk);
        if (s) s = vk->render(frame, image);
        if (!s) return fail(kFailure, "Vulkan backend: " + s.message());
        vk->setTrace(nullptr);
        report.apis.push_back(TracedApi{"vk", "Vulkan", vk->device(), &vkTrace});
    }

    const std::string text = a.format == "json" ? formatTraceJson(report) : a.format == "html" ? formatTraceHtml(report) : formatTraceText(report);
    if (a.out.empty()) {
        std::fwrite(text.data(), 1, text.size(), stdout);
        return std::fflush(stdout) == 0 ? kOk : kOutput;
    }
    if (core::Status s = core::writeFileWhole(a.out, text); !s) return fail(kOutput, s.message());
    std::fprintf(stderr, "lockstep trace: wrote %s (%s)\n", a.out.c_str(), a.format.c_str());
    return kOk;
}

}  // namespace

void addTrace(CLI::App& app, int& result) {
    auto args = std::make_shared<TraceArgs>();
    CLI::App* cmd = app.add_subcommand("trace", "Every GL and Vulkan call of one frame: set-up and frame, by scene node, with counts");
    cmd->add_option("SOURCE", args->source,
                    "a built-in model, a .gltf/.glb/.3ds file, a case file (.json) or a case name under tests/cases (e.g. lighting/spot_cutoff_30)")
        ->capture_default_str();
    cmd->add_option("--time", args->time, "animation time in seconds (models)")->capture_default_str();
    cmd->add_option("--size", args->size, "target size WxH (models; a case has its own)")->capture_default_str();
    cmd->add_option("--format", args->format, "text, json or html")->capture_default_str();
    cmd->add_option("--out", args->out, "write here (whole or not at all) instead of stdout");
    cmd->add_option("--gl-driver", args->glDriver, "osmesa (llvmpipe), softpipe, egl (llvmpipe) or zink")->capture_default_str();
    cmd->add_option("--api", args->api, "gl, vk or both")->capture_default_str();
    cmd->callback([args, &result] { result = run(*args); });
}

}  // namespace lockstep::app
