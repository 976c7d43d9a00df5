// internal.cpp: the failures and checks the formula files share (internal.hpp).
#include "math/internal.hpp"

#include "math/difference.hpp"  // max_abs_diff, for is_rotation

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace slide {

[[noreturn]] void fail(const std::string& function, const std::string& why) {
  throw std::domain_error(function + ": " + why);
}

[[noreturn]] void bad_argument(const std::string& function, const std::string& why) {
  throw std::invalid_argument(function + ": " + why);
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

vec3 unit(const vec3& v, const std::string& function, const std::string& what) {
  const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (!(largest > 0.0) || !std::isfinite(largest))
    fail(function, what + " has no direction (largest |component| = " + number(largest) + ")");
  // Scaled by 2^−k, exactly, so that the largest |component| is in [1, 2): ‖w‖² neither
  // underflows nor overflows (a power of 2 changes no digit of v).
  const int k = std::ilogb(largest);
  const vec3 w(std::ldexp(v.x, -k), std::ldexp(v.y, -k), std::ldexp(v.z, -k));
  return w / glm::length(w);
}

double row_norm_product(const mat3& A) {
  double product = 1.0;
  for (int i = 0; i < 3; ++i) product *= std::hypot(at(A, i, 0), at(A, i, 1), at(A, i, 2));
  return product;
}

double row_norm_product(const mat4& A) {
  double product = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double row = std::sqrt(at(A, i, 0) * at(A, i, 0) + at(A, i, 1) * at(A, i, 1) +
                                 at(A, i, 2) * at(A, i, 2) + at(A, i, 3) * at(A, i, 3));
    product *= row;
  }
  return product;
}

bool is_singular(double det, double hadamard) {
  return !(std::abs(det) > singular_tol * hadamard);
}

bool is_rotation(const mat3& R, double tol) {
  const mat3 RtR = glm::transpose(R) * R;
  return max_abs_diff(RtR, mat3(1.0)) <= tol && std::abs(det3(R) - 1.0) <= tol;
}

void require_rotation(const mat3& R, const std::string& function) {
  if (!is_rotation(R, rotation_tol))
    fail(function, "matrix is not a rotation (RᵀR ≠ I or det ≠ 1)");
}

void require_unit(const Quat& q, const std::string& function, const std::string& what) {
  const double n2 = dot(q, q);
  if (!(std::abs(n2 - 1.0) <= unit_tol))
    fail(function, what + " is not a unit quaternion (n = " + number(std::sqrt(n2)) + ")");
}

namespace {

// The 3×3 left after deleting row i and column j of M.
mat3 minor_matrix(const mat4& M, int i, int j) {
  mat3 A(0.0);
  for (int a = 0, row = 0; row < 4; ++row) {
    if (row == i) continue;
    for (int b = 0, col = 0; col < 4; ++col) {
      if (col == j) continue;
      A[b][a] = at(M, row, col);
      ++b;
    }
    ++a;
  }
  return A;
}

}  // namespace

double cofactor(const mat4& M, int i, int j) {
  const double sign = (i + j) % 2 == 0 ? 1.0 : -1.0;
  return sign * det3(minor_matrix(M, i, j));
}

}  // namespace slide
