// axis_angle.cpp: unit, the stable basis, and the rotation about an axis two ways.
#include "math/axis_angle.hpp"

#include "math/internal.hpp"  // unit (naming the function)
#include "math/rotation.hpp"  // Rx

#include <cmath>

namespace slide {

vec3 unit(const vec3& v) { return unit(v, "unit", "v"); }

Basis orthonormal_basis(const vec3& r_in) {
  const vec3 r = unit(r_in, "orthonormal_basis", "axis r");
  const vec3 a = glm::abs(r);
  vec3 s_bar;
  if (a.x <= a.y && a.x <= a.z)
    s_bar = vec3(0.0, -r.z, r.y);  // |r_x| smallest
  else if (a.y <= a.z)
    s_bar = vec3(-r.z, 0.0, r.x);  // |r_y| smallest
  else
    s_bar = vec3(-r.y, r.x, 0.0);             // |r_z| smallest
  const vec3 s = s_bar / glm::length(s_bar);  // erratum 11: normalise
  return {r, s, glm::cross(r, s)};            // slide: t = r × s
}

mat4 R_axis_basis(const vec3& r, double alpha) {
  const Basis b = orthonormal_basis(r);
  // clang-format off: the matrix as the slide prints it
  const mat4 M = from_rows({{
      {b.r.x, b.r.y, b.r.z, 0},  // rᵀ
      {b.s.x, b.s.y, b.s.z, 0},  // sᵀ
      {b.t.x, b.t.y, b.t.z, 0},  // tᵀ
      {0, 0, 0, 1},
  }});
  // clang-format on
  return glm::transpose(M) * Rx(alpha) * M;  // slide: X = Mᵀ Rx(α) M
}

mat4 R_goldman(const vec3& r_in, double phi) {
  const vec3 r = unit(r_in, "R_goldman", "axis r");
  const double c = std::cos(phi), s = std::sin(phi), k = 1 - c;  // k = 1 − cos φ
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {c + k * r.x * r.x, k * r.x * r.y - r.z * s, k * r.x * r.z + r.y * s, 0},
      {k * r.x * r.y + r.z * s, c + k * r.y * r.y, k * r.y * r.z - r.x * s, 0},
      {k * r.x * r.z - r.y * s, k * r.y * r.z + r.x * s, c + k * r.z * r.z, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

}  // namespace slide
