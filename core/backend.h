// core/backend.h — the one interface backend_gl and backend_vk implement.
//
// Conventions: clip space is GL's (y up, NDC z in [-1,1]); Images are top-to-bottom, depth is
// window-space in [0,1]. Nothing here throws; failures come back as Status.
// Meshes are uploaded lazily the first time a Draw names them, and cached by Mesh::id.
#pragma once
#include <string>
#include <string_view>

#include "core/frame.h"
#include "core/image.h"
#include "core/status.h"

namespace lockstep::core {

struct DeviceInfo {
    std::string api;       // "OpenGL 2.1 Mesa 22.3.6" / "Vulkan 1.3.230"
    std::string renderer;  // "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string driver;    // "osmesa", "egl", "egl-zink", "lavapipe" ...
};

// Optional (for `lockstep bench`): where the wall-clock time of the last draw() and readback()
// went, in milliseconds; negative = not measured by this backend.
struct FrameTiming {
    double issueMs = -1;    // draw(): entry until the work is handed over (GL: every call before
                            // glFinish; VK: recording + vkQueueSubmit)
    double waitMs = -1;     // draw(): glFinish / the fence wait
    double copyMs = -1;     // readback(): glReadPixels / the copy submission and its wait
    double convertMs = -1;  // readback(): conversion into the Image (row flip, depth)
};

class Backend {
public:
    virtual ~Backend() = default;
    virtual std::string_view name() const = 0;   // "gl", "vk"
    virtual DeviceInfo device() const = 0;
    // Draws the frame into the offscreen target and waits until the device is done.
    virtual Status draw(const Frame& frame) = 0;
    // Copies colour and depth of the last draw into `out` (resized to the frame's size).
    virtual Status readback(Image& out) = 0;
    // The split of the last draw() / readback() if this backend measures it (default: false).
    virtual bool lastTiming(FrameTiming& out) const { (void)out; return false; }

    Status render(const Frame& frame, Image& out) {
        LOCKSTEP_TRY(draw(frame));
        return readback(out);
    }
};

}  // namespace lockstep::core
