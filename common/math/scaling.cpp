// scaling.cpp: S, S_w and the scaling along directions.
#include "math/scaling.hpp"

#include "math/axis_angle.hpp"  // orthonormal_basis, Basis
#include "math/difference.hpp"  // max_abs_diff
#include "math/internal.hpp"    // fail, number
#include "math/rotation.hpp"    // Rx, Ry, Rz

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slide {

mat4 S(const vec3& s) {
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {s.x, 0, 0, 0},
      {0, s.y, 0, 0},
      {0, 0, s.z, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 S_w(double s) {
  if (s == 0.0 || !std::isfinite(s)) fail("S_w", "s = " + number(s) + " (1/s undefined)");
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1, 0, 0, 0},
      {0, 1, 0, 0},
      {0, 0, 1, 0},
      {0, 0, 0, 1 / s},
  }});
  // clang-format on
}

mat4 scale_along(const mat3& F, const vec3& s) {
  if (max_abs_diff(glm::transpose(F) * F, mat3(1.0)) > rotation_tol)
    fail("scale_along", "f^x, f^y, f^z are not orthonormal (FᵀF ≠ I)");
  const mat4 F4 = to_mat4(F);
  return F4 * S(s) * glm::transpose(F4);  // slide: X = F S(s) Fᵀ
}

mat4 scale_along(const vec3& f_x, const vec3& f_y, const vec3& f_z, const vec3& s) {
  return scale_along(mat3(f_x, f_y, f_z), s);  // GLM's mat3(a, b, c) takes COLUMNS
}

mat4 scale_along(const vec3& u, double k) {
  const Basis basis = orthonormal_basis(u);  // throws for u = 0
  return scale_along(basis.r, basis.s, basis.t, vec3(k, 1.0, 1.0));
}

int half_turn_axis(const vec3& s) {
  if ((s.x < 0) + (s.y < 0) + (s.z < 0) != 2)
    throw std::invalid_argument("half_turn_axis: s = (" + number(s.x) + ", " + number(s.y) +
                                ", " + number(s.z) + ") has not two negative factors");
  return s.x >= 0 ? 0 : s.y >= 0 ? 1 : 2;  // the factor that is not negative
}

mat4 R_half_turn(int i) {
  const double pi = std::numbers::pi;
  return i == 0 ? Rx(pi) : i == 1 ? Ry(pi) : Rz(pi);
}

}  // namespace slide
