// tests/test_viewer_window.cpp — `lockstep view` in a real window (under the Xvfb that
// test_viewer_xvfb.sh starts): for gl, vk and split, a script moves a control and the camera,
// the viewer writes the window's picture, and this test renders the same Frame offscreen (the
// window-free ViewState replays the same script) and holds the window to it exactly (RGB; the
// window has no alpha channel), as the parity tests do.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "app/viewer/script.h"
#include "app/viewer/view_state.h"
#include "core/image.h"
#include "core/models.h"
#include "tests/backends.h"

namespace lockstep::tests {
namespace {

using app::viewer::Script;
using app::viewer::ViewState;

constexpr int kW = 160, kH = 120, kGap = 4;  // kGap: cmd_view.cpp's gap between the split panels
const char* kScript =
    "0 time 1.5\n"
    "0 pause\n"
    "1 control sweep 75\n"
    "1 hold Right 0.5\n"          // the sweep control's key, held: clamped at 80
    "1 turn own y 8\n"
    "2 turn world y 25\n"
    "2 move own z -0.4\n"
    "3 key Ctrl+I\n"              // about the world x axis
    "3 key F5\n";                 // flat shading

std::string outDir() {  // apart for the run with a window manager (ctest runs both at once)
    const std::string d = std::string(LOCKSTEP_TEST_OUTPUT) + (std::getenv("LOCKSTEP_TEST_WM") ? "/viewer-wm" : "/viewer");
    std::filesystem::create_directories(d);
    return d;
}

// RGB pixels of `shot` at (x0.., 0..) equal to `ref`'s; returns the count that differ.
std::size_t rgbDiffering(const core::Image& shot, int x0, const core::Image& ref) {
    std::size_t n = 0;
    for (int y = 0; y < ref.height; y++)
        for (int x = 0; x < ref.width; x++)
            for (int c = 0; c < 3; c++)
                if (shot.rgba[(std::size_t(y) * shot.width + x0 + x) * 4 + c] != ref.rgba[(std::size_t(y) * ref.width + x) * 4 + c]) {
                    n++;
                    c = 3;
                }
    return n;
}

struct Shots {
    core::Image shot, gl, vk, unmoved;
};

void runViewer(const std::string& backend, Shots& r, const char* scriptText = kScript, const std::string& extra = "") {
    ASSERT_TRUE(std::getenv("DISPLAY")) << "run through test_viewer_xvfb.sh, which starts Xvfb";
    Backends& b = backends();
    ASSERT_TRUE(b.glStatus.ok()) << b.glStatus.message();
    ASSERT_TRUE(b.vkStatus.ok()) << b.vkStatus.message();
    const std::string dir = outDir(), script = dir + "/script.txt", shot = dir + "/" + backend + ".png";
    std::ofstream(script) << scriptText;
    std::filesystem::remove(shot);
    const std::string cmd = std::string("'") + LOCKSTEP_BIN + "' view desk-fan --backend " + backend + " --size " + std::to_string(kW) + "x" +
                            std::to_string(kH) + " --script '" + script + "' --screenshot '" + shot + "' " + extra + " > '" + dir + "/" + backend + ".log' 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " (see " << dir << "/" << backend << ".log)";
    ASSERT_TRUE(core::readColorPng(shot, r.shot).ok());

    // The same Frame, offscreen.
    const core::Scene scene = core::models::deskFan();
    Script s;
    ASSERT_TRUE(app::viewer::parseScript(scriptText, "script.txt", scene, s).ok());
    ViewState st(scene);
    ASSERT_TRUE(app::viewer::runScriptTo(s, s.lastFrame(), st).ok());
    if (scriptText == kScript) {
        EXPECT_DOUBLE_EQ(st.control("sweep"), 80.0);
    }
    const core::Frame frame = st.frame(kW, kH);
    ASSERT_TRUE(b.gl->render(frame, r.gl).ok());
    ASSERT_TRUE(b.vk->render(frame, r.vk).ok());
    ViewState unmoved(scene);
    unmoved.time = 1.5;
    ASSERT_TRUE(b.gl->render(unmoved.frame(kW, kH), r.unmoved).ok());
    core::writeColorPng(r.gl, dir + "/" + backend + "-offscreen-gl.png");
}

TEST(ViewerWindow, GlWindowShowsTheOffscreenFrame) {
    Shots r;
    runViewer("gl", r);
    if (HasFatalFailure()) return;
    ASSERT_EQ(r.shot.width, kW);
    ASSERT_EQ(r.shot.height, kH);
    EXPECT_EQ(rgbDiffering(r.shot, 0, r.gl), 0u);
    EXPECT_EQ(rgbDiffering(r.shot, 0, r.vk), 0u);
    EXPECT_GT(rgbDiffering(r.shot, 0, r.unmoved), std::size_t(kW * kH / 20)) << "the script did not change the picture";
}

TEST(ViewerWindow, VulkanSwapchainShowsTheOffscreenFrame) {
    Shots r;
    runViewer("vk", r);
    if (HasFatalFailure()) return;
    ASSERT_EQ(r.shot.width, kW);
    ASSERT_EQ(r.shot.height, kH);
    EXPECT_EQ(rgbDiffering(r.shot, 0, r.vk), 0u);
    EXPECT_EQ(rgbDiffering(r.shot, 0, r.gl), 0u);
    EXPECT_GT(rgbDiffering(r.shot, 0, r.unmoved), std::size_t(kW * kH / 20));
}

TEST(ViewerWindow, SplitShowsGlVulkanAndABlackDifference) {
    Shots r;
    runViewer("split", r);
    if (HasFatalFailure()) return;
    ASSERT_EQ(r.shot.width, 3 * kW + 2 * kGap);
    ASSERT_EQ(r.shot.height, kH);
    EXPECT_EQ(rgbDiffering(r.shot, 0, r.gl), 0u);
    EXPECT_EQ(rgbDiffering(r.shot, kW + kGap, r.vk), 0u);
    core::Image black;
    black.resize(kW, kH);
    for (std::size_t i = 0; i < black.rgba.size(); i += 4) black.rgba[i] = black.rgba[i + 1] = black.rgba[i + 2] = 0;
    EXPECT_EQ(rgbDiffering(r.shot, 2 * (kW + kGap), black), 0u) << "the heat map shows differences";
}

// The tutor: a scripted drag of glRotated's angle (the fan head's own call), of a material
// component and of a light position changes the Frame; the split window (with the panel) shows
// GL and Vulkan changed the same way, both equal to offscreen renders of the dragged Frame.
const char* kTutorScript =
    "0 time 2\n"
    "0 pause\n"
    "1 drag material base diffuse 0 0.9\n"
    "1 drag light 0 position 1 -0.5\n"
    "2 swap base\n";

TEST(ViewerWindow, TutorDragChangesBothImagesTheSameWay) {
    Shots r;
    runViewer("split", r, kTutorScript, "--tutor");
    if (HasFatalFailure()) return;
    ASSERT_GT(r.shot.width, 3 * kW + 2 * kGap);  // the panel is there
    EXPECT_EQ(rgbDiffering(r.shot, 0, r.gl), 0u);
    EXPECT_EQ(rgbDiffering(r.shot, kW + kGap, r.vk), 0u);
    ViewState undragged(core::models::deskFan());
    undragged.time = 2;
    core::Image before;
    ASSERT_TRUE(backends().vk->render(undragged.frame(kW, kH), before).ok());
    EXPECT_GT(rgbDiffering(r.shot, 0, before), 100u) << "the drags did not change the GL picture";
    EXPECT_GT(rgbDiffering(r.shot, kW + kGap, before), 100u) << "the drags did not change the Vulkan picture";
}

// The tutor panel is drawn by Dear ImGui's own backends: OpenGL2 into the GL window's back buffer,
// Vulkan into the swapchain image. Right of the picture (which stays exact) the screenshot holds
// the panel: white text on ImGui's dark style, many colours, not the black the window is cleared to.
TEST(ViewerWindow, TutorPanelIsDrawnByImGuiBackends) {
    for (const std::string backend : {"gl", "vk"}) {
        SCOPED_TRACE(backend);
        Shots r;
        runViewer(backend, r, kScript, "--tutor");
        if (HasFatalFailure()) return;
        ASSERT_EQ(r.shot.width, kW + 460);  // cmd_view.cpp's kPanel
        ASSERT_EQ(r.shot.height, kH);
        EXPECT_EQ(rgbDiffering(r.shot, 0, backend == "gl" ? r.gl : r.vk), 0u);
        std::size_t white = 0, black = 0, total = 0;
        std::set<std::uint32_t> colours;
        for (int y = 0; y < kH; y++)
            for (int x = kW; x < r.shot.width; x++) {
                const std::uint8_t* p = &r.shot.rgba[(std::size_t(y) * r.shot.width + x) * 4];
                white += p[0] >= 200 && p[1] >= 200 && p[2] >= 200;
                black += p[0] == 0 && p[1] == 0 && p[2] == 0;
                colours.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
                total++;
            }
        EXPECT_GT(white, total / 100) << "no text in the panel";
        EXPECT_LT(black, total / 2) << "the panel was not drawn";
        EXPECT_GT(colours.size(), 20u);
    }
}

// A scripted resize: the GL window's FBO and the Vulkan swapchain are recreated, the projection
// takes the new aspect, and the window still shows exactly the offscreen picture.
TEST(ViewerWindow, ResizeKeepsThePictureExact) {
    const char* script = "0 time 1\n0 pause\n1 resize 200 90\n2 turn own x -6\n";
    for (const char* backend : {"gl", "vk"}) {
        Backends& b = backends();
        ASSERT_TRUE(b.glStatus.ok() && b.vkStatus.ok());
        const std::string dir = outDir(), path = dir + "/resize-script.txt", shot = dir + "/resize-" + backend + ".png";
        std::ofstream(path) << script;
        const std::string cmd = std::string("'") + LOCKSTEP_BIN + "' view desk-fan --backend " + backend + " --size 120x120 --script '" + path +
                                "' --screenshot '" + shot + "' > '" + dir + "/resize-" + backend + ".log' 2>&1";
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        core::Image got, want;
        ASSERT_TRUE(core::readColorPng(shot, got).ok());
        ASSERT_EQ(got.width, 200) << backend;
        ASSERT_EQ(got.height, 90) << backend;
        Script s;
        ASSERT_TRUE(app::viewer::parseScript(script, "resize", core::models::deskFan(), s).ok());
        ViewState st(core::models::deskFan());
        ASSERT_TRUE(app::viewer::runScriptTo(s, s.lastFrame(), st).ok());
        const core::Frame f = st.frame(200, 90);
        EXPECT_DOUBLE_EQ(f.projection[0].v[1], 200.0 / 90.0);  // gluPerspective's aspect
        ASSERT_TRUE(b.vk->render(f, want).ok());
        EXPECT_EQ(rgbDiffering(got, 0, want), 0u) << backend;
    }
}

// Minimised (iconified by the window manager that test_viewer_xvfb.sh --wm starts): frames 2..4
// draw and present nothing, the fixed clock keeps running, and after the restore the window shows
// the offscreen Frame of the last frame exactly (the Vulkan swapchain survives the round trip).
TEST(ViewerWindowManaged, MinimisedWindowDrawsNothingAndComesBack) {
    const char* script =
        "0 time 1.5\n"
        "2 minimise\n"
        "5 restore\n"
        "6 control sweep 75\n"
        "7 turn own y 8\n";
    for (const std::string backend : {"gl", "vk", "split"}) {
        SCOPED_TRACE(backend);
        Shots r;
        runViewer(backend, r, script);
        if (HasFatalFailure()) return;
        std::ifstream logFile(outDir() + "/" + backend + ".log");
        const std::string log((std::istreambuf_iterator<char>(logFile)), std::istreambuf_iterator<char>());
        for (int k = 0; k < 8; k++) {
            const bool says = log.find("frame " + std::to_string(k) + ": minimised, nothing drawn") != std::string::npos;
            EXPECT_EQ(says, k >= 2 && k <= 4) << "frame " << k << "\n" << log;
        }
        EXPECT_EQ(log.find("did not"), std::string::npos) << log;
        EXPECT_EQ(rgbDiffering(r.shot, 0, backend == "vk" ? r.vk : r.gl), 0u);
        EXPECT_EQ(rgbDiffering(r.shot, backend == "split" ? kW + kGap : 0, r.vk), 0u);
        EXPECT_GT(rgbDiffering(r.shot, 0, r.unmoved), std::size_t(kW * kH / 20));
    }
}

// The manual's own sequence, issued to GL: glLoadIdentity; glRotated(-5, 0, 1, 0); glMultMatrixd(C)
// (own axes) and glLoadMatrixd(C); glRotated(-5, 0, 1, 0) (world axes), read back as the manual
// does with glGetDoublev(GL_MODELVIEW_MATRIX): the viewer's [C] after the same turns, in double.
// Mesa keeps matrices in float, so glGetDoublev gives the float result widened: the two agree to
// float rounding (2e-6 relative), and glGetDoublev equals glGetFloatv exactly.
TEST(ViewerCamera, GlComputesTheSameCameraMatrix) {
    Backends& b = backends();
    ASSERT_TRUE(b.glStatus.ok()) << b.glStatus.message();
    ViewState st(core::models::deskFan());
    st.camera.turn(app::viewer::Frame3::World, 40, {0, 1, 0});
    st.camera.move(app::viewer::Frame3::Own, {0.3, 0, -1});
    for (const auto about : {app::viewer::Frame3::Own, app::viewer::Frame3::World}) {
        const auto c = st.camera.array();
        const core::Ops ops = about == app::viewer::Frame3::Own
                                  ? core::Ops{core::Op::rotate(-5, 0, 1, 0), core::Op::multMatrix(c)}
                                  : core::Ops{core::Op::loadMatrix(c), core::Op::rotate(-5, 0, 1, 0)};
        double gl[16];
        ASSERT_TRUE(b.gl->evaluateOpsDouble(ops, false, gl).ok());
        core::Mat4 glf;
        ASSERT_TRUE(b.gl->evaluateOps(ops, false, glf).ok());
        app::viewer::CameraMatrix mine;
        mine.set(st.camera.matrix());
        mine.turn(about, 5, {0, 1, 0});
        bool moved = false;
        for (int col = 0; col < 4; col++)
            for (int row = 0; row < 4; row++) {
                const double want = mine.matrix()[col][row];
                EXPECT_NEAR(gl[col * 4 + row], want, 2e-6 * (1 + std::abs(want)))
                    << (about == app::viewer::Frame3::Own ? "own" : "world") << " [" << col << "][" << row << "]";
                EXPECT_EQ(gl[col * 4 + row], double(glf[col][row]));
                moved |= std::abs(want - st.camera.matrix()[col][row]) > 1e-3;
            }
        EXPECT_TRUE(moved) << "the turn did not change [C]";
    }
}

}  // namespace
}  // namespace lockstep::tests
