// rotation.cpp: Rx, Ry, Rz row by row as the slide prints them; the rotation about a point.
#include "math/rotation.hpp"

#include "math/translation.hpp"  // T, for the rotation about a point

#include <cmath>

namespace slide {

mat4 Rx(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1, 0, 0, 0},
      {0, c, -s, 0},
      {0, s, c, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 Ry(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {c, 0, s, 0},
      {0, 1, 0, 0},
      {-s, 0, c, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 Rz(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {c, -s, 0, 0},
      {s, c, 0, 0},
      {0, 0, 1, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 rotate_about_point(const vec3& p, double phi) {
  return T(p) * Rz(phi) * T(-p);  // slide: X = T(p) Rz(φ) T(−p)
}

}  // namespace slide
