// app/viewer/tutor_window.h — the tutor panel in the viewer's window, through Dear ImGui's own
// backends from Debian's libimgui:
//   - GLFW (imgui_impl_glfw): mouse, wheel and keys, chained before the viewer's own callbacks;
//   - OpenGL2 (imgui_impl_opengl2), `--backend gl`: drawn into the window's back buffer, in the
//     window's EGL context, after backend_gl's picture is blitted and before the swap (and the
//     screenshot). It lives in a module loaded only then (app/viewer/imgui_gl2_module.cpp says why);
//   - Vulkan (imgui_impl_vulkan), `--backend vk|split`: recorded into the swapchain image by the
//     presenter, in its overlay render pass, after the picture is copied in.
// Frame order: newFrame() (both backends' NewFrame), Tutor::layout(), then the GL window's
// present() calls renderGl(), or the presenter records the overlay.
#pragma once
#include <memory>

#include "app/viewer/tutor.h"
#include "backend_vk/vk_swapchain.h"
#include "core/status.h"

struct GLFWwindow;

namespace lockstep::app::viewer {

class TutorWindow : public backend_vk::PresenterOverlay {
public:
    enum class Api { OpenGL2, Vulkan };
    // Installs the GLFW backend on `window` (after the viewer's callbacks, so it chains to them);
    // OpenGL2: loads the module and initialises it (the window's GL context must be current).
    static core::Status create(GLFWwindow* window, Tutor& tutor, Api api, std::unique_ptr<TutorWindow>& out);
    ~TutorWindow() override;

    core::Status newFrame();  // OpenGL2: with the window's GL context current
    void renderGl();          // OpenGL2: ImGui_ImplOpenGL2_RenderDrawData of the laid-out panel

    // PresenterOverlay (Vulkan): ImGui_ImplVulkan_Init with the presenter's render pass, fonts
    // uploaded; each frame ImGui_ImplVulkan_RenderDrawData.
    core::Status attach(const backend_vk::PresenterTarget& target) override;
    void record(VkCommandBuffer cmd) override;
    void detach() override;

    struct Impl;
private:
    TutorWindow();
    std::unique_ptr<Impl> impl_;
};

}  // namespace lockstep::app::viewer
