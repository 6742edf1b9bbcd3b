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
// An overlay (the viewer's tutor panel, drawn by Dear ImGui's Vulkan backend) is recorded after
// the copy, in a render pass of the presenter's (load, keep; TRANSFER_DST layout before and after).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "core/image.h"
#include "core/status.h"

namespace lockstep::backend_vk {

// What an overlay draws with: the presenter's instance, device, queue and render pass.
struct PresenterTarget {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkQueue queue = VK_NULL_HANDLE;
    VkRenderPass renderPass = VK_NULL_HANDLE;  // one colour attachment: the swapchain image
    uint32_t minImageCount = 2, imageCount = 3;
};

class PresenterOverlay {
public:
    virtual ~PresenterOverlay() = default;
    virtual core::Status attach(const PresenterTarget& target) = 0;  // once, from setOverlay
    virtual void record(VkCommandBuffer cmd) = 0;                     // inside the render pass, each frame
    virtual void detach() = 0;                                        // the device is idle and about to go
};

class VkPresenter {
public:
    // `x11Display` is a Display*, `x11Window` a Window (XID).
    static core::Status create(void* x11Display, unsigned long x11Window, std::unique_ptr<VkPresenter>& out);
    ~VkPresenter();

    // Shows `picture` (rows top to bottom, colour only) in the window whose framebuffer is
    // fbWidth x fbHeight. With `shot`, the swapchain image is read back after the copy (what the
    // window shows, cropped to the picture). `presented` is false when the window is minimised.
    core::Status present(const core::Image& picture, int fbWidth, int fbHeight, core::Image* shot, bool& presented);

    // Draws `overlay` (not owned; it outlives the presenter or is removed with nullptr) over every
    // picture from now on. Creates the render pass and attaches the overlay.
    core::Status setOverlay(PresenterOverlay* overlay);

    // Device, driver, API version, surface format, present mode and image count, one per line.
    std::string info() const;

    struct Impl;
private:
    VkPresenter();
    std::unique_ptr<Impl> impl_;
};

}  // namespace lockstep::backend_vk
