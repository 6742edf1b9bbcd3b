// backend_vk/vk_swapchain.h — showing backend images in an X11 window through a Vulkan swapchain.
//
// VkBackend renders offscreen on an instance without surface extensions; the presenter is a
// second, small Vulkan set-up (instance with VK_KHR_surface + VK_KHR_xlib_surface, the same
// physical device preference: llvmpipe/lavapipe, one queue that can transfer and present, a
// FIFO swapchain of B8G8R8A8_UNORM or R8G8B8A8_UNORM images). present() uploads an Image the
// backend read back (or any RGBA picture, e.g. the split view) into a staging buffer and
// copies it into the acquired swapchain image with vkCmdCopyBufferToImage, so the window shows
// exactly the bytes the backend produced. Phases per frame:
//   acquire (semaphore) -> UNDEFINED->TRANSFER_DST -> [clear when the picture is smaller than the
//   swapchain] -> copy -> [TRANSFER_SRC, copy into a host buffer for a screenshot] ->
//   PRESENT_SRC -> submit (fence) -> present.
// The swapchain is recreated when the window size changes or a call answers
// VK_ERROR_OUT_OF_DATE_KHR / VK_SUBOPTIMAL_KHR; a minimised window (extent 0x0) presents nothing.
#pragma once
#include <memory>
#include <string>

#include "core/image.h"
#include "core/status.h"

namespace lockstep::backend_vk {

class VkPresenter {
public:
    // `x11Display` is a Display*, `x11Window` a Window (XID).
    static core::Status create(void* x11Display, unsigned long x11Window, std::unique_ptr<VkPresenter>& out);
    ~VkPresenter();

    // Shows `picture` (rows top to bottom, colour only) in the window whose framebuffer is
    // fbWidth x fbHeight. With `shot`, the swapchain image is read back after the copy (what the
    // window shows, cropped to the picture). `presented` is false when the window is minimised.
    core::Status present(const core::Image& picture, int fbWidth, int fbHeight, core::Image* shot, bool& presented);

    // Device, driver, API version, surface format, present mode and image count, one per line.
    std::string info() const;

    struct Impl;
private:
    VkPresenter();
    std::unique_ptr<Impl> impl_;
};

}  // namespace lockstep::backend_vk
