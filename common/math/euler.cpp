// euler.cpp: E(h, p, r), its inverse, the gimbal lock and extracting h, p, r.
#include "math/euler.hpp"

#include "math/internal.hpp"  // bad_argument, require_rotation
#include "math/rotation.hpp"  // Rx, Ry, Rz

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace slide {

mat4 E(double h, double p, double r) {
  return Rz(r) * Rx(p) * Ry(h);  // slide: E(h, p, r) = Rz(r) Rx(p) Ry(h)
}

mat4 E_inverse(double h, double p, double r) {
  return Ry(-h) * Rx(-p) * Rz(-r);  // slide: E⁻¹ = Eᵀ = Ry(−h) Rx(−p) Rz(−r)
}

mat4 E_gimbal_lock(double h, double r, int sin_p) {
  if (sin_p != 1 && sin_p != -1)
    bad_argument("E_gimbal_lock", "sin_p = " + std::to_string(sin_p) + ", need ±1");
  const double sigma = sin_p;  // the ± of the slide
  const double c = std::cos(r + sigma * h), s = std::sin(r + sigma * h);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {c, 0, sigma * s, 0},   // errata 7, 8: ±sin(r ± h)
      {s, 0, -sigma * c, 0},  //              ∓cos(r ± h)
      {0, sigma, 0, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

Euler extract_euler(const mat3& F, double lock_tol) {
  require_rotation(F, "extract_euler");
  auto f = [&](int i, int j) { return at(F, i, j); };
  // atan2 gives −π where its y is −0 or rounds to 0 from below (sin(−π) = −1.2e-16);
  // that is the angle π, and convention 4 keeps h and r in (−π, π].
  auto angle = [](double y, double x) {
    const double a = std::atan2(y, x);
    return a == -std::numbers::pi ? std::numbers::pi : a;
  };
  const double p = std::asin(std::clamp(f(2, 1), -1.0, 1.0));  // slide: p = arcsin(f21)
  if (std::hypot(f(0, 1), f(1, 1)) <= lock_tol) {
    // slide: cos p = 0, f01 = f11 = 0; set h = 0, then tan r = f10/f00 (erratum 9)
    return {0.0, p, angle(f(1, 0), f(0, 0)), true};
  }
  const double h = angle(-f(2, 0), f(2, 2));  // slide: h = arctan(−f20/f22)
  const double r = angle(-f(0, 1), f(1, 1));  // slide: r = arctan(−f01/f11)
  return {h, p, r, false};
}

Euler extract_euler(const mat4& F, double lock_tol) {
  return extract_euler(upper3x3(F), lock_tol);
}

}  // namespace slide
