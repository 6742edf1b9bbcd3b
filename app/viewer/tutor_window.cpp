// app/viewer/tutor_window.cpp — see tutor_window.h.
#include "app/viewer/tutor_window.h"

#include <dlfcn.h>
#include <unistd.h>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include <GLFW/glfw3.h>

#include <climits>
#include <string>

namespace lockstep::app::viewer {

using core::Status;

namespace {

constexpr const char* kModule = "liblockstep_imgui_gl2.so";

// Beside the executable (the build tree) or in ../lib/lockstep (installed).
std::string executableDir() {
    char buf[PATH_MAX];
    const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) return ".";
    std::string p(buf, std::size_t(n));
    return p.substr(0, p.find_last_of('/'));
}

VkResult g_lastVkError = VK_SUCCESS;
void checkVk(VkResult r) {
    if (r < 0) g_lastVkError = r;
}

}  // namespace

struct TutorWindow::Impl {
    Tutor* tutor = nullptr;
    Api api = Api::Vulkan;
    bool glfw = false;
    // OpenGL2 module
    void* module = nullptr;
    bool (*gl2Init)(ImGuiContext*) = nullptr;
    void (*gl2NewFrame)(ImGuiContext*) = nullptr;
    void (*gl2Render)(ImGuiContext*, ImDrawData*) = nullptr;
    void (*gl2Shutdown)(ImGuiContext*) = nullptr;
    bool gl2 = false;
    // Vulkan
    backend_vk::PresenterTarget target;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    bool vulkan = false;

    Status loadModule() {
        std::string tried;
        const std::string dir = executableDir();
        for (const std::string& path : {dir + "/" + kModule, dir + "/../lib/lockstep/" + kModule}) {
            module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
            if (module) break;
            const char* e = dlerror();
            tried += "\n  " + path + ": " + (e ? e : "?");
        }
        if (!module) return Status::error("tutor: cannot load ImGui's OpenGL2 backend module" + tried);
        auto sym = [&](const char* name, auto& fn) {
            fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(module, name));
            return fn != nullptr;
        };
        if (!sym("lockstepImguiGl2Init", gl2Init) || !sym("lockstepImguiGl2NewFrame", gl2NewFrame) ||
            !sym("lockstepImguiGl2Render", gl2Render) || !sym("lockstepImguiGl2Shutdown", gl2Shutdown))
            return Status::error(std::string("tutor: ") + kModule + " lacks its entry points");
        return {};
    }
};

TutorWindow::TutorWindow() : impl_(std::make_unique<Impl>()) {}

TutorWindow::~TutorWindow() {
    Impl& m = *impl_;
    ImGui::SetCurrentContext(m.tutor->context());
    if (m.gl2) m.gl2Shutdown(m.tutor->context());
    if (m.vulkan) detach();
    if (m.glfw) ImGui_ImplGlfw_Shutdown();
    // The module stays loaded: nothing of it runs after this.
}

Status TutorWindow::create(GLFWwindow* window, Tutor& tutor, Api api, std::unique_ptr<TutorWindow>& out) {
    std::unique_ptr<TutorWindow> w(new TutorWindow);
    Impl& m = *w->impl_;
    m.tutor = &tutor;
    m.api = api;
    ImGui::SetCurrentContext(tutor.context());
    // The GL window's context is backend_gl's (EGL), not GLFW's: for GLFW it is "other".
    m.glfw = api == Api::Vulkan ? ImGui_ImplGlfw_InitForVulkan(window, true) : ImGui_ImplGlfw_InitForOther(window, true);
    if (!m.glfw) return Status::error("tutor: ImGui_ImplGlfw_Init failed");
    if (api == Api::OpenGL2) {
        LOCKSTEP_TRY(m.loadModule());
        if (!m.gl2Init(tutor.context())) return Status::error("tutor: ImGui_ImplOpenGL2_Init failed");
        m.gl2 = true;
    }
    out = std::move(w);
    return {};
}

Status TutorWindow::newFrame() {
    Impl& m = *impl_;
    ImGui::SetCurrentContext(m.tutor->context());
    if (m.gl2) m.gl2NewFrame(m.tutor->context());
    if (m.vulkan) ImGui_ImplVulkan_NewFrame();
    if (m.api == Api::Vulkan && !m.vulkan) return Status::error("tutor: the Vulkan overlay is not attached to the presenter");
    ImGui_ImplGlfw_NewFrame();
    return {};
}

void TutorWindow::renderGl() {
    Impl& m = *impl_;
    if (m.gl2) m.gl2Render(m.tutor->context(), m.tutor->drawData());
}

Status TutorWindow::attach(const backend_vk::PresenterTarget& t) {
    Impl& m = *impl_;
    m.target = t;
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    dpi.maxSets = 1;  // ImGui 1.86: the font's set
    dpi.poolSizeCount = 1;
    dpi.pPoolSizes = &size;
    if (VkResult r = vkCreateDescriptorPool(t.device, &dpi, nullptr, &m.pool); r != VK_SUCCESS)
        return Status::error("tutor: vkCreateDescriptorPool failed (" + std::to_string(int(r)) + ")");
    ImGui::SetCurrentContext(m.tutor->context());
    ImGui_ImplVulkan_InitInfo ii{};
    ii.Instance = t.instance;
    ii.PhysicalDevice = t.physical;
    ii.Device = t.device;
    ii.QueueFamily = t.queueFamily;
    ii.Queue = t.queue;
    ii.DescriptorPool = m.pool;
    ii.MinImageCount = t.minImageCount;
    ii.ImageCount = t.imageCount;
    ii.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    ii.CheckVkResultFn = checkVk;
    if (!ImGui_ImplVulkan_Init(&ii, t.renderPass)) return Status::error("tutor: ImGui_ImplVulkan_Init failed");
    m.vulkan = true;
    // The font atlas, uploaded once with a command buffer of our own.
    VkCommandPool cp = VK_NULL_HANDLE;
    VkCommandPoolCreateInfo cpi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    cpi.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    cpi.queueFamilyIndex = t.queueFamily;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    cai.commandBufferCount = 1;
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    bool ok = vkCreateCommandPool(t.device, &cpi, nullptr, &cp) == VK_SUCCESS;
    cai.commandPool = cp;
    ok = ok && vkAllocateCommandBuffers(t.device, &cai, &cmd) == VK_SUCCESS && vkBeginCommandBuffer(cmd, &bi) == VK_SUCCESS &&
         ImGui_ImplVulkan_CreateFontsTexture(cmd) && vkEndCommandBuffer(cmd) == VK_SUCCESS &&
         vkQueueSubmit(t.queue, 1, &si, VK_NULL_HANDLE) == VK_SUCCESS && vkQueueWaitIdle(t.queue) == VK_SUCCESS;
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    if (cp) vkDestroyCommandPool(t.device, cp, nullptr);
    if (!ok || g_lastVkError != VK_SUCCESS) return Status::error("tutor: uploading ImGui's font atlas to Vulkan failed");
    return {};
}

void TutorWindow::record(VkCommandBuffer cmd) {
    Impl& m = *impl_;
    if (!m.vulkan) return;
    ImDrawData* dd = m.tutor->drawData();
    if (dd && dd->Valid) ImGui_ImplVulkan_RenderDrawData(dd, cmd);
}

void TutorWindow::detach() {
    Impl& m = *impl_;
    if (!m.vulkan) return;
    ImGui::SetCurrentContext(m.tutor->context());
    ImGui_ImplVulkan_Shutdown();
    if (m.pool) vkDestroyDescriptorPool(m.target.device, m.pool, nullptr);
    m.pool = VK_NULL_HANDLE;
    m.vulkan = false;
}

}  // namespace lockstep::app::viewer
