// app/cmd_anim.cpp — `lockstep anim`: a model's animation as numbered PNGs (and MP4 + GIF with ffmpeg).
//
// Frame i is the model at t = start + i / fps, rendered offscreen by the chosen backend (or by
// both, compared exactly: any difference fails, exit 1). Files: DIR/frame-0000.png ... ; when
// `ffmpeg` is on the PATH also DIR/anim.mp4 (H.264, yuv420p) and DIR/anim.gif (palette per clip).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "app/commands.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/image.h"
#include "core/io/load.h"
#include "core/scene.h"

namespace lockstep::app {

namespace {

struct AnimArgs {
    std::string model = "desk-fan";
    int frames = 60;
    double fps = 30;
    double start = 0;
    std::string out = "out/anim";
    std::string size = "512x512";
    std::string backend = "gl";
    std::string glDriver = "osmesa";
};

int fail(int code, const std::string& msg) {
    std::fprintf(stderr, "lockstep anim: %s\n", msg.c_str());
    return code;
}

bool onPath(const char* tool) {
    const std::string cmd = std::string("command -v ") + tool + " >/dev/null 2>&1";
    return std::system(cmd.c_str()) == 0;
}

int run(const AnimArgs& a) {
    int w = 0, h = 0, n = 0;
    if (std::sscanf(a.size.c_str(), "%dx%d%n", &w, &h, &n) != 2 || n != int(a.size.size()) || w < 1 || h < 1 || w > 8192 || h > 8192)
        return fail(kBadInput, "--size '" + a.size + "': expected WxH with 1..8192, e.g. 512x512");
    if (a.frames < 1 || a.frames > 100000) return fail(kBadInput, "--frames " + std::to_string(a.frames) + ": expected 1..100000");
    if (!(a.fps > 0 && a.fps <= 1000)) return fail(kBadInput, "--fps must be in (0, 1000]");
    const bool wantGl = a.backend == "gl" || a.backend == "both", wantVk = a.backend == "vk" || a.backend == "both";
    if (!wantGl && !wantVk) return fail(kBadInput, "--backend '" + a.backend + "': expected gl, vk or both");
    backend_gl::GlDriver driver;
    if (!backend_gl::parseGlDriver(a.glDriver, driver)) return fail(kBadInput, "--gl-driver '" + a.glDriver + "': expected osmesa, softpipe, egl or zink");
    core::Scene scene;
    if (core::Status s = core::io::loadModel(a.model, scene); !s) return fail(kBadInput, s.message());
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) return fail(kBadInput, "--out '" + a.out + "': cannot create folder (" + ec.message() + ")");

    std::unique_ptr<backend_gl::GlBackend> gl;
    std::unique_ptr<backend_vk::VkBackend> vk;
    if (wantGl)
        if (core::Status s = backend_gl::createGlBackend(driver, gl); !s) return fail(kFailure, "GL backend: " + s.message());
    if (wantVk)
        if (core::Status s = backend_vk::createVkBackend({}, vk); !s) return fail(kFailure, "Vulkan backend: " + s.message());
    std::size_t differing = 0;
    for (int i = 0; i < a.frames; i++) {
        const core::Frame frame = core::evaluate(scene, a.start + i / a.fps, {}, w, h);
        core::Image gi, vi;
        if (gl)
            if (core::Status s = gl->render(frame, gi); !s) return fail(kFailure, "GL, frame " + std::to_string(i) + ": " + s.message());
        if (vk)
            if (core::Status s = vk->render(frame, vi); !s) return fail(kFailure, "Vulkan, frame " + std::to_string(i) + ": " + s.message());
        if (gl && vk && !core::compare(gi, vi, core::Tolerance{}).pass()) differing++;
        char name[32];
        std::snprintf(name, sizeof name, "/frame-%04d.png", i);
        if (core::Status s = core::writeColorPng(gl ? gi : vi, a.out + name); !s) return fail(kFailure, s.message());
    }
    std::printf("wrote  %s/frame-0000.png .. frame-%04d.png (%d frames of %s at %g fps, %s)\n", a.out.c_str(), a.frames - 1, a.frames,
                scene.name.c_str(), a.fps, a.backend.c_str());
    if (gl && vk) std::printf("compare %zu of %d frames differ between GL and Vulkan\n", differing, a.frames);
    if (onPath("ffmpeg")) {
        char rate[32];
        std::snprintf(rate, sizeof rate, "%g", a.fps);
        const std::string in = "'" + a.out + "/frame-%04d.png'";
        const std::string mp4 = "ffmpeg -loglevel error -y -framerate " + std::string(rate) + " -i " + in +
                                " -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' '" + a.out + "/anim.mp4'";
        const std::string gif = "ffmpeg -loglevel error -y -framerate " + std::string(rate) + " -i " + in +
                                " -vf 'split[a][b];[a]palettegen[p];[b][p]paletteuse' '" + a.out + "/anim.gif'";
        for (const auto& [cmd, file] : {std::pair{mp4, "anim.mp4"}, std::pair{gif, "anim.gif"}}) {
            if (std::system(cmd.c_str()) != 0) return fail(kFailure, std::string("ffmpeg failed to write ") + file);
            std::printf("wrote  %s/%s\n", a.out.c_str(), file);
        }
    } else {
        std::printf("note   ffmpeg is not installed: PNGs only (apt-get install ffmpeg for anim.mp4 and anim.gif)\n");
    }
    return differing ? kMismatch : kOk;
}

}  // namespace

void addAnim(CLI::App& app, int& result) {
    auto args = std::make_shared<AnimArgs>();
    CLI::App* cmd = app.add_subcommand("anim", "Render a model's animation as numbered PNGs (and MP4 + GIF when ffmpeg is installed)");
    cmd->add_option("MODEL", args->model, "a built-in model (see `lockstep list`) or a .gltf/.glb/.3ds file")->capture_default_str();
    cmd->add_option("--frames", args->frames, "number of frames")->capture_default_str();
    cmd->add_option("--fps", args->fps, "frames per second of animation time")->capture_default_str();
    cmd->add_option("--start", args->start, "animation time of the first frame, seconds")->capture_default_str();
    cmd->add_option("--out", args->out, "folder for frame-NNNN.png, anim.mp4, anim.gif")->capture_default_str();
    cmd->add_option("--size", args->size, "frame size WxH")->capture_default_str();
    cmd->add_option("--backend", args->backend, "gl, vk, or both (compared exactly; the PNGs are GL's)")->capture_default_str();
    cmd->add_option("--gl-driver", args->glDriver, "osmesa, softpipe, egl or zink")->capture_default_str();
    cmd->callback([args, &result] { result = run(*args); });
}

}  // namespace lockstep::app
