// tests/test_viewer.cpp — the viewer's state without a window: keys, toggles, projections, scripts.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/viewer/script.h"
#include "app/viewer/split.h"
#include "app/viewer/view_state.h"
#include "core/models.h"

namespace lockstep::app::viewer {
namespace {

TEST(ViewState, StartsWithTheModelsFrame) {
    ViewState st(core::models::deskFan());
    st.time = 1.0;
    const core::Frame mine = st.frame(200, 100);
    const core::Frame model = core::evaluate(st.scene(), 1.0, {}, 200, 100);
    ASSERT_EQ(mine.draws.size(), model.draws.size());
    EXPECT_EQ(mine.projection[0].v, model.projection[0].v);  // gluPerspective with aspect 2
    ASSERT_EQ(mine.view[0].kind, core::OpKind::LoadMatrix);
    const core::Mat4 a = core::matrixOf(mine.view), b = core::matrixOf(model.view);
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) EXPECT_EQ(a[c][r], b[c][r]);  // [C] starts as GL's gluLookAt matrix
}

TEST(ViewState, EveryModelControlKeyMovesItsControl) {
    for (const core::ModelInfo& info : core::builtinModels()) {
        ViewState st(info.build());
        for (const core::Control& c : st.scene().controls) {
            for (const std::string& k : {c.keyUp, c.keyDown}) {
                if (k.empty()) continue;
                ViewState s2(st.scene());
                s2.setControl(c.name, (c.min + c.max) / 2);
                const double before = s2.control(c.name);
                EXPECT_TRUE(s2.key(k)) << info.name << " " << k;
                EXPECT_NE(s2.control(c.name), before) << info.name << ": key " << k << " did not move " << c.name;
            }
        }
    }
}

TEST(ViewState, EveryViewerKeyDoesSomething) {
    ViewState st(core::models::deskFan());
    for (const Binding& b : viewerBindings()) {
        if (b.key.find(' ') != std::string::npos || b.key.find('<') != std::string::npos || b.key == "F12" || b.key == "Escape") continue;
        EXPECT_TRUE(st.key(b.key)) << b.key;
    }
    for (const char* k : {"1", "8", "Ctrl+J", "Minus", "Equal"}) EXPECT_TRUE(st.key(k)) << k;
    EXPECT_FALSE(st.key("F11"));
}

TEST(ViewState, TogglesReachTheFrame) {
    ViewState st(core::models::deskFan());
    const core::Frame f0 = st.frame(64, 64);
    st.key("F2");  // lighting off
    st.key("F5");  // flat
    st.key("F6");  // cull
    st.key("F7");  // normalize
    st.key("F3");  // local viewer
    st.key("F4");  // two-side
    st.key("1");   // light 0
    const core::Frame f = st.frame(64, 64);
    for (const core::Draw& d : f.draws) {
        EXPECT_EQ(d.state.lighting, !f0.draws.front().state.lighting);
        EXPECT_EQ(d.state.shadeModel, f0.draws.front().state.shadeModel == core::ShadeModel::Flat ? core::ShadeModel::Smooth : core::ShadeModel::Flat);
        EXPECT_EQ(d.state.cull != core::CullMode::None, f0.draws.front().state.cull == core::CullMode::None);
        EXPECT_EQ(d.state.normalize, !f0.draws.front().state.normalize);
    }
    EXPECT_NE(f.lightModel.localViewer, f0.lightModel.localViewer);
    EXPECT_NE(f.lightModel.twoSide, f0.lightModel.twoSide);
    EXPECT_NE(f.lights[0].enabled, f0.lights[0].enabled);
}

TEST(ViewState, WorldLightsFollowTheCameraMatrixOrTheIdentity) {
    ViewState st(core::models::deskFan());
    ASSERT_FALSE(st.scene().lights.empty());
    ASSERT_TRUE(st.scene().lights[0].modelview.empty());  // specified in world space
    st.key("J");
    core::Frame f = st.frame(64, 64);
    ASSERT_EQ(f.lights[0].modelview.size(), 1u);
    EXPECT_EQ(f.lights[0].modelview[0].v, f.view[0].v);  // after gluLookAt: under [C]
    st.key("F9");
    f = st.frame(64, 64);
    EXPECT_TRUE(f.lights[0].modelview.empty());  // before: under the identity, moves with the camera
}

TEST(ViewState, Projections) {
    ViewState st(core::models::deskFan());
    st.key("P");
    core::Frame f = st.frame(200, 100);
    ASSERT_EQ(f.projection.size(), 1u);
    EXPECT_EQ(f.projection[0].kind, core::OpKind::Ortho);
    EXPECT_DOUBLE_EQ(f.projection[0].v[1] / f.projection[0].v[3], 2.0);  // right / top = aspect
    st.key("P");
    f = st.frame(200, 100);
    ASSERT_EQ(f.projection.size(), 2u);  // glOrtho(..., 0, Zs); glMultMatrixd(P)
    EXPECT_EQ(f.projection[0].kind, core::OpKind::Ortho);
    EXPECT_EQ(f.projection[0].v[4], 0.0);
    EXPECT_EQ(f.projection[1].kind, core::OpKind::MultMatrix);
    EXPECT_DOUBLE_EQ(f.projection[1].v[11], -1.0 / f.projection[0].v[5]);  // P's -1/Zs, Zs = far
    st.key("P");
    EXPECT_EQ(st.frame(200, 100).projection[0].kind, core::OpKind::Perspective);
}

TEST(ViewState, PlayPauseStepSpeed) {
    ViewState st(core::models::deskFan());
    st.advance(1.0);
    EXPECT_DOUBLE_EQ(st.time, 1.0);
    st.key("Space");
    st.advance(1.0);
    EXPECT_DOUBLE_EQ(st.time, 1.0);
    st.key("Period");
    EXPECT_DOUBLE_EQ(st.time, 1.0 + ViewState::kStep);
    st.key("Space");
    st.key("Equal");
    st.advance(1.0);
    EXPECT_DOUBLE_EQ(st.time, 3.0 + ViewState::kStep);
}

TEST(Script, ErrorsNameTheFileAndLine) {
    const core::Scene scene = core::models::deskFan();
    Script s;
    auto err = [&](const std::string& text) { return parseScript(text, "s.txt", scene, s).message(); };
    EXPECT_NE(err("0 key J\nx key J\n").find("s.txt:2: 'x' is not a frame number"), std::string::npos);
    EXPECT_NE(err("0 jump\n").find("s.txt:1: unknown command 'jump'"), std::string::npos);
    EXPECT_NE(err("0 control nope 1\n").find("no control 'nope'"), std::string::npos);
    EXPECT_NE(err("0 turn own w 5\n").find("axis x, y or z"), std::string::npos);
    EXPECT_NE(err("0 key F11\n").find("key 'F11' does nothing"), std::string::npos);
    EXPECT_NE(err("0 control speed fast\n").find("not a number"), std::string::npos);
    EXPECT_TRUE(parseScript("# comment\n\n2 control speed 1.5 # trailing\n0 pause\n", "s.txt", scene, s).ok());
    ASSERT_EQ(s.lines.size(), 2u);
    EXPECT_EQ(s.lines[0].verb, "pause");  // sorted by frame
    EXPECT_EQ(s.lastFrame(), 2);
}

TEST(Script, ReplaysControlsTimeAndScreenshots) {
    const core::Scene scene = core::models::deskFan();
    Script s;
    ASSERT_TRUE(parseScript("0 control sweep 70\n1 pause\n3 screenshot a.png\n3 quit\n", "s.txt", scene, s).ok());
    ViewState st(scene);
    ASSERT_TRUE(runScriptTo(s, 3, st).ok());
    EXPECT_DOUBLE_EQ(st.control("sweep"), 70.0);
    EXPECT_DOUBLE_EQ(st.time, ViewState::kStep);  // played from frame 0 to 1, paused at 1
    std::vector<std::string> shots;
    bool quit = false;
    ASSERT_TRUE(applyFrame(s, 3, st, shots, quit).ok());
    EXPECT_TRUE(quit);
    ASSERT_EQ(shots.size(), 1u);
    EXPECT_EQ(shots[0], "a.png");
}

}  // namespace
}  // namespace lockstep::app::viewer

namespace lockstep::app::viewer {
namespace {

TEST(Tutor, DragsReachTheFrame) {
    const core::Scene scene = core::models::deskFan();
    const core::Frame f0 = ViewState(scene).frame(64, 64);
    // Pick a drawn node with a glRotated of its own, and the first light.
    std::string node;
    int opIndex = -1;
    for (const core::Draw& d : f0.draws)
        for (const core::NodeXform& l : d.chain)
            for (std::size_t i = 0; i < l.ops.size() && node.empty(); i++)
                if (l.ops[i].kind == core::OpKind::Rotate) node = l.node, opIndex = int(i);
    ASSERT_FALSE(node.empty());
    Script s;
    const std::string text = "0 drag op " + node + " " + std::to_string(opIndex) + " 0 33\n0 drag material " + f0.draws[0].name +
                             " diffuse 1 0.25\n0 drag light 0 position 1 7.5\n";
    ASSERT_TRUE(parseScript(text, "t.txt", scene, s).ok()) << parseScript(text, "t.txt", scene, s).message();
    ViewState st(scene);
    ASSERT_TRUE(runScriptTo(s, 0, st).ok());
    const core::Frame f = st.frame(64, 64);
    int levels = 0;
    for (const core::Draw& d : f.draws)
        for (const core::NodeXform& l : d.chain)
            if (l.node == node) {
                EXPECT_EQ(l.ops[std::size_t(opIndex)].v[0], 33.0);
                levels++;
            }
    EXPECT_GE(levels, 1);
    EXPECT_FLOAT_EQ(f.draws[0].front.diffuse.g, 0.25f);
    EXPECT_FLOAT_EQ(f.lights[0].position.y, 7.5f);
    EXPECT_NE(parseScript("0 drag op nowhere 0 0 1\n", "t.txt", scene, s).message().find("no node 'nowhere'"), std::string::npos);
    EXPECT_NE(parseScript("0 drag material " + node + " glow 0 1\n", "t.txt", scene, s).message().find("expected ambient"), std::string::npos);
}

TEST(Tutor, SwapTranslateAndRotate) {
    const core::Scene scene = core::models::deskFan();
    ViewState st(scene);
    const core::Frame f0 = st.frame(64, 64);
    for (const core::Draw& d : f0.draws) {
        const core::Ops& ops = d.chain.back().ops;
        int t = -1, r = -1;
        for (int i = 0; i < int(ops.size()); i++) {
            if (ops[std::size_t(i)].kind == core::OpKind::Translate && t < 0) t = i;
            if (ops[std::size_t(i)].kind == core::OpKind::Rotate && r < 0) r = i;
        }
        if (t < 0 || r < 0) continue;
        st.toggleSwap(d.chain.back().node);
        const core::Frame f = st.frame(64, 64);
        for (const core::Draw& e : f.draws)
            if (e.name == d.name) {
                EXPECT_EQ(e.chain.back().ops[std::size_t(t)].kind, core::OpKind::Rotate);
                EXPECT_EQ(e.chain.back().ops[std::size_t(r)].kind, core::OpKind::Translate);
            }
        return;
    }
    GTEST_SKIP() << "no node of the desk fan has both a translate and a rotate";
}

}  // namespace
}  // namespace lockstep::app::viewer

namespace lockstep::app::viewer {
namespace {

TEST(Split, OneLsbIsVisibleAndTheWorstPixelIsNamed) {
    core::Image a, b;
    a.resize(8, 4);
    std::fill(a.rgba.begin(), a.rgba.end(), std::uint8_t(100));
    std::fill(a.depth.begin(), a.depth.end(), 0.5f);
    b = a;
    EXPECT_EQ(agreement(a, b), "colour exact, depth exact (0 px differ)");
    b.rgba[(1 * 8 + 2) * 4 + 1] = 101;  // 1 LSB at (2,1)
    b.rgba[(3 * 8 + 6) * 4 + 0] = 60;   // 40 LSB at (6,3): the worst
    const core::Image c = composite(a, b);
    ASSERT_EQ(c.width, 3 * 8 + 2 * kGap);
    auto heat = [&](int x, int y) { return &c.rgba[(std::size_t(y) * c.width + 2 * (8 + kGap) + x) * 4]; };
    EXPECT_EQ(heat(0, 0)[0] + heat(0, 0)[1] + heat(0, 0)[2], 0);  // equal: black
    const std::uint8_t* one = heat(2, 1);
    EXPECT_GE(std::max({one[0], one[1], one[2]}), 200) << "1 LSB must be clearly visible";
    const std::uint8_t* forty = heat(6, 3);
    EXPECT_NE(forty[0] * 65536 + forty[1] * 256 + forty[2], one[0] * 65536 + one[1] * 256 + one[2]) << "40 LSB looks like 1 LSB";
    EXPECT_EQ(c.rgba[(std::size_t(1) * c.width + 8 + kGap + 2) * 4 + 1], 101);  // the VK panel shows b
    const std::string s = agreement(a, b);
    EXPECT_NE(s.find("2 px differ, max 40 LSB, worst pixel (6,3)"), std::string::npos) << s;
}

}  // namespace
}  // namespace lockstep::app::viewer
