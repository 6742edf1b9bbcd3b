// core/math.cpp — GL/GLU/Mesa matrix arithmetic, reproduced operation by operation in float.
// Compiled with -ffp-contract=off (top-level CMakeLists): no FMA may merge a product and a sum.
#include "core/math.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/mesa_matrix.h"

namespace lockstep::core {

namespace {

// Mesa's flag bits (m_matrix.c).
enum : unsigned {
    kGeneral = 0x1, kRotation = 0x2, kTranslation = 0x4, kUniformScale = 0x8, kGeneralScale = 0x10,
    kGeneral3D = 0x20, kPerspective = 0x40, kSingular = 0x80,
    kDirtyType = 0x100, kDirtyFlags = 0x200, kDirtyInverse = 0x400,
    kGeometry = kGeneral | kRotation | kTranslation | kUniformScale | kGeneralScale | kGeneral3D | kPerspective | kSingular,
    kAnglePreserving = kRotation | kTranslation | kUniformScale,
    kLengthPreserving = kRotation | kTranslation,
    k3D = kRotation | kTranslation | kUniformScale | kGeneralScale | kGeneral3D,
    kDirty = kDirtyType | kDirtyFlags | kDirtyInverse,
};

bool onlyFlags(unsigned flags, unsigned allowed) { return (kGeometry & ~allowed & flags) == 0; }

float* raw(Mat4& m) { return &m[0][0]; }
const float* raw(const Mat4& m) { return &m[0][0]; }

// a[c*4+r]: column-major element (row r, column c).
#define AT(p, r, c) (p)[(c) * 4 + (r)]

void matmul4(float* p, const float* a, const float* b) {
    float tmp[16];
    for (int i = 0; i < 4; i++) {
        const float ai0 = AT(a, i, 0), ai1 = AT(a, i, 1), ai2 = AT(a, i, 2), ai3 = AT(a, i, 3);
        for (int j = 0; j < 4; j++)
            AT(tmp, i, j) = ai0 * AT(b, 0, j) + ai1 * AT(b, 1, j) + ai2 * AT(b, 2, j) + ai3 * AT(b, 3, j);
    }
    std::memcpy(p, tmp, sizeof tmp);
}

void matmul34(float* p, const float* a, const float* b) {
    float tmp[16];
    for (int i = 0; i < 3; i++) {
        const float ai0 = AT(a, i, 0), ai1 = AT(a, i, 1), ai2 = AT(a, i, 2), ai3 = AT(a, i, 3);
        for (int j = 0; j < 3; j++)
            AT(tmp, i, j) = ai0 * AT(b, 0, j) + ai1 * AT(b, 1, j) + ai2 * AT(b, 2, j);
        AT(tmp, i, 3) = ai0 * AT(b, 0, 3) + ai1 * AT(b, 1, 3) + ai2 * AT(b, 2, 3) + ai3;
    }
    AT(tmp, 3, 0) = 0; AT(tmp, 3, 1) = 0; AT(tmp, 3, 2) = 0; AT(tmp, 3, 3) = 1;
    std::memcpy(p, tmp, sizeof tmp);
}

Mat4 fromFloats(const float* f) { Mat4 m; std::memcpy(raw(m), f, 64); return m; }
Mat4 fromDoubles(const std::array<double, 16>& d) {
    Mat4 m;
    for (int i = 0; i < 16; i++) raw(m)[i] = float(d[i]);  // glMultMatrixd / glLoadMatrixd convert to float
    return m;
}

// glFrustum's matrix in float (Mesa _math_matrix_frustum).
Mat4 frustumMatrix(float l, float r, float b, float t, float n, float f) {
    float m[16] = {};
    AT(m, 0, 0) = (2.0f * n) / (r - l);
    AT(m, 1, 1) = (2.0f * n) / (t - b);
    AT(m, 0, 2) = (r + l) / (r - l);
    AT(m, 1, 2) = (t + b) / (t - b);
    AT(m, 2, 2) = -(f + n) / (f - n);
    AT(m, 2, 3) = -(2.0f * f * n) / (f - n);
    AT(m, 3, 2) = -1.0f;
    return fromFloats(m);
}

// glOrtho's matrix in float (Mesa _math_float_ortho).
Mat4 orthoMatrix(float l, float r, float b, float t, float n, float f) {
    float m[16] = {};
    AT(m, 0, 0) = 2.0f / (r - l);
    AT(m, 0, 3) = -(r + l) / (r - l);
    AT(m, 1, 1) = 2.0f / (t - b);
    AT(m, 1, 3) = -(t + b) / (t - b);
    AT(m, 2, 2) = -2.0f / (f - n);
    AT(m, 2, 3) = -(f + n) / (f - n);
    AT(m, 3, 3) = 1.0f;
    return fromFloats(m);
}

// gluPerspective computes in double and calls glMultMatrixd (GLU 9 project.c).
std::array<double, 16> perspectiveMatrix(double fovy, double aspect, double n, double f, bool& ok) {
    std::array<double, 16> m{};
    const double radians = fovy / 2 * 3.14159265358979323846 / 180;
    const double deltaZ = f - n;
    const double sine = std::sin(radians);
    ok = !(deltaZ == 0 || sine == 0 || aspect == 0);  // GLU silently does nothing then
    if (!ok) return m;
    const double cotangent = std::cos(radians) / sine;
    m[0] = cotangent / aspect;
    m[5] = cotangent;
    m[10] = -(f + n) / deltaZ;
    m[11] = -1;
    m[14] = -2 * n * f / deltaZ;
    m[15] = 0;
    return m;
}

// GLU's float helpers: sqrt of a float sum in double, then divide each component.
void gluNormalize(float v[3]) {
    const float r = float(std::sqrt(double(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])));
    if (r == 0.0f) return;
    v[0] /= r; v[1] /= r; v[2] /= r;
}
void gluCross(const float a[3], const float b[3], float out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

// gluLookAt's rotation part in float (GLU 9); it is followed by glTranslated(-eye).
Mat4 lookAtRotation(const std::array<double, 16>& v) {
    float forward[3] = {float(v[3] - v[0]), float(v[4] - v[1]), float(v[5] - v[2])};
    float up[3] = {float(v[6]), float(v[7]), float(v[8])};
    float side[3];
    gluNormalize(forward);
    gluCross(forward, up, side);
    gluNormalize(side);
    gluCross(side, forward, up);
    float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    // GLU fills m[col][row] row-wise in C: m[0][0]=side[0], m[1][0]=side[1], m[2][0]=side[2] ...
    m[0] = side[0]; m[4] = side[1]; m[8] = side[2];
    m[1] = up[0]; m[5] = up[1]; m[9] = up[2];
    m[2] = -forward[0]; m[6] = -forward[1]; m[10] = -forward[2];
    return fromFloats(m);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Op construction and naming

Op Op::identity() { return Op{}; }
Op Op::frustum(double l, double r, double b, double t, double n, double f) { Op o; o.kind = OpKind::Frustum; o.v = {l, r, b, t, n, f}; return o; }
Op Op::perspective(double fovy, double aspect, double n, double f) { Op o; o.kind = OpKind::Perspective; o.v = {fovy, aspect, n, f}; return o; }
Op Op::ortho(double l, double r, double b, double t, double n, double f) { Op o; o.kind = OpKind::Ortho; o.v = {l, r, b, t, n, f}; return o; }
Op Op::ortho2d(double l, double r, double b, double t) { Op o; o.kind = OpKind::Ortho2D; o.v = {l, r, b, t}; return o; }
Op Op::lookAt(glm::dvec3 e, glm::dvec3 c, glm::dvec3 u) { Op o; o.kind = OpKind::LookAt; o.v = {e.x, e.y, e.z, c.x, c.y, c.z, u.x, u.y, u.z}; return o; }
Op Op::translate(double x, double y, double z) { Op o; o.kind = OpKind::Translate; o.v = {x, y, z}; return o; }
Op Op::rotate(double a, double x, double y, double z) { Op o; o.kind = OpKind::Rotate; o.v = {a, x, y, z}; return o; }
Op Op::scale(double x, double y, double z) { Op o; o.kind = OpKind::Scale; o.v = {x, y, z}; return o; }
Op Op::loadMatrix(const std::array<double, 16>& m) { Op o; o.kind = OpKind::LoadMatrix; o.v = m; return o; }
Op Op::multMatrix(const std::array<double, 16>& m) { Op o; o.kind = OpKind::MultMatrix; o.v = m; return o; }

const char* opName(OpKind k) {
    switch (k) {
        case OpKind::LoadIdentity: return "glLoadIdentity";
        case OpKind::Frustum: return "glFrustum";
        case OpKind::Perspective: return "gluPerspective";
        case OpKind::Ortho: return "glOrtho";
        case OpKind::Ortho2D: return "gluOrtho2D";
        case OpKind::LookAt: return "gluLookAt";
        case OpKind::Translate: return "glTranslated";
        case OpKind::Rotate: return "glRotated";
        case OpKind::Scale: return "glScaled";
        case OpKind::LoadMatrix: return "glLoadMatrixd";
        case OpKind::MultMatrix: return "glMultMatrixd";
    }
    return "?";
}

int opArgCount(OpKind k) {
    switch (k) {
        case OpKind::LoadIdentity: return 0;
        case OpKind::Frustum: case OpKind::Ortho: return 6;
        case OpKind::Perspective: case OpKind::Ortho2D: case OpKind::Rotate: return 4;
        case OpKind::LookAt: return 9;
        case OpKind::Translate: case OpKind::Scale: return 3;
        case OpKind::LoadMatrix: case OpKind::MultMatrix: return 16;
    }
    return 0;
}

std::string describe(const Op& op) {
    std::string s = opName(op.kind);
    s += '(';
    const int n = opArgCount(op.kind);
    for (int i = 0; i < n; i++) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", op.v[i]);
        if (i) s += ", ";
        s += buf;
    }
    return s + ')';
}

// ---------------------------------------------------------------------------------------------
// MesaMatrix

void MesaMatrix::multiply(const Mat4& b, unsigned flags) {
    flags_ |= flags | kDirtyType | kDirtyInverse;
    if (onlyFlags(flags_, k3D)) matmul34(raw(m_), raw(m_), raw(b));
    else matmul4(raw(m_), raw(m_), raw(b));
}

void MesaMatrix::apply(const Op& op) {
    const auto& v = op.v;
    switch (op.kind) {
        case OpKind::LoadIdentity:  // _math_matrix_set_identity keeps the geometry flags
            m_ = Mat4(1.0f); inv_ = Mat4(1.0f); type_ = Identity;
            flags_ &= ~(kDirtyFlags | kDirtyType | kDirtyInverse);
            break;
        case OpKind::Frustum: {
            const float l = float(v[0]), r = float(v[1]), b = float(v[2]), t = float(v[3]), n = float(v[4]), f = float(v[5]);
            if (n <= 0.0f || f <= 0.0f || n == f || l == r || t == b) break;  // GL_INVALID_VALUE
            multiply(frustumMatrix(l, r, b, t, n, f), kPerspective);
            break;
        }
        case OpKind::Ortho: {
            const float l = float(v[0]), r = float(v[1]), b = float(v[2]), t = float(v[3]), n = float(v[4]), f = float(v[5]);
            if (l == r || b == t || n == f) break;  // GL_INVALID_VALUE
            multiply(orthoMatrix(l, r, b, t, n, f), kGeneralScale | kTranslation);
            break;
        }
        case OpKind::Ortho2D: apply(Op::ortho(v[0], v[1], v[2], v[3], -1, 1)); break;
        case OpKind::Perspective: {
            bool ok = false;
            const auto p = perspectiveMatrix(v[0], v[1], v[2], v[3], ok);
            if (ok) apply(Op::multMatrix(p));
            break;
        }
        case OpKind::LookAt: {
            const Mat4 r = lookAtRotation(v);  // glMultMatrixf
            flags_ |= kGeneral | kDirtyType | kDirtyInverse | kDirtyFlags;
            matmul4(raw(m_), raw(m_), raw(r));
            apply(Op::translate(-v[0], -v[1], -v[2]));
            break;
        }
        case OpKind::Translate: {
            const float x = float(v[0]), y = float(v[1]), z = float(v[2]);
            float* m = raw(m_);
            m[12] = m[0] * x + m[4] * y + m[8] * z + m[12];
            m[13] = m[1] * x + m[5] * y + m[9] * z + m[13];
            m[14] = m[2] * x + m[6] * y + m[10] * z + m[14];
            m[15] = m[3] * x + m[7] * y + m[11] * z + m[15];
            flags_ |= kTranslation | kDirtyType | kDirtyInverse;
            break;
        }
        case OpKind::Scale: {
            const float x = float(v[0]), y = float(v[1]), z = float(v[2]);
            float* m = raw(m_);
            m[0] *= x; m[4] *= y; m[8] *= z;
            m[1] *= x; m[5] *= y; m[9] *= z;
            m[2] *= x; m[6] *= y; m[10] *= z;
            m[3] *= x; m[7] *= y; m[11] *= z;
            flags_ |= (std::fabs(x - y) < 1e-8f && std::fabs(x - z) < 1e-8f) ? kUniformScale : kGeneralScale;
            flags_ |= kDirtyType | kDirtyInverse;
            break;
        }
        case OpKind::Rotate: {
            const float angle = float(v[0]);
            float x = float(v[1]), y = float(v[2]), z = float(v[3]);
            if (angle == 0.0f) break;  // _mesa_Rotatef skips a zero angle
            const float s = std::sin(float(angle * M_PI / 180.0));
            const float c = std::cos(float(angle * M_PI / 180.0));
            float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
            bool optimized = false;
            if (x == 0.0f) {
                if (y == 0.0f) {
                    if (z != 0.0f) {  // about z only
                        optimized = true;
                        AT(m, 0, 0) = c; AT(m, 1, 1) = c;
                        if (z < 0.0f) { AT(m, 0, 1) = s; AT(m, 1, 0) = -s; }
                        else { AT(m, 0, 1) = -s; AT(m, 1, 0) = s; }
                    }
                } else if (z == 0.0f) {  // about y only
                    optimized = true;
                    AT(m, 0, 0) = c; AT(m, 2, 2) = c;
                    if (y < 0.0f) { AT(m, 0, 2) = -s; AT(m, 2, 0) = s; }
                    else { AT(m, 0, 2) = s; AT(m, 2, 0) = -s; }
                }
            } else if (y == 0.0f && z == 0.0f) {  // about x only
                optimized = true;
                AT(m, 1, 1) = c; AT(m, 2, 2) = c;
                if (x < 0.0f) { AT(m, 1, 2) = s; AT(m, 2, 1) = -s; }
                else { AT(m, 1, 2) = -s; AT(m, 2, 1) = s; }
            }
            if (!optimized) {
                const float mag = std::sqrt(x * x + y * y + z * z);
                if (mag <= 1.0e-4f) break;  // no rotation
                x /= mag; y /= mag; z /= mag;
                const float xx = x * x, yy = y * y, zz = z * z, xy = x * y, yz = y * z, zx = z * x;
                const float xs = x * s, ys = y * s, zs = z * s, one_c = 1.0f - c;
                AT(m, 0, 0) = (one_c * xx) + c;  AT(m, 0, 1) = (one_c * xy) - zs; AT(m, 0, 2) = (one_c * zx) + ys;
                AT(m, 1, 0) = (one_c * xy) + zs; AT(m, 1, 1) = (one_c * yy) + c;  AT(m, 1, 2) = (one_c * yz) - xs;
                AT(m, 2, 0) = (one_c * zx) - ys; AT(m, 2, 1) = (one_c * yz) + xs; AT(m, 2, 2) = (one_c * zz) + c;
            }
            multiply(fromFloats(m), kRotation);
            break;
        }
        case OpKind::LoadMatrix: {
            const Mat4 m = fromDoubles(v);
            if (std::memcmp(raw(m), raw(m_), 64) == 0) break;  // Mesa skips loading an equal matrix
            m_ = m;
            flags_ = kGeneral | kDirty;
            break;
        }
        case OpKind::MultMatrix: {
            const Mat4 m = fromDoubles(v);
            flags_ |= kGeneral | kDirtyType | kDirtyInverse | kDirtyFlags;
            matmul4(raw(m_), raw(m_), raw(m));
            break;
        }
    }
}

void MesaMatrix::analyseFromScratch() {
    const float* m = raw(m_);
    unsigned mask = 0;
    for (int i = 0; i < 16; i++) if (m[i] == 0.0f) mask |= 1u << i;
    if (m[0] == 1.0f) mask |= 1u << 16;
    if (m[5] == 1.0f) mask |= 1u << 21;
    if (m[10] == 1.0f) mask |= 1u << 26;
    if (m[15] == 1.0f) mask |= 1u << 31;
    auto Z = [](int i) { return 1u << i; };
    auto O = [](int i) { return 1u << (i + 16); };
    const unsigned noTrx = Z(12) | Z(13) | Z(14);
    const unsigned no2dScale = O(0) | O(5);
    const unsigned identity = O(0) | Z(4) | Z(8) | Z(12) | Z(1) | O(5) | Z(9) | Z(13) | Z(2) | Z(6) | O(10) | Z(14) | Z(3) | Z(7) | Z(11) | O(15);
    const unsigned noRot2d = Z(4) | Z(8) | Z(1) | Z(9) | Z(2) | Z(6) | O(10) | Z(14) | Z(3) | Z(7) | Z(11) | O(15);
    const unsigned affine2d = Z(8) | Z(9) | Z(2) | Z(6) | O(10) | Z(14) | Z(3) | Z(7) | Z(11) | O(15);
    const unsigned noRot3d = Z(4) | Z(8) | Z(1) | Z(9) | Z(2) | Z(6) | Z(3) | Z(7) | Z(11) | O(15);
    const unsigned affine3d = Z(3) | Z(7) | Z(11) | O(15);
    const unsigned persp = Z(4) | Z(12) | Z(1) | Z(13) | Z(2) | Z(6) | Z(3) | Z(7) | Z(15);
    auto sq = [](float x) { return x * x; };
    auto dot2 = [](const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1]; };
    auto dot3 = [](const float* a, const float* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    const float eps2 = sq(1e-6f);

    flags_ &= ~kGeometry;
    if ((mask & noTrx) != noTrx) flags_ |= kTranslation;
    if (mask == identity) {
        type_ = Identity;
    } else if ((mask & noRot2d) == noRot2d) {
        type_ = NoRot2D;
        if ((mask & no2dScale) != no2dScale) flags_ = kGeneralScale;  // Mesa assigns (drops other flags)
    } else if ((mask & affine2d) == affine2d) {
        const float mm = dot2(m, m), m4m4 = dot2(m + 4, m + 4), mm4 = dot2(m, m + 4);
        type_ = Affine2D;
        if (sq(mm - 1) > eps2 || sq(m4m4 - 1) > eps2) flags_ |= kGeneralScale;
        flags_ |= sq(mm4) > eps2 ? kGeneral3D : kRotation;
    } else if ((mask & noRot3d) == noRot3d) {
        type_ = NoRot3D;
        if (sq(m[0] - m[5]) < eps2 && sq(m[0] - m[10]) < eps2) {
            if (sq(m[0] - 1.0f) > eps2) flags_ |= kUniformScale;
        } else {
            flags_ |= kGeneralScale;
        }
    } else if ((mask & affine3d) == affine3d) {
        const float c1 = dot3(m, m), c2 = dot3(m + 4, m + 4), c3 = dot3(m + 8, m + 8), d1 = dot3(m, m + 4);
        type_ = Affine3D;
        if (sq(c1 - c2) < eps2 && sq(c1 - c3) < eps2) {
            if (sq(c1 - 1.0f) > eps2) flags_ |= kUniformScale;
        } else {
            flags_ |= kGeneralScale;
        }
        if (sq(d1) < eps2) {
            float cp[3] = {m[1] * m[6] - m[2] * m[5], m[2] * m[4] - m[0] * m[6], m[0] * m[5] - m[1] * m[4]};
            cp[0] -= m[8]; cp[1] -= m[9]; cp[2] -= m[10];
            flags_ |= (cp[0] * cp[0] + cp[1] * cp[1] + cp[2] * cp[2]) < eps2 ? kRotation : kGeneral3D;
        } else {
            flags_ |= kGeneral3D;
        }
    } else if ((mask & persp) == persp && m[11] == -1.0f) {
        type_ = Perspective;
        flags_ |= kGeneral;
    } else {
        type_ = General;
        flags_ |= kGeneral;
    }
}

void MesaMatrix::analyseFromFlags() {
    const float* m = raw(m_);
    if (onlyFlags(flags_, 0)) {
        type_ = Identity;
    } else if (onlyFlags(flags_, kTranslation | kUniformScale | kGeneralScale)) {
        type_ = (m[10] == 1.0f && m[14] == 0.0f) ? NoRot2D : NoRot3D;
    } else if (onlyFlags(flags_, k3D)) {
        type_ = (m[8] == 0.0f && m[9] == 0.0f && m[2] == 0.0f && m[6] == 0.0f && m[10] == 1.0f && m[14] == 0.0f) ? Affine2D : Affine3D;
    } else if (m[4] == 0.0f && m[12] == 0.0f && m[1] == 0.0f && m[13] == 0.0f && m[2] == 0.0f && m[6] == 0.0f &&
               m[3] == 0.0f && m[7] == 0.0f && m[11] == -1.0f && m[15] == 0.0f) {
        type_ = Perspective;
    } else {
        type_ = General;
    }
}

namespace {

bool invertGeneral(const float* m, float* out) {
    float wtmp[4][8];
    float *r0 = wtmp[0], *r1 = wtmp[1], *r2 = wtmp[2], *r3 = wtmp[3];
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) wtmp[i][j] = AT(m, i, j);
        for (int j = 4; j < 8; j++) wtmp[i][j] = (j - 4 == i) ? 1.0f : 0.0f;
    }
    auto swap = [](float*& a, float*& b) { float* t = a; a = b; b = t; };
    // Gaussian elimination with partial pivoting, in Mesa's order.
    if (std::fabs(r3[0]) > std::fabs(r2[0])) swap(r3, r2);
    if (std::fabs(r2[0]) > std::fabs(r1[0])) swap(r2, r1);
    if (std::fabs(r1[0]) > std::fabs(r0[0])) swap(r1, r0);
    if (0.0f == r0[0]) return false;
    float m0, m1 = r1[0] / r0[0], m2 = r2[0] / r0[0], m3 = r3[0] / r0[0], s;
    for (int j = 1; j < 4; j++) { s = r0[j]; r1[j] -= m1 * s; r2[j] -= m2 * s; r3[j] -= m3 * s; }
    for (int j = 4; j < 8; j++) { s = r0[j]; if (s != 0.0f) { r1[j] -= m1 * s; r2[j] -= m2 * s; r3[j] -= m3 * s; } }
    if (std::fabs(r3[1]) > std::fabs(r2[1])) swap(r3, r2);
    if (std::fabs(r2[1]) > std::fabs(r1[1])) swap(r2, r1);
    if (0.0f == r1[1]) return false;
    m2 = r2[1] / r1[1]; m3 = r3[1] / r1[1];
    for (int j = 2; j < 4; j++) { r2[j] -= m2 * r1[j]; r3[j] -= m3 * r1[j]; }
    for (int j = 4; j < 8; j++) { s = r1[j]; if (0.0f != s) { r2[j] -= m2 * s; r3[j] -= m3 * s; } }
    if (std::fabs(r3[2]) > std::fabs(r2[2])) swap(r3, r2);
    if (0.0f == r2[2]) return false;
    m3 = r3[2] / r2[2];
    for (int j = 3; j < 8; j++) r3[j] -= m3 * r2[j];
    if (0.0f == r3[3]) return false;
    s = 1.0f / r3[3];
    for (int j = 4; j < 8; j++) r3[j] *= s;
    m2 = r2[3];
    s = 1.0f / r2[2];
    for (int j = 4; j < 8; j++) r2[j] = s * (r2[j] - r3[j] * m2);
    m1 = r1[3];
    for (int j = 4; j < 8; j++) r1[j] -= r3[j] * m1;
    m0 = r0[3];
    for (int j = 4; j < 8; j++) r0[j] -= r3[j] * m0;
    m1 = r1[2];
    s = 1.0f / r1[1];
    for (int j = 4; j < 8; j++) r1[j] = s * (r1[j] - r2[j] * m1);
    m0 = r0[2];
    for (int j = 4; j < 8; j++) r0[j] -= r2[j] * m0;
    m0 = r0[1];
    s = 1.0f / r0[0];
    for (int j = 4; j < 8; j++) r0[j] = s * (r0[j] - r1[j] * m0);
    float* rows[4] = {r0, r1, r2, r3};
    for (int i = 0; i < 4; i++) for (int j = 0; j < 4; j++) AT(out, i, j) = rows[i][j + 4];
    return true;
}

void translationPart(const float* in, float* out) {
    for (int r = 0; r < 3; r++)
        AT(out, r, 3) = -(AT(in, 0, 3) * AT(out, r, 0) + AT(in, 1, 3) * AT(out, r, 1) + AT(in, 2, 3) * AT(out, r, 2));
}

bool invert3DGeneral(const float* in, float* out) {
    float pos = 0.0f, neg = 0.0f, t;
    auto acc = [&](float v) { if (v >= 0.0f) pos += v; else neg += v; };
    t = AT(in, 0, 0) * AT(in, 1, 1) * AT(in, 2, 2); acc(t);
    t = AT(in, 1, 0) * AT(in, 2, 1) * AT(in, 0, 2); acc(t);
    t = AT(in, 2, 0) * AT(in, 0, 1) * AT(in, 1, 2); acc(t);
    t = -AT(in, 2, 0) * AT(in, 1, 1) * AT(in, 0, 2); acc(t);
    t = -AT(in, 1, 0) * AT(in, 0, 1) * AT(in, 2, 2); acc(t);
    t = -AT(in, 0, 0) * AT(in, 2, 1) * AT(in, 1, 2); acc(t);
    float det = pos + neg;
    if (std::fabs(det) < 1e-25f) return false;
    det = 1.0f / det;
    AT(out, 0, 0) = ((AT(in, 1, 1) * AT(in, 2, 2) - AT(in, 2, 1) * AT(in, 1, 2)) * det);
    AT(out, 0, 1) = (-(AT(in, 0, 1) * AT(in, 2, 2) - AT(in, 2, 1) * AT(in, 0, 2)) * det);
    AT(out, 0, 2) = ((AT(in, 0, 1) * AT(in, 1, 2) - AT(in, 1, 1) * AT(in, 0, 2)) * det);
    AT(out, 1, 0) = (-(AT(in, 1, 0) * AT(in, 2, 2) - AT(in, 2, 0) * AT(in, 1, 2)) * det);
    AT(out, 1, 1) = ((AT(in, 0, 0) * AT(in, 2, 2) - AT(in, 2, 0) * AT(in, 0, 2)) * det);
    AT(out, 1, 2) = (-(AT(in, 0, 0) * AT(in, 1, 2) - AT(in, 1, 0) * AT(in, 0, 2)) * det);
    AT(out, 2, 0) = ((AT(in, 1, 0) * AT(in, 2, 1) - AT(in, 2, 0) * AT(in, 1, 1)) * det);
    AT(out, 2, 1) = (-(AT(in, 0, 0) * AT(in, 2, 1) - AT(in, 2, 0) * AT(in, 0, 1)) * det);
    AT(out, 2, 2) = ((AT(in, 0, 0) * AT(in, 1, 1) - AT(in, 1, 0) * AT(in, 0, 1)) * det);
    translationPart(in, out);
    return true;
}

}  // namespace

bool MesaMatrix::invert() {
    const float* in = raw(m_);
    float out[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    bool ok = true;
    switch (type_) {
        case General:
        case Perspective:  // Mesa's perspective inverse is disabled: general
            ok = invertGeneral(in, out);
            break;
        case Identity:
            break;
        case NoRot3D:
        case NoRot2D: {
            const bool is3d = type_ == NoRot3D;
            if (AT(in, 0, 0) == 0 || AT(in, 1, 1) == 0 || (is3d && AT(in, 2, 2) == 0)) { ok = false; break; }
            AT(out, 0, 0) = 1.0f / AT(in, 0, 0);
            AT(out, 1, 1) = 1.0f / AT(in, 1, 1);
            if (is3d) AT(out, 2, 2) = 1.0f / AT(in, 2, 2);
            if (flags_ & kTranslation) {
                AT(out, 0, 3) = -(AT(in, 0, 3) * AT(out, 0, 0));
                AT(out, 1, 3) = -(AT(in, 1, 3) * AT(out, 1, 1));
                if (is3d) AT(out, 2, 3) = -(AT(in, 2, 3) * AT(out, 2, 2));
            }
            break;
        }
        case Affine2D:
        case Affine3D: {
            if (!onlyFlags(flags_, kAnglePreserving)) { ok = invert3DGeneral(in, out); break; }
            if (flags_ & kUniformScale) {
                float scale = AT(in, 0, 0) * AT(in, 0, 0) + AT(in, 0, 1) * AT(in, 0, 1) + AT(in, 0, 2) * AT(in, 0, 2);
                if (scale == 0.0f) { ok = false; break; }
                scale = 1.0f / scale;
                for (int r = 0; r < 3; r++) for (int c = 0; c < 3; c++) AT(out, r, c) = scale * AT(in, c, r);
            } else if (flags_ & kRotation) {
                for (int r = 0; r < 3; r++) for (int c = 0; c < 3; c++) AT(out, r, c) = AT(in, c, r);
            } else {  // pure translation
                AT(out, 0, 3) = -AT(in, 0, 3);
                AT(out, 1, 3) = -AT(in, 1, 3);
                AT(out, 2, 3) = -AT(in, 2, 3);
                break;
            }
            if (flags_ & kTranslation) translationPart(in, out);
            break;
        }
    }
    if (ok) { flags_ &= ~kSingular; inv_ = fromFloats(out); }
    else { flags_ |= kSingular; inv_ = Mat4(1.0f); }
    return ok;
}

void MesaMatrix::analyse() {
    if (flags_ & kDirtyType) {
        if (flags_ & kDirtyFlags) analyseFromScratch();
        else analyseFromFlags();
    }
    if (flags_ & kDirtyInverse) invert();
    flags_ &= ~(kDirtyFlags | kDirtyType | kDirtyInverse);
}

Mat4 MesaMatrix::product(const MesaMatrix& a, const MesaMatrix& b) {
    Mat4 p;
    if (onlyFlags(a.flags_ | b.flags_, k3D)) matmul34(raw(p), raw(a.m_), raw(b.m_));
    else matmul4(raw(p), raw(a.m_), raw(b.m_));
    return p;
}

const Mat4& MesaMatrix::inverse() { analyse(); return inv_; }

bool MesaMatrix::lengthPreserving() const { return onlyFlags(flags_, kLengthPreserving); }

// ---------------------------------------------------------------------------------------------
// Free functions

Mat4 mul(const Mat4& a, const Mat4& b) { Mat4 p; matmul4(raw(p), raw(a), raw(b)); return p; }

namespace {
MesaMatrix loaded(const Mat4& start) {
    MesaMatrix m;
    if (start != Mat4(1.0f)) {
        std::array<double, 16> d;
        for (int i = 0; i < 16; i++) d[i] = raw(start)[i];
        m.apply(Op::loadMatrix(d));
    }
    return m;
}
}  // namespace

Mat4 apply(const Mat4& current, const Op& op) {
    MesaMatrix m = loaded(current);
    m.apply(op);
    return m.value();
}

Mat4 matrixOf(const Ops& ops, const Mat4& start) {
    MesaMatrix m = loaded(start);
    for (const Op& op : ops) m.apply(op);
    return m.value();
}

glm::vec4 transformPoint(const Mat4& mat, const glm::vec4& p) {
    const float* m = raw(mat);
    return {m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12] * p[3],
            m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13] * p[3],
            m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14] * p[3],
            m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15] * p[3]};
}

glm::mat3 normalMatrix(const Mat4& modelview) {
    MesaMatrix m;
    std::array<double, 16> d;
    for (int i = 0; i < 16; i++) d[i] = raw(modelview)[i];
    m.apply(Op::loadMatrix(d));  // flags dirty: analysed from scratch, as after glLoadMatrix
    const float* inv = raw(m.inverse());
    glm::mat3 n;
    for (int c = 0; c < 3; c++) for (int r = 0; r < 3; r++) n[c][r] = inv[r * 4 + c];  // transpose
    return n;
}

glm::vec3 transformNormal(const glm::mat3& n, const glm::vec3& v) {
    return {n[0][0] * v[0] + n[1][0] * v[1] + n[2][0] * v[2],
            n[0][1] * v[0] + n[1][1] * v[1] + n[2][1] * v[2],
            n[0][2] * v[0] + n[1][2] * v[1] + n[2][2] * v[2]};
}

glm::vec3 normalize3(const glm::vec3& v) {
    float len = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    if (len == 0.0f) return v;
    len = 1.0f / std::sqrt(len);
    return {v[0] * len, v[1] * len, v[2] * len};
}

}  // namespace lockstep::core
