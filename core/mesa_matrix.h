// core/mesa_matrix.h — a model of how Mesa 22 keeps a GL matrix: its value, the flags each call
// adds, and the analysis that later picks an inverse method.
//
// GL computes the fixed-function normal matrix from the inverse of the modelview, and Mesa picks
// the inverse method (transpose, scaled transpose, 3x3 adjugate, Gaussian elimination) from flags
// that accumulate call by call and are re-derived when the matrix is analysed (at glPushMatrix and
// at draw time). To reproduce GL's normals bit for bit, core follows the same bookkeeping.
// Known limit: Mesa's glLoadIdentity keeps stale geometry flags; we start every frame from
// flags = 0, which equals Mesa whenever the view ops contain gluLookAt / glLoadMatrix / glMultMatrix
// (they force a full re-analysis) or the previous frame left no stale flags.
#pragma once
#include "core/math.h"

namespace lockstep::core {

class MesaMatrix {
public:
    // Mesa's GLmatrix types (order matters only internally).
    enum Type { General, Identity, NoRot3D, Perspective, Affine2D, NoRot2D, Affine3D };

    const Mat4& value() const { return m_; }
    void apply(const Op& op);      // one GL call on this matrix
    void analyse();                // _math_matrix_analyse: type, flags, inverse
    const Mat4& inverse();         // analyses first
    bool lengthPreserving() const; // _math_matrix_is_length_preserving (flags only; analyse first)
    unsigned flags() const { return flags_; }
    // _math_matrix_mul_matrix: a * b, with matmul34 when both flag sets are affine.
    static Mat4 product(const MesaMatrix& a, const MesaMatrix& b);

private:
    void multiply(const Mat4& b, unsigned flags);  // matrix_multf
    void analyseFromScratch();
    void analyseFromFlags();
    bool invert();

    Mat4 m_{1.0f};
    Mat4 inv_{1.0f};
    unsigned flags_ = 0;
    Type type_ = Identity;
};

}  // namespace lockstep::core
