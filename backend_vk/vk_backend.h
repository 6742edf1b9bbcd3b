// backend_vk/vk_backend.h — the Vulkan backend: offscreen RGBA8 + D24S8 target on lavapipe, fixed-function
// emulation shaders (shaders/ff.*), readback into core::Image.
//
// Conventions (DESIGN.md, measured against llvmpipe): positive viewport height, so Vulkan memory row 0
// is GL window row 0 (the bottom row of the picture); GL_CCW front faces = VK_FRONT_FACE_CLOCKWISE;
// VK_EXT_depth_clip_control negativeOneToOne for GL clip-space z; VK_EXT_provoking_vertex LAST;
// VK_EXT_line_rasterization Bresenham lines. Textures: one R8G8B8A8_UNORM image per Texture::id, a
// sampler per filter/wrap combination. The shaders are specialised per fixed-function state key
// (pipeline cache key = render state + ff.vert/ff.frag specialisation constants, see vk_pipeline.h).
// Files: vk_context (instance, device), vk_api (the dispatch table and trace point), vk_resources
// (buffers, images, staging, command buffers), vk_pipeline (pipelines), vk_backend (the frame);
// what to draw is planned API-neutrally by core/ff/plan.h.
// Nothing throws; every failure is a Status.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/backend.h"
#include "core/ff/plan.h"
#include "core/trace.h"

namespace lockstep::backend_vk {

// With VkOptions::submissions 0, a frame of at least VkBackend::splitIndices() indices goes in two
// submissions (lavapipe rasterises the first while it bins the second; record() in vk_backend.cpp):
// kSplitIndices when llvmpipe has fewer raster threads than there are cores, so that one is free
// for lavapipe's queue thread to bin on; kSplitIndicesAllCores when its raster threads take every
// core (LP_NUM_THREADS unset, llvmpipe's default of one per core, or at least the cores): there the
// binning that overlaps the rasterising takes a core from it, and only frames whose binning is long
// gain; never with LP_NUM_THREADS=0 (no raster threads, nothing overlaps).
constexpr std::uint64_t kSplitIndices = 3000;
constexpr std::uint64_t kSplitIndicesAllCores = 15000;

// Of a frame cut into submissions, the first takes this share of its indices and the others share
// the rest evenly (VkOptions::firstShare). lavapipe's raster threads can start only when the first
// submission has been binned: the smaller it is, the sooner they start, as long as rasterising it
// lasts while the queue thread bins the rest (record() in vk_backend.cpp; docs/design-notes.md).
constexpr double kFirstShare = 0.1;

// Where the render pass's clear is rasterised (lavapipe, Mesa 22.3; record() in vk_backend.cpp):
// Apart, as a scene of its own that the raster threads run while the queue thread bins the first
// submission (the fragment shader then reads each cleared tile back from L3); WithDraws, in the
// first submission's scene, each tile cleared just before it is shaded (as llvmpipe GL does), by
// binding the first pipeline before the render pass begins. Auto is WithDraws: with the first
// submission a tenth of the frame (kFirstShare) there is little binning for a clear apart to
// overlap. The pixels are the same.
enum class ClearScene { Auto, Apart, WithDraws };

struct VkOptions {
    bool validation = false;  // enable VK_LAYER_KHRONOS_validation + a debug messenger
    std::string deviceHint;   // substring of VkPhysicalDeviceProperties::deviceName; "" prefers llvmpipe
    core::Trace* trace = nullptr;  // when set, the set-up's calls are traced too (phase Setup)
    bool textbookShader = false;   // ff_textbook.vert instead of ff.vert (`--shader textbook`: the lesson, not exact)
    int submissions = 0;           // a frame's draws in this many submissions (0: automatic)
    double firstShare = kFirstShare;  // of a cut frame's indices, in the first submission (0 or less: every submission an equal share)
    ClearScene clearScene = ClearScene::Auto;
};

class VkBackend : public core::Backend {
public:
    ~VkBackend() override;
    std::string_view name() const override { return "vk"; }
    core::DeviceInfo device() const override;
    // Records and submits one frame (render passes only: one submission, or two for a frame of
    // splitIndices() indices or more, the first with a tenth of them, see record() in
    // vk_backend.cpp), waits for the fence. A point size or line width outside the device's range fails before anything
    // is drawn, naming the draw.
    // glPolygonMode with different front and back modes is recorded as two draws (front faces with
    // the back culled, then back faces with the front culled).
    core::Status draw(const core::Frame& frame) override;
    // Records the image -> host buffer copies of colour and depth in a second command buffer,
    // submits, waits, converts into `out` (as glReadPixels follows GL's glFinish).
    core::Status readback(core::Image& out) override;
    // issue (checks, plan, caches, recording, submit), fence wait, copy (readback submission and
    // wait), convert (row flip, depth) of the last draw() / readback(), in milliseconds.
    bool lastTiming(core::FrameTiming& out) const override;

    // When set, every Vulkan call the backend makes (through backend_vk/vk_api) is appended, with
    // its result and created handle, grouped by scene node (Trace::beginNode per draw); calls that
    // create what is cached across frames (pipelines, buffers, images) are in phase Setup.
    void setTrace(core::Trace* trace);

    // How many submissions the next frames are cut into (VkOptions::submissions), and how many the
    // last draw() cut its frame into (see record() in vk_backend.cpp).
    void setSubmissions(int submissions);
    // The share of a cut frame's indices in its first submission (VkOptions::firstShare).
    void setFirstShare(double share);
    // How many indices a frame needs to be cut (VkOptions::submissions 0): kSplitIndices or
    // kSplitIndicesAllCores by LP_NUM_THREADS and the cores when the backend was created, or
    // UINT64_MAX with LP_NUM_THREADS=0.
    std::uint64_t splitIndices() const;
    std::size_t lastSubmissionCount() const;
    // Where the next frames' clears are rasterised (VkOptions::clearScene), and where the last
    // draw() put its clear (Apart or WithDraws; Auto before the first frame).
    void setClearScene(ClearScene where);
    ClearScene lastClearScene() const;

    // Validation-layer messages (severity >= warning, or any validation-type message) since creation.
    std::size_t validationMessageCount() const;
    const std::vector<std::string>& validationMessages() const;
    // Best-practices and performance warnings (with the layer's best-practices checks on:
    // VK_LAYER_ENABLES=VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT). Reported, not failures;
    // the layer's notes on the special-use extensions Lockstep needs are counted apart.
    const std::vector<std::string>& validationAdvice() const;
    // The device's point, line and viewport limits, as the plan (core/ff/plan.h) uses them.
    const core::ff::DeviceLimits& limits() const;
    std::size_t expectedValidationNotes() const;

    struct Impl;  // defined in vk_backend.cpp

private:
    friend core::Status createVkBackend(const VkOptions&, std::unique_ptr<VkBackend>&);
    VkBackend();
    std::unique_ptr<Impl> impl_;
};

core::Status createVkBackend(const VkOptions& options, std::unique_ptr<VkBackend>& out);

}  // namespace lockstep::backend_vk
