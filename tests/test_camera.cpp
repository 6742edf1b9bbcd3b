// tests/test_camera.cpp — the manual's camera [C]: turns and moves about its own axes (left
// multiplication) and about the world axes (right multiplication), checked against the
// manual's formulas written out independently, and what they mean geometrically.
#include <gtest/gtest.h>

#include <cmath>

#include "app/viewer/camera.h"
#include "app/viewer/script.h"
#include "app/viewer/view_state.h"
#include "core/models.h"

namespace lockstep::app::viewer {
namespace {

constexpr double kEps = 1e-12;

void expectNear(const glm::dmat4& a, const glm::dmat4& b, double eps = kEps) {
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) EXPECT_NEAR(a[c][r], b[c][r], eps) << "element [" << c << "][" << r << "]";
}
void expectNear(const glm::dvec3& a, const glm::dvec3& b, double eps = 1e-9) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

// glRotated(angle, 0, 1, 0) written out from the GL spec, column-major.
glm::dmat4 rotY(double deg) {
    const double r = deg * M_PI / 180, c = std::cos(r), s = std::sin(r);
    return glm::dmat4(c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1);
}
glm::dmat4 rotX(double deg) {
    const double r = deg * M_PI / 180, c = std::cos(r), s = std::sin(r);
    return glm::dmat4(1, 0, 0, 0, 0, c, s, 0, 0, -s, c, 0, 0, 0, 0, 1);
}
glm::dmat4 trans(double x, double y, double z) { return glm::dmat4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1); }

TEST(Camera, LookAtIsGluLookAt) {
    CameraMatrix c;
    c.lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    expectNear(c.matrix(), trans(0, 0, -5));
    // The manual's example: eye (0,100,0), center (0,-20,-500): the camera sits at the eye and looks at the centre.
    c.lookAt({0, 100, 0}, {0, -20, -500}, {0, 1, 0});
    expectNear(c.eye(), {0, 100, 0});
    expectNear(c.forward(), glm::normalize(glm::dvec3(0, -120, -500)));
}

TEST(Camera, OwnAxisTurnIsLeftMultiplication) {
    // glLoadIdentity; glRotated(-5, 0, 1, 0); glMultMatrixd(C)  ==  R(-5) * C
    CameraMatrix c;
    c.lookAt({1, 2, 6}, {0, 1, 0}, {0, 1, 0});
    const glm::dmat4 before = c.matrix();
    c.turn(Frame3::Own, 5, {0, 1, 0});
    expectNear(c.matrix(), rotY(-5) * before);
    // Turning about its own axes leaves the camera where it was.
    CameraMatrix d;
    d.lookAt({1, 2, 6}, {0, 1, 0}, {0, 1, 0});
    const glm::dvec3 eye = d.eye();
    d.turn(Frame3::Own, 30, {0, 1, 0});
    d.turn(Frame3::Own, -12, {1, 0, 0});
    expectNear(d.eye(), eye);
}

TEST(Camera, WorldAxisTurnIsRightMultiplication) {
    // [C] <- [C] * inverse(R(+deg)) = C * R(-deg)
    CameraMatrix c;
    c.lookAt({1, 2, 6}, {0, 1, 0}, {0, 1, 0});
    const glm::dmat4 before = c.matrix();
    c.turn(Frame3::World, 5, {0, 1, 0});
    expectNear(c.matrix(), before * rotY(-5));
}

TEST(Camera, TurnsMeanWhatTheManualSays) {
    // Camera at (0,0,5) looking at the origin. +90 about its own y: it stays, and now looks along -x (turned left).
    CameraMatrix own;
    own.lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    own.turn(Frame3::Own, 90, {0, 1, 0});
    expectNear(own.eye(), {0, 0, 5});
    expectNear(own.forward(), {-1, 0, 0});
    // +90 about the world y axis: the camera goes round the origin to (5,0,0) and still faces it.
    CameraMatrix world;
    world.lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    world.turn(Frame3::World, 90, {0, 1, 0});
    expectNear(world.eye(), {5, 0, 0});
    expectNear(world.forward(), {-1, 0, 0});
    // A pitch about its own x after a yaw is not the same as a pitch about the world x.
    CameraMatrix a = own, b = own;
    a.turn(Frame3::Own, 20, {1, 0, 0});
    b.turn(Frame3::World, 20, {1, 0, 0});
    expectNear(a.matrix(), rotX(-20) * own.matrix());
    expectNear(b.matrix(), own.matrix() * rotX(-20));
    EXPECT_GT(glm::length(a.forward() - b.forward()), 0.1);
}

TEST(Camera, MovesAlongOwnAndWorldAxes) {
    CameraMatrix c;
    c.lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0});
    c.turn(Frame3::Own, 90, {0, 1, 0});  // now facing -x
    const glm::dmat4 m = c.matrix();
    CameraMatrix own = c, world = c;
    own.move(Frame3::Own, {0, 0, -2});   // forward, along its own -z: to (-2,0,5)
    world.move(Frame3::World, {0, 0, -2});  // along the world's -z: to (0,0,3)
    expectNear(own.matrix(), trans(0, 0, 2) * m);
    expectNear(world.matrix(), m * trans(0, 0, 2));
    expectNear(own.eye(), {-2, 0, 5});
    expectNear(world.eye(), {0, 0, 3});
}

TEST(Camera, OrbitKeepsTheTargetInView) {
    CameraMatrix c;
    c.lookAt({0, 1, 4}, {0, 1, 0}, {0, 1, 0});
    c.orbit(90, {0, 1, 0}, {0, 1, 0});
    expectNear(c.eye(), {4, 1, 0});
    expectNear(c.forward(), {-1, 0, 0});
}

TEST(Camera, ScriptedTurnsGiveTheManualsMatrix) {
    // A script turns about own and world axes and moves; the view matrix the Frame loads must be
    // the product the manual's formulas give, applied in order.
    core::Scene scene = core::models::deskFan();
    Script s;
    ASSERT_TRUE(parseScript("0 turn own y 5\n1 turn world y 30\n2 turn own x -10\n2 move own z -0.5\n3 key Ctrl+J\n3 key I\n", "t.txt", scene, s).ok());
    ViewState st(scene);
    const glm::dmat4 c0 = st.camera.matrix();
    ASSERT_TRUE(runScriptTo(s, 3, st).ok());
    const glm::dmat4 want = rotX(-ViewState::kTurnStep) * (trans(0, 0, 0.5) * rotX(10) * (rotY(-5) * c0 * rotY(-30))) * rotY(-ViewState::kTurnStep);
    // Key I (own x, +5) is applied after Ctrl+J (world y, +5): rotX(-5) * (... * rotY(-5)).
    expectNear(st.camera.matrix(), want, 1e-12);
    const core::Frame f = st.frame(64, 48);
    ASSERT_EQ(f.view.size(), 1u);
    EXPECT_EQ(f.view[0].kind, core::OpKind::LoadMatrix);
    EXPECT_EQ(f.view[0].v, st.camera.array());  // glLoadMatrixd(C), column-major
}

}  // namespace
}  // namespace lockstep::app::viewer
