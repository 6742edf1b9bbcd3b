// backend_vk/vk_swapchain.cpp — instance, xlib surface, device, swapchain, per-frame upload + present.
#include "backend_vk/vk_swapchain.h"

#include "backend_vk/vk_api.h"  // every call through the dispatch table, as in the offscreen backend

#include <algorithm>
#include <cstring>
#include <vector>

#include "backend_vk/vk_util.h"

namespace lockstep::backend_vk {

using core::Status;

struct VkPresenter::Impl {
    Vk vk;
    VkInstance instance = VK_NULL_HANDLE;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VkPhysicalDevice physical = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties props{};
    VkDevice device = VK_NULL_HANDLE;
    uint32_t family = 0;
    VkQueue queue = VK_NULL_HANDLE;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkSemaphore acquired = VK_NULL_HANDLE, done = VK_NULL_HANDLE;
    VkFence fence = VK_NULL_HANDLE;
    VkSurfaceFormatKHR format{};
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkExtent2D extent{0, 0};
    std::vector<VkImage> images;
    bool canReadBack = false;
    // Host-visible buffers: staging (picture -> image) and readback (image -> screenshot).
    VkBuffer staging = VK_NULL_HANDLE, readback = VK_NULL_HANDLE;
    VkDeviceMemory stagingMem = VK_NULL_HANDLE, readbackMem = VK_NULL_HANDLE;
    VkDeviceSize bufferSize = 0;
    void* stagingPtr = nullptr;
    void* readbackPtr = nullptr;
    // The overlay's render pass and a view + framebuffer per swapchain image.
    PresenterOverlay* overlay = nullptr;
    VkRenderPass renderPass = VK_NULL_HANDLE;
    std::vector<VkImageView> views;
    std::vector<VkFramebuffer> framebuffers;

    ~Impl() {
        if (device) vk.DeviceWaitIdle(device);
        if (overlay) overlay->detach();
        freeFramebuffers();
        if (renderPass) vk.DestroyRenderPass(device, renderPass, nullptr);
        freeBuffers();
        if (swapchain) vk.DestroySwapchainKHR(device, swapchain, nullptr);
        if (fence) vk.DestroyFence(device, fence, nullptr);
        if (acquired) vk.DestroySemaphore(device, acquired, nullptr);
        if (done) vk.DestroySemaphore(device, done, nullptr);
        if (pool) vk.DestroyCommandPool(device, pool, nullptr);
        if (device) vk.DestroyDevice(device, nullptr);
        if (surface) vk.DestroySurfaceKHR(instance, surface, nullptr);
        if (instance) vk.DestroyInstance(instance, nullptr);
    }

    void freeBuffers() {
        for (auto [b, m] : {std::pair{&staging, &stagingMem}, std::pair{&readback, &readbackMem}}) {
            if (*b) vk.DestroyBuffer(device, *b, nullptr);
            if (*m) vk.FreeMemory(device, *m, nullptr);
            *b = VK_NULL_HANDLE;
            *m = VK_NULL_HANDLE;
        }
        bufferSize = 0;
        stagingPtr = readbackPtr = nullptr;
    }

    Status makeBuffer(VkDeviceSize size, VkBufferUsageFlags usage, VkBuffer& b, VkDeviceMemory& m, void*& ptr) {
        VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
        bi.size = size;
        bi.usage = usage;
        VK_TRY(vk.CreateBuffer(device, &bi, nullptr, &b));
        VkMemoryRequirements req;
        vk.GetBufferMemoryRequirements(device, b, &req);
        VkPhysicalDeviceMemoryProperties mp;
        vk.GetPhysicalDeviceMemoryProperties(physical, &mp);
        const VkMemoryPropertyFlags want = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        uint32_t type = UINT32_MAX;
        for (uint32_t i = 0; i < mp.memoryTypeCount; i++)
            if ((req.memoryTypeBits & (1u << i)) && (mp.memoryTypes[i].propertyFlags & want) == want) { type = i; break; }
        if (type == UINT32_MAX) return Status::error("backend_vk: presenter: no host-visible coherent memory for a buffer");
        VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
        ai.allocationSize = req.size;
        ai.memoryTypeIndex = type;
        VK_TRY(vk.AllocateMemory(device, &ai, nullptr, &m));
        VK_TRY(vk.BindBufferMemory(device, b, m, 0));
        VK_TRY(vk.MapMemory(device, m, 0, size, 0, &ptr));
        return {};
    }

    Status ensureBuffers(VkDeviceSize size) {
        if (size <= bufferSize) return {};
        freeBuffers();
        LOCKSTEP_TRY(makeBuffer(size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, staging, stagingMem, stagingPtr));
        LOCKSTEP_TRY(makeBuffer(size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, readback, readbackMem, readbackPtr));
        bufferSize = size;
        return {};
    }

    // --- 3. physical device (llvmpipe first, as VkBackend) and a queue that transfers and presents ---
    Status pickDevice() {
        uint32_t n = 0;
        VK_TRY(vk.EnumeratePhysicalDevices(instance, &n, nullptr));
        std::vector<VkPhysicalDevice> devs(n);
        VK_TRY(vk.EnumeratePhysicalDevices(instance, &n, devs.data()));
        std::stable_sort(devs.begin(), devs.end(), [this](VkPhysicalDevice a, VkPhysicalDevice b) {
            VkPhysicalDeviceProperties pa, pb;
            vk.GetPhysicalDeviceProperties(a, &pa);
            vk.GetPhysicalDeviceProperties(b, &pb);
            return std::strstr(pa.deviceName, "llvmpipe") && !std::strstr(pb.deviceName, "llvmpipe");
        });
        for (VkPhysicalDevice d : devs) {
            uint32_t qn = 0;
            vk.GetPhysicalDeviceQueueFamilyProperties(d, &qn, nullptr);
            std::vector<VkQueueFamilyProperties> q(qn);
            vk.GetPhysicalDeviceQueueFamilyProperties(d, &qn, q.data());
            for (uint32_t i = 0; i < qn && !physical; i++) {
                VkBool32 present = VK_FALSE;
                vk.GetPhysicalDeviceSurfaceSupportKHR(d, i, surface, &present);
                if (present && (q[i].queueFlags & (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_TRANSFER_BIT))) {
                    physical = d;
                    family = i;
                }
            }
            if (physical) break;
        }
        if (!physical) return Status::error("backend_vk: presenter: no Vulkan device can present to this X11 window");
        return {};
    }

    // --- 6. command buffer and synchronisation ---
    Status createSync() {
        VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;  // reset whole before each frame's recording
        pci.queueFamilyIndex = family;
        VK_TRY(vk.CreateCommandPool(device, &pci, nullptr, &pool));
        VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        cai.commandPool = pool;
        cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        cai.commandBufferCount = 1;
        VK_TRY(vk.AllocateCommandBuffers(device, &cai, &cmd));
        VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VK_TRY(vk.CreateSemaphore(device, &sem, nullptr, &acquired));
        VK_TRY(vk.CreateSemaphore(device, &sem, nullptr, &done));
        VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VK_TRY(vk.CreateFence(device, &fci, nullptr, &fence));
        return {};
    }

    void upload(const core::Image& pic, uint32_t w, uint32_t h);
    Status record(uint32_t index, uint32_t w, uint32_t h, bool wantShot, VkBufferImageCopy& shotRegion);
    Status submit(const VkBufferImageCopy* shotRegion, core::Image* shot);

    void freeFramebuffers() {
        for (VkFramebuffer f : framebuffers) vk.DestroyFramebuffer(device, f, nullptr);
        for (VkImageView v : views) vk.DestroyImageView(device, v, nullptr);
        framebuffers.clear();
        views.clear();
    }

    Status createFramebuffers() {
        freeFramebuffers();
        if (!overlay) return {};
        for (VkImage image : images) {
            VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
            vi.image = image;
            vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
            vi.format = format.format;
            vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            views.push_back(VK_NULL_HANDLE);
            VK_TRY(vk.CreateImageView(device, &vi, nullptr, &views.back()));
            VkFramebufferCreateInfo fi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
            fi.renderPass = renderPass;
            fi.attachmentCount = 1;
            fi.pAttachments = &views.back();
            fi.width = extent.width;
            fi.height = extent.height;
            fi.layers = 1;
            framebuffers.push_back(VK_NULL_HANDLE);
            VK_TRY(vk.CreateFramebuffer(device, &fi, nullptr, &framebuffers.back()));
        }
        return {};
    }

    // The overlay's pass: the picture copied in stays (LOAD), the image is in TRANSFER_DST layout
    // before and after, so the frame's other steps do not change; the dependencies order the copy
    // before the overlay's drawing and the drawing before the readback / present transitions.
    Status createRenderPass() {
        VkAttachmentDescription a{};
        a.format = format.format;
        a.samples = VK_SAMPLE_COUNT_1_BIT;
        a.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
        a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        a.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        a.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
        VkSubpassDescription sub{};
        sub.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
        sub.colorAttachmentCount = 1;
        sub.pColorAttachments = &ref;
        VkSubpassDependency deps[2]{};
        deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
        deps[0].dstSubpass = 0;
        deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
        deps[0].srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        deps[1].srcSubpass = 0;
        deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
        deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
        deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
        deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
        deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
        VkRenderPassCreateInfo rpi{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
        rpi.attachmentCount = 1;
        rpi.pAttachments = &a;
        rpi.subpassCount = 1;
        rpi.pSubpasses = &sub;
        rpi.dependencyCount = 2;
        rpi.pDependencies = deps;
        VK_TRY(vk.CreateRenderPass(device, &rpi, nullptr, &renderPass));
        return {};
    }

    // --- swapchain (re)creation: size from the surface, else from the framebuffer ---
    Status recreate(int fbW, int fbH) {
        vk.DeviceWaitIdle(device);
        freeFramebuffers();  // they hold views of the old swapchain's images
        VkSurfaceCapabilitiesKHR caps;
        VK_TRY(vk.GetPhysicalDeviceSurfaceCapabilitiesKHR(physical, surface, &caps));
        VkExtent2D e = caps.currentExtent;
        if (e.width == UINT32_MAX) e = {uint32_t(fbW), uint32_t(fbH)};
        e.width = std::clamp(e.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        e.height = std::clamp(e.height, caps.minImageExtent.height, caps.maxImageExtent.height);
        if (e.width == 0 || e.height == 0) {  // minimised
            extent = e;
            return {};
        }
        canReadBack = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
        if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
            return Status::error("backend_vk: presenter: the surface's images cannot be transfer destinations");
        VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
        ci.surface = surface;
        ci.minImageCount = std::max(caps.minImageCount, 2u);
        if (caps.maxImageCount) ci.minImageCount = std::min(ci.minImageCount, caps.maxImageCount);
        ci.imageFormat = format.format;
        ci.imageColorSpace = format.colorSpace;
        ci.imageExtent = e;
        ci.imageArrayLayers = 1;
        ci.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | (canReadBack ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0) |
                        (overlay ? VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT : 0);
        ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
        ci.preTransform = caps.currentTransform;
        ci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                                ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                                : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
        ci.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always there; the swap-interval-1 of Vulkan
        ci.clipped = VK_TRUE;
        ci.oldSwapchain = swapchain;
        VkSwapchainKHR next = VK_NULL_HANDLE;
        VK_TRY(vk.CreateSwapchainKHR(device, &ci, nullptr, &next));
        if (swapchain) vk.DestroySwapchainKHR(device, swapchain, nullptr);
        swapchain = next;
        uint32_t n = 0;
        VK_TRY(vk.GetSwapchainImagesKHR(device, swapchain, &n, nullptr));
        images.resize(n);
        VK_TRY(vk.GetSwapchainImagesKHR(device, swapchain, &n, images.data()));
        extent = e;
        return createFramebuffers();
    }
};

VkPresenter::VkPresenter() : impl_(std::make_unique<Impl>()) {}
VkPresenter::~VkPresenter() = default;

Status VkPresenter::create(void* x11Display, unsigned long x11Window, std::unique_ptr<VkPresenter>& out) {
    std::unique_ptr<VkPresenter> p(new VkPresenter);
    Impl& m = *p->impl_;
    Vk& vk = m.vk;
    LOCKSTEP_TRY(vk.loadGlobal());
    // --- 1. instance with the surface extensions ---
    const char* exts[] = {VK_KHR_SURFACE_EXTENSION_NAME, VK_KHR_XLIB_SURFACE_EXTENSION_NAME};
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "lockstep view";
    app.apiVersion = VK_API_VERSION_1_1;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ici.pApplicationInfo = &app;
    ici.enabledExtensionCount = 2;
    ici.ppEnabledExtensionNames = exts;
    VK_TRY(vk.CreateInstance(&ici, nullptr, &m.instance));
    LOCKSTEP_TRY(vk.loadInstance(m.instance, false));
    if (!vk.hasSurface()) return Status::error("backend_vk: presenter: the instance has no VK_KHR_xlib_surface");
    // --- 2. surface of the X11 window ---
    VkXlibSurfaceCreateInfoKHR sci{VK_STRUCTURE_TYPE_XLIB_SURFACE_CREATE_INFO_KHR};
    sci.dpy = static_cast<Display*>(x11Display);
    sci.window = Window(x11Window);
    VK_TRY(vk.CreateXlibSurfaceKHR(m.instance, &sci, nullptr, &m.surface));
    LOCKSTEP_TRY(m.pickDevice());
    vk.GetPhysicalDeviceProperties(m.physical, &m.props);
    // --- 4. device with VK_KHR_swapchain ---
    const float prio = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = m.family;
    qci.queueCount = 1;
    qci.pQueuePriorities = &prio;
    const char* devExts[] = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = 1;
    dci.ppEnabledExtensionNames = devExts;
    VK_TRY(vk.CreateDevice(m.physical, &dci, nullptr, &m.device));
    LOCKSTEP_TRY(vk.loadDevice(m.device));
    if (!vk.hasSwapchain()) return Status::error("backend_vk: presenter: the device has no VK_KHR_swapchain");
    vk.GetDeviceQueue(m.device, m.family, 0, &m.queue);
    // --- 5. surface format: UNORM bytes as they are (no sRGB encoding) ---
    uint32_t fn = 0;
    VK_TRY(vk.GetPhysicalDeviceSurfaceFormatsKHR(m.physical, m.surface, &fn, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(fn);
    VK_TRY(vk.GetPhysicalDeviceSurfaceFormatsKHR(m.physical, m.surface, &fn, formats.data()));
    bool found = false;
    for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
        for (const auto& f : formats)
            if (!found && f.format == want) { m.format = f; found = true; }
    if (!found) return Status::error("backend_vk: presenter: the surface offers neither B8G8R8A8_UNORM nor R8G8B8A8_UNORM");
    LOCKSTEP_TRY(m.createSync());
    out = std::move(p);
    return {};
}

namespace {
void barrier(Vk& vk, VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags srcAccess, VkAccessFlags dstAccess) {
    VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    b.srcAccessMask = srcAccess;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vk.CmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 1, &b);
}
}  // namespace

// --- one frame, in phases ---

// The picture's rows into the staging buffer, in the swapchain's byte order (w x h of it).
void VkPresenter::Impl::upload(const core::Image& pic, uint32_t w, uint32_t h) {
    const bool bgra = format.format == VK_FORMAT_B8G8R8A8_UNORM;
    auto* dst = static_cast<std::uint8_t*>(stagingPtr);
    for (uint32_t y = 0; y < h; y++)
        for (uint32_t x = 0; x < w; x++) {
            const std::uint8_t* s = &pic.rgba[(std::size_t(y) * pic.width + x) * 4];
            std::uint8_t* d = &dst[(std::size_t(y) * w + x) * 4];
            d[0] = bgra ? s[2] : s[0];
            d[1] = s[1];
            d[2] = bgra ? s[0] : s[2];
            d[3] = 255;
        }
}

// UNDEFINED -> TRANSFER_DST, [clear], copy, [overlay pass], [TRANSFER_SRC + copy out], PRESENT_SRC.
// `shotRegion` is what a screenshot holds: the picture, or with an overlay the whole image.
Status VkPresenter::Impl::record(uint32_t index, uint32_t w, uint32_t h, bool wantShot, VkBufferImageCopy& shotRegion) {
    const VkImage image = images[index];
    VK_TRY(vk.ResetCommandPool(device, pool, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_TRY(vk.BeginCommandBuffer(cmd, &bi));
    barrier(vk, cmd, image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT);
    if (w < extent.width || h < extent.height) {
        const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vk.CmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
        barrier(vk, cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
                VK_ACCESS_TRANSFER_WRITE_BIT);
    }
    VkBufferImageCopy region{};
    region.bufferRowLength = w;
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {w, h, 1};
    if (w && h) vk.CmdCopyBufferToImage(cmd, staging, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    shotRegion = region;
    if (overlay) {
        shotRegion.bufferRowLength = extent.width;
        shotRegion.imageExtent = {extent.width, extent.height, 1};
    }
    if (overlay && index < framebuffers.size()) {  // the overlay, over the copied picture
        VkRenderPassBeginInfo rbi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        rbi.renderPass = renderPass;
        rbi.framebuffer = framebuffers[index];
        rbi.renderArea = {{0, 0}, extent};
        vk.CmdBeginRenderPass(cmd, &rbi, VK_SUBPASS_CONTENTS_INLINE);
        overlay->record(cmd);
        vk.CmdEndRenderPass(cmd);
    }
    VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    if (wantShot) {
        barrier(vk, cmd, image, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT);
        layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
        vk.CmdCopyImageToBuffer(cmd, image, layout, readback, 1, &shotRegion);
        VkBufferMemoryBarrier bb{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
        bb.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
        bb.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
        bb.srcQueueFamilyIndex = bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        bb.buffer = readback;
        bb.size = VK_WHOLE_SIZE;
        vk.CmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &bb, 0, nullptr);
    }
    barrier(vk, cmd, image, layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT, 0);
    VK_TRY(vk.EndCommandBuffer(cmd));
    return {};
}

// Submit after the acquire, wait on the fence, then the screenshot's bytes back in RGBA order.
Status VkPresenter::Impl::submit(const VkBufferImageCopy* shotRegion, core::Image* shot) {
    const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.waitSemaphoreCount = 1;
    si.pWaitSemaphores = &acquired;
    si.pWaitDstStageMask = &waitStage;
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    si.signalSemaphoreCount = 1;
    si.pSignalSemaphores = &done;
    VK_TRY(vk.ResetFences(device, 1, &fence));
    VK_TRY(vk.QueueSubmit(queue, 1, &si, fence));
    VK_TRY(vk.WaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));
    if (!shot) return {};
    const bool bgra = format.format == VK_FORMAT_B8G8R8A8_UNORM;
    const uint32_t sw = shotRegion->imageExtent.width, sh = shotRegion->imageExtent.height;
    shot->resize(int(sw), int(sh));
    const auto* src = static_cast<const std::uint8_t*>(readbackPtr);
    for (std::size_t i = 0; i < std::size_t(sw) * sh; i++) {
        shot->rgba[i * 4 + 0] = bgra ? src[i * 4 + 2] : src[i * 4 + 0];
        shot->rgba[i * 4 + 1] = src[i * 4 + 1];
        shot->rgba[i * 4 + 2] = bgra ? src[i * 4 + 0] : src[i * 4 + 2];
        shot->rgba[i * 4 + 3] = src[i * 4 + 3];
    }
    return {};
}

Status VkPresenter::present(const core::Image& pic, int fbW, int fbH, core::Image* shot, bool& presented) {
    Impl& m = *impl_;
    Vk& vk = m.vk;
    presented = false;
    if (fbW <= 0 || fbH <= 0) return {};  // minimised: nothing to show
    if (!m.swapchain || m.extent.width != uint32_t(fbW) || m.extent.height != uint32_t(fbH)) LOCKSTEP_TRY(m.recreate(fbW, fbH));
    if (m.extent.width == 0 || m.extent.height == 0) return {};
    if (shot && !m.canReadBack) return Status::error("backend_vk: presenter: the surface's images cannot be read back (no TRANSFER_SRC usage)");

    uint32_t index = 0;
    VkResult r = vk.AcquireNextImageKHR(m.device, m.swapchain, UINT64_MAX, m.acquired, VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {  // resized between our size check and the acquire: next frame
        LOCKSTEP_TRY(m.recreate(fbW, fbH));
        return {};
    }
    if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) return vkError("vkAcquireNextImageKHR", r, __FILE__, __LINE__);

    const uint32_t w = std::min(uint32_t(pic.width), m.extent.width), h = std::min(uint32_t(pic.height), m.extent.height);
    LOCKSTEP_TRY(m.ensureBuffers(VkDeviceSize(m.extent.width) * m.extent.height * 4));
    m.upload(pic, w, h);
    VkBufferImageCopy shotRegion{};
    LOCKSTEP_TRY(m.record(index, w, h, shot != nullptr, shotRegion));
    LOCKSTEP_TRY(m.submit(&shotRegion, shot));

    VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    pi.waitSemaphoreCount = 1;
    pi.pWaitSemaphores = &m.done;
    pi.swapchainCount = 1;
    pi.pSwapchains = &m.swapchain;
    pi.pImageIndices = &index;
    r = vk.QueuePresentKHR(m.queue, &pi);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) {
        LOCKSTEP_TRY(m.recreate(fbW, fbH));
    } else if (r != VK_SUCCESS) {
        return vkError("vkQueuePresentKHR", r, __FILE__, __LINE__);
    }
    presented = true;
    return {};
}

Status VkPresenter::setOverlay(PresenterOverlay* overlay) {
    Impl& m = *impl_;
    m.vk.DeviceWaitIdle(m.device);
    if (m.overlay) m.overlay->detach();
    m.overlay = nullptr;
    if (!overlay) return m.createFramebuffers();
    if (!m.renderPass) LOCKSTEP_TRY(m.createRenderPass());
    PresenterTarget t;
    t.instance = m.instance;
    t.physical = m.physical;
    t.device = m.device;
    t.queueFamily = m.family;
    t.queue = m.queue;
    t.renderPass = m.renderPass;
    LOCKSTEP_TRY(overlay->attach(t));
    m.overlay = overlay;
    if (m.swapchain) LOCKSTEP_TRY(m.recreate(int(m.extent.width), int(m.extent.height)));  // images need COLOR_ATTACHMENT usage
    return {};
}

std::string VkPresenter::info() const {
    const Impl& m = *impl_;
    const uint32_t v = m.props.apiVersion, d = m.props.driverVersion;
    char b[512];
    std::snprintf(b, sizeof b,
                  "Vulkan device %s\nVulkan API %u.%u.%u\nVulkan driver version 0x%08x\nsurface VK_KHR_xlib_surface, format %s, "
                  "present mode FIFO, %zu images of %ux%u\n",
                  m.props.deviceName, VK_API_VERSION_MAJOR(v), VK_API_VERSION_MINOR(v), VK_API_VERSION_PATCH(v), d,
                  m.format.format == VK_FORMAT_B8G8R8A8_UNORM ? "B8G8R8A8_UNORM" : "R8G8B8A8_UNORM", m.images.size(), m.extent.width,
                  m.extent.height);
    return b;
}

}  // namespace lockstep::backend_vk
