// core/math.h — GL/GLU matrix definitions reproduced in float, the way Mesa 22 and GLU 9 compute them.
//
// Conventions: matrices are column-major (m[col][row], as GL stores them); points are column
// vectors; every op post-multiplies the current matrix (M <- M * Op), exactly like GL's calls.
// Parameters are doubles because the manual calls the GL `d` entry points; Mesa converts them to
// float before computing (GLU's gluPerspective computes in double, gluLookAt in float).
// All functions here are compiled with -ffp-contract=off so that no FMA changes a rounding.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lockstep::core {

using Mat4 = glm::mat4;

enum class OpKind {
    LoadIdentity,  // glLoadIdentity
    Frustum,       // glFrustum(l, r, b, t, n, f)
    Perspective,   // gluPerspective(fovy, aspect, n, f)
    Ortho,         // glOrtho(l, r, b, t, n, f)
    Ortho2D,       // gluOrtho2D(l, r, b, t)
    LookAt,        // gluLookAt(eye xyz, center xyz, up xyz)
    Translate,     // glTranslated(x, y, z)
    Rotate,        // glRotated(angle in degrees, x, y, z)
    Scale,         // glScaled(x, y, z)
    LoadMatrix,    // glLoadMatrixd(m[16], column-major)
    MultMatrix,    // glMultMatrixd(m[16], column-major)
};

// One transform call with its arguments, in GL's parameter order.
struct Op {
    OpKind kind = OpKind::LoadIdentity;
    std::array<double, 16> v{};

    static Op identity();
    static Op frustum(double l, double r, double b, double t, double n, double f);
    static Op perspective(double fovy, double aspect, double n, double f);
    static Op ortho(double l, double r, double b, double t, double n, double f);
    static Op ortho2d(double l, double r, double b, double t);
    static Op lookAt(glm::dvec3 eye, glm::dvec3 center, glm::dvec3 up);
    static Op translate(double x, double y, double z);
    static Op rotate(double angleDeg, double x, double y, double z);
    static Op scale(double x, double y, double z);
    static Op loadMatrix(const std::array<double, 16>& m);
    static Op multMatrix(const std::array<double, 16>& m);
};
using Ops = std::vector<Op>;

const char* opName(OpKind k);        // "glFrustum", "gluPerspective", ...
int opArgCount(OpKind k);            // 0, 6, 4, 9, 3, 4, 16 ...
std::string describe(const Op& op);  // "glRotated(60, 1, 1, 1)"

// Mesa's matmul4: product = a * b, each element summed left to right in float.
Mat4 mul(const Mat4& a, const Mat4& b);
// current * op, exactly as GL would leave the current matrix after the call.
Mat4 apply(const Mat4& current, const Op& op);
// Applies ops in order, starting from `start`.
Mat4 matrixOf(const Ops& ops, const Mat4& start = Mat4(1.0f));

// Mesa's TRANSFORM_POINT: m * p, summed left to right in float (used for light positions).
glm::vec4 transformPoint(const Mat4& m, const glm::vec4& p);
// The upper 3x3 of the inverse-transpose of the modelview, as Mesa feeds fixed-function normals.
glm::mat3 normalMatrix(const Mat4& modelview);
// Transforms a direction by the normal matrix: n' = N * n (used for spot directions).
glm::vec3 transformNormal(const glm::mat3& n, const glm::vec3& v);
// Mesa's NORMALIZE_3FV: v * (1/sqrtf(|v|^2)), unchanged when zero.
glm::vec3 normalize3(const glm::vec3& v);

}  // namespace lockstep::core
