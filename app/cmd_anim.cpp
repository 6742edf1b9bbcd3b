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

#include "app/animation_run.h"
#include "app/commands.h"
#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/image.h"
#include "core/io/load.h"
#include "core/scene.h"

namespace lockstep::app {

namespace {

struct AnimArgs {
    AnimationOptions run{"desk-fan", 60, 30, "512x512", "gl", "osmesa"};
    double start = 0;
    std::string out = "out/anim";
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
    if (a.run.frames < 1 || a.run.frames > 100000) return fail(kBadInput, "--frames " + std::to_string(a.run.frames) + ": expected 1..100000");
    if (!(a.run.fps > 0 && a.run.fps <= 1000)) return fail(kBadInput, "--fps must be in (0, 1000]");
    AnimationRun r;
    if (const int rc = openAnimationRun("anim", a.run, r); rc != kOk) return rc;
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) return fail(kBadInput, "--out '" + a.out + "': cannot create folder (" + ec.message() + ")");
    std::size_t differing = 0;
    for (int i = 0; i < a.run.frames; i++) {
        const core::Frame frame = core::evaluate(r.scene, a.start + i / a.run.fps, {}, r.width, r.height);
        core::Image gi, vi;
        bool differ = false;
        if (core::Status s = r.render(frame, i, gi, vi, differ); !s) return fail(kFailure, s.message());
        if (differ) differing++;
        char name[32];
        std::snprintf(name, sizeof name, "/frame-%04d.png", i);
        if (core::Status s = core::writeColorPng(r.gl ? gi : vi, a.out + name); !s) return fail(kFailure, s.message());
    }
    std::printf("wrote  %s/frame-0000.png .. frame-%04d.png (%d frames of %s at %g fps, %s)\n", a.out.c_str(), a.run.frames - 1, a.run.frames,
                r.scene.name.c_str(), a.run.fps, a.run.backend.c_str());
    if (r.gl && r.vk) std::printf("compare %zu of %d frames differ between GL and Vulkan\n", differing, a.run.frames);
    if (onPath("ffmpeg")) {
        char rate[32];
        std::snprintf(rate, sizeof rate, "%g", a.run.fps);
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
    addAnimationOptions(cmd, args->run, "gl, vk, or both (compared exactly; the PNGs are GL's)");
    cmd->add_option("--start", args->start, "animation time of the first frame, seconds")->capture_default_str();
    cmd->add_option("--out", args->out, "folder for frame-NNNN.png, anim.mp4, anim.gif")->capture_default_str();
    cmd->callback([args, &result] { result = run(*args); });
}

}  // namespace lockstep::app
