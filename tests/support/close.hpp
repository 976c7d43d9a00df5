// close(a, b, tol) for the tests' checks: true when slide::max_abs_diff(a, b) ≤ tol (a NaN
// is never close); streaming it prints both values and the difference, so
// CHECK(close(A, B, 1e-12)) shows the matrices when it fails.
#pragma once

#include "math/slides.hpp"

#include <cstdio>
#include <ostream>
#include <string>

namespace slide::test {

// 17 significant digits: enough to tell any two doubles apart.
inline std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// Row by row, as on the slides: "[[1, 0, 0, 2], [0, 1, 0, 1], ...]".
template <typename Matrix>
std::string rows_text(const Matrix& M, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) {
    s += i ? ", [" : "[";
    for (int j = 0; j < n; ++j) s += (j ? ", " : "") + number(at(M, i, j));
    s += "]";
  }
  return s + "]";
}

inline std::string to_string(const mat4& M) { return rows_text(M, 4); }
inline std::string to_string(const mat3& M) { return rows_text(M, 3); }
inline std::string to_string(const vec4& v) {
  return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ", " + number(v.w) + "]";
}
inline std::string to_string(const vec3& v) {
  return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]";
}
inline std::string to_string(const Quat& q) {
  return to_string(vec4(q.v, q.w));
}  // [x, y, z, w]

struct Closeness {
  bool ok;
  std::string report;
  explicit operator bool() const { return ok; }
};
inline std::ostream& operator<<(std::ostream& os, const Closeness& c) { return os << c.report; }

template <typename T>
Closeness compare(const T& a, const T& b, double tol) {
  const double difference = max_abs_diff(a, b);
  const bool ok = difference <= tol;  // false for NaN too
  return {ok, "max |a − b| = " + number(difference) + (ok ? " ≤ " : " > ") + number(tol) +
                  "\n  a = " + to_string(a) + "\n  b = " + to_string(b)};
}

// One overload per type, so that arguments convert as they would for max_abs_diff.
inline Closeness close(const mat4& A, const mat4& B, double tol) { return compare(A, B, tol); }
inline Closeness close(const mat3& A, const mat3& B, double tol) { return compare(A, B, tol); }
inline Closeness close(const vec4& a, const vec4& b, double tol) { return compare(a, b, tol); }
inline Closeness close(const vec3& a, const vec3& b, double tol) { return compare(a, b, tol); }
inline Closeness close(const Quat& a, const Quat& b, double tol) { return compare(a, b, tol); }

}  // namespace slide::test
