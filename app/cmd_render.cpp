// app/cmd_render.cpp — `lockstep render`: one frame of a scene on GL, Vulkan or both, compared.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <tuple>

#include "app/bisect.h"
#include "app/commands.h"
#include "app/diagnose.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/image.h"
#include "core/io/case_file.h"
#include "core/io/load.h"
#include "core/scene.h"
#include "core/trace.h"

namespace lockstep::app {

namespace {

struct RenderArgs {
    std::string model = "desk-fan";
    std::string backend = "both";
    std::string size = "512x512";
    double time = 1.0;
    std::string out = "out";
    std::string glDriver = "osmesa";
    std::vector<std::string> controls;  // name=value
    bool validation = false;
    bool trace = false;
    bool bisect = false;  // on a disagreement, the first draw whose buffers differ (bisect.json)
    std::string shader = "exact";  // the Vulkan vertex stage: exact or textbook
    bool sizeGiven = false, timeGiven = false;  // set from the command line (a case file has its own)
    std::string maxMemory;               // --max-memory SIZE
    std::vector<std::string> limits;     // --limit NAME=VALUE
};

// The files `render` writes into --out. Only these (and their temporary names, NAME.tmp.PID, left
// by a run that was killed) are removed from the folder before a run, so no file of an earlier
// run stays beside the new ones and nothing else in the folder is touched.
const char* const kOwnedOutputs[] = {"gl.png", "vk.png", "diff.png", "mask.png", "side-by-side.png", "gl-depth.png", "vk-depth.png",
                                     "gl-calls.txt", "vk-calls.txt", "bisect.json"};

bool ownedName(const std::string& f) {
    for (const char* o : kOwnedOutputs) {
        const std::string n = o;
        if (f == n) return true;
        if (f.size() > n.size() + 5 && f.compare(0, n.size() + 5, n + ".tmp.") == 0 &&
            f.find_first_not_of("0123456789", n.size() + 5) == std::string::npos)
            return true;
    }
    return false;
}

// Removes the owned files of an earlier run from `dir`; returns how many, or -1 with `err` set.
int removeStaleOutputs(const std::string& dir, std::string& err) {
    int removed = 0;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code fe;
        if (!ownedName(name) || it->is_directory(fe)) continue;
        if (!std::filesystem::remove(it->path(), fe) || fe) {
            err = it->path().string() + ": cannot remove the file of an earlier run (" + fe.message() + ")";
            return -1;
        }
        removed++;
    }
    if (ec) { err = dir + ": cannot list (" + ec.message() + ")"; return -1; }
    return removed;
}

// One API call per line, numbered like a listing.
std::string listing(const core::Trace& t) {
    std::string out;
    for (std::size_t i = 0; i < t.calls.size(); i++) {
        char num[32];
        std::snprintf(num, sizeof num, "%5zu  ", i + 1);
        out += num + t.calls[i].text + "\n";
    }
    return out;
}

bool parseSize(const std::string& s, int& w, int& h) {
    int n = 0;
    if (std::sscanf(s.c_str(), "%dx%d%n", &w, &h, &n) != 2 || n != int(s.size())) return false;
    return w > 0 && h > 0 && w <= 8192 && h <= 8192;
}

int fail(int code, const std::string& msg) {
    std::fprintf(stderr, "lockstep render: %s\n", msg.c_str());
    return code;
}

int run(const RenderArgs& a) {
    int w = 0, h = 0;
    if (!parseSize(a.size, w, h)) return fail(kBadInput, "--size '" + a.size + "': expected WxH with 1..8192, e.g. 512x512");
    const bool wantGl = a.backend == "gl" || a.backend == "both";
    const bool wantVk = a.backend == "vk" || a.backend == "both";
    if (!wantGl && !wantVk) return fail(kBadInput, "--backend '" + a.backend + "': expected gl, vk or both");
    if (a.bisect && !(wantGl && wantVk)) return fail(kBadInput, "--bisect compares GL with Vulkan: it needs --backend both, not '" + a.backend + "'");
    backend_gl::GlDriver driver;
    if (!backend_gl::parseGlDriver(a.glDriver, driver))
        return fail(kBadInput, "--gl-driver '" + a.glDriver + "': expected osmesa, softpipe, egl or zink");

    if (!std::isfinite(a.time)) return fail(kBadInput, "--time " + std::to_string(a.time) + ": expected a finite number of seconds");
    core::io::LoadOptions load;
    if (!a.maxMemory.empty()) {
        if (core::Status s = core::io::setLimit(load.limits, "memory=" + a.maxMemory); !s)
            return fail(kBadInput, "--max-memory '" + a.maxMemory + "': expected a size such as 8G, 512M or 1000000 bytes");
    }
    for (const std::string& l : a.limits)
        if (core::Status s = core::io::setLimit(load.limits, l); !s) return fail(kBadInput, s.message());
    std::vector<std::string> warnings;
    load.warnings = &warnings;
    core::Scene scene;
    core::Frame frame;
    // A case file (or a case name under tests/cases) is one fixed frame: its own size, no time, no controls.
    const std::string caseFile = caseFileFor(a.model);
    if (!caseFile.empty()) {
        if (a.sizeGiven || a.timeGiven || !a.controls.empty())
            return fail(kBadInput, "'" + a.model + "' is a case file, one fixed frame with its own size: --size, --time and --control apply to models only");
        core::io::Case c;
        if (core::Status s = core::io::loadCase(caseFile, c); !s) return fail(kBadInput, s.message());
        frame = c.frame;
        scene.name = c.name;
        w = frame.width, h = frame.height;
    } else {
        if (core::Status s = core::io::loadModel(a.model, scene, load); !s) return fail(kBadInput, s.message());
    }
    for (const std::string& w : warnings) std::fprintf(stderr, "lockstep render: warning: %s\n", w.c_str());
    core::ControlValues values;
    for (const std::string& kv : a.controls) {
        const auto eq = kv.find('=');
        const std::string name = kv.substr(0, eq);
        const core::Control* c = nullptr;
        for (const auto& ctl : scene.controls) if (ctl.name == name) c = &ctl;
        if (eq == std::string::npos || !c) {
            std::string names;
            for (const auto& ctl : scene.controls) names += (names.empty() ? "" : ", ") + ctl.name;
            return fail(kBadInput, "--control '" + kv + "': expected NAME=VALUE with NAME one of " +
                                       (names.empty() ? std::string("(this model has no controls)") : names));
        }
        try {
            std::size_t used = 0;
            const double v = std::stod(kv.substr(eq + 1), &used);
            if (used != kv.size() - eq - 1) throw std::invalid_argument("trailing");
            values[name] = v;
        } catch (const std::exception&) {
            return fail(kBadInput, "--control '" + kv + "': value is not a number");
        }
    }
    std::vector<std::string> clamped;
    if (core::Status s = core::checkControls(scene, values, clamped); !s) return fail(kBadInput, "--control " + s.message());
    for (const std::string& c : clamped) std::fprintf(stderr, "lockstep render: warning: --control %s\n", c.c_str());
    if (caseFile.empty()) frame = core::evaluate(scene, a.time, values, w, h);

    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) return fail(kOutput, "--out '" + a.out + "': cannot create folder (" + ec.message() + ")");
    const std::string dir = a.out + "/";
    std::string err;
    const int stale = removeStaleOutputs(a.out, err);
    if (stale < 0) return fail(kOutput, err);

    if (!caseFile.empty())
        std::printf("scene  %s (case %s), %dx%d, %zu draws\n", scene.name.c_str(), caseFile.c_str(), w, h, frame.draws.size());
    else
        std::printf("scene  %s, t = %.3f s, %dx%d, %zu draws\n", scene.name.c_str(), a.time, w, h, frame.draws.size());
    if (!scene.controls.empty()) {
        std::string used;
        for (const core::Control& c : scene.controls) {
            char b[128];
            auto it = values.find(c.name);
            std::snprintf(b, sizeof b, "%s%s = %g %s%s", used.empty() ? "" : ", ", c.name.c_str(), it != values.end() ? it->second : c.initial, c.unit.c_str(),
                          it != values.end() ? "" : " (initial)");
            used += b;
        }
        std::printf("controls %s\n", used.c_str());
    }
    if (stale > 0) std::printf("clean  removed %d file%s of an earlier run from %s\n", stale, stale == 1 ? "" : "s", dir.c_str());
    core::Image gl, vk;
    core::Trace glTrace, vkTrace;
    std::unique_ptr<backend_gl::GlBackend> glBackend;  // kept to name the draw behind a disagreement
    std::unique_ptr<backend_vk::VkBackend> vkBackend;
    if (wantGl) {
        std::unique_ptr<backend_gl::GlBackend>& b = glBackend;
        core::Status s = backend_gl::createGlBackend(driver, b);
        if (s && a.trace) b->setTrace(&glTrace);
        if (s) s = b->render(frame, gl);
        if (!s) return fail(kFailure, "GL backend: " + s.message());
        const auto dev = b->device();
        std::printf("gl     %s | %s | %s\n", dev.driver.c_str(), dev.renderer.c_str(), dev.api.c_str());
        if (!(s = core::writeColorPng(gl, dir + "gl.png")) || !(s = core::writeDepthPng(gl, dir + "gl-depth.png")))
            return fail(kOutput, s.message());
    }
    if (wantVk) {
        std::unique_ptr<backend_vk::VkBackend>& b = vkBackend;
        backend_vk::VkOptions opt;
        opt.validation = a.validation;
        opt.textbookShader = a.shader == "textbook";
        if (a.trace) opt.trace = &vkTrace;  // the set-up too: instance, device, pipelines' layouts, shaders
        core::Status s = backend_vk::createVkBackend(opt, b);
        if (s) s = b->render(frame, vk);
        if (!s) return fail(kFailure, "Vulkan backend: " + s.message());
        const auto dev = b->device();
        std::printf("vk     %s | %s | %s\n", dev.driver.c_str(), dev.renderer.c_str(), dev.api.c_str());
        if (a.validation) {  // errors fail the run; best-practices advice is reported apart
            for (const auto& m : b->validationAdvice()) std::fprintf(stderr, "best practices: %s\n", m.c_str());
            if (!b->validationAdvice().empty())
                std::fprintf(stderr, "lockstep render: %zu best-practices warnings (not failures)\n", b->validationAdvice().size());
            for (const auto& m : b->validationMessages()) std::fprintf(stderr, "validation: %s\n", m.c_str());
            if (b->validationMessageCount() > 0)
                return fail(kFailure, std::to_string(b->validationMessageCount()) + " validation messages");
        }
        if (!(s = core::writeColorPng(vk, dir + "vk.png")) || !(s = core::writeDepthPng(vk, dir + "vk-depth.png")))
            return fail(kOutput, s.message());
    }
    if (a.trace) {
        for (const auto& [want, name, t] : {std::tuple{wantGl, "gl-calls.txt", &glTrace}, std::tuple{wantVk, "vk-calls.txt", &vkTrace}}) {
            if (!want) continue;
            if (core::Status s = core::writeFileWhole(dir + name, listing(*t)); !s) return fail(kOutput, s.message());
            std::printf("trace  %s%s: %zu %s calls\n", dir.c_str(), name, t->calls.size(), t == &glTrace ? "OpenGL" : "Vulkan");
        }
    }
    if (!(wantGl && wantVk)) {
        std::printf("wrote  %s%s.png\n", dir.c_str(), wantGl ? "gl" : "vk");
        return kOk;
    }
    const core::Tolerance tol;  // held to exact agreement: colour and depth bit for bit
    const core::Comparison cmp = core::compare(gl, vk, tol);
    core::Status s = core::writeDiffPng(gl, vk, dir + "diff.png");
    if (s) s = core::writeErrorMaskPng(gl, vk, tol, dir + "mask.png");
    if (s) s = core::writeSideBySidePng(gl, vk, dir + "side-by-side.png");
    if (!s) return fail(kOutput, s.message());
    std::printf("wrote  %sgl.png vk.png diff.png mask.png side-by-side.png gl-depth.png vk-depth.png\n", dir.c_str());
    std::printf("compare (%s)\n%s\n", tol.describe().c_str(), cmp.summary().c_str());
    if (!cmp.pass()) {
        if (glBackend) glBackend->setTrace(nullptr);
        if (vkBackend) vkBackend->setTrace(nullptr);
        std::printf("%s", describeDisagreement(frame, gl, vk, cmp, glBackend.get(), vkBackend.get()).c_str());
        if (a.bisect) {
            const nlohmann::json b = bisect(frame, tol, *glBackend, *vkBackend);
            std::printf("%s", describeBisect(b).c_str());
            if (core::Status w = core::writeFileWhole(dir + "bisect.json", b.dump(1) + "\n"); !w) return fail(kOutput, w.message());
            std::printf("wrote  %sbisect.json\n", dir.c_str());
        }
    } else if (a.bisect) {
        std::printf("bisect  not run: the buffers agree bit for bit, no draw differs (no bisect.json)\n");
    }
    return cmp.pass() ? kOk : kMismatch;
}

}  // namespace

void addRender(CLI::App& app, int& result) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App* cmd = app.add_subcommand("render", "Render a model on GL and/or Vulkan, write PNGs and compare the buffers");
    cmd->add_option("MODEL", args->model, "a built-in model (see `lockstep list`), a .gltf/.glb/.3ds file, a case file (.json) or a case name under tests/cases (e.g. lighting/spot_cutoff_30)")->capture_default_str();
    cmd->add_option("--backend", args->backend, "gl, vk or both")->capture_default_str();
    CLI::Option* size = cmd->add_option("--size", args->size, "target size WxH (models only)")->capture_default_str();
    CLI::Option* time = cmd->add_option("--time", args->time, "animation time in seconds (models only)")->capture_default_str();
    cmd->add_option("--out", args->out, "folder for gl.png, vk.png, diff.png, mask.png and depth images")->capture_default_str();
    cmd->add_option("--gl-driver", args->glDriver, "osmesa (llvmpipe), softpipe, egl (llvmpipe) or zink")->capture_default_str();
    cmd->add_option("--control", args->controls, "set a control, NAME=VALUE (repeatable; `lockstep list` shows each model's)");
    cmd->add_flag("--validation", args->validation, "enable the Vulkan validation layers; any message fails");
    cmd->add_flag("--trace", args->trace, "also write the API calls each backend made: gl-calls.txt and vk-calls.txt");
    cmd->add_flag("--bisect", args->bisect, "when GL and Vulkan disagree, read back after every draw on both and name the first draw whose buffers differ, with its state and calls (bisect.json)");
    cmd->add_option("--shader", args->shader, "the Vulkan vertex stage: exact (Mesa's program, op for op) or textbook (the GL 2.1 equations written plainly)")
        ->check(CLI::IsMember({"exact", "textbook"}))->capture_default_str();
    cmd->add_option("--max-memory", args->maxMemory, "memory a model file may make Lockstep allocate, e.g. 8G (default 4G; same as --limit memory=SIZE)");
    cmd->add_option("--limit", args->limits, "raise a reader limit, NAME=VALUE: memory, file-size (256M), nodes (100000), texture-side (16384), json-depth (256)");
    cmd->callback([args, size, time, &result] {
        args->sizeGiven = size->count() > 0;
        args->timeGiven = time->count() > 0;
        result = run(*args);
    });
}

}  // namespace lockstep::app
