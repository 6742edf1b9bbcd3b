// Scene evaluation: dependent objects follow their parents, controls clamp, evaluation is deterministic.
#include <gtest/gtest.h>

#include "core/demo.h"
#include "core/geometry.h"
#include "core/scene.h"

using namespace lockstep::core;

namespace {

glm::vec3 origin(const Scene& s, const std::string& node, double t = 0, const ControlValues& v = {}) {
    Mat4 m;
    EXPECT_TRUE(worldTransform(s, node, t, v, m)) << node;
    return glm::vec3(transformPoint(m, {0, 0, 0, 1}));
}

// parent -> arm -> tip, each one unit along the parent's x; the parent turns with control "turn".
Scene chainScene() {
    Scene s;
    s.root.name = "parent";
    s.root.animate = [](const EvalContext& c) { return Ops{Op::rotate(c.control("turn"), 0, 0, 1)}; };
    s.controls = {{"turn", "", "deg", -90, 90, 0, 10, "", ""}};
    Node arm;
    arm.name = "arm";
    arm.ops = {Op::translate(1, 0, 0)};
    arm.animate = [](const EvalContext& c) { return Ops{Op::scale(1 + c.time, 1 + c.time, 1 + c.time)}; };
    Node tip;
    tip.name = "tip";
    tip.ops = {Op::translate(1, 0, 0)};
    tip.mesh = finish(geometry::box({0.1f, 0.1f, 0.1f}));
    arm.add(std::move(tip));
    s.root.add(std::move(arm));
    return s;
}

}  // namespace

TEST(Scene, DependentObjectsFollowTranslationRotationAndScale) {
    const Scene s = chainScene();
    glm::vec3 p = origin(s, "tip");
    EXPECT_NEAR(p.x, 2.0f, 1e-6f);
    p = origin(s, "tip", 0, {{"turn", 90}});  // parent turns: arm and tip swing to +y
    EXPECT_NEAR(p.x, 0.0f, 1e-6f);
    EXPECT_NEAR(p.y, 2.0f, 1e-6f);
    p = origin(s, "tip", 1.0);  // arm scaled x2 at t=1: tip's offset doubles, arm stays put
    EXPECT_NEAR(p.x, 3.0f, 1e-6f);
    EXPECT_NEAR(origin(s, "arm", 1.0).x, 1.0f, 1e-6f);
}

TEST(Scene, ControlsClampToTheirRange) {
    const Scene s = chainScene();
    const glm::vec3 p = origin(s, "tip", 0, {{"turn", 500}});  // clamps to 90
    EXPECT_NEAR(p.y, 2.0f, 1e-6f);
    EvalContext ctx{0, &s.controls, nullptr};
    EXPECT_EQ(ctx.control("turn"), 0.0);
    ControlValues v{{"turn", -1000}};
    ctx.values = &v;
    EXPECT_EQ(ctx.control("turn"), -90.0);
    Mat4 m;
    EXPECT_FALSE(worldTransform(s, "nope", 0, {}, m));
}

TEST(Scene, FrameCarriesTheChainAsOps) {
    const Frame f = evaluate(chainScene(), 0.5, {{"turn", 30}}, 320, 200);
    ASSERT_EQ(f.draws.size(), 1u);
    const Draw& d = f.draws[0];
    ASSERT_EQ(d.chain.size(), 3u);
    EXPECT_EQ(d.chain[0].node, "parent");
    EXPECT_EQ(d.chain[2].node, "tip");
    ASSERT_EQ(d.chain[0].ops.size(), 1u);
    EXPECT_EQ(d.chain[0].ops[0].kind, OpKind::Rotate);
    EXPECT_EQ(d.chain[0].ops[0].v[0], 30.0);
    EXPECT_EQ(f.projection[0].kind, OpKind::Perspective);
    EXPECT_DOUBLE_EQ(f.projection[0].v[1], 1.6);  // aspect = 320 / 200
}

TEST(Scene, EvaluationIsDeterministic) {
    const Scene s = deskFan();
    const Frame a = evaluate(s, 2.25), b = evaluate(s, 2.25);
    ASSERT_EQ(a.draws.size(), b.draws.size());
    for (std::size_t i = 0; i < a.draws.size(); i++) {
        const DrawMatrices ma = drawMatrices(a, a.draws[i]), mb = drawMatrices(b, b.draws[i]);
        EXPECT_EQ(ma.mvp, mb.mvp) << a.draws[i].name;
        EXPECT_EQ(a.draws[i].mesh, b.draws[i].mesh);
    }
}

TEST(Scene, DeskFanBladesFollowTheHead) {
    const Scene s = deskFan();
    // The head sweeps: at t=2 (quarter period) the yaw is +sweep; the hub moves with it.
    const glm::vec3 still = origin(s, "hub", 0.0, {{"tilt", 0}});
    const glm::vec3 swept = origin(s, "hub", 2.0, {{"sweep", 60}, {"tilt", 0}});
    EXPECT_NEAR(glm::length(glm::vec2(still.x, still.z)), glm::length(glm::vec2(swept.x, swept.z)), 1e-5f);
    EXPECT_NEAR(swept.x, 0.16f * std::sin(glm::radians(60.0f)), 1e-5f);
    // The blades spin about the hub: a blade's origin stays on the hub, its x axis turns.
    Mat4 b0, b1;
    ASSERT_TRUE(worldTransform(s, "blade1", 0.0, {{"tilt", 0}, {"sweep", 0}}, b0));
    ASSERT_TRUE(worldTransform(s, "blade1", 0.1, {{"tilt", 0}, {"sweep", 0}, {"speed", 100}}, b1));
    const glm::vec3 x0 = glm::vec3(b0[0]), x1 = glm::vec3(b1[0]);
    EXPECT_NEAR(glm::degrees(std::acos(glm::dot(x0, x1))), 60.0f, 1e-3f);  // 100 rpm * 0.1 s = 60 deg
    EXPECT_EQ(evaluate(s, 0).draws.size(), 8u);  // base, stand, head, guard, hub, three blades
}

TEST(Scene, BlendedDrawsGoLastBackToFront) {
    Scene s;
    s.root.name = "root";
    auto add = [&](const char* name, double z, bool blend) {
        Node n;
        n.name = name;
        n.ops = {Op::translate(0, 0, z)};
        n.mesh = finish(geometry::box({1, 1, 1}));
        n.state.blend = blend;
        s.root.add(std::move(n));
    };
    add("near-glass", 2, true);
    add("opaque", 0, false);
    add("far-glass", -2, true);
    const Frame f = evaluate(s, 0);
    ASSERT_EQ(f.draws.size(), 3u);
    EXPECT_EQ(f.draws[0].name, "opaque");
    EXPECT_EQ(f.draws[1].name, "far-glass");
    EXPECT_EQ(f.draws[2].name, "near-glass");
}
