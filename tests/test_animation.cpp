// Keyframe interpolation against hand-computed values; procedural drivers.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/animation.h"
#include "core/geometry.h"
#include "core/scene.h"

using namespace lockstep::core;
using namespace lockstep::core::anim;

namespace {
glm::vec4 quatAboutZ(double deg) {
    const double h = glm::radians(deg) / 2;
    return {0, 0, float(std::sin(h)), float(std::cos(h))};
}
}  // namespace

TEST(Animation, StepHoldsTheEarlierKey) {
    Channel c{"n", Path::Translation, Interp::Step, {0, 1, 2}, {{0, 0, 0, 0}, {10, 0, 0, 0}, {20, 0, 0, 0}}};
    EXPECT_EQ(c.sample(0.99).x, 0.0f);
    EXPECT_EQ(c.sample(1.0).x, 10.0f);
    EXPECT_EQ(c.sample(1.5).x, 10.0f);
    EXPECT_EQ(c.sample(-3).x, 0.0f);   // clamped before the first key
    EXPECT_EQ(c.sample(9).x, 20.0f);   // and after the last
}

TEST(Animation, LinearTranslationAndScale) {
    Channel c{"n", Path::Translation, Interp::Linear, {1, 3}, {{0, 2, 4, 0}, {10, 2, -4, 0}}};
    const glm::vec4 v = c.sample(1.5);  // a quarter of the way
    EXPECT_FLOAT_EQ(v.x, 2.5f);
    EXPECT_FLOAT_EQ(v.y, 2.0f);
    EXPECT_FLOAT_EQ(v.z, 2.0f);
}

TEST(Animation, LinearRotationSlerpsTheShortWay) {
    Channel c{"n", Path::Rotation, Interp::Linear, {0, 1}, {quatAboutZ(0), quatAboutZ(90)}};
    const glm::vec4 q = c.sample(0.5);
    EXPECT_NEAR(q.z, std::sin(glm::radians(22.5)), 1e-6);
    EXPECT_NEAR(q.w, std::cos(glm::radians(22.5)), 1e-6);
    // -q is the same rotation: slerp must still take the 45 degree path, not the 315 degree one.
    Channel d{"n", Path::Rotation, Interp::Linear, {0, 1}, {quatAboutZ(0), -quatAboutZ(90)}};
    const glm::vec4 p = d.sample(0.5);
    EXPECT_NEAR(std::abs(p.z), std::sin(glm::radians(22.5)), 1e-6);
    EXPECT_NEAR(std::abs(p.w), std::cos(glm::radians(22.5)), 1e-6);
}

TEST(Animation, CubicSplineIsHermite) {
    // keys at t=0 (value 0, out-tangent 2) and t=2 (in-tangent -1, value 4); at u = 0.5:
    // p(u) = h00*p0 + h10*dt*m0 + h01*p1 + h11*dt*m1 with h00=.5 h10=.125 h01=.5 h11=-.125
    //      = 0 + 0.125*2*2 + 0.5*4 - 0.125*2*(-1) = 0.5 + 2 + 0.25 = 2.75
    Channel c{"n", Path::Translation, Interp::CubicSpline, {0, 2},
              {{9, 9, 9, 0}, {0, 0, 0, 0}, {2, 0, 0, 0}, {-1, 0, 0, 0}, {4, 0, 0, 0}, {9, 9, 9, 0}}};
    EXPECT_FLOAT_EQ(c.sample(1.0).x, 2.75f);
    EXPECT_FLOAT_EQ(c.sample(0.0).x, 0.0f);
    EXPECT_FLOAT_EQ(c.sample(2.0).x, 4.0f);
}

TEST(Animation, TrsOpsEqualTranslateRotateScale) {
    Trs trs;
    trs.t = {1, 2, 3};
    trs.r = glm::angleAxis(glm::radians(40.0f), glm::normalize(glm::vec3(1, 2, 0.5f)));
    trs.s = {2, 0.5f, 1.5f};
    const Mat4 mine = matrixOf(trsOps(trs));
    const glm::mat4 ref = glm::translate(glm::mat4(1), trs.t) * glm::mat4_cast(trs.r) * glm::scale(glm::mat4(1), trs.s);
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) EXPECT_NEAR(mine[c][r], ref[c][r], 1e-5f);
    EXPECT_TRUE(trsOps(Trs{}).empty());  // identity: no calls at all
}

TEST(Animation, BindClipDrivesTheNodeAndLoops) {
    Scene s;
    s.root.name = "root";
    Node n;
    n.name = "box";
    n.mesh = finish(geometry::box({1, 1, 1}));
    s.root.add(n);
    Clip clip{"slide", {Channel{"box", Path::Translation, Interp::Linear, {0, 2}, {{0, 0, 0, 0}, {4, 0, 0, 0}}},
                        Channel{"ghost", Path::Scale, Interp::Linear, {0, 1}, {{1, 1, 1, 0}, {2, 2, 2, 0}}}}};
    const auto missing = bindClip(s, clip, {});
    ASSERT_EQ(missing.size(), 1u);
    EXPECT_EQ(missing[0], "ghost");
    Mat4 m;
    ASSERT_TRUE(worldTransform(s, "box", 1.0, {}, m));
    EXPECT_FLOAT_EQ(m[3][0], 2.0f);
    ASSERT_TRUE(worldTransform(s, "box", 2.5, {}, m));  // loops every 2 s
    EXPECT_FLOAT_EQ(m[3][0], 1.0f);
}

TEST(Animation, Drivers) {
    EXPECT_DOUBLE_EQ(constantRate(2, 30, 10), 70);
    EXPECT_NEAR(oscillate(1, 10, 4), 10, 1e-12);          // quarter period: peak
    EXPECT_NEAR(oscillate(2, 10, 4), 0, 1e-12);
    EXPECT_DOUBLE_EQ(pingPong(0, -1, 3, 4), -1);
    EXPECT_DOUBLE_EQ(pingPong(1, -1, 3, 4), 1);
    EXPECT_DOUBLE_EQ(pingPong(2, -1, 3, 4), 3);
    EXPECT_DOUBLE_EQ(pingPong(3, -1, 3, 4), 1);
    EXPECT_DOUBLE_EQ(easedPingPong(0.2, 0, 90, 10), 0);   // resting closed
    EXPECT_DOUBLE_EQ(easedPingPong(5, 0, 90, 10), 90);    // resting open
    const glm::dvec3 p = circle(1, 2, 4);                 // a quarter turn CCW from +x: -z
    EXPECT_NEAR(p.x, 0, 1e-12);
    EXPECT_NEAR(p.z, -2, 1e-12);
    // Heading: a model facing +x, turned about +y, faces along the path's tangent.
    const double h = glm::radians(circleHeading(1, 4));
    const glm::dvec3 fwd(std::cos(h), 0, -std::sin(h));
    const glm::dvec3 tangent = (circle(1.001, 2, 4) - circle(0.999, 2, 4)) / 0.002;
    EXPECT_NEAR(glm::dot(glm::normalize(tangent), fwd), 1.0, 1e-6);
    EXPECT_NEAR(rollAngle(2 * 3.14159265358979323846 * 0.5, 0.5), -360.0, 1e-9);
}
