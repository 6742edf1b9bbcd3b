// app/cmd_info.cpp — `lockstep info`: what the manual's §1 reads at start-up, per context kind.
//
// One GL library per process (docs/design-notes.md), so `lockstep info` runs itself once per GL
// kind (`lockstep info --kind osmesa|egl|zink|window`) and reads Vulkan in its own process.
// Per GL kind: GL_VENDOR, GL_RENDERER, GL_VERSION, the extension count (all of them with
// --extensions), the extensions Lockstep needs and which are missing; the window kind adds the
// pixel format and swap control it got. Vulkan: every device, its driver, driver version and API
// version, and the device extensions backend_vk needs.
#include <GL/gl.h>
#ifdef LOCKSTEP_VIEWER
#include <GLFW/glfw3.h>
typedef struct _XDisplay Display;  // Xlib's typedefs, without <X11/Xlib.h> (see cmd_view.cpp)
typedef unsigned long Window;
extern "C" {
Display* glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow* window);
}
#endif
#include <vulkan/vulkan.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/commands.h"
#include "backend_gl/gl_context.h"

namespace lockstep::app {

namespace {

struct InfoArgs {
    std::string kind;  // empty: all, each GL kind in a child process
    bool extensions = false;
};

bool hasWord(const std::string& list, const std::string& w) {
    std::istringstream in(list);
    for (std::string x; in >> x;)
        if (x == w) return true;
    return false;
}

// The GL side of §1 for a current context.
int printGl(backend_gl::GlContext& ctx, bool all) {
    auto getString = reinterpret_cast<const GLubyte* (*)(GLenum)>(ctx.proc("glGetString"));
    if (!getString) {
        std::printf("  error: glGetString not found\n");
        return kFailure;
    }
    auto str = [&](GLenum e) { const GLubyte* p = getString(e); return std::string(p ? reinterpret_cast<const char*>(p) : "(null)"); };
    const std::string version = str(GL_VERSION), ext = str(GL_EXTENSIONS);
    std::printf("  GL_VENDOR      %s\n  GL_RENDERER    %s\n  GL_VERSION     %s\n", str(GL_VENDOR).c_str(), str(GL_RENDERER).c_str(), version.c_str());
    std::istringstream in(ext);
    std::vector<std::string> list;
    for (std::string x; in >> x;) list.push_back(x);
    std::printf("  GL_EXTENSIONS  %zu%s\n", list.size(), all ? ":" : " (all of them with --extensions)");
    if (all)
        for (const auto& e : list) std::printf("    %s\n", e.c_str());
    const int major = std::atoi(version.c_str());
    const double ver = std::atof(version.c_str());
    struct Need { const char* what; bool ok; };
    const Need needs[] = {
        {"framebuffer objects (GL 3.0, GL_ARB_framebuffer_object, or GL_EXT_framebuffer_object + GL_EXT_packed_depth_stencil)",
         major >= 3 || hasWord(ext, "GL_ARB_framebuffer_object") || (hasWord(ext, "GL_EXT_framebuffer_object") && hasWord(ext, "GL_EXT_packed_depth_stencil"))},
        {"buffer objects (GL 1.5 or GL_ARB_vertex_buffer_object)", ver >= 1.5 || hasWord(ext, "GL_ARB_vertex_buffer_object")},
        {"the compatibility profile (glBegin, glLightfv, the matrix stack)", version.find("Core Profile") == std::string::npos},
    };
    int missing = 0;
    for (const Need& n : needs) {
        std::printf("  needs %-8s %s\n", n.ok ? "ok" : "MISSING", n.what);
        missing += !n.ok;
    }
    return missing ? kFailure : kOk;
}

int infoGlKind(const std::string& kind, bool all) {
    std::printf("%s\n", kind == "osmesa" ? "OSMesa (llvmpipe)" : kind == "egl" ? "EGL surfaceless (llvmpipe)" : kind == "zink" ? "EGL zink (GL on Vulkan)" : "window GL (EGL on X11)");
    std::unique_ptr<backend_gl::GlContext> ctx;
    if (kind == "window") {
#ifdef LOCKSTEP_VIEWER
        if (!glfwInit()) {
            std::printf("  not available: no X display (DISPLAY unset or unreachable)\n");
            return kFailure;
        }
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        GLFWwindow* win = glfwCreateWindow(64, 64, "lockstep info", nullptr, nullptr);
        if (!win) {
            std::printf("  not available: glfwCreateWindow failed\n");
            return kFailure;
        }
        backend_gl::setGlWindowTarget({glfwGetX11Display(), glfwGetX11Window(win)});
        core::Status s = backend_gl::createGlContext(backend_gl::GlDriver::Egl, ctx);
        backend_gl::setGlWindowTarget({});
        if (!s) {
            std::printf("  error: %s\n", s.message().c_str());
            return kFailure;
        }
        std::istringstream in(ctx->windowInfo());
        for (std::string line; std::getline(in, line);) std::printf("  %s\n", line.c_str());
        const int r = printGl(*ctx, all);
        ctx.reset();
        glfwDestroyWindow(win);
        glfwTerminate();
        return r;
#else
        std::printf("  not built (LOCKSTEP_VIEWER=OFF)\n");
        return kFailure;
#endif
    }
    backend_gl::GlDriver d;
    if (!backend_gl::parseGlDriver(kind, d)) return kBadInput;
    if (core::Status s = backend_gl::createGlContext(d, ctx); !s) {
        std::printf("  error: %s\n", s.message().c_str());
        return kFailure;
    }
    return printGl(*ctx, all);
}

int infoVulkan(bool all) {
    std::printf("Vulkan\n");
    VkApplicationInfo app{};
    app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
    app.pApplicationName = "lockstep info";
    app.apiVersion = VK_API_VERSION_1_1;
    VkInstanceCreateInfo ici{};
    ici.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
    ici.pApplicationInfo = &app;
    VkInstance inst = VK_NULL_HANDLE;
    if (VkResult r = vkCreateInstance(&ici, nullptr, &inst); r != VK_SUCCESS) {
        std::printf("  error: vkCreateInstance failed (%d): no Vulkan loader or driver\n", int(r));
        return kFailure;
    }
    uint32_t iv = 0;
    vkEnumerateInstanceVersion(&iv);
    std::printf("  loader API     %u.%u.%u\n", VK_API_VERSION_MAJOR(iv), VK_API_VERSION_MINOR(iv), VK_API_VERSION_PATCH(iv));
    uint32_t n = 0;
    vkEnumeratePhysicalDevices(inst, &n, nullptr);
    std::vector<VkPhysicalDevice> devs(n);
    vkEnumeratePhysicalDevices(inst, &n, devs.data());
    int result = n ? kOk : kFailure;
    for (VkPhysicalDevice d : devs) {
        VkPhysicalDeviceDriverProperties drv{};
        drv.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
        VkPhysicalDeviceProperties2 p2{};
        p2.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
        p2.pNext = &drv;
        vkGetPhysicalDeviceProperties2(d, &p2);
        const VkPhysicalDeviceProperties& p = p2.properties;
        std::printf("  device         %s\n  driver         %s (%s), driver version 0x%08x\n  API version    %u.%u.%u\n", p.deviceName,
                    drv.driverName, drv.driverInfo, p.driverVersion, VK_API_VERSION_MAJOR(p.apiVersion), VK_API_VERSION_MINOR(p.apiVersion),
                    VK_API_VERSION_PATCH(p.apiVersion));
        uint32_t en = 0;
        vkEnumerateDeviceExtensionProperties(d, nullptr, &en, nullptr);
        std::vector<VkExtensionProperties> ext(en);
        vkEnumerateDeviceExtensionProperties(d, nullptr, &en, ext.data());
        std::printf("  extensions     %u%s\n", en, all ? ":" : "");
        if (all)
            for (const auto& e : ext) std::printf("    %s\n", e.extensionName);
        // backend_vk's required device extensions (vk_backend.cpp), and the viewer's.
        for (const char* want : {VK_EXT_PROVOKING_VERTEX_EXTENSION_NAME, VK_EXT_DEPTH_CLIP_CONTROL_EXTENSION_NAME,
                                 VK_EXT_LINE_RASTERIZATION_EXTENSION_NAME, VK_KHR_SWAPCHAIN_EXTENSION_NAME}) {
            bool ok = false;
            for (const auto& e : ext) ok = ok || std::strcmp(e.extensionName, want) == 0;
            const bool viewerOnly = std::strcmp(want, VK_KHR_SWAPCHAIN_EXTENSION_NAME) == 0;
            std::printf("  needs %-8s %s%s\n", ok ? "ok" : "MISSING", want, viewerOnly ? " (lockstep view only)" : "");
            if (!ok && !viewerOnly && std::strstr(p.deviceName, "llvmpipe")) result = kFailure;
        }
    }
    uint32_t ien = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &ien, nullptr);
    std::vector<VkExtensionProperties> iext(ien);
    vkEnumerateInstanceExtensionProperties(nullptr, &ien, iext.data());
    for (const char* want : {VK_KHR_SURFACE_EXTENSION_NAME, "VK_KHR_xlib_surface"}) {
        bool ok = false;
        for (const auto& e : iext) ok = ok || std::strcmp(e.extensionName, want) == 0;
        std::printf("  instance %-5s %s (lockstep view)\n", ok ? "ok" : "MISSING", want);
    }
    vkDestroyInstance(inst, nullptr);
    return result;
}

int run(const InfoArgs& a) {
    if (!a.kind.empty()) {
        if (a.kind == "vulkan") return infoVulkan(a.extensions);
        if (a.kind != "osmesa" && a.kind != "egl" && a.kind != "zink" && a.kind != "window") {
            std::fprintf(stderr, "lockstep info: --kind '%s': expected osmesa, egl, zink, window or vulkan\n", a.kind.c_str());
            return kBadInput;
        }
        return infoGlKind(a.kind, a.extensions);
    }
    // One child process per GL kind: each loads its own GL library.
    int worst = kOk;
    char self[4096];
    const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
    if (len <= 0) {
        std::fprintf(stderr, "lockstep info: cannot find its own executable (/proc/self/exe)\n");
        return kFailure;
    }
    self[len] = 0;
    for (const char* k : {"osmesa", "egl", "zink", "window"}) {
        const std::string cmd = "'" + std::string(self) + "' info --kind " + k + (a.extensions ? " --extensions" : "") + " 2>&1";
        FILE* p = popen(cmd.c_str(), "r");
        if (!p) {
            std::printf("%s\n  error: cannot run %s\n", k, cmd.c_str());
            continue;
        }
        std::array<char, 4096> buf;
        while (std::fgets(buf.data(), int(buf.size()), p)) std::fputs(buf.data(), stdout);
        const int st = pclose(p);
        if (std::strcmp(k, "window") != 0 && st != 0) worst = kFailure;  // no display is not an error
        std::fflush(stdout);
    }
    const int v = infoVulkan(a.extensions);
    return worst != kOk ? worst : v;
}

}  // namespace

void addInfo(CLI::App& app, int& result) {
    auto args = std::make_shared<InfoArgs>();
    CLI::App* cmd = app.add_subcommand("info", "What each GL context kind and Vulkan report at start-up (the manual's §1), and what Lockstep needs");
    cmd->add_option("--kind", args->kind, "only one: osmesa, egl, zink, window or vulkan");
    cmd->add_flag("--extensions", args->extensions, "list every extension");
    cmd->callback([args, &result] { result = run(*args); });
}

}  // namespace lockstep::app
