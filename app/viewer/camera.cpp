// app/viewer/camera.cpp — [C] and its left / right multiplications.
#include "app/viewer/camera.h"

#include <cmath>

namespace lockstep::app::viewer {

glm::dmat4 rotation(double deg, glm::dvec3 a) {
    const double len = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    if (len == 0.0) return glm::dmat4(1.0);
    a /= len;
    const double r = deg * 3.14159265358979323846 / 180.0, c = std::cos(r), s = std::sin(r), t = 1.0 - c;
    glm::dmat4 m(1.0);  // m[col][row]; the glRotate matrix of the GL spec
    m[0][0] = a.x * a.x * t + c;       m[1][0] = a.x * a.y * t - a.z * s; m[2][0] = a.x * a.z * t + a.y * s;
    m[0][1] = a.y * a.x * t + a.z * s; m[1][1] = a.y * a.y * t + c;       m[2][1] = a.y * a.z * t - a.x * s;
    m[0][2] = a.x * a.z * t - a.y * s; m[1][2] = a.y * a.z * t + a.x * s; m[2][2] = a.z * a.z * t + c;
    return m;
}

glm::dmat4 translation(const glm::dvec3& d) {
    glm::dmat4 m(1.0);
    m[3] = glm::dvec4(d, 1.0);
    return m;
}

void CameraMatrix::lookAt(const glm::dvec3& eye, const glm::dvec3& center, const glm::dvec3& up) {
    const glm::dvec3 f = glm::normalize(center - eye);   // GLU: forward
    const glm::dvec3 s = glm::normalize(glm::cross(f, up));  // side
    const glm::dvec3 u = glm::cross(s, f);                 // recomputed up
    glm::dmat4 m(1.0);
    m[0][0] = s.x;  m[1][0] = s.y;  m[2][0] = s.z;
    m[0][1] = u.x;  m[1][1] = u.y;  m[2][1] = u.z;
    m[0][2] = -f.x; m[1][2] = -f.y; m[2][2] = -f.z;
    c_ = m * translation(-eye);  // glMultMatrixf(M); glTranslated(-eye)
}

std::array<double, 16> CameraMatrix::array() const {
    std::array<double, 16> a{};
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++) a[std::size_t(c * 4 + r)] = c_[c][r];
    return a;
}

void CameraMatrix::turn(Frame3 about, double deg, const glm::dvec3& axis) {
    const glm::dmat4 inv = rotation(-deg, axis);  // inverse([T]) of a turn by +deg
    c_ = about == Frame3::Own ? inv * c_ : c_ * inv;
}

void CameraMatrix::move(Frame3 about, const glm::dvec3& d) {
    const glm::dmat4 inv = translation(-d);       // inverse([T]) of a shift by +d
    c_ = about == Frame3::Own ? inv * c_ : c_ * inv;
}

void CameraMatrix::orbit(double deg, const glm::dvec3& axisWorld, const glm::dvec3& pivot) {
    // [T] = T(p) R(deg) T(-p) about the world axis through p; [C] <- [C] * inverse([T]).
    c_ = c_ * (translation(pivot) * rotation(-deg, axisWorld) * translation(-pivot));
}

glm::dvec3 CameraMatrix::eye() const { return glm::dvec3(glm::inverse(c_) * glm::dvec4(0, 0, 0, 1)); }
glm::dvec3 CameraMatrix::forward() const { return glm::normalize(glm::dvec3(glm::inverse(c_) * glm::dvec4(0, 0, -1, 0))); }
glm::dvec3 CameraMatrix::up() const { return glm::normalize(glm::dvec3(glm::inverse(c_) * glm::dvec4(0, 1, 0, 0))); }

}  // namespace lockstep::app::viewer
