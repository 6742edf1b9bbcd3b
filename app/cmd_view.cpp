// app/cmd_view.cpp — `lockstep view`: the model in a window, on GL, Vulkan or both side by side.
//
//   gl     a GLFW window (GLFW_NO_API) given the manual's §1 GL set-up through EGL on X11
//          (backend_gl/gl_window.h); backend_gl draws each Frame and its FBO is blitted to the
//          window and swapped.
//   vk     backend_vk draws each Frame offscreen; the read-back picture is copied into a Vulkan
//          swapchain image of the window and presented (backend_vk/vk_swapchain.h).
//   split  both backends draw the same Frame offscreen (GL on --gl-driver, default osmesa); the
//          window shows GL | Vulkan | difference heat map through the Vulkan swapchain, with the
//          frame's agreement and worst pixel in the title (and on stdout in scripted runs).
// The state the keys and scripts change lives in app/viewer/view_state.h (window-free, tested).
#include <GLFW/glfw3.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/viewer/script.h"
#include "app/viewer/split.h"
#include "app/viewer/tutor.h"
#include "app/viewer/tutor_window.h"
#include "app/viewer/view_state.h"
#include "backend_gl/gl_backend.h"
#include "backend_gl/gl_window.h"
#include "backend_vk/vk_backend.h"
#include "backend_vk/vk_swapchain.h"
#include "core/image.h"
#include "core/io/case_file.h"
#include "core/io/load.h"

// From glfw3native.h (which drags in Xrandr headers, and Xlib's `#define Status int`): the X11
// handles of a GLFW window, with Xlib's own typedefs.
typedef struct _XDisplay Display;
typedef unsigned long Window;
extern "C" {
Display* glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow* window);
}

namespace lockstep::app {

namespace {

using viewer::ViewState;
using viewer::agreement;
using viewer::composite;
using viewer::kGap;

struct ViewArgs {
    std::string model = "desk-fan";
    std::string backend = "gl";
    std::string size = "640x480";
    std::string glDriver = "osmesa";  // split only
    std::string script;
    std::string screenshot;
    int frames = 0;
    bool keys = false;
    bool tutor = false, noTutor = false;
};

constexpr int kPanel = 460;  // width of the tutor panel, right of the pictures

int fail(int code, const std::string& msg) {
    std::fprintf(stderr, "lockstep view: %s\n", msg.c_str());
    return code;
}

std::string keyName(int key) {
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return std::string(1, char('A' + key - GLFW_KEY_A));
    if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return std::string(1, char('0' + key - GLFW_KEY_0));
    if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return "F" + std::to_string(key - GLFW_KEY_F1 + 1);
    switch (key) {
        case GLFW_KEY_SPACE: return "Space";
        case GLFW_KEY_PERIOD: return "Period";
        case GLFW_KEY_MINUS: return "Minus";
        case GLFW_KEY_EQUAL: return "Equal";
        case GLFW_KEY_BACKSPACE: return "Backspace";
        case GLFW_KEY_HOME: return "Home";
        case GLFW_KEY_LEFT: return "Left";
        case GLFW_KEY_RIGHT: return "Right";
        case GLFW_KEY_UP: return "Up";
        case GLFW_KEY_DOWN: return "Down";
        case GLFW_KEY_PAGE_UP: return "PageUp";
        case GLFW_KEY_PAGE_DOWN: return "PageDown";
        case GLFW_KEY_ESCAPE: return "Escape";
        default: return "";
    }
}

bool parseSize(const std::string& s, int& w, int& h) {
    int n = 0;
    if (std::sscanf(s.c_str(), "%dx%d%n", &w, &h, &n) != 2 || n != int(s.size())) return false;
    return w >= 16 && h >= 16 && w <= 4096 && h <= 4096;
}

struct Input {
    ViewState* st = nullptr;
    viewer::Tutor* tutor = nullptr;
    int panelX = 1 << 30;  // window x where the panel starts
    bool dragging = false;
    double lastX = 0, lastY = 0;
    bool screenshot = false, quit = false;
};

void onKey(GLFWwindow* win, int key, int, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    auto* in = static_cast<Input*>(glfwGetWindowUserPointer(win));
    const std::string name = keyName(key);
    if (name.empty()) return;
    if (name == "Escape") { in->quit = true; return; }
    if (name == "F12") { in->screenshot = action == GLFW_PRESS; return; }
    if ((mods & GLFW_MOD_CONTROL) && in->st->key("Ctrl+" + name)) return;
    in->st->key(name);
}

void onButton(GLFWwindow* win, int button, int action, int) {
    auto* in = static_cast<Input*>(glfwGetWindowUserPointer(win));
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    glfwGetCursorPos(win, &in->lastX, &in->lastY);
    in->dragging = action == GLFW_PRESS && in->lastX < in->panelX;  // drags in the panel are the tutor's
}

void onCursor(GLFWwindow* win, double x, double y) {
    auto* in = static_cast<Input*>(glfwGetWindowUserPointer(win));
    if (!in->dragging) return;
    const double dx = x - in->lastX, dy = y - in->lastY;
    in->lastX = x, in->lastY = y;
    // Drag right: the camera goes round the target to the left; drag down: over the top.
    in->st->camera.orbit(-dx * 0.3, {0, 1, 0}, in->st->target);
    in->st->camera.orbit(-dy * 0.3, glm::normalize(glm::cross(in->st->camera.forward(), in->st->camera.up())), in->st->target);
}

void onScroll(GLFWwindow* win, double, double dy) {
    auto* in = static_cast<Input*>(glfwGetWindowUserPointer(win));
    double x = 0, y = 0;
    glfwGetCursorPos(win, &x, &y);
    if (x >= in->panelX) {
        return;
    }
    in->st->camera.move(viewer::Frame3::Own, {0, 0, -dy * in->st->moveStep()});
}

struct CliInfo { bool sizeGiven = false; };

int run(const ViewArgs& a, const CliInfo& cli) {
    int w = 0, h = 0;
    if (!parseSize(a.size, w, h)) return fail(kBadInput, "--size '" + a.size + "': expected WxH with 16..4096, e.g. 640x480");
    if (a.backend != "gl" && a.backend != "vk" && a.backend != "split") return fail(kBadInput, "--backend '" + a.backend + "': expected gl, vk or split");
    if (a.frames < 0) return fail(kBadInput, "--frames must be >= 0");
    backend_gl::GlDriver driver;
    if (!backend_gl::parseGlDriver(a.glDriver, driver))
        return fail(kBadInput, "--gl-driver '" + a.glDriver + "': expected osmesa, softpipe, egl or zink");
    core::Scene scene;
    std::unique_ptr<ViewState> state;
    const std::string caseFile = caseFileFor(a.model);
    if (!caseFile.empty()) {
        core::io::Case c;
        if (core::Status s = core::io::loadCase(caseFile, c); !s) return fail(kBadInput, s.message());
        state = std::make_unique<ViewState>(c.frame, c.name);
        scene.name = c.name;
        if (!cli.sizeGiven) w = c.frame.width, h = c.frame.height;
    } else {
        if (core::Status s = core::io::loadModel(a.model, scene); !s) return fail(kBadInput, s.message());
        state = std::make_unique<ViewState>(scene);
    }
    ViewState& st = *state;
    if (a.keys) {
        for (const auto& b : st.bindings()) std::printf("  %-18s %s\n", b.key.c_str(), b.what.c_str());
        return kOk;
    }
    viewer::Script script;
    if (!a.script.empty())
        if (core::Status s = viewer::loadScript(a.script, scene, script); !s) return fail(kBadInput, s.message());
    const bool scripted = !a.script.empty() || a.frames > 0;
    const int frames = a.frames > 0 ? a.frames : (!a.script.empty() ? script.lastFrame() + 1 : 0);

    // --- window (no GL from GLFW: the contexts are backend_gl's and backend_vk's) ---
    if (!glfwInit()) return fail(kFailure, "cannot open a window (glfwInit failed; is DISPLAY set? e.g. `Xvfb :99 & export DISPLAY=:99`)");
    struct Terminate { ~Terminate() { glfwTerminate(); } } terminate;
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    const bool split = a.backend == "split";
    const bool withTutor = a.tutor || (!scripted && !a.noTutor);
    const int panelW = withTutor ? kPanel : 0;
    const int winW = (split ? 3 * w + 2 * kGap : w) + panelW;
    GLFWwindow* win = glfwCreateWindow(winW, h, ("lockstep view " + scene.name).c_str(), nullptr, nullptr);
    if (!win) return fail(kFailure, "glfwCreateWindow failed");
    Input input;
    input.st = &st;
    std::unique_ptr<viewer::Tutor> tutor;
    if (withTutor) tutor = std::make_unique<viewer::Tutor>();
    input.tutor = tutor.get();
    std::unique_ptr<viewer::TutorWindow> tutorWin;  // outlives the presenter, which detaches it
    glfwSetWindowUserPointer(win, &input);
    glfwSetKeyCallback(win, onKey);
    glfwSetMouseButtonCallback(win, onButton);
    glfwSetCursorPosCallback(win, onCursor);
    glfwSetScrollCallback(win, onScroll);
    void* xdpy = glfwGetX11Display();
    const unsigned long xwin = glfwGetX11Window(win);

    std::unique_ptr<backend_gl::GlBackend> gl;
    std::unique_ptr<backend_gl::GlWindow> glWin;
    std::unique_ptr<backend_vk::VkBackend> vk;
    std::unique_ptr<backend_vk::VkPresenter> presenter;
    if (a.backend == "gl") {
        if (core::Status s = backend_gl::GlWindow::create({xdpy, xwin}, glWin, gl); !s) return fail(kFailure, "GL window: " + s.message());
        std::printf("%s", glWin->info().c_str());
    } else {
        if (split)
            if (core::Status s = backend_gl::createGlBackend(driver, gl); !s) return fail(kFailure, "GL backend: " + s.message());
        if (core::Status s = backend_vk::createVkBackend({}, vk); !s) return fail(kFailure, "Vulkan backend: " + s.message());
        if (core::Status s = backend_vk::VkPresenter::create(xdpy, xwin, presenter); !s) return fail(kFailure, "Vulkan window: " + s.message());
    }
    if (tutor) {  // Dear ImGui's GLFW backend, and its OpenGL2 (gl) or Vulkan (vk, split) backend
        const auto api = a.backend == "gl" ? viewer::TutorWindow::Api::OpenGL2 : viewer::TutorWindow::Api::Vulkan;
        if (core::Status s = viewer::TutorWindow::create(win, *tutor, api, tutorWin); !s) return fail(kFailure, s.message());
        if (presenter)
            if (core::Status s = presenter->setOverlay(tutorWin.get()); !s) return fail(kFailure, "tutor: " + s.message());
    }
    for (core::Backend* b : {static_cast<core::Backend*>(gl.get()), static_cast<core::Backend*>(vk.get())})
        if (b) std::printf("%s: %s | %s | %s\n", std::string(b->name()).c_str(), b->device().driver.c_str(), b->device().renderer.c_str(),
                           b->device().api.c_str());
    bool presenterShown = false;  // its swapchain exists after the first present

    // --- the loop: script lines, frame, draw, present, screenshots ---
    viewer::TutorInfo tutorInfo;
    auto last = std::chrono::steady_clock::now();
    int shotCount = 0;
    for (int k = 0; !glfwWindowShouldClose(win) && !input.quit && (!scripted || k < frames); k++) {
        glfwPollEvents();
        std::vector<std::string> shots;
        bool quit = false;
        viewer::WindowRequest req;
        if (core::Status s = viewer::applyFrame(script, k, st, shots, quit, &req); !s) return fail(kBadInput, s.message());
        const int resizeW = req.resizeW, resizeH = req.resizeH;
        if (resizeW > 0) {  // a scripted resize: wait (up to 2 s) until the framebuffer has the new size
            const int want = (split ? 3 * resizeW + 2 * kGap : resizeW) + panelW;
            glfwSetWindowSize(win, want, resizeH);
            for (int i = 0; i < 40; i++) {
                int cw = 0, ch = 0;
                glfwGetFramebufferSize(win, &cw, &ch);
                if (cw == want && ch == resizeH) break;
                glfwWaitEventsTimeout(0.05);
            }
        }
        if (req.minimise || req.restore) {  // asks the window manager, then waits (up to 2 s) until it has
            if (req.minimise) glfwIconifyWindow(win);
            else glfwRestoreWindow(win);
            int i = 0;
            for (; i < 40 && (glfwGetWindowAttrib(win, GLFW_ICONIFIED) != 0) != req.minimise; i++) glfwWaitEventsTimeout(0.05);
            if (i == 40)
                std::printf("frame %d: the window manager did not %s the window (is one running?)\n", k, req.minimise ? "minimise" : "restore");
        }
        if (scripted && k == frames - 1 && !a.screenshot.empty()) shots.push_back(a.screenshot);
        if (input.screenshot) shots.push_back("lockstep-view-" + std::to_string(++shotCount) + ".png"), input.screenshot = false;

        int fbW = 0, fbH = 0;
        glfwGetFramebufferSize(win, &fbW, &fbH);
        const int picsW = fbW - panelW;
        const int fw = split ? (picsW - 2 * kGap) / 3 : picsW;
        input.panelX = withTutor ? picsW : 1 << 30;
        // Minimised: X11 keeps the size of an iconified window, other systems report 0x0. Nothing
        // is drawn or presented (no swapchain image is acquired); an interactive viewer sleeps
        // until an event and its animation stands still; a scripted one keeps its fixed clock.
        if (glfwGetWindowAttrib(win, GLFW_ICONIFIED) || fw <= 0 || fbH <= 0) {
            if (!shots.empty()) return fail(kFailure, "frame " + std::to_string(k) + ": a screenshot of a minimised window (restore it first)");
            if (scripted) {
                std::printf("frame %d: minimised, nothing drawn\n", k);
                st.advance(ViewState::kStep);
                if (quit) break;
            } else {
                glfwWaitEventsTimeout(0.2);
                last = std::chrono::steady_clock::now();
                k--;
            }
            continue;
        }
        const core::Frame frame = st.frame(fw, fbH);
        core::Image shot, glImg, vkImg;
        const bool wantShot = !shots.empty();
        std::string title = "lockstep view " + a.backend + "  " + st.status();
        using Clock = std::chrono::steady_clock;
        auto ms = [](Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); };
        auto layoutPanel = [&]() -> core::Status {  // ImGui's GLFW + renderer NewFrame, then the panel
            if (!tutor) return {};
            LOCKSTEP_TRY(tutorWin->newFrame());
            tutorInfo.backend = a.backend;
            tutor->layout(st, frame, tutorInfo, picsW, panelW, fbH);
            return {};
        };
        if (a.backend == "gl") {
            const auto t0 = Clock::now();
            if (core::Status s = gl->draw(frame); !s) return fail(kFailure, "GL: " + s.message());
            tutorInfo.glMs = ms(t0);
            tutorInfo.glRenderer = gl->device().renderer;
            if (core::Status s = layoutPanel(); !s) return fail(kFailure, s.message());
            const std::function<void()> overlay = tutor ? std::function<void()>([&] { tutorWin->renderGl(); }) : nullptr;
            if (core::Status s = glWin->present(fw, fbH, fbW, fbH, overlay, wantShot ? &shot : nullptr); !s)
                return fail(kFailure, s.message());
        } else {
            core::Image pic;
            auto t0 = Clock::now();
            if (core::Status s = vk->render(frame, vkImg); !s) return fail(kFailure, "Vulkan: " + s.message());
            tutorInfo.vkMs = ms(t0);
            tutorInfo.vkRenderer = vk->device().renderer;
            if (split) {
                t0 = Clock::now();
                if (core::Status s = gl->render(frame, glImg); !s) return fail(kFailure, "GL: " + s.message());
                tutorInfo.glMs = ms(t0);
                tutorInfo.glRenderer = gl->device().renderer;
                pic = composite(glImg, vkImg);
                const std::string agree = agreement(glImg, vkImg);
                tutorInfo.agreement = agree;
                title += "  |  GL | VK | diff: " + agree;
                if (scripted) std::printf("frame %d: %s\n", k, agree.c_str());
            } else {
                pic = vkImg;
            }
            if (core::Status s = layoutPanel(); !s) return fail(kFailure, s.message());
            bool presented = false;
            if (core::Status s = presenter->present(pic, fbW, fbH, wantShot ? &shot : nullptr, presented); !s)
                return fail(kFailure, s.message());
            if (presented && (!presenterShown || resizeW > 0)) std::printf("%s", presenter->info().c_str()), presenterShown = true;
        }
        for (const std::string& path : shots) {
            if (core::Status s = core::writeColorPng(shot, path); !s) return fail(kFailure, s.message());
            std::printf("screenshot %s (%dx%d, frame %d)\n", path.c_str(), shot.width, shot.height, k);
        }
        glfwSetWindowTitle(win, title.c_str());
        if (quit) break;
        const auto now = std::chrono::steady_clock::now();
        st.advance(scripted ? ViewState::kStep : std::chrono::duration<double>(now - last).count());
        last = now;
    }
    return kOk;
}

}  // namespace

void addView(CLI::App& app, int& result) {
    auto args = std::make_shared<ViewArgs>();
    CLI::App* cmd = app.add_subcommand("view", "Show a model in a window on GL, Vulkan or both (split), and drive it with keys, mouse or a script");
    cmd->add_option("MODEL", args->model, "a built-in model (see `lockstep list`), a .gltf/.glb/.3ds file, a case file (.json) or a case name under tests/cases")->capture_default_str();
    cmd->add_option("--backend", args->backend, "gl (GL window), vk (Vulkan swapchain) or split (GL | VK | difference)")->capture_default_str();
    CLI::Option* size = cmd->add_option("--size", args->size, "size of each picture WxH (split: the window is three of them wide; a case: its own size)")->capture_default_str();
    cmd->add_option("--gl-driver", args->glDriver, "split: the offscreen GL driver (osmesa, softpipe, egl, zink)")->capture_default_str();
    cmd->add_option("--frames", args->frames, "draw N frames with a fixed 1/30 s clock, then exit");
    cmd->add_option("--script", args->script, "timed keys, control values and camera moves (see app/viewer/script.h)");
    cmd->add_option("--screenshot", args->screenshot, "write the window's last frame as PNG (scripted runs)");
    cmd->add_flag("--keys", args->keys, "print the key bindings for the model and exit");
    cmd->add_flag("--tutor", args->tutor, "show the tutor panel in scripted runs too (it is on in interactive ones)");
    cmd->add_flag("--no-tutor", args->noTutor, "hide the tutor panel");
    cmd->callback([args, size, &result] { result = run(*args, CliInfo{size->count() > 0}); });
}

}  // namespace lockstep::app
