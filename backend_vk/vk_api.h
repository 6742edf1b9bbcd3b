// backend_vk/vk_api.h — the one table every Vulkan call of backend_vk goes through, and its trace
// point (as backend_gl/gl_api.h is for GL).
//
// Only vkGetInstanceProcAddr is linked from the loader. Everything else is loaded into VkApi:
// global entry points first (loadGlobal), instance ones after vkCreateInstance (loadInstance),
// device ones through vkGetDeviceProcAddr after vkCreateDevice (loadDevice). Each is called
// through a wrapper of class Vk with the Vulkan name minus "vk" (vk.CreateBuffer(...)). With a
// core::Trace attached, each call appends one TraceCall: the call with its arguments, e.g.
//   vkCmdDrawIndexed(VkCommandBuffer#1, 36, 1, 0, 0, 0)
//   vkCreateBuffer(VkDevice#1, {size 1024, usage VERTEX_BUFFER}, null, &VkBuffer#4)
// and as result the VkResult and the handle it created ("VK_SUCCESS, VkBuffer#4"). Handles are
// named by type and order of creation, so traces are reproducible across runs; create-info
// structs print their fields that matter for teaching, other pointers print as {...}.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include <vulkan/vulkan.h>
// VK_KHR_xlib_surface without <X11/Xlib.h> (which #defines Status): Xlib's own typedefs.
typedef struct _XDisplay Display;
typedef unsigned long Window;
typedef unsigned long VisualID;
#include <vulkan/vulkan_xlib.h>

#include "core/status.h"
#include "core/trace.h"

namespace lockstep::backend_vk {

#define LOCKSTEP_VK_GLOBAL_FUNCS(X) X(EnumerateInstanceVersion) X(EnumerateInstanceLayerProperties) X(CreateInstance)
#define LOCKSTEP_VK_INSTANCE_FUNCS(X)                                                                   \
    X(DestroyInstance) X(EnumeratePhysicalDevices) X(GetPhysicalDeviceProperties)                      \
    X(GetPhysicalDeviceProperties2) X(GetPhysicalDeviceMemoryProperties) X(GetPhysicalDeviceFeatures2) \
    X(GetPhysicalDeviceQueueFamilyProperties) X(GetPhysicalDeviceFormatProperties)                      \
    X(EnumerateDeviceExtensionProperties) X(CreateDevice) X(GetDeviceProcAddr)
#define LOCKSTEP_VK_DEBUG_FUNCS(X) X(CreateDebugUtilsMessengerEXT) X(DestroyDebugUtilsMessengerEXT)
// Window-system entry points (the viewer's presenter, backend_vk/vk_swapchain): loaded when the
// instance / device has the extensions, null otherwise.
#define LOCKSTEP_VK_WSI_INSTANCE_FUNCS(X)                                                               \
    X(CreateXlibSurfaceKHR) X(DestroySurfaceKHR) X(GetPhysicalDeviceSurfaceSupportKHR)                 \
    X(GetPhysicalDeviceSurfaceCapabilitiesKHR) X(GetPhysicalDeviceSurfaceFormatsKHR)
#define LOCKSTEP_VK_WSI_DEVICE_FUNCS(X)                                                                 \
    X(CreateSwapchainKHR) X(DestroySwapchainKHR) X(GetSwapchainImagesKHR) X(AcquireNextImageKHR)       \
    X(QueuePresentKHR)
#define LOCKSTEP_VK_DEVICE_FUNCS(X)                                                                     \
    X(DestroyDevice) X(GetDeviceQueue) X(DeviceWaitIdle) X(QueueSubmit) X(CreateFence) X(DestroyFence) \
    X(ResetFences) X(WaitForFences) X(CreateCommandPool) X(DestroyCommandPool)                         \
    X(AllocateCommandBuffers) X(ResetCommandPool) X(BeginCommandBuffer) X(EndCommandBuffer)          \
    X(CreateBuffer) X(DestroyBuffer) X(GetBufferMemoryRequirements) X(BindBufferMemory)                \
    X(CreateImage) X(DestroyImage) X(GetImageMemoryRequirements) X(BindImageMemory)                    \
    X(CreateImageView) X(DestroyImageView) X(AllocateMemory) X(FreeMemory) X(MapMemory)                \
    X(CreateSampler) X(DestroySampler) X(CreateRenderPass) X(DestroyRenderPass)                        \
    X(CreateFramebuffer) X(DestroyFramebuffer) X(CreateShaderModule) X(DestroyShaderModule)            \
    X(CreateDescriptorSetLayout) X(DestroyDescriptorSetLayout) X(CreatePipelineLayout)                 \
    X(DestroyPipelineLayout) X(CreateDescriptorPool) X(DestroyDescriptorPool)                          \
    X(AllocateDescriptorSets) X(FreeDescriptorSets) X(UpdateDescriptorSets) X(CreateGraphicsPipelines) X(DestroyPipeline)    \
    X(CmdBeginRenderPass) X(CmdEndRenderPass) X(CmdBindPipeline) X(CmdBindDescriptorSets)              \
    X(CmdBindVertexBuffers) X(CmdBindIndexBuffer) X(CmdDrawIndexed) X(CmdSetViewport)                  \
    X(CmdSetScissor) X(CmdSetDepthBias) X(CmdPipelineBarrier) X(CmdCopyBufferToImage)                 \
    X(CmdCopyImageToBuffer) X(CmdClearColorImage) X(CreateSemaphore) X(DestroySemaphore)

#define LOCKSTEP_VK_ALL_FUNCS(X)                                                                        \
    LOCKSTEP_VK_GLOBAL_FUNCS(X) LOCKSTEP_VK_INSTANCE_FUNCS(X) LOCKSTEP_VK_DEBUG_FUNCS(X)               \
    LOCKSTEP_VK_WSI_INSTANCE_FUNCS(X) LOCKSTEP_VK_DEVICE_FUNCS(X) LOCKSTEP_VK_WSI_DEVICE_FUNCS(X)

struct VkApi {
#define LOCKSTEP_X(n) PFN_vk##n n = nullptr;
    LOCKSTEP_VK_ALL_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
};

// Names of the handle types the backend creates, for the trace.
template <typename T> struct VkHandleName { static constexpr const char* value = nullptr; };
#define LOCKSTEP_VK_HANDLES(X)                                                                          \
    X(Instance) X(PhysicalDevice) X(Device) X(Queue) X(CommandPool) X(CommandBuffer) X(Fence)          \
    X(RenderPass) X(DescriptorSetLayout) X(PipelineLayout) X(DescriptorPool) X(DescriptorSet)          \
    X(ShaderModule) X(Pipeline) X(Buffer) X(DeviceMemory) X(Image) X(ImageView) X(Framebuffer)        \
    X(Sampler) X(DebugUtilsMessengerEXT) X(SurfaceKHR) X(SwapchainKHR) X(Semaphore)
#define LOCKSTEP_X(n) template <> struct VkHandleName<Vk##n> { static constexpr const char* value = "Vk" #n; };
LOCKSTEP_VK_HANDLES(LOCKSTEP_X)
#undef LOCKSTEP_X

class Vk {
public:
    // Loads the global entry points through the loader's vkGetInstanceProcAddr.
    core::Status loadGlobal();
    // Instance entry points (and the debug-utils ones when `debugUtils`), after vkCreateInstance.
    core::Status loadInstance(VkInstance instance, bool debugUtils);
    // Device entry points through vkGetDeviceProcAddr, after vkCreateDevice.
    core::Status loadDevice(VkDevice device);

    void setTrace(core::Trace* t) { trace_ = t; }
    core::Trace* trace() const { return trace_; }

#define LOCKSTEP_X(n) template <typename... A> auto n(A... args) { return call("vk" #n, fns_.n, args...); }
    LOCKSTEP_VK_ALL_FUNCS(LOCKSTEP_X)
#undef LOCKSTEP_X
    bool hasDebugUtils() const { return fns_.CreateDebugUtilsMessengerEXT != nullptr; }
    bool hasSurface() const { return fns_.CreateXlibSurfaceKHR != nullptr && fns_.GetPhysicalDeviceSurfaceSupportKHR != nullptr; }
    bool hasSwapchain() const { return fns_.CreateSwapchainKHR != nullptr && fns_.QueuePresentKHR != nullptr; }

    // The trace name of a handle ("VkBuffer#4"), registering it when new.
    template <typename T> std::string handleName(T h) {
        if (h == VK_NULL_HANDLE) return "VK_NULL_HANDLE";
        const auto key = reinterpret_cast<std::uintptr_t>(h);
        auto it = names_.find(key);
        if (it != names_.end()) return it->second;
        const std::string n = std::string(VkHandleName<T>::value) + "#" + std::to_string(++counts_[VkHandleName<T>::value]);
        names_.emplace(key, n);
        return n;
    }

private:
    // --- argument formatting (vk_api.cpp has the struct overloads) ---
    template <typename T> std::string fmt(T v) {
        if constexpr (std::is_same_v<T, VkResult>) return resultText(v);
        else if constexpr (std::is_enum_v<T>) return std::to_string(static_cast<long long>(v));
        else if constexpr (std::is_same_v<T, float>) return numf(v);
        else if constexpr (std::is_floating_point_v<T>) return num(double(v));
        else if constexpr (std::is_integral_v<T>) return std::to_string(v);
        else if constexpr (VkHandleName<T>::value != nullptr) return handleName(v);
        else if constexpr (std::is_pointer_v<T>) return ptr(v);
        else return "?";
    }
    template <typename P> std::string ptr(P p) {
        using E = std::remove_cv_t<std::remove_pointer_t<P>>;
        if (p == nullptr) return "null";
        if constexpr (VkHandleName<E>::value != nullptr) return "&" + handleName(*p);  // created (out) or the first of an array (in)
        else if constexpr (std::is_void_v<E>) return "ptr";
        else if constexpr (std::is_pointer_v<E>) return "&ptr";
        else if constexpr (std::is_const_v<std::remove_pointer_t<P>>) return describe(p);
        else if constexpr (std::is_arithmetic_v<E>) return "&" + std::to_string(*p);  // a count (filled in)
        else return "&out";
    }
    std::string num(double v);
    std::string numf(float v);  // the shortest form that reads back to the same float
    std::string resultText(VkResult r);
    template <typename T> std::string describe(const T*) { return "{...}"; }
    std::string describe(const VkBufferCreateInfo* p);
    std::string describe(const VkImageCreateInfo* p);
    std::string describe(const VkMemoryAllocateInfo* p);
    std::string describe(const VkSubmitInfo* p);
    std::string describe(const VkViewport* p);
    std::string describe(const VkRect2D* p);
    std::string describe(const VkRenderPassBeginInfo* p);
    std::string describe(const VkGraphicsPipelineCreateInfo* p);
    std::string describe(const VkShaderModuleCreateInfo* p);
    std::string describe(const VkSamplerCreateInfo* p);
    std::string describe(const VkDeviceSize* p);
    std::string describe(const uint32_t* p);
    std::string describe(const char* p);

    // The handle an output parameter received (the last handle-pointer argument), for `result`.
    template <typename T> void created(std::string& out, T v) {
        if constexpr (std::is_pointer_v<T>) {
            using E = std::remove_pointer_t<T>;
            if constexpr (!std::is_const_v<E> && VkHandleName<E>::value != nullptr)
                if (v && *v != VK_NULL_HANDLE) out = handleName(*v);
        }
    }

    template <typename R, typename... P, typename... A>
    R call(const char* name, R(VKAPI_PTR* fn)(P...), A... args) {
        if constexpr (std::is_void_v<R>) {
            fn(P(args)...);
            if (trace_) {
                record(name, {fmt(P(args))...}, "", handleOut(P(args)...));
                if (name[2] == 'D' || name[2] == 'F') forgetSecond(name, P(args)...);  // vkDestroy* / vkFree*
            }
        } else {
            R r = fn(P(args)...);
            if (trace_) record(name, {fmt(P(args))...}, fmt(r), handleOut(P(args)...));
            return r;
        }
    }
    template <typename... P> std::string handleOut(P... args) {
        std::string out;
        (created(out, args), ...);
        return out;
    }
    // After vkDestroyX(device, handle) / vkFreeMemory(device, memory): a later handle with the
    // same value is a new object and gets a new name.
    template <typename P0, typename P1, typename... P> void forgetSecond(const char* name, P0, P1 h, P...) {
        if constexpr (VkHandleName<P1>::value != nullptr)
            if ((std::string(name).rfind("vkDestroy", 0) == 0 || std::string(name).rfind("vkFree", 0) == 0) && h != VK_NULL_HANDLE)
                names_.erase(reinterpret_cast<std::uintptr_t>(h));
    }
    template <typename P0> void forgetSecond(const char*, P0) {}
    void record(const char* name, std::vector<std::string> args, std::string result, std::string handle);

    VkApi fns_;
    core::Trace* trace_ = nullptr;
    std::map<std::uintptr_t, std::string> names_;
    std::map<std::string, int> counts_;
};

}  // namespace lockstep::backend_vk
