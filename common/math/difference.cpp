// difference.cpp: max_abs_diff, where a NaN counts as the largest difference.
#include "math/difference.hpp"

#include <cmath>

namespace slide {

namespace {

// The larger of d and |x|, where a NaN wins (std::max would drop it).
double worse(double d, double x) {
  const double a = std::abs(x);
  return (std::isnan(a) || a > d) ? a : d;
}

}  // namespace

double max_abs_diff(const mat4& A, const mat4& B) {
  double d = 0.0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) d = worse(d, A[j][i] - B[j][i]);
  return d;
}

double max_abs_diff(const mat3& A, const mat3& B) {
  double d = 0.0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) d = worse(d, A[j][i] - B[j][i]);
  return d;
}

double max_abs_diff(const vec4& a, const vec4& b) {
  double d = 0.0;
  for (int i = 0; i < 4; ++i) d = worse(d, a[i] - b[i]);
  return d;
}

double max_abs_diff(const vec3& a, const vec3& b) {
  double d = 0.0;
  for (int i = 0; i < 3; ++i) d = worse(d, a[i] - b[i]);
  return d;
}

double max_abs_diff(const Quat& a, const Quat& b) {
  return worse(max_abs_diff(a.v, b.v), a.w - b.w);
}

}  // namespace slide
