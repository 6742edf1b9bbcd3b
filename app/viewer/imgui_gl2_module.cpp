// app/viewer/imgui_gl2_module.cpp — Dear ImGui's OpenGL2 backend (Debian's libimgui, unchanged), as
// a module that `lockstep view --backend gl` loads with dlopen(RTLD_LOCAL) and no other command.
//
// Why a module: the backend calls gl* directly, so it must link a GL library (glvnd's
// libOpenGL.so.0). Linked into the lockstep executable, that library would come first in the
// global scope, and GLU's gl* references would bind to it even in processes that draw with OSMesa,
// where they would go nowhere (docs/design-notes.md, "One GL library per process"). Loaded locally
// and only by the GL window — whose context is EGL's, through glvnd, which libGLU already loaded —
// its gl* calls reach the window's context. The module has its own copy of ImGui's code; each call
// makes the viewer's ImGui context current in that copy first (ImGui's documented way across
// shared-library boundaries).
#include <imgui.h>
#include <backends/imgui_impl_opengl2.h>

#define LOCKSTEP_EXPORT extern "C" __attribute__((visibility("default")))

LOCKSTEP_EXPORT bool lockstepImguiGl2Init(ImGuiContext* ctx) {
    ImGui::SetCurrentContext(ctx);
    return ImGui_ImplOpenGL2_Init();
}

// With the window's GL context current: the font texture on the first call.
LOCKSTEP_EXPORT void lockstepImguiGl2NewFrame(ImGuiContext* ctx) {
    ImGui::SetCurrentContext(ctx);
    ImGui_ImplOpenGL2_NewFrame();
}

LOCKSTEP_EXPORT void lockstepImguiGl2Render(ImGuiContext* ctx, ImDrawData* data) {
    ImGui::SetCurrentContext(ctx);
    ImGui_ImplOpenGL2_RenderDrawData(data);
}

LOCKSTEP_EXPORT void lockstepImguiGl2Shutdown(ImGuiContext* ctx) {
    ImGui::SetCurrentContext(ctx);
    ImGui_ImplOpenGL2_Shutdown();
}
