// core/io/op_check.h — internal: the values GL refuses (GL_INVALID_VALUE) or that make a matrix
// singular in every backend, checked where ops are read from a file (case files, glTF extras).
#pragma once
#include <cmath>
#include <string>

#include "core/math.h"

namespace lockstep::core::io {

// "" if the op is usable, else the reason (its arguments are finite: the readers check that).
inline std::string opProblem(const Op& op) {
    const auto& v = op.v;
    switch (op.kind) {
        case OpKind::Frustum:
            if (v[0] == v[1] || v[2] == v[3]) return "left = right or bottom = top (GL_INVALID_VALUE)";
            if (!(v[4] > 0) || !(v[5] > 0) || v[4] == v[5]) return "near and far must be positive and different (GL_INVALID_VALUE)";
            return "";
        case OpKind::Ortho:
            if (v[0] == v[1] || v[2] == v[3] || v[4] == v[5]) return "left = right, bottom = top or near = far (GL_INVALID_VALUE)";
            return "";
        case OpKind::Ortho2D:
            if (v[0] == v[1] || v[2] == v[3]) return "left = right or bottom = top";
            return "";
        case OpKind::Perspective:
            if (!(v[0] > 0 && v[0] < 180)) return "fovy must be in (0, 180) degrees";
            if (v[1] == 0) return "aspect must not be 0";
            if (v[2] == v[3]) return "near = far";
            return "";
        case OpKind::LookAt:
            if (v[0] == v[3] && v[1] == v[4] && v[2] == v[5]) return "eye = center";
            if (v[6] == 0 && v[7] == 0 && v[8] == 0) return "up is the zero vector";
            return "";
        default:
            return "";
    }
}

}  // namespace lockstep::core::io
