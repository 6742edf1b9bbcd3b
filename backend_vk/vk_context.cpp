// backend_vk/vk_context.cpp — see vk_context.h. Set-up in the order Vulkan needs it.
#include "backend_vk/vk_context.h"

#include <cstdlib>
#include <cstring>
#include <iterator>

#include "backend_vk/vk_util.h"

namespace lockstep::backend_vk {

using core::Status;

namespace {

// Whether llvmpipe's generated code fuses multiply-adds: gallivm gives LLVM "+fma" when the CPU
// has it (lp_bld_misc.cpp), so the draw module's llvm.fmuladd in its viewport mapping is one
// rounding there. ff.vert's legacy points and the GS replay that (DeviceLimits::fusedViewport).
// Mesa's own override counts (u_cpu_detect.c, check_cpu_caps_override): GALLIUM_OVERRIDE_CPU_CAPS
// at sse .. sse4.1 clears AVX and with it FMA, which is how a CPU without FMA is simulated here
// (ctest conform.no-fma). GALLIUM_NOSSE and "nosse" probably leave llvmpipe's float arithmetic to x87 and
// its extended precision, which no replay here follows (in the one case measured it rounded as the
// fused form does).
bool cpuHasFma() {
#if defined(__x86_64__) || defined(__i386__)
    if (const char* caps = std::getenv("GALLIUM_OVERRIDE_CPU_CAPS"))
        for (const char* level : {"sse", "sse2", "sse3", "ssse3", "sse4.1"})
            if (!std::strcmp(caps, level)) return false;
    return __builtin_cpu_supports("fma");
#else
    return false;  // not measured on other CPUs: the unfused mapping
#endif
}

// The device extensions GL semantics need (checked, then enabled).
const char* const kRequired[] = {VK_EXT_PROVOKING_VERTEX_EXTENSION_NAME, VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME,
                                 VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME};

bool hasExtension(const std::vector<VkExtensionProperties>& list, const char* name) {
    for (const auto& e : list)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

// Best-practices messages that describe what Lockstep is, not a mistake in it. Each is the
// layer's note that an extension is meant for a special use; Lockstep is that use:
const char* const kExpectedAdvice[] = {
    // VK_EXT_provoking_vertex and VK_EXT_depth_clip_control "are intended to support OpenGL
    // emulation": Lockstep emulates GL 1.x (flat shading's last vertex, GL's [-1,1] depth range).
    "UNASSIGNED-BestPractices-vkCreateDevice-specialuse-extension-glemulation",
    // VK_EXT_line_rasterization "is intended for CAD/CAM": GL's lines are Bresenham lines, which
    // core Vulkan does not draw.
    "UNASSIGNED-BestPractices-vkCreateDevice-specialuse-extension-cadsupport",
    // VK_EXT_debug_utils "is intended for debugging": it is enabled only with --validation, to
    // receive these very messages.
    "UNASSIGNED-BestPractices-vkCreateInstance-specialuse-extension-debugging",
};

VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
                                             const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<VkContext*>(user);
    const bool serious = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
    // Info-level validation messages count only when they are real checks (a VUID), not the
    // layer's own status lines ("Khronos Validation Layer Active", shader cache notes).
    const char* id = data && data->pMessageIdName ? data->pMessageIdName : "";
    const std::string text = data && data->pMessage ? data->pMessage : "(no message)";
    const bool validation = (type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT) != 0 &&
                            severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT && std::strncmp(id, "VUID-", 5) == 0;
    // Best practices (VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT) and performance warnings
    // are advice: reported apart, never a failure; errors always are.
    const bool bestPractice = severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT &&
                              ((type & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) != 0 || std::strstr(id, "BestPractices") != nullptr);
    if (bestPractice) {
        bool expected = false;
        for (const char* e : kExpectedAdvice) expected |= std::strcmp(id, e) == 0;
        if (expected) ++self->expectedNotes;
        else self->advice.push_back(text);
    } else if (serious || validation) {
        self->messages.push_back(text);
    }
    return VK_FALSE;
}

}  // namespace

uint32_t VkContext::memoryType(uint32_t bits, VkMemoryPropertyFlags want) const {
    for (uint32_t i = 0; i < memProps.memoryTypeCount; ++i)
        if ((bits & (1u << i)) && (memProps.memoryTypes[i].propertyFlags & want) == want) return i;
    return UINT32_MAX;
}

Status VkContext::create(Vk& vk, bool validation, const std::string& deviceHint) {
    LOCKSTEP_TRY(vk.loadGlobal());
    LOCKSTEP_TRY(createInstance(vk, validation));
    LOCKSTEP_TRY(pickPhysicalDevice(vk, deviceHint));
    return createDevice(vk);
}

Status VkContext::createInstance(Vk& vk, bool validation) {
    // --- 1. instance: Vulkan 1.2 (1.1 at least), optional validation layer + debug messenger ---
    uint32_t instanceVersion = VK_API_VERSION_1_0;
    vk.EnumerateInstanceVersion(&instanceVersion);
    if (instanceVersion < VK_API_VERSION_1_1)
        return Status::error("backend_vk: the Vulkan loader only offers 1.0; Lockstep needs 1.1+");
    apiVersion = instanceVersion >= VK_API_VERSION_1_2 ? VK_API_VERSION_1_2 : VK_API_VERSION_1_1;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "lockstep";
    app.pEngineName = "lockstep";
    app.apiVersion = apiVersion;
    std::vector<const char*> layers, instanceExts;
    if (validation) {
        uint32_t n = 0;
        vk.EnumerateInstanceLayerProperties(&n, nullptr);
        std::vector<VkLayerProperties> avail(n);
        vk.EnumerateInstanceLayerProperties(&n, avail.data());
        bool found = false;
        for (auto& l : avail) found |= std::strcmp(l.layerName, "VK_LAYER_KHRONOS_validation") == 0;
        if (!found) return Status::error("backend_vk: validation requested but VK_LAYER_KHRONOS_validation is not installed");
        layers.push_back("VK_LAYER_KHRONOS_validation");
        instanceExts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    VkDebugUtilsMessengerCreateInfoEXT dbg{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    dbg.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                          VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    dbg.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                      VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    dbg.pfnUserCallback = &debugCallback;
    dbg.pUserData = this;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ici.pApplicationInfo = &app;
    ici.enabledLayerCount = uint32_t(layers.size());
    ici.ppEnabledLayerNames = layers.data();
    ici.enabledExtensionCount = uint32_t(instanceExts.size());
    ici.ppEnabledExtensionNames = instanceExts.data();
    if (validation) ici.pNext = &dbg;  // also reports instance creation/destruction
    VK_TRY(vk.CreateInstance(&ici, nullptr, &instance));
    LOCKSTEP_TRY(vk.loadInstance(instance, validation));
    if (validation) {
        VK_TRY(vk.CreateDebugUtilsMessengerEXT(instance, &dbg, nullptr, &messenger));
    }
    return {};
}

Status VkContext::pickPhysicalDevice(Vk& vk, const std::string& deviceHint) {
    // --- 2. physical device: deviceHint substring, else prefer llvmpipe (lavapipe), else the first ---
    uint32_t count = 0;
    VK_TRY(vk.EnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_TRY(vk.EnumeratePhysicalDevices(instance, &count, devices.data()));
    if (devices.empty()) return Status::error("backend_vk: no Vulkan physical device (is mesa-vulkan-drivers installed?)");
    const std::string hint = deviceHint.empty() ? "llvmpipe" : deviceHint;
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vk.GetPhysicalDeviceProperties(d, &p);
        if (std::string(p.deviceName).find(hint) != std::string::npos) { physical = d; break; }
    }
    if (!physical) {
        if (!deviceHint.empty()) return Status::error("backend_vk: no physical device matches hint '" + deviceHint + "'");
        physical = devices[0];
    }
    vk.GetPhysicalDeviceProperties(physical, &props);
    vk.GetPhysicalDeviceMemoryProperties(physical, &memProps);
    if (props.apiVersion < VK_API_VERSION_1_1) return Status::error(std::string("backend_vk: ") + props.deviceName + " is Vulkan 1.0; need 1.1+");
    if (apiVersion >= VK_API_VERSION_1_2 && props.apiVersion >= VK_API_VERSION_1_2) {
        VkPhysicalDeviceDriverProperties dp{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
        p2.pNext = &dp;
        vk.GetPhysicalDeviceProperties2(physical, &p2);
        driverName = dp.driverName;
        driverInfo = dp.driverInfo;
    }
    return {};
}

// What legacy GL needs of the device: provoking vertex LAST, depth clip control, Bresenham lines;
// large points, wide lines, non-solid fill, clip distances. Fills `limits`.
Status VkContext::checkDevice(Vk& vk) {
    uint32_t extCount = 0;
    vk.EnumerateDeviceExtensionProperties(physical, nullptr, &extCount, nullptr);
    std::vector<VkExtensionProperties> exts(extCount);
    vk.EnumerateDeviceExtensionProperties(physical, nullptr, &extCount, exts.data());
    for (const char* e : kRequired)
        if (!hasExtension(exts, e)) return Status::error(std::string("backend_vk: device ") + props.deviceName + " lacks " + e);

    VkPhysicalDeviceProvokingVertexFeaturesEXT pvF{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROVOKING_VERTEX_FEATURES_EXT};
    VkPhysicalDeviceDepthClipControlFeaturesEXT dccF{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_CONTROL_FEATURES_EXT};
    VkPhysicalDeviceLineRasterizationFeaturesEXT lrF{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT};
    pvF.pNext = &dccF;
    dccF.pNext = &lrF;
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    f2.pNext = &pvF;
    vk.GetPhysicalDeviceFeatures2(physical, &f2);
    if (!pvF.provokingVertexLast) return Status::error("backend_vk: VK_EXT_provoking_vertex without provokingVertexLast");
    if (!dccF.depthClipControl) return Status::error("backend_vk: VK_EXT_depth_clip_control without depthClipControl");
    if (!lrF.bresenhamLines) return Status::error("backend_vk: VK_EXT_line_rasterization without bresenhamLines");
    // Legacy GL state: glPointSize > 1, glLineWidth > 1, glPolygonMode GL_LINE / GL_POINT.
    if (!f2.features.largePoints) return Status::error(std::string("backend_vk: ") + props.deviceName + " lacks the largePoints feature (glPointSize)");
    if (!f2.features.wideLines) return Status::error(std::string("backend_vk: ") + props.deviceName + " lacks the wideLines feature (glLineWidth)");
    if (!f2.features.fillModeNonSolid) return Status::error(std::string("backend_vk: ") + props.deviceName + " lacks fillModeNonSolid (glPolygonMode)");
    if (!f2.features.shaderClipDistance) return Status::error(std::string("backend_vk: ") + props.deviceName + " lacks shaderClipDistance (wide lines at GL's viewport)");
    limits.maxViewport[0] = float(props.limits.maxViewportDimensions[0]);
    limits.maxViewport[1] = float(props.limits.maxViewportDimensions[1]);
    limits.viewportBounds[0] = props.limits.viewportBoundsRange[0];
    limits.viewportBounds[1] = props.limits.viewportBoundsRange[1];
    limits.maxPointSize = props.limits.pointSizeRange[1];
    limits.minLineWidth = props.limits.lineWidthRange[0];
    limits.maxLineWidth = props.limits.lineWidthRange[1];
    // Optional: glPolygonMode(GL_POINT) replays Mesa's clipper and unfilled stage in a geometry
    // shader that writes gl_PointSize and maps to the window in double, as the draw module's fused
    // mapping does (shaders/ff_clip_points.geom); without these features point mode is lavapipe's.
    limits.fusedViewport = cpuHasFma();
    limits.clipPointsShader = f2.features.geometryShader && f2.features.shaderTessellationAndGeometryPointSize && f2.features.shaderFloat64;
    // The same for glPolygonMode(GL_LINE) (RasterPass::clipLines), with depth clamping in place of
    // depth clipping: GL does not clip an edge again after the clipper, whose new vertices may lie
    // a rounding past the near or far plane.
    limits.clipLinesShader = limits.clipPointsShader && f2.features.depthClamp;
    // Optional: line stipple routes a fill pass through lavapipe's draw-module pipeline
    // (RasterPass::perVertexOffset); without it such passes are offset by the triangle setup.
    limits.perVertexOffset = lrF.stippledBresenhamLines == VK_TRUE;
    return {};
}

// The device with a graphics queue and those features on.
Status VkContext::createDevice(Vk& vk) {
    LOCKSTEP_TRY(checkDevice(vk));
    uint32_t qfCount = 0;
    vk.GetPhysicalDeviceQueueFamilyProperties(physical, &qfCount, nullptr);
    std::vector<VkQueueFamilyProperties> qfs(qfCount);
    vk.GetPhysicalDeviceQueueFamilyProperties(physical, &qfCount, qfs.data());
    queueFamily = UINT32_MAX;
    for (uint32_t i = 0; i < qfCount; ++i)
        if (qfs[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) { queueFamily = i; break; }
    if (queueFamily == UINT32_MAX) return Status::error(std::string("backend_vk: ") + props.deviceName + " has no graphics queue");

    VkPhysicalDeviceProvokingVertexFeaturesEXT pvOn{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROVOKING_VERTEX_FEATURES_EXT};
    VkPhysicalDeviceDepthClipControlFeaturesEXT dccOn{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_CONTROL_FEATURES_EXT};
    VkPhysicalDeviceLineRasterizationFeaturesEXT lrOn{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT};
    pvOn.provokingVertexLast = VK_TRUE;
    dccOn.depthClipControl = VK_TRUE;
    lrOn.bresenhamLines = VK_TRUE;
    lrOn.stippledBresenhamLines = limits.perVertexOffset ? VK_TRUE : VK_FALSE;
    pvOn.pNext = &dccOn;
    dccOn.pNext = &lrOn;
    VkPhysicalDeviceFeatures2 on{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    on.pNext = &pvOn;
    on.features.largePoints = VK_TRUE;
    on.features.wideLines = VK_TRUE;
    on.features.fillModeNonSolid = VK_TRUE;
    on.features.shaderClipDistance = VK_TRUE;
    on.features.geometryShader = limits.clipPointsShader ? VK_TRUE : VK_FALSE;
    on.features.shaderTessellationAndGeometryPointSize = limits.clipPointsShader ? VK_TRUE : VK_FALSE;
    on.features.shaderFloat64 = limits.clipPointsShader ? VK_TRUE : VK_FALSE;
    on.features.depthClamp = limits.clipLinesShader ? VK_TRUE : VK_FALSE;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = queueFamily;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    dci.pNext = &on;
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = uint32_t(std::size(kRequired));
    dci.ppEnabledExtensionNames = kRequired;
    VK_TRY(vk.CreateDevice(physical, &dci, nullptr, &device));
    LOCKSTEP_TRY(vk.loadDevice(device));
    vk.GetDeviceQueue(device, queueFamily, 0, &queue);

    // --- 4. formats: RGBA8 UNORM colour, D24S8 depth (GL_DEPTH24_STENCIL8's precision) ---
    VkFormatProperties fp;
    vk.GetPhysicalDeviceFormatProperties(physical, kColorFormat, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT))
        return Status::error("backend_vk: VK_FORMAT_R8G8B8A8_UNORM is not a blendable colour attachment");
    vk.GetPhysicalDeviceFormatProperties(physical, kDepthFormat, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
        return Status::error("backend_vk: VK_FORMAT_D24_UNORM_S8_UINT is not a depth attachment on this device");
    return {};
}

void VkContext::destroy(Vk& vk) {
    if (device) {
        vk.DestroyDevice(device, nullptr);
        device = VK_NULL_HANDLE;
    }
    if (messenger) {
        vk.DestroyDebugUtilsMessengerEXT(instance, messenger, nullptr);
        messenger = VK_NULL_HANDLE;
    }
    if (instance) vk.DestroyInstance(instance, nullptr);
    instance = VK_NULL_HANDLE;
}

}  // namespace lockstep::backend_vk
