// app/animation_run.cpp — see animation_run.h.
#include "app/animation_run.h"

#include <cstdio>

#include "app/commands.h"
#include "core/io/load.h"

namespace lockstep::app {

void addAnimationOptions(CLI::App* cmd, AnimationOptions& o, const char* backendHelp) {
    cmd->add_option("MODEL", o.model, "a built-in model (see `lockstep list`) or a .gltf/.glb/.3ds file")->capture_default_str();
    cmd->add_option("--frames", o.frames, "number of frames")->capture_default_str();
    cmd->add_option("--fps", o.fps, "frames per second of animation time")->capture_default_str();
    cmd->add_option("--size", o.size, "frame size WxH")->capture_default_str();
    cmd->add_option("--backend", o.backend, backendHelp)->capture_default_str();
    cmd->add_option("--gl-driver", o.glDriver, "osmesa, softpipe, egl or zink")->capture_default_str();
}

int openAnimationRun(const char* command, const AnimationOptions& o, AnimationRun& out) {
    auto fail = [command](int code, const std::string& msg) {
        std::fprintf(stderr, "lockstep %s: %s\n", command, msg.c_str());
        return code;
    };
    int w = 0, h = 0, n = 0;
    if (std::sscanf(o.size.c_str(), "%dx%d%n", &w, &h, &n) != 2 || n != int(o.size.size()) || w < 1 || h < 1 || w > 8192 || h > 8192)
        return fail(kBadInput, "--size '" + o.size + "': expected WxH with 1..8192, e.g. 512x512");
    const bool wantGl = o.backend == "gl" || o.backend == "both", wantVk = o.backend == "vk" || o.backend == "both";
    if (!wantGl && !wantVk) return fail(kBadInput, "--backend '" + o.backend + "': expected gl, vk or both");
    backend_gl::GlDriver driver;
    if (!backend_gl::parseGlDriver(o.glDriver, driver)) return fail(kBadInput, "--gl-driver '" + o.glDriver + "': expected osmesa, softpipe, egl or zink");
    if (core::Status s = core::io::loadModel(o.model, out.scene); !s) return fail(kBadInput, s.message());
    out.width = w;
    out.height = h;
    if (wantGl)
        if (core::Status s = backend_gl::createGlBackend(driver, out.gl); !s) return fail(kFailure, "GL backend: " + s.message());
    if (wantVk)
        if (core::Status s = backend_vk::createVkBackend({}, out.vk); !s) return fail(kFailure, "Vulkan backend: " + s.message());
    return kOk;
}

core::Status AnimationRun::render(const core::Frame& frame, int index, core::Image& glImage, core::Image& vkImage, bool& differ) {
    differ = false;
    if (gl)
        if (core::Status s = gl->render(frame, glImage); !s) return core::Status::error("GL, frame " + std::to_string(index) + ": " + s.message());
    if (vk)
        if (core::Status s = vk->render(frame, vkImage); !s) return core::Status::error("Vulkan, frame " + std::to_string(index) + ": " + s.message());
    differ = gl && vk && !core::compare(glImage, vkImage, core::Tolerance{}).pass();
    return {};
}

}  // namespace lockstep::app
