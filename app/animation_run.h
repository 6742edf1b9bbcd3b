// app/animation_run.h — what `lockstep anim` and `lockstep soak` share: their common options, the
// model, frame size and backends those options name, and one frame rendered on each backend.
#pragma once
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "backend_gl/gl_backend.h"
#include "backend_vk/vk_backend.h"
#include "core/image.h"
#include "core/scene.h"

namespace lockstep::app {

// The options both commands take, with their defaults already in the fields.
struct AnimationOptions {
    std::string model = "desk-fan";
    int frames = 0;
    double fps = 30;
    std::string size;
    std::string backend;
    std::string glDriver = "osmesa";
};

// MODEL, --frames, --fps, --size, --backend (its help text given: the commands judge differently)
// and --gl-driver.
void addAnimationOptions(CLI::App* cmd, AnimationOptions& o, const char* backendHelp);

struct AnimationRun {
    core::Scene scene;
    int width = 0, height = 0;
    std::unique_ptr<backend_gl::GlBackend> gl;  // null unless --backend is gl or both
    std::unique_ptr<backend_vk::VkBackend> vk;  // null unless --backend is vk or both

    // `frame` on each backend there is; `differ` is set when both drew and the buffers are not
    // identical. The message names the backend and frame `index`.
    core::Status render(const core::Frame& frame, int index, core::Image& glImage, core::Image& vkImage, bool& differ);
};

// Checks --size (WxH, 1..8192 each), --backend (gl, vk, both) and --gl-driver, loads the model and
// creates the backends. On an error prints "lockstep COMMAND: message" and returns its exit code
// (kBadInput, or kFailure when a backend cannot start); kOk otherwise.
int openAnimationRun(const char* command, const AnimationOptions& o, AnimationRun& out);

}  // namespace lockstep::app
