// backend_vk/vk_context.h — instance, physical device, device, queue and what the device can do.
//
// Vulkan 1.2 (1.1 at least); the device must offer what legacy GL needs: provoking vertex LAST
// (VK_EXT_provoking_vertex), GL's clip-space z (VK_EXT_depth_clip_control), Bresenham lines
// (VK_EXT_line_rasterization), large points, wide lines, non-solid fill and clip distances.
// Validation (optional) adds VK_LAYER_KHRONOS_validation and a debug messenger whose messages
// are kept in `messages`.
#pragma once
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "backend_vk/vk_api.h"
#include "core/ff/plan.h"
#include "core/status.h"

namespace lockstep::backend_vk {

// The offscreen target's formats: GL_RGBA8 and GL_DEPTH24_STENCIL8.
constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D24_UNORM_S8_UINT;

struct VkContext {
    uint32_t apiVersion = 0;                 // the instance's (1.2, else 1.1)
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties props{};
    VkPhysicalDeviceMemoryProperties memProps{};
    std::string driverName, driverInfo;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkQueue queue = VK_NULL_HANDLE;
    core::ff::DeviceLimits limits;           // point sizes, line widths, viewport bounds
    std::vector<std::string> messages;       // validation errors and warnings since creation (failures)
    std::vector<std::string> advice;         // best-practices / performance warnings (reported, not failures)
    std::size_t expectedNotes = 0;           // best-practices notes that are Lockstep's design (kExpectedAdvice)

    // `deviceHint`: substring of the device name; "" prefers llvmpipe (lavapipe).
    core::Status create(Vk& vk, bool validation, const std::string& deviceHint);
    void destroy(Vk& vk);  // the device and the instance (everything else is gone by then)

    // The first memory type with `want` among `bits`, UINT32_MAX when none.
    uint32_t memoryType(uint32_t bits, VkMemoryPropertyFlags want) const;

private:
    core::Status createInstance(Vk& vk, bool validation);
    core::Status pickPhysicalDevice(Vk& vk, const std::string& deviceHint);
    core::Status checkDevice(Vk& vk);
    core::Status createDevice(Vk& vk);
};

}  // namespace lockstep::backend_vk
