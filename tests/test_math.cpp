// core's matrix math against hand-computed values (GL/GLU definitions), CPU only.
#include <cmath>

#include <gtest/gtest.h>

#include "core/frame.h"
#include "core/math.h"

using namespace lockstep::core;

namespace {

// Expects m (column-major, m[col][row]) to equal the row-major table `rows` within eps.
void expectMatrix(const Mat4& m, const float (&rows)[4][4], float eps) {
    for (int r = 0; r < 4; r++)
        for (int c = 0; c < 4; c++) EXPECT_NEAR(m[c][r], rows[r][c], eps) << "row " << r << " col " << c;
}

glm::vec4 project(const Mat4& m, glm::vec4 p) { return transformPoint(m, p); }

}  // namespace

TEST(Math, TranslateRotateScaleCompose) {
    const Mat4 m = matrixOf({Op::translate(1, 2, 3), Op::scale(2, 2, 2)});
    const glm::vec4 p = project(m, {1, 1, 1, 1});  // scale first, then translate
    EXPECT_FLOAT_EQ(p.x, 3.0f);
    EXPECT_FLOAT_EQ(p.y, 4.0f);
    EXPECT_FLOAT_EQ(p.z, 5.0f);
    EXPECT_FLOAT_EQ(p.w, 1.0f);
}

TEST(Math, RotateSixtyAboutOneOneOne) {  // the manual's glGetDoublev example
    const float a = 2.0f / 3.0f, b = -1.0f / 3.0f;
    const float rows[4][4] = {{a, b, a, 0}, {a, a, b, 0}, {b, a, a, 0}, {0, 0, 0, 1}};
    expectMatrix(matrixOf({Op::rotate(60, 1, 1, 1)}), rows, 2e-7f);
}

TEST(Math, RotateAboutAxesFollowsRightHandRule) {
    const glm::vec4 y = project(matrixOf({Op::rotate(90, 0, 0, 1)}), {1, 0, 0, 1});
    EXPECT_NEAR(y.x, 0.0f, 1e-7f);
    EXPECT_NEAR(y.y, 1.0f, 1e-7f);
    const glm::vec4 z = project(matrixOf({Op::rotate(90, 0, -1, 0)}), {1, 0, 0, 1});  // about -y: x -> +z
    EXPECT_NEAR(z.z, 1.0f, 1e-7f);
    // Mesa: an axis-aligned axis of any length rotates; another axis shorter than 1e-4 does nothing.
    const glm::vec4 tinyZ = project(matrixOf({Op::rotate(90, 0, 0, 1e-5)}), {1, 0, 0, 1});
    EXPECT_NEAR(tinyZ.y, 1.0f, 1e-7f);
    const glm::vec4 same = project(matrixOf({Op::rotate(90, 1e-5, 1e-5, 0)}), {1, 0, 0, 1});
    EXPECT_FLOAT_EQ(same.x, 1.0f);
}

TEST(Math, RotationAboutAPoint) {  // translate(+p) rotate translate(-p), written in reverse as in the manual
    const Mat4 m = matrixOf({Op::translate(2, 0, 0), Op::rotate(180, 0, 0, 1), Op::translate(-2, 0, 0)});
    const glm::vec4 q = project(m, {3, 0, 0, 1});
    EXPECT_NEAR(q.x, 1.0f, 1e-6f);
    EXPECT_NEAR(q.y, 0.0f, 1e-6f);
}

TEST(Math, Frustum) {
    const float rows[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, -11.0f / 9, -20.0f / 9}, {0, 0, -1, 0}};
    expectMatrix(matrixOf({Op::frustum(-1, 1, -1, 1, 1, 10)}), rows, 1e-6f);
}

TEST(Math, PerspectiveMatchesFrustum) {
    const Mat4 p = matrixOf({Op::perspective(90, 2.0, 1, 10)});
    EXPECT_NEAR(p[0][0], 0.5f, 1e-7f);  // cot(45)/aspect
    EXPECT_NEAR(p[1][1], 1.0f, 1e-7f);
    EXPECT_NEAR(p[2][2], -11.0f / 9, 1e-6f);
    EXPECT_NEAR(p[3][2], -20.0f / 9, 1e-6f);
    EXPECT_EQ(p[2][3], -1.0f);
    EXPECT_EQ(p[3][3], 0.0f);
}

TEST(Math, OrthoWithNegativeNearFar) {  // the volume may lie behind the camera
    const Mat4 m = matrixOf({Op::ortho(-2, 2, -1, 1, -5, -1)});
    EXPECT_FLOAT_EQ(m[0][0], 0.5f);
    EXPECT_FLOAT_EQ(m[2][2], -0.5f);
    EXPECT_FLOAT_EQ(m[3][2], 1.5f);  // -(f+n)/(f-n) = 6/4
    const glm::vec4 behind = project(m, {0, 0, 3, 1});  // z = +3: behind the eye, inside [-f,-n] = [1,5]
    EXPECT_GT(behind.z, -1.0f);
    EXPECT_LT(behind.z, 1.0f);
    EXPECT_EQ(matrixOf({Op::ortho2d(0, 4, 0, 2)}), matrixOf({Op::ortho(0, 4, 0, 2, -1, 1)}));
}

TEST(Math, ManualZsPerspective) {  // glOrtho(-100,100,-100,100,0,500); glMultMatrixd(P), Zs = 500
    const double zs = 500;
    const std::array<double, 16> P = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1 / zs, 0, 0, 0, 1};
    const Mat4 m = matrixOf({Op::ortho(-100, 100, -100, 100, 0, 500), Op::multMatrix(P)});
    const glm::vec4 nearPt = project(m, {100, 0, 0, 1});
    const glm::vec4 farPt = project(m, {100, 0, -500, 1});  // twice as far from the eye at z = Zs
    EXPECT_NEAR(nearPt.x / nearPt.w, 1.0f, 1e-6f);
    EXPECT_NEAR(farPt.x / farPt.w, 0.5f, 1e-6f);
}

TEST(Math, LookAtManualExample) {  // eye (0,100,0), centre (0,-20,-500), up (0,1,0)
    const Mat4 v = matrixOf({Op::lookAt({0, 100, 0}, {0, -20, -500}, {0, 1, 0})});
    const glm::vec4 eye = project(v, {0, 100, 0, 1});
    const glm::vec4 centre = project(v, {0, -20, -500, 1});
    EXPECT_NEAR(glm::length(glm::vec3(eye)), 0.0f, 1e-4f);
    EXPECT_NEAR(centre.x, 0.0f, 1e-3f);
    EXPECT_NEAR(centre.y, 0.0f, 1e-3f);
    EXPECT_NEAR(centre.z, -float(std::sqrt(120.0 * 120 + 500 * 500)), 1e-3f);
}

TEST(Math, NormalMatrixOfRotationIsTheRotationExactly) {
    const Mat4 r = matrixOf({Op::rotate(33, 0.3, 0.9, -0.2)});
    const glm::mat3 n = normalMatrix(r);
    for (int c = 0; c < 3; c++)
        for (int row = 0; row < 3; row++) EXPECT_NEAR(n[c][row], r[c][row], 2e-7f);
}

TEST(Math, NormalMatrixUndoesScale) {
    const glm::mat3 u = normalMatrix(matrixOf({Op::scale(2, 2, 2)}));
    EXPECT_FLOAT_EQ(u[0][0], 0.5f);
    const glm::mat3 g = normalMatrix(matrixOf({Op::scale(4, 1, 2)}));
    EXPECT_FLOAT_EQ(g[0][0], 0.25f);
    EXPECT_FLOAT_EQ(g[1][1], 1.0f);
    EXPECT_FLOAT_EQ(g[2][2], 0.5f);
    // Mesa quirk, kept on purpose: analysing a freshly loaded 2D no-rotation scale *assigns* the
    // flags (m_matrix.c analyse_from_scratch), dropping MAT_DIRTY_INVERSE, so the inverse stays stale.
    const glm::mat3 stale = normalMatrix(matrixOf({Op::scale(4, 1, 1)}));
    EXPECT_FLOAT_EQ(stale[0][0], 1.0f);
    const glm::mat3 mirror = normalMatrix(matrixOf({Op::scale(1, 1, -1)}));
    EXPECT_FLOAT_EQ(mirror[2][2], -1.0f);
    // A sheared general matrix: N * (M * tangent) must stay perpendicular to N * normal.
    const Mat4 m = matrixOf({Op::rotate(20, 1, 0, 0), Op::scale(3, 1, 0.5), Op::rotate(40, 0, 1, 1)});
    const glm::mat3 n = normalMatrix(m);
    const glm::vec3 normal = transformNormal(n, {0, 1, 0});
    const glm::vec3 tangent = glm::mat3(m) * glm::vec3(1, 0, 0);
    EXPECT_NEAR(glm::dot(normal, tangent), 0.0f, 1e-5f);
}

TEST(Math, DescribeNamesTheGlCall) {
    EXPECT_EQ(describe(Op::rotate(30, 0, 1, 0)), "glRotated(30, 0, 1, 0)");
    EXPECT_EQ(describe(Op::perspective(25, 1.5, 300, 700)), "gluPerspective(25, 1.5, 300, 700)");
}

TEST(Math, EyeLightFollowsItsModelview) {
    Light l = gl0();
    l.position = {0, 100, 400, 1};
    l.modelview = {Op::translate(0, 0, -500)};
    const EyeLight e = eyeLight(l);
    EXPECT_FLOAT_EQ(e.position.z, -100.0f);
    EXPECT_FLOAT_EQ(e.position.w, 1.0f);
    l.modelview = {Op::rotate(90, 0, 1, 0)};
    l.spotDirection = {0, 0, -2};
    EXPECT_NEAR(eyeLight(l).spotDirection.x, -1.0f, 1e-6f);  // normalised, rotated
}
