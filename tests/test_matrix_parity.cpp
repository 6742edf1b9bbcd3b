// Matrix parity: core's matrices against the ones GL computes and reports with glGetFloatv.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "core/math.h"
#include "tests/backends.h"

using namespace lockstep;
using core::Op;

namespace {

struct MatrixCase {
    const char* name;
    bool projection;      // GL_PROJECTION or GL_MODELVIEW
    core::Ops ops;
    int ulp;              // allowed distance; 0 = bit-exact
    const char* why;      // why not exact, when ulp > 0
};

std::int64_t ulpDistance(float a, float b) {
    if (a == b) return 0;  // also +0 == -0
    std::int32_t ia, ib;
    std::memcpy(&ia, &a, 4);
    std::memcpy(&ib, &b, 4);
    if (ia < 0) ia = std::int32_t(0x80000000u) - ia;
    if (ib < 0) ib = std::int32_t(0x80000000u) - ib;
    return std::llabs(std::int64_t(ia) - ib);
}

std::vector<MatrixCase> buildMatrixCases() {
    const double zs = 500;
    const std::array<double, 16> P = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -1 / zs, 0, 0, 0, 1};
    const std::array<double, 16> odd = {0.3, -1.7, 2.9, 0.01, 4.4, 0.5, -0.25, 0, -3.1, 1.1, 0.7, 0.02, 12.5, -7.25, 3.3, 1};
    return {
        {"identity", false, {}, 0, ""},
        {"frustum", true, {Op::frustum(-1.3, 0.7, -0.4, 1.1, 0.9, 123.4)}, 0, ""},
        {"frustum_offcentre_tiny_near", true, {Op::frustum(0.001, 0.003, -0.002, 0.0017, 0.001, 1e5)}, 0, ""},
        {"perspective_manual", true, {Op::perspective(25, 640.0 / 480.0, 300, 700)}, 0, ""},
        {"perspective_wrong_aspect", true, {Op::perspective(60, 0.37, 0.1, 1000)}, 0, ""},
        {"ortho", true, {Op::ortho(-3.5, 1.25, -2, 2.75, 0.5, 40)}, 0, ""},
        {"ortho_negative_near_far", true, {Op::ortho(-100, 100, -100, 100, -500, -10)}, 0, ""},
        {"ortho2d", true, {Op::ortho2d(0, 640, 480, 0)}, 0, ""},
        {"manual_zs_perspective", true, {Op::ortho(-100, 100, -100, 100, 0, 500), Op::multMatrix(P)}, 0, ""},
        {"lookat_manual", false, {Op::lookAt({0, 100, 0}, {0, -20, -500}, {0, 1, 0})}, 0, ""},
        {"lookat_oblique", false, {Op::lookAt({3.3, -1.7, 8.1}, {-0.4, 0.9, 0.2}, {0.2, 1, 0.1})}, 0, ""},
        {"translate", false, {Op::translate(1.1, -2.2, 3.3), Op::translate(1e-3, 7e4, -0.5)}, 0, ""},
        {"rotate_axes", false, {Op::rotate(30, 1, 0, 0), Op::rotate(-47, 0, 1, 0), Op::rotate(113, 0, 0, -1)}, 0, ""},
        {"rotate_60_about_111", false, {Op::rotate(60, 1, 1, 1)}, 0, ""},
        {"rotate_odd_axis_big_angle", false, {Op::rotate(1234.5, -0.3, 2.2, 0.7)}, 0, ""},
        {"scale", false, {Op::scale(2, 0.5, 3.25)}, 0, ""},
        {"mirror", false, {Op::scale(1, 1, -1), Op::rotate(20, 0, 1, 0)}, 0, ""},
        {"rotation_about_point", false, {Op::translate(5, 2, 0), Op::rotate(75, 0, 0, 1), Op::translate(-5, -2, 0)}, 0, ""},
        {"load_matrix", false, {Op::loadMatrix(odd)}, 0, ""},
        {"mult_matrix", false, {Op::rotate(10, 0, 1, 0), Op::multMatrix(odd), Op::translate(1, 2, 3)}, 0, ""},
        {"camera_turn_own_axis", false, {Op::rotate(-5, 0, 1, 0), Op::multMatrix(odd)}, 0, ""},
        {"full_chain", false, {Op::lookAt({1.7, 1.9, 3.4}, {0, 0.8, 0}, {0, 1, 0}), Op::translate(0, 0.08, 0), Op::translate(0, 0.95, 0),
                               Op::rotate(31.7, 0, 1, 0), Op::rotate(-8, 1, 0, 0), Op::translate(0, 0, 0.16), Op::rotate(250, 0, 0, 1),
                               Op::rotate(120, 0, 0, 1), Op::rotate(22, 1, 0, 0), Op::scale(1.5, 1.5, 1.5)}, 0, ""},
        {"projection_chain", true, {Op::perspective(35, 1, 0.5, 20), Op::translate(0.1, 0, 0), Op::scale(1, -1, 1)}, 0, ""},
    };
}

const std::vector<MatrixCase>& matrixCases() {
    static const std::vector<MatrixCase> cases = buildMatrixCases();
    return cases;
}

class MatrixParity : public ::testing::TestWithParam<std::size_t> {};

TEST_P(MatrixParity, CoreEqualsGlGetFloatv) {
    const MatrixCase& c = matrixCases()[GetParam()];
    auto& b = tests::backends();
    ASSERT_TRUE(b.glStatus.ok()) << b.glStatus.message();
    core::Mat4 gl;
    const core::Status s = b.gl->evaluateOps(c.ops, c.projection, gl);
    ASSERT_TRUE(s.ok()) << s.message();
    const core::Mat4 mine = core::matrixOf(c.ops);
    std::string calls;
    for (const Op& op : c.ops) calls += core::describe(op) + "; ";
    for (int col = 0; col < 4; col++)
        for (int row = 0; row < 4; row++)
            EXPECT_LE(ulpDistance(mine[col][row], gl[col][row]), c.ulp)
                << c.name << " [" << calls << "] element row " << row << " col " << col << ": core " << mine[col][row]
                << " GL " << gl[col][row] << (c.ulp ? std::string(" (") + c.why + ")" : "");
}

INSTANTIATE_TEST_SUITE_P(Ops, MatrixParity, ::testing::Range<std::size_t>(0, matrixCases().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& info) { return matrixCases()[info.param].name; });

}  // namespace
