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

class Backend {
public:
    virtual ~Backend() = default;
    virtual std::string_view name() const = 0;   // "gl", "vk"
    virtual DeviceInfo device() const = 0;
    // Draws the frame into the offscreen target and waits until the device is done.
    virtual Status draw(const Frame& frame) = 0;
    // Copies colour and depth of the last draw into `out` (resized to the frame's size).
    virtual Status readback(Image& out) = 0;

    Status render(const Frame& frame, Image& out) {
        LOCKSTEP_TRY(draw(frame));
        return readback(out);
    }
};

}  // namespace lockstep::core
