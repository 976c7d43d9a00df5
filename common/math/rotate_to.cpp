// rotate_to.cpp: the rotation that turns s onto t, as a quaternion and as a matrix.
#include "math/rotate_to.hpp"

#include "math/axis_angle.hpp"  // orthonormal_basis, for opposite vectors
#include "math/internal.hpp"    // unit (naming the function)

#include <algorithm>
#include <cmath>

namespace slide {

Quat rotation_between(const vec3& s_in, const vec3& t_in) {
  const vec3 s = unit(s_in, "rotation_between", "s");
  const vec3 t = unit(t_in, "rotation_between", "t");
  const double root = glm::length(s + t);  // = √(2(1 + e)), e = s·t
  if (root < 1e-8) {
    // Opposite: e = −1, any axis perpendicular to s turns it onto t by π.
    return {orthonormal_basis(s).s, 0.0};
  }
  // slide: q̂ = ((s × t)/√(2(1 + e)), √(2(1 + e))/2)
  return normalize(Quat{glm::cross(s, t) / root, root / 2});
}

namespace {

// e = s·t of unit s and t, kept in [−1, 1] (e_between).
double e_of_units(const vec3& s, const vec3& t) {
  return std::clamp(glm::dot(s, t), -1.0, 1.0);
}

}  // namespace

double e_between(const vec3& s_in, const vec3& t_in) {
  return e_of_units(unit(s_in, "e_between", "s"), unit(t_in, "e_between", "t"));
}

mat4 R_between(const vec3& s_in, const vec3& t_in) {
  const vec3 s = unit(s_in, "R_between", "s");
  const vec3 t = unit(t_in, "R_between", "t");
  const double root = glm::length(s + t);
  if (root < 1e-8) {
    const vec3 u = orthonormal_basis(s).s;  // rotation by π about u: 2uuᵀ − I
    // clang-format off: the matrix as the slide prints it
    return from_rows({{
        {2 * u.x * u.x - 1, 2 * u.x * u.y, 2 * u.x * u.z, 0},
        {2 * u.x * u.y, 2 * u.y * u.y - 1, 2 * u.y * u.z, 0},
        {2 * u.x * u.z, 2 * u.y * u.z, 2 * u.z * u.z - 1, 0},
        {0, 0, 0, 1},
    }});
    // clang-format on
  }
  const vec3 v = glm::cross(s, t);     // slide: v = s × t
  const double e = e_of_units(s, t);   // slide: e = cos 2φ = s·t
  const double h = 2 / (root * root);  // slide: h = 1/(1 + e), 1 + e = ‖s + t‖²/2
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {e + h * v.x * v.x, h * v.x * v.y - v.z, h * v.x * v.z + v.y, 0},
      {h * v.x * v.y + v.z, e + h * v.y * v.y, h * v.y * v.z - v.x, 0},
      {h * v.x * v.z - v.y, h * v.y * v.z + v.x, e + h * v.z * v.z, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

}  // namespace slide
