// app/viewer/camera.h — the manual's camera matrix [C] (SEED.md §2), window-free.
//
// [C] is the modelview the camera sets (what gluLookAt leaves), kept in an array of doubles and
// loaded before each frame (glLoadMatrixd(C)). A camera move T (a turn or a shift of the camera)
// changes it by the inverse of T:
//   about the camera's own axes:  [C] <- inverse([T]) * [C]   (multiply on the left)
//   about the world axes:         [C] <- [C] * inverse([T])   (multiply on the right)
// e.g. turning the camera +5 degrees about its own y axis is
//   glLoadIdentity(); glRotated(-5, 0, 1, 0); glMultMatrixd(C); glGetDoublev(GL_MODELVIEW_MATRIX, C).
// Angles in degrees, column-major like GL (m[col][row]); computed in double, as glGetDoublev
// returns it. Mouse orbit turns about world axes through the target point.
#pragma once
#include <array>

#include <glm/glm.hpp>

namespace lockstep::app::viewer {

enum class Frame3 { Own, World };  // which axes a move is about

class CameraMatrix {
public:
    CameraMatrix() = default;
    // [C] = gluLookAt(eye, center, up), in double (GLU's formulas).
    void lookAt(const glm::dvec3& eye, const glm::dvec3& center, const glm::dvec3& up);
    void set(const glm::dmat4& c) { c_ = c; }
    const glm::dmat4& matrix() const { return c_; }
    std::array<double, 16> array() const;  // column-major, for glLoadMatrixd

    // Turn the camera by `deg` about axis (x, y, z) of its own frame / of the world.
    void turn(Frame3 about, double deg, const glm::dvec3& axis);
    // Shift the camera by d (in its own axes / in world axes).
    void move(Frame3 about, const glm::dvec3& d);
    // Orbit: turn by `deg` about a world-space axis through `pivot` (the camera keeps facing it).
    void orbit(double deg, const glm::dvec3& axisWorld, const glm::dvec3& pivot);

    glm::dvec3 eye() const;      // camera position in world space (inverse([C]) * origin)
    glm::dvec3 forward() const;  // world direction of the camera's -z
    glm::dvec3 up() const;       // world direction of the camera's +y

private:
    glm::dmat4 c_{1.0};
};

// GL's glRotated / glTranslated matrices in double (the definitions of the GL 1.x spec).
glm::dmat4 rotation(double deg, glm::dvec3 axis);
glm::dmat4 translation(const glm::dvec3& d);

}  // namespace lockstep::app::viewer
