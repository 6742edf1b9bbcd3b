// backend_vk/vk_util.h — VK_TRY and small helpers shared by the Vulkan backend's files.
#pragma once
#include <string>

#include <vulkan/vulkan.h>

#include "core/status.h"

namespace lockstep::backend_vk {

const char* resultName(VkResult r);  // "VK_ERROR_OUT_OF_DEVICE_MEMORY", ...

// Status naming the failing call, the VkResult and where it happened.
inline core::Status vkError(const char* call, VkResult r, const char* file, int line) {
    return core::Status::error(std::string(file) + ":" + std::to_string(line) + ": " + call + " failed: " + resultName(r));
}

}  // namespace lockstep::backend_vk

// Evaluates a Vulkan call; on failure returns a Status naming the call and its VkResult.
#define VK_TRY(expr)                                                                                   \
    do {                                                                                               \
        VkResult vk_try_result_ = (expr);                                                              \
        if (vk_try_result_ != VK_SUCCESS)                                                              \
            return ::lockstep::backend_vk::vkError(#expr, vk_try_result_, __FILE__, __LINE__); \
    } while (0)

