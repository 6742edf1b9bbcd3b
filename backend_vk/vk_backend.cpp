// backend_vk/vk_backend.cpp — linear Vulkan set-up in commented phases, per-frame recording, readback.
#include "backend_vk/vk_backend.h"

#include <algorithm>
#include <cstring>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include <vulkan/vulkan.h>

#include "backend_vk/vk_topology.h"
#include "backend_vk/vk_util.h"
#include "core/ff_lighting.h"
#include "shaders/shaders.h"

namespace lockstep::backend_vk {

using core::Status;

namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D24_UNORM_S8_UINT;

// glClearDepth takes a double, which Mesa clamps and packs into D24 as lrint(z * 0xffffff)
// (util_pack_z); VkClearDepthStencilValue is a float, and float(0.3) packs one code higher. The
// float nearest to GL's code / 0xffffff is within a quarter code of it, so it packs to the same code.
float d24ClearDepth(double z) {
    z = std::clamp(z, 0.0, 1.0);
    return float(std::nearbyint(z * 16777215.0) / 16777215.0);
}
constexpr float kSamplerMaxLod = VK_LOD_CLAMP_NONE;  // GL's default GL_TEXTURE_MAX_LOD (1000)

struct Buffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr;
};

// A split quad / quad strip / polygon list with its own three corners per triangle, for the
// GL_LINE and GL_POINT passes that must honour GL's edge flags (ff.frag FF_EDGE_FLAGS).
struct EdgeFlagGeometry {
    Buffer positions, normals, colors, texcoords, corners, internal, indices;
    uint32_t count = 0;
};

struct MeshGpu {
    Buffer positions, normals, colors, texcoords;
    std::map<std::string, std::pair<Buffer, PrimitiveList>> lists;  // by splitKey(SplitRules)
    std::map<std::string, EdgeFlagGeometry> edgeFlagged;         // same key, built on first use
};

// Specialisation constants of ff.vert / ff.frag (the fixed-function state key), by slot.
enum SpecSlot : int {
    kSpecPositionForm, kSpecLit, kSpecNumLights, kSpecKind0, kSpecEye = kSpecKind0 + core::kFFMaxLights, kSpecTwoSide,
    kSpecLocalViewer, kSpecNormalize, kSpecRescale, kSpecShininessZero, kSpecVertexColor, kSpecTexMatrix, kSpecPointSize,
    kSpecPolygonPoints,
    kSpecVertexCount,  // slots above: ff.vert constant ids 0, 2, 3, ... 18, 21, 22, 23
    kSpecCurrentColor = kSpecVertexCount, kSpecAlphaFunc, kSpecTexEnv, kSpecEdgePass,
    kSpecCount         // ff.frag constant ids 30, 31, 32, 33
};
using SpecData = std::array<int32_t, kSpecCount>;

struct PipelineKey {
    Topology topology;
    core::CullMode cull;
    core::FrontFace frontFace;
    bool depthTest, depthMask;
    core::CompareFunc depthFunc;
    bool blend;
    core::BlendFactor src, dst;
    core::PolygonMode polygonMode;
    float lineWidth;
    bool depthBias;
    unsigned variant;  // shaders::FFVariant bits: which ff.vert / ff.frag modules
    SpecData spec;
    bool clipViewport = false;  // ff.vert's FF_CLIP_VIEWPORT module (wide lines under a widened viewport)
    auto tie() const { return std::tie(topology, cull, frontFace, depthTest, depthMask, depthFunc, blend, src, dst, polygonMode, lineWidth, depthBias, variant, spec, clipViewport); }
    bool operator<(const PipelineKey& o) const { return tie() < o.tie(); }
};

struct TextureGpu {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
};

// One sampler per filter/wrap combination: (min, mag, wrapS, wrapT).
using SamplerKey = std::tuple<core::Texture::Filter, core::Texture::Filter, core::Texture::Wrap, core::Texture::Wrap>;

VkFilter vkFilter(core::Texture::Filter f) { return f == core::Texture::Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

VkSamplerAddressMode vkWrap(core::Texture::Wrap w) {
    switch (w) {
    case core::Texture::Wrap::Repeat: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case core::Texture::Wrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case core::Texture::Wrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkPolygonMode vkPolygonMode(core::PolygonMode m) {
    switch (m) {
    case core::PolygonMode::Fill: return VK_POLYGON_MODE_FILL;
    case core::PolygonMode::Line: return VK_POLYGON_MODE_LINE;
    case core::PolygonMode::Point: return VK_POLYGON_MODE_POINT;
    }
    return VK_POLYGON_MODE_FILL;
}

VkCompareOp compareOp(core::CompareFunc f) {
    switch (f) {
    case core::CompareFunc::Never: return VK_COMPARE_OP_NEVER;
    case core::CompareFunc::Less: return VK_COMPARE_OP_LESS;
    case core::CompareFunc::Equal: return VK_COMPARE_OP_EQUAL;
    case core::CompareFunc::LessEqual: return VK_COMPARE_OP_LESS_OR_EQUAL;
    case core::CompareFunc::Greater: return VK_COMPARE_OP_GREATER;
    case core::CompareFunc::NotEqual: return VK_COMPARE_OP_NOT_EQUAL;
    case core::CompareFunc::GreaterEqual: return VK_COMPARE_OP_GREATER_OR_EQUAL;
    case core::CompareFunc::Always: return VK_COMPARE_OP_ALWAYS;
    }
    return VK_COMPARE_OP_ALWAYS;
}

VkBlendFactor blendFactor(core::BlendFactor f) {
    switch (f) {
    case core::BlendFactor::Zero: return VK_BLEND_FACTOR_ZERO;
    case core::BlendFactor::One: return VK_BLEND_FACTOR_ONE;
    case core::BlendFactor::SrcAlpha: return VK_BLEND_FACTOR_SRC_ALPHA;
    case core::BlendFactor::OneMinusSrcAlpha: return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    case core::BlendFactor::DstAlpha: return VK_BLEND_FACTOR_DST_ALPHA;
    case core::BlendFactor::OneMinusDstAlpha: return VK_BLEND_FACTOR_ONE_MINUS_DST_ALPHA;
    case core::BlendFactor::SrcColor: return VK_BLEND_FACTOR_SRC_COLOR;
    case core::BlendFactor::OneMinusSrcColor: return VK_BLEND_FACTOR_ONE_MINUS_SRC_COLOR;
    case core::BlendFactor::DstColor: return VK_BLEND_FACTOR_DST_COLOR;
    case core::BlendFactor::OneMinusDstColor: return VK_BLEND_FACTOR_ONE_MINUS_DST_COLOR;
    }
    return VK_BLEND_FACTOR_ONE;
}

VkPrimitiveTopology vkTopology(Topology t) {
    switch (t) {
    case Topology::PointList: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    case Topology::LineList: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    case Topology::LineStrip: return VK_PRIMITIVE_TOPOLOGY_LINE_STRIP;
    case Topology::TriangleList: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    case Topology::TriangleStrip: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
    case Topology::TriangleFan: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_FAN;
    }
    return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
}

VkCullModeFlags cullMode(core::CullMode c) {
    switch (c) {
    case core::CullMode::None: return VK_CULL_MODE_NONE;
    case core::CullMode::Front: return VK_CULL_MODE_FRONT_BIT;
    case core::CullMode::Back: return VK_CULL_MODE_BACK_BIT;
    case core::CullMode::FrontAndBack: return VK_CULL_MODE_FRONT_AND_BACK;
    }
    return VK_CULL_MODE_NONE;
}

bool hasExtension(const std::vector<VkExtensionProperties>& list, const char* name) {
    for (const auto& e : list)
        if (std::strcmp(e.extensionName, name) == 0) return true;
    return false;
}

}  // namespace

struct VkBackend::Impl {
    VkInstance instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties props{};
    VkPhysicalDeviceMemoryProperties memProps{};
    std::string driverName, driverInfo;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool commandPool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;      // draw(): the frame
    VkCommandBuffer readCmd = VK_NULL_HANDLE;  // readback(): image -> buffer copies
    VkCommandBuffer uploadCmd = VK_NULL_HANDLE;  // texture uploads
    VkFence fence = VK_NULL_HANDLE;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    VkDescriptorPool descriptorPool = VK_NULL_HANDLE;
    VkDescriptorSet descriptorSet = VK_NULL_HANDLE;
    VkDescriptorSetLayout textureSetLayout = VK_NULL_HANDLE;  // set 1: the combined image sampler
    std::vector<VkDescriptorPool> texturePools;               // 64 sets each, added when full
    uint32_t texturePoolUsed = 0;
    float maxPointSize = 1.0f, minLineWidth = 1.0f, maxLineWidth = 1.0f;
    VkShaderModule vert[shaders::kFFVariantCount] = {}, frag[shaders::kFFVariantCount] = {};  // by FFVariant bits
    VkShaderModule vertClip[shaders::kFFClipVariantCount] = {};                              // FF_CLIP_VIEWPORT
    float maxViewport[2] = {0, 0}, viewportBounds[2] = {0, 0};
    int positionForm = 0;  // ff.vert specialisation constant 0

    // target, recreated on size change
    int width = 0, height = 0;
    VkImage colorImage = VK_NULL_HANDLE, depthImage = VK_NULL_HANDLE;
    VkDeviceMemory colorMemory = VK_NULL_HANDLE, depthMemory = VK_NULL_HANDLE;
    VkImageView colorView = VK_NULL_HANDLE, depthView = VK_NULL_HANDLE;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    Buffer colorReadback, depthReadback;
    bool haveFrame = false;

    Buffer uniforms;  // per-draw FFUniforms at aligned offsets
    VkDeviceSize uniformStride = 0;

    std::unordered_map<core::MeshId, MeshGpu> meshes;
    std::map<PipelineKey, VkPipeline> pipelines;
    std::unordered_map<std::uint64_t, TextureGpu> textures;  // by core::Texture::id (0: see tempTextures)
    std::vector<TextureGpu> tempTextures;                    // textures without an id, freed after the next wait
    std::map<SamplerKey, VkSampler> samplers;
    std::map<std::pair<VkImageView, VkSampler>, VkDescriptorSet> textureSets;
    TextureGpu dummyTexture;                                 // bound for untextured draws (1x1 white)

    std::vector<std::string> messages;
    core::Trace* trace = nullptr;

    void log(const std::string& line) { if (trace) trace->add(line); }

    ~Impl() { destroy(); }

    uint32_t memoryType(uint32_t bits, VkMemoryPropertyFlags want) const {
        for (uint32_t i = 0; i < memProps.memoryTypeCount; ++i)
            if ((bits & (1u << i)) && (memProps.memoryTypes[i].propertyFlags & want) == want) return i;
        return UINT32_MAX;
    }

    Status createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, Buffer& b, const char* what) {
        destroyBuffer(b);
        VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        bi.size = std::max<VkDeviceSize>(size, 16);
        bi.usage = usage;
        bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
        VK_TRY(vkCreateBuffer(device, &bi, nullptr, &b.buffer));
        VkMemoryRequirements req;
        vkGetBufferMemoryRequirements(device, b.buffer, &req);
        VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        ai.allocationSize = req.size;
        ai.memoryTypeIndex = memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
        if (ai.memoryTypeIndex == UINT32_MAX)
            return Status::error(std::string("backend_vk: no host-visible coherent memory for ") + what);
        VK_TRY(vkAllocateMemory(device, &ai, nullptr, &b.memory));
        VK_TRY(vkBindBufferMemory(device, b.buffer, b.memory, 0));
        VK_TRY(vkMapMemory(device, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped));
        b.size = bi.size;
        return {};
    }

    // Submits one recorded command buffer and waits for it on the backend's fence. `trace`: the
    // suffix for the two traced calls ("" or " [readback]"), or nullptr for untraced work.
    Status submitAndWait(VkCommandBuffer c, const char* trace) {
        VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        si.commandBufferCount = 1;
        si.pCommandBuffers = &c;
        VK_TRY(vkResetFences(device, 1, &fence));
        VK_TRY(vkQueueSubmit(queue, 1, &si, fence));
        if (trace) log(std::string("vkQueueSubmit(1 command buffer, fence)") + trace);
        VK_TRY(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
        if (trace) log(std::string("vkWaitForFences(fence)") + trace);
        return {};
    }

    template <typename T>
    Status uploadArray(const std::vector<T>& data, VkBufferUsageFlags usage, Buffer& b, const char* what) {
        LOCKSTEP_TRY(createBuffer(VkDeviceSize(data.size() * sizeof(T)), usage, b, what));
        if (!data.empty()) std::memcpy(b.mapped, data.data(), data.size() * sizeof(T));
        return {};
    }

    void destroyBuffer(Buffer& b) {
        if (!device) return;
        if (b.buffer) vkDestroyBuffer(device, b.buffer, nullptr);
        if (b.memory) vkFreeMemory(device, b.memory, nullptr);
        b = Buffer{};
    }

    void destroyTexture(TextureGpu& t) {
        if (!device) return;
        if (t.view) vkDestroyImageView(device, t.view, nullptr);
        if (t.image) vkDestroyImage(device, t.image, nullptr);
        if (t.memory) vkFreeMemory(device, t.memory, nullptr);
        t = TextureGpu{};
    }

    void destroyTarget() {
        if (!device) return;
        if (framebuffer) vkDestroyFramebuffer(device, framebuffer, nullptr);
        if (colorView) vkDestroyImageView(device, colorView, nullptr);
        if (depthView) vkDestroyImageView(device, depthView, nullptr);
        if (colorImage) vkDestroyImage(device, colorImage, nullptr);
        if (depthImage) vkDestroyImage(device, depthImage, nullptr);
        if (colorMemory) vkFreeMemory(device, colorMemory, nullptr);
        if (depthMemory) vkFreeMemory(device, depthMemory, nullptr);
        destroyBuffer(colorReadback);
        destroyBuffer(depthReadback);
        framebuffer = VK_NULL_HANDLE; colorView = depthView = VK_NULL_HANDLE; colorImage = depthImage = VK_NULL_HANDLE;
        colorMemory = depthMemory = VK_NULL_HANDLE;
        width = height = 0;
        haveFrame = false;
    }

    void destroy() {
        if (device) {
            vkDeviceWaitIdle(device);
            for (auto& [key, p] : pipelines) vkDestroyPipeline(device, p, nullptr);
            pipelines.clear();
            for (auto& [id, m] : meshes) {
                destroyBuffer(m.positions); destroyBuffer(m.normals); destroyBuffer(m.colors); destroyBuffer(m.texcoords);
                for (auto& [k, l] : m.lists) destroyBuffer(l.first);
                for (auto& [k, e] : m.edgeFlagged)
                    for (Buffer* b : {&e.positions, &e.normals, &e.colors, &e.texcoords, &e.corners, &e.internal, &e.indices}) destroyBuffer(*b);
            }
            meshes.clear();
            destroyBuffer(uniforms);
            destroyTarget();
            for (auto& [id, t] : textures) destroyTexture(t);
            textures.clear();
            for (TextureGpu& t : tempTextures) destroyTexture(t);
            tempTextures.clear();
            destroyTexture(dummyTexture);
            for (auto& [k, smp] : samplers) vkDestroySampler(device, smp, nullptr);
            samplers.clear();
            for (VkDescriptorPool pool : texturePools) vkDestroyDescriptorPool(device, pool, nullptr);
            texturePools.clear();
            if (textureSetLayout) vkDestroyDescriptorSetLayout(device, textureSetLayout, nullptr);
            for (VkShaderModule m : vert) if (m) vkDestroyShaderModule(device, m, nullptr);
            for (VkShaderModule m : frag) if (m) vkDestroyShaderModule(device, m, nullptr);
            for (VkShaderModule m : vertClip) if (m) vkDestroyShaderModule(device, m, nullptr);
            if (descriptorPool) vkDestroyDescriptorPool(device, descriptorPool, nullptr);
            if (pipelineLayout) vkDestroyPipelineLayout(device, pipelineLayout, nullptr);
            if (setLayout) vkDestroyDescriptorSetLayout(device, setLayout, nullptr);
            if (renderPass) vkDestroyRenderPass(device, renderPass, nullptr);
            if (fence) vkDestroyFence(device, fence, nullptr);
            if (commandPool) vkDestroyCommandPool(device, commandPool, nullptr);
            vkDestroyDevice(device, nullptr);
            device = VK_NULL_HANDLE;
        }
        if (messenger) {
            auto destroyMessenger = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
                vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
            if (destroyMessenger) destroyMessenger(instance, messenger, nullptr);
            messenger = VK_NULL_HANDLE;
        }
        if (instance) vkDestroyInstance(instance, nullptr);
        instance = VK_NULL_HANDLE;
    }

    static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                        VkDebugUtilsMessageTypeFlagsEXT type,
                                                        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
        auto* self = static_cast<Impl*>(user);
        const bool serious = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
        // Info-level validation messages count only when they are real checks (a VUID), not the
        // layer's own status lines ("Khronos Validation Layer Active", shader cache notes).
        const char* id = data && data->pMessageIdName ? data->pMessageIdName : "";
        const bool validation = (type & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT) != 0 &&
                                severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT && std::strncmp(id, "VUID-", 5) == 0;
        if (serious || validation) self->messages.push_back(data && data->pMessage ? data->pMessage : "(no message)");
        return VK_FALSE;
    }

    Status init(const VkOptions& opt);
    Status ensureTarget(int w, int h);
    Status ensureMesh(const core::Mesh& mesh, const SplitRules& rules, MeshGpu*& gpu, const std::pair<Buffer, PrimitiveList>*& list);
    Status ensureEdgeFlagged(const core::Mesh& mesh, const SplitRules& rules, MeshGpu& gpu, const PrimitiveList& list, const EdgeFlagGeometry*& out);
    Status pipeline(const PipelineKey& key, VkPipeline& out);
    Status uploadTexture(int w, int h, const std::uint8_t* rgba, TextureGpu& out);
    Status textureSet(const core::Draw* d, VkDescriptorSet& out);
    Status drawFrame(const core::Frame& frame);
    Status readback(core::Image& out);
};

// ---------------------------------------------------------------------------------------------
Status VkBackend::Impl::init(const VkOptions& opt) {
    // --- 1. instance: Vulkan 1.2 (1.1 at least), optional validation layer + debug messenger ---
    uint32_t instanceVersion = VK_API_VERSION_1_0;
    vkEnumerateInstanceVersion(&instanceVersion);
    if (instanceVersion < VK_API_VERSION_1_1)
        return Status::error("backend_vk: the Vulkan loader only offers 1.0; Lockstep needs 1.1+");
    const uint32_t apiVersion = instanceVersion >= VK_API_VERSION_1_2 ? VK_API_VERSION_1_2 : VK_API_VERSION_1_1;
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "lockstep";
    app.pEngineName = "lockstep";
    app.apiVersion = apiVersion;
    std::vector<const char*> layers, instanceExts;
    if (opt.validation) {
        uint32_t n = 0;
        vkEnumerateInstanceLayerProperties(&n, nullptr);
        std::vector<VkLayerProperties> avail(n);
        vkEnumerateInstanceLayerProperties(&n, avail.data());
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
    dbg.pfnUserCallback = &Impl::debugCallback;
    dbg.pUserData = this;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ici.pApplicationInfo = &app;
    ici.enabledLayerCount = uint32_t(layers.size());
    ici.ppEnabledLayerNames = layers.data();
    ici.enabledExtensionCount = uint32_t(instanceExts.size());
    ici.ppEnabledExtensionNames = instanceExts.data();
    if (opt.validation) ici.pNext = &dbg;  // also reports instance creation/destruction
    VK_TRY(vkCreateInstance(&ici, nullptr, &instance));
    if (opt.validation) {
        auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
        if (!createMessenger) return Status::error("backend_vk: vkCreateDebugUtilsMessengerEXT not found");
        VK_TRY(createMessenger(instance, &dbg, nullptr, &messenger));
    }

    // --- 2. physical device: deviceHint substring, else prefer llvmpipe (lavapipe), else the first ---
    uint32_t count = 0;
    VK_TRY(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_TRY(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    if (devices.empty()) return Status::error("backend_vk: no Vulkan physical device (is mesa-vulkan-drivers installed?)");
    const std::string hint = opt.deviceHint.empty() ? "llvmpipe" : opt.deviceHint;
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        if (std::string(p.deviceName).find(hint) != std::string::npos) { physical = d; break; }
    }
    if (!physical) {
        if (!opt.deviceHint.empty()) return Status::error("backend_vk: no physical device matches hint '" + opt.deviceHint + "'");
        physical = devices[0];
    }
    vkGetPhysicalDeviceProperties(physical, &props);
    vkGetPhysicalDeviceMemoryProperties(physical, &memProps);
    if (props.apiVersion < VK_API_VERSION_1_1) return Status::error(std::string("backend_vk: ") + props.deviceName + " is Vulkan 1.0; need 1.1+");
    if (apiVersion >= VK_API_VERSION_1_2 && props.apiVersion >= VK_API_VERSION_1_2) {
        VkPhysicalDeviceDriverProperties dp{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
        VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
        p2.pNext = &dp;
        vkGetPhysicalDeviceProperties2(physical, &p2);
        driverName = dp.driverName;
        driverInfo = dp.driverInfo;
    }

    // --- 3. device: graphics queue; provoking vertex LAST, depth clip control, Bresenham lines;
    //        large points, wide lines, non-solid fill ---
    uint32_t extCount = 0;
    vkEnumerateDeviceExtensionProperties(physical, nullptr, &extCount, nullptr);
    std::vector<VkExtensionProperties> exts(extCount);
    vkEnumerateDeviceExtensionProperties(physical, nullptr, &extCount, exts.data());
    const char* required[] = {VK_EXT_PROVOKING_VERTEX_EXTENSION_NAME, VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME,
                              VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME};
    for (const char* e : required)
        if (!hasExtension(exts, e)) return Status::error(std::string("backend_vk: device ") + props.deviceName + " lacks " + e);

    VkPhysicalDeviceProvokingVertexFeaturesEXT pvF{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROVOKING_VERTEX_FEATURES_EXT};
    VkPhysicalDeviceDepthClipControlFeaturesEXT dccF{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_CLIP_CONTROL_FEATURES_EXT};
    VkPhysicalDeviceLineRasterizationFeaturesEXT lrF{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_LINE_RASTERIZATION_FEATURES_EXT};
    pvF.pNext = &dccF;
    dccF.pNext = &lrF;
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    f2.pNext = &pvF;
    vkGetPhysicalDeviceFeatures2(physical, &f2);
    if (!pvF.provokingVertexLast) return Status::error("backend_vk: VK_EXT_provoking_vertex without provokingVertexLast");
    if (!dccF.depthClipControl) return Status::error("backend_vk: VK_EXT_depth_clip_control without depthClipControl");
    if (!lrF.bresenhamLines) return Status::error("backend_vk: VK_EXT_line_rasterization without bresenhamLines");
    // Legacy GL state: glPointSize > 1, glLineWidth > 1, glPolygonMode GL_LINE / GL_POINT.
    if (!f2.features.largePoints) return Status::error(std::string("backend_vk: ") + props.deviceName + " lacks the largePoints feature (glPointSize)");
    if (!f2.features.wideLines) return Status::error(std::string("backend_vk: ") + props.deviceName + " lacks the wideLines feature (glLineWidth)");
    if (!f2.features.fillModeNonSolid) return Status::error(std::string("backend_vk: ") + props.deviceName + " lacks fillModeNonSolid (glPolygonMode)");
    if (!f2.features.shaderClipDistance) return Status::error(std::string("backend_vk: ") + props.deviceName + " lacks shaderClipDistance (wide lines at GL's viewport)");
    maxViewport[0] = float(props.limits.maxViewportDimensions[0]);
    maxViewport[1] = float(props.limits.maxViewportDimensions[1]);
    viewportBounds[0] = props.limits.viewportBoundsRange[0];
    viewportBounds[1] = props.limits.viewportBoundsRange[1];
    maxPointSize = props.limits.pointSizeRange[1];
    minLineWidth = props.limits.lineWidthRange[0];
    maxLineWidth = props.limits.lineWidthRange[1];

    uint32_t qfCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &qfCount, nullptr);
    std::vector<VkQueueFamilyProperties> qfs(qfCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &qfCount, qfs.data());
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
    pvOn.pNext = &dccOn;
    dccOn.pNext = &lrOn;
    VkPhysicalDeviceFeatures2 on{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    on.pNext = &pvOn;
    on.features.largePoints = VK_TRUE;
    on.features.wideLines = VK_TRUE;
    on.features.fillModeNonSolid = VK_TRUE;
    on.features.shaderClipDistance = VK_TRUE;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = queueFamily;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    dci.pNext = &on;
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = uint32_t(std::size(required));
    dci.ppEnabledExtensionNames = required;
    VK_TRY(vkCreateDevice(physical, &dci, nullptr, &device));
    vkGetDeviceQueue(device, queueFamily, 0, &queue);

    // --- 4. formats: RGBA8 UNORM colour, D24S8 depth (GL_DEPTH24_STENCIL8's precision) ---
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(physical, kColorFormat, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT))
        return Status::error("backend_vk: VK_FORMAT_R8G8B8A8_UNORM is not a blendable colour attachment");
    vkGetPhysicalDeviceFormatProperties(physical, kDepthFormat, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
        return Status::error("backend_vk: VK_FORMAT_D24_UNORM_S8_UINT is not a depth attachment on this device");

    // --- 5. command pool, command buffers (frame, readback, uploads), fence ---
    VkCommandPoolCreateInfo cpi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    cpi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    cpi.queueFamilyIndex = queueFamily;
    VK_TRY(vkCreateCommandPool(device, &cpi, nullptr, &commandPool));
    VkCommandBufferAllocateInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    cbi.commandPool = commandPool;
    cbi.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    cbi.commandBufferCount = 1;
    VK_TRY(vkAllocateCommandBuffers(device, &cbi, &cmd));
    VK_TRY(vkAllocateCommandBuffers(device, &cbi, &readCmd));
    VK_TRY(vkAllocateCommandBuffers(device, &cbi, &uploadCmd));
    VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VK_TRY(vkCreateFence(device, &fci, nullptr, &fence));

    // --- 6. render pass: clear colour + depth, store both, end in transfer-source layout ---
    VkAttachmentDescription att[2]{};
    att[0].format = kColorFormat;
    att[0].samples = VK_SAMPLE_COUNT_1_BIT;
    att[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    att[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    att[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    att[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    att[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    att[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    att[1] = att[0];
    att[1].format = kDepthFormat;
    att[1].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    att[1].stencilStoreOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription sub{};
    sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    sub.colorAttachmentCount = 1;
    sub.pColorAttachments = &colorRef;
    sub.pDepthStencilAttachment = &depthRef;
    VkSubpassDependency deps[2]{};
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    deps[0].srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT;
    deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                            VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT;
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    rpi.attachmentCount = 2;
    rpi.pAttachments = att;
    rpi.subpassCount = 1;
    rpi.pSubpasses = &sub;
    rpi.dependencyCount = 2;
    rpi.pDependencies = deps;
    VK_TRY(vkCreateRenderPass(device, &rpi, nullptr, &renderPass));

    // --- 7. descriptors: set 0 one dynamic uniform buffer (FFUniforms per draw), set 1 the texture
    //        (a combined image sampler per texture and sampler), shaders ---
    VkDescriptorSetLayoutBinding bind{};
    bind.binding = 0;
    bind.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    bind.descriptorCount = 1;
    bind.stageFlags = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    VkDescriptorSetLayoutCreateInfo dsl{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    dsl.bindingCount = 1;
    dsl.pBindings = &bind;
    VK_TRY(vkCreateDescriptorSetLayout(device, &dsl, nullptr, &setLayout));
    VkDescriptorSetLayoutBinding texBind{};
    texBind.binding = 0;
    texBind.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    texBind.descriptorCount = 1;
    texBind.stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT;
    dsl.pBindings = &texBind;
    VK_TRY(vkCreateDescriptorSetLayout(device, &dsl, nullptr, &textureSetLayout));
    const VkDescriptorSetLayout setLayouts[2] = {setLayout, textureSetLayout};
    VkPipelineLayoutCreateInfo pli{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    pli.setLayoutCount = 2;
    pli.pSetLayouts = setLayouts;
    VK_TRY(vkCreatePipelineLayout(device, &pli, nullptr, &pipelineLayout));
    VkDescriptorPoolSize ps{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1};
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.maxSets = 1;
    dpi.poolSizeCount = 1;
    dpi.pPoolSizes = &ps;
    VK_TRY(vkCreateDescriptorPool(device, &dpi, nullptr, &descriptorPool));
    VkDescriptorSetAllocateInfo dsa{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dsa.descriptorPool = descriptorPool;
    dsa.descriptorSetCount = 1;
    dsa.pSetLayouts = &setLayout;
    VK_TRY(vkAllocateDescriptorSets(device, &dsa, &descriptorSet));
    const VkDeviceSize align = std::max<VkDeviceSize>(props.limits.minUniformBufferOffsetAlignment, 16);
    uniformStride = (sizeof(core::FFUniforms) + align - 1) / align * align;

    auto module = [&](shaders::SpirvBlob blob, VkShaderModule& out) -> Status {
        VkShaderModuleCreateInfo smi{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        smi.codeSize = blob.bytes();
        smi.pCode = blob.words;
        VK_TRY(vkCreateShaderModule(device, &smi, nullptr, &out));
        return {};
    };
    for (unsigned v = 0; v < shaders::kFFVariantCount; ++v) {
        LOCKSTEP_TRY(module(shaders::ffVertSpirv(v), vert[v]));
        LOCKSTEP_TRY(module(shaders::ffFragSpirv(v), frag[v]));
    }
    for (unsigned v = 0; v < shaders::kFFClipVariantCount; ++v) LOCKSTEP_TRY(module(shaders::ffVertClipSpirv(v), vertClip[v]));
    if (const char* env = std::getenv("LOCKSTEP_VK_POSITION_FORM")) positionForm = std::atoi(env);  // experiments only
    const std::uint8_t white[4] = {255, 255, 255, 255};
    LOCKSTEP_TRY(uploadTexture(1, 1, white, dummyTexture));
    return {};
}

// ---------------------------------------------------------------------------------------------
Status VkBackend::Impl::ensureTarget(int w, int h) {
    if (w == width && h == height && colorImage) return {};
    if (w <= 0 || h <= 0) return Status::error("backend_vk: frame size " + std::to_string(w) + "x" + std::to_string(h) + " is empty");
    vkDeviceWaitIdle(device);
    destroyTarget();
    // --- 8. offscreen target: colour + depth images, views, framebuffer, readback buffers ---
    auto image = [&](VkFormat fmt, VkImageUsageFlags usage, VkImageAspectFlags aspect, VkImage& img, VkDeviceMemory& mem,
                     VkImageView& view) -> Status {
        VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
        ii.imageType = VK_IMAGE_TYPE_2D;
        ii.format = fmt;
        ii.extent = {uint32_t(w), uint32_t(h), 1};
        ii.mipLevels = 1;
        ii.arrayLayers = 1;
        ii.samples = VK_SAMPLE_COUNT_1_BIT;
        ii.tiling = VK_IMAGE_TILING_OPTIMAL;
        ii.usage = usage | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        ii.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        VK_TRY(vkCreateImage(device, &ii, nullptr, &img));
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device, img, &req);
        VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        ai.allocationSize = req.size;
        ai.memoryTypeIndex = memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
        if (ai.memoryTypeIndex == UINT32_MAX) ai.memoryTypeIndex = memoryType(req.memoryTypeBits, 0);
        VK_TRY(vkAllocateMemory(device, &ai, nullptr, &mem));
        VK_TRY(vkBindImageMemory(device, img, mem, 0));
        VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vi.image = img;
        vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
        vi.format = fmt;
        vi.subresourceRange = {aspect, 0, 1, 0, 1};
        VK_TRY(vkCreateImageView(device, &vi, nullptr, &view));
        return {};
    };
    LOCKSTEP_TRY(image(kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, VK_IMAGE_ASPECT_COLOR_BIT, colorImage, colorMemory, colorView));
    LOCKSTEP_TRY(image(kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                       VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT, depthImage, depthMemory, depthView));
    VkImageView views[2] = {colorView, depthView};
    VkFramebufferCreateInfo fbi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fbi.renderPass = renderPass;
    fbi.attachmentCount = 2;
    fbi.pAttachments = views;
    fbi.width = uint32_t(w);
    fbi.height = uint32_t(h);
    fbi.layers = 1;
    VK_TRY(vkCreateFramebuffer(device, &fbi, nullptr, &framebuffer));
    const VkDeviceSize pixels = VkDeviceSize(w) * VkDeviceSize(h);
    LOCKSTEP_TRY(createBuffer(pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, colorReadback, "colour readback"));
    LOCKSTEP_TRY(createBuffer(pixels * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, depthReadback, "depth readback"));
    width = w;
    height = h;
    return {};
}

// The cache key of one way of splitting a mesh's primitives.
static std::string splitKey(const SplitRules& r) {
    std::string k = {r.flat ? 'f' : 's', r.indexedPath ? 'i' : 'n', r.asList ? 'l' : 'p'};
    for (bool c : r.pipelineChunks) k += c ? '1' : '0';
    return k;
}

Status VkBackend::Impl::ensureMesh(const core::Mesh& mesh, const SplitRules& rules, MeshGpu*& gpu,
                                   const std::pair<Buffer, PrimitiveList>*& list) {
    auto it = meshes.find(mesh.id);
    if (it == meshes.end()) {
        const std::size_t n = mesh.positions.size();
        if (!mesh.normals.empty() && mesh.normals.size() != n)
            return Status::error("backend_vk: mesh '" + mesh.name + "' has " + std::to_string(mesh.normals.size()) + " normals for " + std::to_string(n) + " positions");
        if (!mesh.colors.empty() && mesh.colors.size() != n)
            return Status::error("backend_vk: mesh '" + mesh.name + "' has " + std::to_string(mesh.colors.size()) + " colours for " + std::to_string(n) + " positions");
        if (!mesh.texcoords.empty() && mesh.texcoords.size() != n)
            return Status::error("backend_vk: mesh '" + mesh.name + "' has " + std::to_string(mesh.texcoords.size()) + " texcoords for " + std::to_string(n) + " positions");
        for (std::uint32_t i : mesh.indices)
            if (i >= n) return Status::error("backend_vk: mesh '" + mesh.name + "' index " + std::to_string(i) + " out of range");
        MeshGpu m;
        // Missing arrays take GL's current values: normal (0,0,1), texcoord (0,0) (backend_gl sets
        // it for textured draws); colours are then ignored by the shader.
        std::vector<glm::vec3> normals = mesh.normals.empty() ? std::vector<glm::vec3>(n, glm::vec3(0, 0, 1)) : mesh.normals;
        std::vector<glm::vec4> colors = mesh.colors.empty() ? std::vector<glm::vec4>(n, glm::vec4(1.0f)) : mesh.colors;
        std::vector<glm::vec2> texcoords = mesh.texcoords.empty() ? std::vector<glm::vec2>(n, glm::vec2(0.0f)) : mesh.texcoords;
        LOCKSTEP_TRY(uploadArray(mesh.positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.positions, "positions"));
        LOCKSTEP_TRY(uploadArray(normals, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.normals, "normals"));
        LOCKSTEP_TRY(uploadArray(colors, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.colors, "colours"));
        LOCKSTEP_TRY(uploadArray(texcoords, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, m.texcoords, "texcoords"));
        it = meshes.emplace(mesh.id, std::move(m)).first;
    }
    gpu = &it->second;
    const std::string key = splitKey(rules);
    auto lit = gpu->lists.find(key);
    if (lit == gpu->lists.end()) {
        std::pair<Buffer, PrimitiveList> entry;
        entry.second = convertPrimitives(mesh, rules);
        LOCKSTEP_TRY(uploadArray(entry.second.indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, entry.first, "indices"));
        lit = gpu->lists.emplace(key, std::move(entry)).first;
    }
    list = &lit->second;
    return {};
}

// Every triangle of `list` with three corners of its own (the mesh's attributes copied), a one-hot
// corner coordinate and the triangle's internal-edge mask on each corner, drawn 0, 1, 2, ...
Status VkBackend::Impl::ensureEdgeFlagged(const core::Mesh& mesh, const SplitRules& rules, MeshGpu& gpu, const PrimitiveList& list,
                                          const EdgeFlagGeometry*& out) {
    const std::string key = splitKey(rules);
    if (auto it = gpu.edgeFlagged.find(key); it != gpu.edgeFlagged.end()) { out = &it->second; return {}; }
    const std::size_t corners = list.indices.size();
    std::vector<glm::vec4> positions(corners), colors(corners, glm::vec4(1.0f));
    std::vector<glm::vec3> normals(corners, glm::vec3(0, 0, 1)), corner(corners);
    std::vector<glm::vec2> texcoords(corners, glm::vec2(0.0f));
    std::vector<uint32_t> internal(corners), indices(corners);
    for (std::size_t c = 0; c < corners; ++c) {
        const uint32_t v = list.indices[c];
        positions[c] = mesh.positions[v];
        if (!mesh.normals.empty()) normals[c] = mesh.normals[v];
        if (!mesh.colors.empty()) colors[c] = mesh.colors[v];
        if (!mesh.texcoords.empty()) texcoords[c] = mesh.texcoords[v];
        corner[c] = glm::vec3(0.0f);
        corner[c][int(c % 3)] = 1.0f;
        internal[c] = list.internalEdges[c / 3];
        indices[c] = uint32_t(c);
    }
    EdgeFlagGeometry g;
    LOCKSTEP_TRY(uploadArray(positions, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.positions, "positions (edge flags)"));
    LOCKSTEP_TRY(uploadArray(normals, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.normals, "normals (edge flags)"));
    LOCKSTEP_TRY(uploadArray(colors, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.colors, "colours (edge flags)"));
    LOCKSTEP_TRY(uploadArray(texcoords, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.texcoords, "texcoords (edge flags)"));
    LOCKSTEP_TRY(uploadArray(corner, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.corners, "corners (edge flags)"));
    LOCKSTEP_TRY(uploadArray(internal, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, g.internal, "internal edges (edge flags)"));
    LOCKSTEP_TRY(uploadArray(indices, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, g.indices, "indices (edge flags)"));
    g.count = uint32_t(corners);
    out = &gpu.edgeFlagged.emplace(key, std::move(g)).first->second;
    return {};
}

// ---------------------------------------------------------------------------------------------
// A w x h R8G8B8A8_UNORM image (GL_RGBA8), one level, filled through a staging buffer and left in
// SHADER_READ_ONLY_OPTIMAL. Submits on uploadCmd and waits: textures are uploaded once per id.
Status VkBackend::Impl::uploadTexture(int w, int h, const std::uint8_t* rgba, TextureGpu& out) {
    VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ii.imageType = VK_IMAGE_TYPE_2D;
    ii.format = VK_FORMAT_R8G8B8A8_UNORM;
    ii.extent = {uint32_t(w), uint32_t(h), 1};
    ii.mipLevels = 1;  // GL side: no mipmaps
    ii.arrayLayers = 1;
    ii.samples = VK_SAMPLE_COUNT_1_BIT;
    ii.tiling = VK_IMAGE_TILING_OPTIMAL;
    ii.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    ii.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VK_TRY(vkCreateImage(device, &ii, nullptr, &out.image));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, out.image, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (ai.memoryTypeIndex == UINT32_MAX) ai.memoryTypeIndex = memoryType(req.memoryTypeBits, 0);
    VK_TRY(vkAllocateMemory(device, &ai, nullptr, &out.memory));
    VK_TRY(vkBindImageMemory(device, out.image, out.memory, 0));
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = out.image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = VK_FORMAT_R8G8B8A8_UNORM;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VK_TRY(vkCreateImageView(device, &vi, nullptr, &out.view));

    Buffer staging;
    LOCKSTEP_TRY(createBuffer(VkDeviceSize(w) * VkDeviceSize(h) * 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, staging, "texture staging"));
    std::memcpy(staging.mapped, rgba, std::size_t(w) * std::size_t(h) * 4);  // row 0 = t 0, as glTexImage2D
    VK_TRY(vkResetCommandBuffer(uploadCmd, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_TRY(vkBeginCommandBuffer(uploadCmd, &bi));
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = 0;
    b.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    b.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = out.image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(uploadCmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {uint32_t(w), uint32_t(h), 1};
    vkCmdCopyBufferToImage(uploadCmd, staging.buffer, out.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    b.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    b.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    b.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    b.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    vkCmdPipelineBarrier(uploadCmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
    VK_TRY(vkEndCommandBuffer(uploadCmd));
    LOCKSTEP_TRY(submitAndWait(uploadCmd, nullptr));
    destroyBuffer(staging);
    return {};
}

// The set-1 descriptor of a draw: its texture with the sampler of its filter/wrap combination, or
// the dummy texture for untextured draws (the shaders never read it then). Cached per (view, sampler).
Status VkBackend::Impl::textureSet(const core::Draw* d, VkDescriptorSet& out) {
    const core::Texture* t = d ? d->texture.get() : nullptr;
    VkImageView view = dummyTexture.view;
    if (t) {
        const std::string what = "draw '" + d->name + "': texture '" + t->name + "'";
        if (t->width <= 0 || t->height <= 0 || t->rgba.size() != std::size_t(t->width) * std::size_t(t->height) * 4)
            return Status::error("backend_vk: " + what + " is " + std::to_string(t->width) + "x" + std::to_string(t->height) +
                                 " with " + std::to_string(t->rgba.size()) + " bytes (need width * height * 4)");
        if (uint32_t(t->width) > props.limits.maxImageDimension2D || uint32_t(t->height) > props.limits.maxImageDimension2D)
            return Status::error("backend_vk: " + what + " exceeds maxImageDimension2D " + std::to_string(props.limits.maxImageDimension2D));
        TextureGpu* gpu = nullptr;
        if (t->id != 0) {
            auto it = textures.find(t->id);
            if (it == textures.end()) {
                TextureGpu g;
                Status s = uploadTexture(t->width, t->height, t->rgba.data(), g);
                if (!s) { destroyTexture(g); return Status::error(s.message() + " (" + what + ")"); }
                it = textures.emplace(t->id, g).first;
            }
            gpu = &it->second;
        } else {
            tempTextures.emplace_back();
            Status s = uploadTexture(t->width, t->height, t->rgba.data(), tempTextures.back());
            if (!s) return Status::error(s.message() + " (" + what + ")");
            gpu = &tempTextures.back();
        }
        view = gpu->view;
    }
    const SamplerKey sk = t ? SamplerKey{t->minFilter, t->magFilter, t->wrapS, t->wrapT}
                            : SamplerKey{core::Texture::Filter::Nearest, core::Texture::Filter::Nearest, core::Texture::Wrap::Repeat, core::Texture::Wrap::Repeat};
    auto sit = samplers.find(sk);
    if (sit == samplers.end()) {
        // GL's sampler state for a texture without mipmaps, as st/mesa hands it to llvmpipe:
        // normalised coordinates, no anisotropy or compare, LOD range [0, 1000] (GL's default
        // MAX_LOD; the one-level image selects level 0), r clamped. maxLod must not be 0: the
        // clamped LOD then always selects magFilter, and a minified texture with min LINEAR / mag
        // NEAREST differed from GL in 4839 of 4841 pixels (measured).
        VkSamplerCreateInfo sci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
        sci.minFilter = vkFilter(std::get<0>(sk));
        sci.magFilter = vkFilter(std::get<1>(sk));
        sci.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        sci.addressModeU = vkWrap(std::get<2>(sk));
        sci.addressModeV = vkWrap(std::get<3>(sk));
        sci.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        sci.minLod = 0.0f;
        sci.maxLod = kSamplerMaxLod;
        sci.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
        sci.unnormalizedCoordinates = VK_FALSE;
        VkSampler smp = VK_NULL_HANDLE;
        VK_TRY(vkCreateSampler(device, &sci, nullptr, &smp));
        sit = samplers.emplace(sk, smp).first;
    }
    const auto setKey = std::make_pair(view, sit->second);
    auto dit = textureSets.find(setKey);
    if (dit != textureSets.end()) { out = dit->second; return {}; }
    if (texturePools.empty() || texturePoolUsed == 64) {
        VkDescriptorPoolSize ps{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 64};
        VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        dpi.maxSets = 64;
        dpi.poolSizeCount = 1;
        dpi.pPoolSizes = &ps;
        VkDescriptorPool pool = VK_NULL_HANDLE;
        VK_TRY(vkCreateDescriptorPool(device, &dpi, nullptr, &pool));
        texturePools.push_back(pool);
        texturePoolUsed = 0;
    }
    VkDescriptorSetAllocateInfo dsa{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dsa.descriptorPool = texturePools.back();
    dsa.descriptorSetCount = 1;
    dsa.pSetLayouts = &textureSetLayout;
    VK_TRY(vkAllocateDescriptorSets(device, &dsa, &out));
    ++texturePoolUsed;
    VkDescriptorImageInfo dii{sit->second, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = out;
    w.dstBinding = 0;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    w.pImageInfo = &dii;
    vkUpdateDescriptorSets(device, 1, &w, 0, nullptr);
    if (t && t->id == 0) return {};  // a temporary view: not cached
    textureSets.emplace(setKey, out);
    return {};
}

// ---------------------------------------------------------------------------------------------
Status VkBackend::Impl::pipeline(const PipelineKey& key, VkPipeline& out) {
    auto it = pipelines.find(key);
    if (it != pipelines.end()) { out = it->second; return {}; }
    // --- 9. graphics pipeline for one render-state key (created lazily, cached): fixed state plus
    //        the shaders' specialisation constants (Mesa's fixed-function program key) ---
    static const uint32_t vertexIds[kSpecVertexCount] = {0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 21, 22, 23};
    static const uint32_t fragmentIds[kSpecCount - kSpecVertexCount] = {30, 31, 32, 33};
    VkSpecializationMapEntry vEntries[kSpecVertexCount], fEntries[kSpecCount - kSpecVertexCount];
    for (int i = 0; i < kSpecVertexCount; ++i) vEntries[i] = {vertexIds[i], uint32_t(i * sizeof(int32_t)), sizeof(int32_t)};
    for (int i = kSpecVertexCount; i < kSpecCount; ++i)
        fEntries[i - kSpecVertexCount] = {fragmentIds[i - kSpecVertexCount], uint32_t(i * sizeof(int32_t)), sizeof(int32_t)};
    VkSpecializationInfo vSpec{uint32_t(kSpecVertexCount), vEntries, sizeof(SpecData), key.spec.data()};
    VkSpecializationInfo fSpec{uint32_t(kSpecCount - kSpecVertexCount), fEntries, sizeof(SpecData), key.spec.data()};
    VkPipelineShaderStageCreateInfo stages[2]{};
    stages[0].sType = stages[1].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = key.clipViewport ? vertClip[key.variant % shaders::kFFClipVariantCount] : vert[key.variant];
    stages[0].pName = "main";
    stages[0].pSpecializationInfo = &vSpec;
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = frag[key.variant];
    stages[1].pName = "main";
    stages[1].pSpecializationInfo = &fSpec;

    VkVertexInputBindingDescription bindings[6] = {{0, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {1, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {2, sizeof(glm::vec4), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {3, sizeof(glm::vec2), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {4, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX},
                                                   {5, sizeof(uint32_t), VK_VERTEX_INPUT_RATE_VERTEX}};
    VkVertexInputAttributeDescription attrs[6] = {{0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
                                                  {1, 1, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                  {2, 2, VK_FORMAT_R32G32B32A32_SFLOAT, 0},
                                                  {3, 3, VK_FORMAT_R32G32_SFLOAT, 0},
                                                  {4, 4, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                  {5, 5, VK_FORMAT_R32_UINT, 0}};
    const uint32_t inputs = (key.variant & shaders::kFFVariantEdgeFlags) ? 6 : 4;  // corner + internal mask
    VkPipelineVertexInputStateCreateInfo vin{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vin.vertexBindingDescriptionCount = inputs;
    vin.pVertexBindingDescriptions = bindings;
    vin.vertexAttributeDescriptionCount = inputs;
    vin.pVertexAttributeDescriptions = attrs;
    VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    ia.topology = vkTopology(key.topology);

    VkPipelineViewportDepthClipControlCreateInfoEXT clip{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_DEPTH_CLIP_CONTROL_CREATE_INFO_EXT};
    clip.negativeOneToOne = VK_TRUE;  // GL clip-space z in [-w, w]
    VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    vp.pNext = &clip;
    vp.viewportCount = 1;
    vp.scissorCount = 1;

    VkPipelineRasterizationProvokingVertexStateCreateInfoEXT pv{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_PROVOKING_VERTEX_STATE_CREATE_INFO_EXT};
    pv.provokingVertexMode = VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT;
    VkPipelineRasterizationLineStateCreateInfoEXT line{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_LINE_STATE_CREATE_INFO_EXT};
    line.lineRasterizationMode = VK_LINE_RASTERIZATION_MODE_BRESENHAM_EXT;
    pv.pNext = &line;
    VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    rs.pNext = &pv;
    rs.polygonMode = vkPolygonMode(key.polygonMode);
    rs.cullMode = cullMode(key.cull);
    // Positive viewport height keeps GL's window orientation in memory, which flips the apparent winding.
    rs.frontFace = key.frontFace == core::FrontFace::CCW ? VK_FRONT_FACE_CLOCKWISE : VK_FRONT_FACE_COUNTER_CLOCKWISE;
    rs.lineWidth = key.lineWidth;
    rs.depthBiasEnable = key.depthBias ? VK_TRUE : VK_FALSE;  // factors: vkCmdSetDepthBias per draw

    VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    ds.depthTestEnable = key.depthTest ? VK_TRUE : VK_FALSE;
    ds.depthWriteEnable = key.depthTest && key.depthMask ? VK_TRUE : VK_FALSE;  // GL writes no depth with the test off
    ds.depthCompareOp = compareOp(key.depthFunc);
    VkPipelineColorBlendAttachmentState cb{};
    cb.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    cb.blendEnable = key.blend ? VK_TRUE : VK_FALSE;
    cb.srcColorBlendFactor = cb.srcAlphaBlendFactor = blendFactor(key.src);
    cb.dstColorBlendFactor = cb.dstAlphaBlendFactor = blendFactor(key.dst);
    cb.colorBlendOp = cb.alphaBlendOp = VK_BLEND_OP_ADD;
    VkPipelineColorBlendStateCreateInfo cbs{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    cbs.attachmentCount = 1;
    cbs.pAttachments = &cb;
    VkDynamicState dyn[3] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_DEPTH_BIAS};
    VkPipelineDynamicStateCreateInfo dys{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dys.dynamicStateCount = key.depthBias ? 3 : 2;
    dys.pDynamicStates = dyn;

    VkGraphicsPipelineCreateInfo gpi{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    gpi.stageCount = 2;
    gpi.pStages = stages;
    gpi.pVertexInputState = &vin;
    gpi.pInputAssemblyState = &ia;
    gpi.pViewportState = &vp;
    gpi.pRasterizationState = &rs;
    gpi.pMultisampleState = &ms;
    gpi.pDepthStencilState = &ds;
    gpi.pColorBlendState = &cbs;
    gpi.pDynamicState = &dys;
    gpi.layout = pipelineLayout;
    gpi.renderPass = renderPass;
    gpi.subpass = 0;
    VK_TRY(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &gpi, nullptr, &out));
    pipelines.emplace(key, out);
    if (trace) {
        static const char* const topologies[] = {"POINT_LIST", "LINE_LIST", "LINE_STRIP", "TRIANGLE_LIST", "TRIANGLE_STRIP", "TRIANGLE_FAN"};
        static const char* const modes[] = {"FILL", "LINE", "POINT"};
        std::ostringstream os;
        os << "vkCreateGraphicsPipelines(ff.vert + ff.frag variant " << key.variant << ", " << topologies[int(key.topology)] << ", polygon mode "
           << modes[int(key.polygonMode)] << ", cull " << (rs.cullMode == VK_CULL_MODE_NONE ? "NONE" : rs.cullMode == VK_CULL_MODE_FRONT_BIT ? "FRONT" : rs.cullMode == VK_CULL_MODE_BACK_BIT ? "BACK" : "FRONT_AND_BACK")
           << ", front " << (rs.frontFace == VK_FRONT_FACE_COUNTER_CLOCKWISE ? "CCW" : "CW") << ", depth test " << (key.depthTest ? "on" : "off")
           << ", depth write " << (key.depthMask ? "on" : "off") << ", blend " << (key.blend ? "on" : "off") << ", " << kSpecCount
           << " specialisation constants: the fixed-function state GL keeps)";
        log(os.str());
    }
    return {};
}

// The specialisation constants for one draw, read off the same FFUniforms the shaders get, so the
// key and the constants cannot disagree. State the shaders do not use is zeroed (fewer pipelines).
static SpecData specFor(const core::FFUniforms& u, const core::Draw& d, int positionForm, bool textureMatrix, int pointSize, bool polygonPoints) {
    SpecData k{};
    const int fl = u.flags.x;
    const bool lit = (fl & core::kFFLighting) != 0;
    k[kSpecPositionForm] = positionForm;
    k[kSpecLit] = lit;
    if (lit) {
        k[kSpecNumLights] = u.flags.y;
        for (int i = 0; i < u.flags.y && i < core::kFFMaxLights; ++i) k[kSpecKind0 + i] = u.lights[i].kind.x;
        k[kSpecEye] = (fl & core::kFFEyeSpace) != 0;
        k[kSpecTwoSide] = (fl & core::kFFTwoSide) != 0;
        k[kSpecLocalViewer] = (fl & core::kFFLocalViewer) != 0;
        k[kSpecNormalize] = (fl & core::kFFNormalize) != 0;
        k[kSpecRescale] = (fl & core::kFFRescale) != 0;
        k[kSpecShininessZero] = (fl & core::kFFShininessZero) != 0;
    } else {
        k[kSpecVertexColor] = (fl & core::kFFVertexColor) != 0;
        k[kSpecCurrentColor] = !k[kSpecVertexColor];
    }
    k[kSpecTexMatrix] = d.texture != nullptr && textureMatrix;
    k[kSpecPointSize] = pointSize;
    k[kSpecPolygonPoints] = pointSize > 0 && polygonPoints;
    k[kSpecAlphaFunc] = d.state.alphaTest ? int(d.state.alphaFunc) : -1;
    k[kSpecTexEnv] = d.texture ? int(d.texEnv) : 0;
    return k;
}

// The interface variant: flat colours, a back colour (two-sided lighting), a texture coordinate.
static unsigned variantFor(const core::FFUniforms& u, const core::Draw& d) {
    unsigned v = 0;
    if (d.state.shadeModel == core::ShadeModel::Flat) v |= shaders::kFFVariantFlat;
    if ((u.flags.x & core::kFFLighting) && (u.flags.x & core::kFFTwoSide)) v |= shaders::kFFVariantTwoSide;
    if (d.texture) v |= shaders::kFFVariantTextured;
    return v;
}

static bool isLineMode(core::Prim m) { return m == core::Prim::Lines || m == core::Prim::LineStrip || m == core::Prim::LineLoop; }

// A vertex's clip position as ff.vert computes gl_Position (MUL + 3 MAD by columns, unfused).
static glm::vec4 clipPosition(const core::FFUniforms& u, const glm::vec4& v) {
    glm::vec4 t = u.mvp[0] * v.x;
    t = v.y * u.mvp[1] + t;
    t = v.z * u.mvp[2] + t;
    t = v.w * u.mvp[3] + t;
    return t;
}

// The draw module's clip mask (no guard band): x > w, x + w < 0, the same for y and z.
static bool outsideClipVolume(const glm::vec4& t) {
    return t.x > t.w || t.x + t.w < 0.0f || t.y > t.w || t.y + t.w < 0.0f || t.z > t.w || t.z + t.w < 0.0f;
}

static bool anyOutsideClipVolume(const core::Mesh& mesh, const core::FFUniforms& u) {
    for (std::size_t k = 0; k < mesh.vertexCount(); k++)
        if (outsideClipVolume(clipPosition(u, mesh.positions[mesh.indices.empty() ? k : mesh.indices[k]]))) return true;
    return false;
}

// Which chunks of a GL_QUADS / GL_QUAD_STRIP draw llvmpipe's draw module sends down its pipeline
// path (draw_pt_fetch_shade_pipeline_llvm.c): all of them with an unfilled polygon mode; else a
// chunk whose vertices include one outside the clip volume (the vertex shader's clip mask: x > w,
// x + w < 0, the same for y and z; no guard band). Only the non-indexed path is told apart: an
// indexed draw splits quads along v1-v3 on both paths. The clip positions are computed the way
// ff.vert computes gl_Position (MUL + 3 MAD by columns, unfused), so the test agrees with GL's.
static std::vector<bool> pipelineChunks(const core::Mesh& mesh, const core::FFUniforms& u, bool indexedPath, bool unfilled) {
    const std::size_t n = mesh.vertexCount();
    const bool strip = mesh.mode == core::Prim::QuadStrip;
    const std::size_t quads = strip ? (n >= 4 ? (n - 2) / 2 : 0) : n / 4;
    const std::size_t perChunk = strip ? kStripQuadsPerChunk : kQuadsPerChunk;
    std::vector<bool> chunks((quads + perChunk - 1) / perChunk, unfilled);
    if (unfilled || indexedPath) return chunks;
    auto outside = [&](std::size_t k) { return outsideClipVolume(clipPosition(u, mesh.positions[mesh.indices.empty() ? k : mesh.indices[k]])); };
    for (std::size_t c = 0; c < chunks.size(); c++) {
        // the chunk's vertices: quads c*perChunk .. ; a strip's chunks share their two edge vertices
        const std::size_t first = strip ? c * perChunk * 2 : c * perChunk * 4;
        const std::size_t last = std::min(n, strip ? first + perChunk * 2 + 2 : first + perChunk * 4);
        for (std::size_t k = first; k < last && !chunks[c]; k++) chunks[c] = outside(k);
    }
    return chunks;
}

// ---------------------------------------------------------------------------------------------
Status VkBackend::Impl::drawFrame(const core::Frame& frame) {
    // Check what cannot be drawn, before touching anything.
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        const core::Draw& d = frame.draws[i];
        const core::RenderState& s = d.state;
        const std::string label = "backend_vk: draw " + std::to_string(i) + " '" + d.name + "'";
        if (!d.mesh) return Status::error(label + " has no mesh");
        if (!(s.pointSize >= 1.0f) || float(core::ffLegacyPointSize(s.pointSize)) > maxPointSize)
            return Status::error(label + ": point size " + std::to_string(s.pointSize) + " outside 1.." + std::to_string(maxPointSize) + " (pointSizeRange)");
        if (!(s.lineWidth >= minLineWidth && s.lineWidth <= maxLineWidth))
            return Status::error(label + ": line width " + std::to_string(s.lineWidth) + " outside " + std::to_string(minLineWidth) + ".." +
                                 std::to_string(maxLineWidth) + " (lineWidthRange)");
    }
    LOCKSTEP_TRY(ensureTarget(frame.width, frame.height));
    for (TextureGpu& t : tempTextures) destroyTexture(t);  // the previous frame has been waited for
    tempTextures.clear();

    // Per-draw constants, laid out at aligned offsets in one host-visible buffer.
    const VkDeviceSize need = uniformStride * std::max<std::size_t>(frame.draws.size(), 1);
    if (uniforms.size < need) {
        vkDeviceWaitIdle(device);
        LOCKSTEP_TRY(createBuffer(std::max(need, uniforms.size * 2), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, uniforms, "uniforms"));
        VkDescriptorBufferInfo dbi{uniforms.buffer, 0, sizeof(core::FFUniforms)};
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstSet = descriptorSet;
        w.dstBinding = 0;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
        w.pBufferInfo = &dbi;
        vkUpdateDescriptorSets(device, 1, &w, 0, nullptr);
    }

    // One recorded draw per GL draw, two when glPolygonMode differs between front and back faces
    // (one pipeline has one polygon mode: front faces with the back culled, then back faces with
    // the front culled).
    struct Recorded {
        std::size_t draw;
        VkPipeline pipeline;
        const MeshGpu* mesh;
        const std::pair<Buffer, PrimitiveList>* list;
        const EdgeFlagGeometry* edges;  // non-null: a GL_LINE / GL_POINT pass over split polygons
        uint32_t offset;
        VkDescriptorSet textureSet;
        float biasUnits, biasFactor;
        const char* pass;
        uint32_t first, count;          // index range (UINT32_MAX: all) of the list or edge geometry
        bool wideViewport;              // recorded under `viewport` instead of the frame's
        VkViewport viewport;
    };
    std::vector<Recorded> recs;
    for (std::size_t i = 0; i < frame.draws.size(); ++i) {
        const core::Draw& d = frame.draws[i];
        const core::RenderState& st = d.state;
        const bool flat = st.shadeModel == core::ShadeModel::Flat;
        // GL reaches glDrawElements (llvmpipe's indexed split of quads) only for an indexed mesh
        // drawn by glDrawElements, glDrawArrays (which backend_gl turns into glDrawElements for
        // indexed meshes) or buffer objects; immediate mode and glArrayElement go through Mesa's
        // immediate-mode path as a plain vertex stream, and non-indexed meshes use glDrawArrays.
        const bool indexedPath = !d.mesh->indices.empty() && d.submission != core::Submission::Immediate &&
                                 d.submission != core::Submission::ArrayElement;
        const core::Prim mode = d.mesh->mode;
        const bool polygonMesh = mode != core::Prim::Points && mode != core::Prim::Lines && mode != core::Prim::LineStrip &&
                                 mode != core::Prim::LineLoop;
        const bool unfilled = polygonMesh && (st.polygonFront != core::PolygonMode::Fill || st.polygonBack != core::PolygonMode::Fill);
        // Different front and back modes: GL rasterises the primitives in order, each in its
        // facing's mode; one pipeline has one mode, so each primitive is recorded on its own.
        const bool perPrimitive = polygonMesh && st.polygonFront != st.polygonBack;
        core::FFUniforms u = core::ffUniforms(frame, d);
        // Wide GL points reach past a viewport smaller than the target (GL's viewport does not
        // scissor; a point is clipped by its centre only). lavapipe cuts every primitive at the
        // Vulkan viewport (llvmpipe's setup clips to it whenever point_size_per_vertex is set, as
        // lavapipe always sets it), so such draws get a viewport covering viewport and target,
        // and ff.vert places the point square through it (rasterViewport).
        bool wideViewport = false, clipViewport = false;
        VkViewport drawViewport{};
        {
            const core::Viewport v = frame.effectiveViewport();
            const bool covers = v.x <= 0 && v.y <= 0 && v.x + v.width >= frame.width && v.y + v.height >= frame.height;
            const bool wideLines = isLineMode(mode) && st.lineWidth > 1.0f;
            if (wideLines && !covers) {
                // 2^k times GL's viewport around the same centre (k >= 1 per axis, the least that
                // covers the target): scaling clip x, y by 2^-k is exact, so are the window coordinates.
                const float hw = float(v.width) * 0.5f, hh = float(v.height) * 0.5f;
                const float cx = float(v.x) + hw, cy = float(v.y) + hh;
                float sx = 2.0f, sy = 2.0f;
                while (sx < 65536.0f && (cx - sx * hw > 0.0f || cx + sx * hw < float(frame.width))) sx *= 2.0f;
                while (sy < 65536.0f && (cy - sy * hh > 0.0f || cy + sy * hh < float(frame.height))) sy *= 2.0f;
                const VkViewport w{cx - sx * hw, cy - sy * hh, 2.0f * sx * hw, 2.0f * sy * hh, float(frame.depthNear), float(frame.depthFar)};
                if (w.width <= maxViewport[0] && w.height <= maxViewport[1] && w.x >= viewportBounds[0] && w.y >= viewportBounds[0] &&
                    w.x + w.width <= viewportBounds[1] && w.y + w.height <= viewportBounds[1]) {
                    drawViewport = w;
                    u.rasterViewport = glm::vec4(cx, cy, sx * hw, sy * hh);
                    wideViewport = clipViewport = true;
                }
            } else if (isLineMode(mode) && anyOutsideClipVolume(*d.mesh, u)) {
                // A line that GL clips: lavapipe would clip it against its guard band (different
                // endpoints, other pixels); clip distances at GL's view volume give GL's endpoints.
                clipViewport = true;
            } else if (mode == core::Prim::Points && core::ffLegacyPointSize(st.pointSize) > 1 && !covers) {
                const int x0 = std::min(v.x, 0), y0 = std::min(v.y, 0);
                const int x1 = std::max(v.x + v.width, frame.width), y1 = std::max(v.y + v.height, frame.height);
                drawViewport = {float(x0), float(y0), float(x1 - x0), float(y1 - y0), float(frame.depthNear), float(frame.depthFar)};
                const float hw = float(x1 - x0) * 0.5f, hh = float(y1 - y0) * 0.5f;
                u.rasterViewport = glm::vec4(float(x0) + hw, float(y0) + hh, hw, hh);
                wideViewport = true;
            }
        }
        SplitRules rules;
        // llvmpipe's glDrawArrays quad split looks at whether the fragment shader has a constant
        // (flat) input, not at glShadeModel: Mesa's fixed-function fragment program reads no colour
        // with GL_REPLACE, nor with lighting off and no colour array (it takes the current colour
        // as a constant), so those flat draws split like smooth ones.
        const bool readsColour = !(d.texture && d.texEnv == core::TexEnv::Replace) && (st.lighting || !d.mesh->colors.empty());
        rules.flat = flat && readsColour;
        rules.indexedPath = indexedPath;
        rules.asList = perPrimitive;
        if (mode == core::Prim::Quads || mode == core::Prim::QuadStrip) rules.pipelineChunks = pipelineChunks(*d.mesh, u, indexedPath, unfilled);
        MeshGpu* gpu = nullptr;
        const std::pair<Buffer, PrimitiveList>* list = nullptr;
        LOCKSTEP_TRY(ensureMesh(*d.mesh, rules, gpu, list));
        VkDescriptorSet texSet = VK_NULL_HANDLE;
        LOCKSTEP_TRY(textureSet(&d, texSet));
        const uint32_t offset = uint32_t(uniformStride * i);
        std::memcpy(static_cast<char*>(uniforms.mapped) + offset, &u, sizeof(u));

        const Topology topo = list->second.topology;
        const bool points = isPointTopology(topo), lines = isLineTopology(topo), polygons = !points && !lines;
        struct Pass { core::PolygonMode mode; core::CullMode cull; const char* name; VkPipeline pipeline; const EdgeFlagGeometry* edges; bool bias; };
        std::vector<Pass> passes;
        if (!polygons || st.polygonFront == st.polygonBack) {
            passes.push_back({polygons ? st.polygonFront : core::PolygonMode::Fill, st.cull, "", VK_NULL_HANDLE, nullptr, false});
        } else {
            const bool frontCulled = st.cull == core::CullMode::Front || st.cull == core::CullMode::FrontAndBack;
            const bool backCulled = st.cull == core::CullMode::Back || st.cull == core::CullMode::FrontAndBack;
            if (!frontCulled) passes.push_back({st.polygonFront, core::CullMode::Back, " (front faces)", VK_NULL_HANDLE, nullptr, false});
            if (!backCulled) passes.push_back({st.polygonBack, core::CullMode::Front, " (back faces)", VK_NULL_HANDLE, nullptr, false});
        }
        for (Pass& pass : passes) {
            const bool pointRaster = points || (polygons && pass.mode == core::PolygonMode::Point);
            const bool lineRaster = lines || (polygons && pass.mode == core::PolygonMode::Line);
            // GL offsets polygons only, by the mode they are rasterised in. But llvmpipe (Mesa 22.3)
            // offsets every filled triangle of a draw that does not need the draw module's pipeline
            // once any of the three enables is on: st/mesa hands it offset_units/scale whenever
            // one is, and its triangle setup applies them without looking at offset_tri.
            const bool anyOffset = st.polygonOffsetFill || st.polygonOffsetLine || st.polygonOffsetPoint;
            pass.bias = polygons && ((pass.mode == core::PolygonMode::Fill && (unfilled ? st.polygonOffsetFill : anyOffset)) ||
                                     (pass.mode == core::PolygonMode::Line && st.polygonOffsetLine) ||
                                     (pass.mode == core::PolygonMode::Point && st.polygonOffsetPoint));
            // GL's edge flags: the diagonals of split quads and polygons are not drawn in GL_LINE and
            // GL_POINT modes (see ff.frag).
            if (polygons && pass.mode != core::PolygonMode::Fill && !list->second.internalEdges.empty())
                LOCKSTEP_TRY(ensureEdgeFlagged(*d.mesh, rules, *gpu, list->second, pass.edges));
            PipelineKey key{topo, pass.cull, st.frontFace, st.depthTest, st.depthMask, st.depthFunc, st.blend, st.blendSrc, st.blendDst,
                            pass.mode, lineRaster ? st.lineWidth : 1.0f, pass.bias, variantFor(u, d) | (pass.edges ? shaders::kFFVariantEdgeFlags : 0u),
                            specFor(u, d, positionForm, !frame.textureMatrix.empty(), pointRaster ? core::ffLegacyPointSize(st.pointSize) : 0, polygons)};
            if (pass.edges) key.spec[kSpecEdgePass] = pass.mode == core::PolygonMode::Line ? 1 : 2;
            key.clipViewport = clipViewport;
            if (!key.depthTest) { key.depthMask = false; key.depthFunc = core::CompareFunc::Always; }
            if (!key.blend) { key.src = core::BlendFactor::One; key.dst = core::BlendFactor::Zero; }
            LOCKSTEP_TRY(pipeline(key, pass.pipeline));
        }
        auto record = [&](const Pass& pass, uint32_t first, uint32_t count) {
            recs.push_back({i, pass.pipeline, gpu, list, pass.edges, offset, texSet, pass.bias ? st.polygonOffsetUnits : 0.0f,
                            pass.bias ? st.polygonOffsetFactor : 0.0f, pass.name, first, count, wideViewport, drawViewport});
        };
        if (perPrimitive && passes.size() > 1) {
            for (uint32_t t = 0; t + 3 <= uint32_t(list->second.indices.size()); t += 3)
                for (const Pass& pass : passes) record(pass, t, 3);
        } else {
            for (const Pass& pass : passes) record(pass, 0, UINT32_MAX);
        }
    }

    // --- 10. record: clear, draws ---
    VK_TRY(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_TRY(vkBeginCommandBuffer(cmd, &bi));
    log("vkBeginCommandBuffer(ONE_TIME_SUBMIT)");
    VkClearValue clears[2];
    clears[0].color = {{frame.clearColor.r, frame.clearColor.g, frame.clearColor.b, frame.clearColor.a}};
    clears[1].depthStencil = {d24ClearDepth(frame.clearDepth), 0};
    VkRenderPassBeginInfo rbi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    rbi.renderPass = renderPass;
    rbi.framebuffer = framebuffer;
    rbi.renderArea = {{0, 0}, {uint32_t(width), uint32_t(height)}};
    rbi.clearValueCount = 2;
    rbi.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &rbi, VK_SUBPASS_CONTENTS_INLINE);
    {
        std::ostringstream os;
        os << "vkCmdBeginRenderPass(" << width << "x" << height << ", clear colour (" << frame.clearColor.r << ", "
           << frame.clearColor.g << ", " << frame.clearColor.b << ", " << frame.clearColor.a << "), depth " << frame.clearDepth << ")";
        log(os.str());
    }
    const core::Viewport v = frame.effectiveViewport();
    VkViewport viewport{float(v.x), float(v.y), float(v.width), float(v.height), float(frame.depthNear), float(frame.depthFar)};
    vkCmdSetViewport(cmd, 0, 1, &viewport);  // positive height: memory row 0 = GL window row 0
    VkRect2D scissor{{0, 0}, {uint32_t(width), uint32_t(height)}};
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    {
        std::ostringstream os;
        os << "vkCmdSetViewport(" << v.x << ", " << v.y << ", " << v.width << ", " << v.height << ", " << frame.depthNear << ", " << frame.depthFar << ")";
        log(os.str());
        log("vkCmdSetScissor(0, 0, " + std::to_string(width) + ", " + std::to_string(height) + ")");
    }
    VkPipeline bound = VK_NULL_HANDLE;
    for (const Recorded& r : recs) {
        const core::Draw& d = frame.draws[r.draw];
        if (r.list->second.indices.empty()) continue;
        if (r.pipeline != bound) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, r.pipeline);
            log("vkCmdBindPipeline(GRAPHICS, pipeline for '" + d.name + "'" + r.pass + ")");
            bound = r.pipeline;
        }
        if (r.biasUnits != 0.0f || r.biasFactor != 0.0f || d.state.polygonOffsetFill || d.state.polygonOffsetLine || d.state.polygonOffsetPoint) {
            // glPolygonOffset(factor, units): constant = units (lavapipe and llvmpipe scale units by
            // the same depth-format rule), slope = factor.
            vkCmdSetDepthBias(cmd, r.biasUnits, 0.0f, r.biasFactor);
            std::ostringstream os;
            os << "vkCmdSetDepthBias(" << r.biasUnits << ", 0, " << r.biasFactor << ")";
            log(os.str());
        }
        const VkDescriptorSet sets[2] = {descriptorSet, r.textureSet};
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout, 0, 2, sets, 1, &r.offset);
        log("vkCmdBindDescriptorSets(GRAPHICS, sets 0-1, dynamic offset " + std::to_string(r.offset) + ")");
        const VkDeviceSize offs[6] = {0, 0, 0, 0, 0, 0};
        if (r.edges) {
            const VkBuffer vbs[6] = {r.edges->positions.buffer, r.edges->normals.buffer, r.edges->colors.buffer, r.edges->texcoords.buffer,
                                     r.edges->corners.buffer, r.edges->internal.buffer};
            vkCmdBindVertexBuffers(cmd, 0, 6, vbs, offs);
            log("vkCmdBindVertexBuffers(0, 6: positions, normals, colours, texcoords, corners, internal edges of '" + d.mesh->name + "', 3 corners per triangle)");
            vkCmdBindIndexBuffer(cmd, r.edges->indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        } else {
            const VkBuffer vbs[4] = {r.mesh->positions.buffer, r.mesh->normals.buffer, r.mesh->colors.buffer, r.mesh->texcoords.buffer};
            vkCmdBindVertexBuffers(cmd, 0, 4, vbs, offs);
            log("vkCmdBindVertexBuffers(0, 4: positions, normals, colours, texcoords of '" + d.mesh->name + "')");
            vkCmdBindIndexBuffer(cmd, r.list->first.buffer, 0, VK_INDEX_TYPE_UINT32);
        }
        log("vkCmdBindIndexBuffer(UINT32)");
        const uint32_t all = r.edges ? r.edges->count : uint32_t(r.list->second.indices.size());
        const uint32_t count = r.count == UINT32_MAX ? all : r.count;
        if (r.wideViewport) {
            vkCmdSetViewport(cmd, 0, 1, &r.viewport);
            std::ostringstream os;
            os << "vkCmdSetViewport(" << r.viewport.x << ", " << r.viewport.y << ", " << r.viewport.width << ", " << r.viewport.height
               << ", ...) (wide points: GL does not cut them at its viewport)";
            log(os.str());
        }
        vkCmdDrawIndexed(cmd, count, 1, r.first, 0, 0);
        log("vkCmdDrawIndexed(" + std::to_string(count) + ", 1, " + std::to_string(r.first) + ", 0, 0)");
        if (r.wideViewport) {
            vkCmdSetViewport(cmd, 0, 1, &viewport);
            log("vkCmdSetViewport(frame viewport)");
        }
    }
    vkCmdEndRenderPass(cmd);
    log("vkCmdEndRenderPass()");
    VK_TRY(vkEndCommandBuffer(cmd));
    log("vkEndCommandBuffer()");

    // --- 11. submit and wait (the render pass leaves colour and depth in TRANSFER_SRC_OPTIMAL) ---
    LOCKSTEP_TRY(submitAndWait(cmd, ""));
    haveFrame = true;
    return {};
}

Status VkBackend::Impl::readback(core::Image& out) {
    if (!haveFrame) return Status::error("backend_vk: readback() before a successful draw()");
    // --- 12. readback: copy colour and depth into host-visible buffers (second command buffer) ---
    VK_TRY(vkResetCommandBuffer(readCmd, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_TRY(vkBeginCommandBuffer(readCmd, &bi));
    log("vkBeginCommandBuffer(ONE_TIME_SUBMIT) [readback]");
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {uint32_t(width), uint32_t(height), 1};
    vkCmdCopyImageToBuffer(readCmd, colorImage, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, colorReadback.buffer, 1, &region);
    log("vkCmdCopyImageToBuffer(colour R8G8B8A8_UNORM -> host buffer)");
    region.imageSubresource.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
    vkCmdCopyImageToBuffer(readCmd, depthImage, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, depthReadback.buffer, 1, &region);
    log("vkCmdCopyImageToBuffer(depth aspect D24 as X8_D24 words -> host buffer)");
    VkBufferMemoryBarrier toHost[2]{};
    for (int i = 0; i < 2; ++i) {
        toHost[i].sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
        toHost[i].srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        toHost[i].dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        toHost[i].srcQueueFamilyIndex = toHost[i].dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toHost[i].buffer = i == 0 ? colorReadback.buffer : depthReadback.buffer;
        toHost[i].size = VK_WHOLE_SIZE;
    }
    vkCmdPipelineBarrier(readCmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 2, toHost, 0, nullptr);
    log("vkCmdPipelineBarrier(TRANSFER_WRITE -> HOST_READ on both readback buffers)");
    VK_TRY(vkEndCommandBuffer(readCmd));
    log("vkEndCommandBuffer() [readback]");
    LOCKSTEP_TRY(submitAndWait(readCmd, " [readback]"));

    out.resize(width, height);
    const auto* rgba = static_cast<const std::uint8_t*>(colorReadback.mapped);
    const auto* z = static_cast<const std::uint32_t*>(depthReadback.mapped);
    for (int y = 0; y < height; ++y) {
        const int src = height - 1 - y;  // VK row 0 is GL's bottom row; Image row 0 is the top
        std::memcpy(&out.rgba[std::size_t(y) * width * 4], rgba + std::size_t(src) * width * 4, std::size_t(width) * 4);
        for (int x = 0; x < width; ++x)
            out.depth[std::size_t(y) * width + x] = core::depthFromUnorm24(z[std::size_t(src) * width + x]);
    }
    return {};
}

// ---------------------------------------------------------------------------------------------
VkBackend::VkBackend() : impl_(std::make_unique<Impl>()) {}
VkBackend::~VkBackend() = default;

core::DeviceInfo VkBackend::device() const {
    core::DeviceInfo info;
    const uint32_t v = impl_->props.apiVersion;
    info.api = "Vulkan " + std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
               std::to_string(VK_API_VERSION_PATCH(v));
    if (!impl_->driverInfo.empty()) info.api += " " + impl_->driverInfo;
    info.renderer = impl_->props.deviceName;
    std::string dn = impl_->driverName;
    info.driver = dn.find("llvmpipe") != std::string::npos || info.renderer.find("llvmpipe") != std::string::npos ? "lavapipe" : dn;
    return info;
}

Status VkBackend::draw(const core::Frame& frame) {
    impl_->trace = trace_;
    return impl_->drawFrame(frame);
}

Status VkBackend::readback(core::Image& out) { return impl_->readback(out); }

std::size_t VkBackend::validationMessageCount() const { return impl_->messages.size(); }
const std::vector<std::string>& VkBackend::validationMessages() const { return impl_->messages; }

Status createVkBackend(const VkOptions& options, std::unique_ptr<VkBackend>& out) {
    std::unique_ptr<VkBackend> b(new VkBackend());
    LOCKSTEP_TRY(b->impl_->init(options));
    out = std::move(b);
    return {};
}

}  // namespace lockstep::backend_vk
