// quaternion.cpp: the quaternions' algebra, the rotation q̂ p̂ q̂⁻¹, and quaternion ↔ matrix.
#include "math/quaternion.hpp"

#include "math/internal.hpp"  // fail, number, unit, require_unit, require_rotation

#include <cmath>

namespace slide {

namespace {

// The quaternion matrix M^q: its upper 3×3 a rotation and m33 = 1 (errata 14, 16).
void require_rotation_4x4(const mat4& M, const std::string& function) {
  require_rotation(upper3x3(M), function);
  if (std::abs(at(M, 3, 3) - 1.0) > rotation_tol)
    fail(function, "m33 = " + number(at(M, 3, 3)) + ", the matrix M^q has m33 = 1");
}

}  // namespace

Quat operator*(const Quat& q, const Quat& r) {
  // slide: q̂ r̂ = (q_v × r_v + r_w q_v + q_w r_v, q_w r_w − q_v · r_v)
  return {glm::cross(q.v, r.v) + r.w * q.v + q.w * r.v, q.w * r.w - glm::dot(q.v, r.v)};
}

Quat operator+(const Quat& q, const Quat& r) { return {q.v + r.v, q.w + r.w}; }

Quat operator-(const Quat& q, const Quat& r) { return {q.v - r.v, q.w - r.w}; }

Quat operator-(const Quat& q) { return {-q.v, -q.w}; }

Quat operator*(double s, const Quat& q) { return {s * q.v, s * q.w}; }

Quat operator*(const Quat& q, double s) { return s * q; }

Quat conj(const Quat& q) { return {-q.v, q.w}; }  // slide: q̂* = (−q_v, q_w)

double n(const Quat& q) { return std::sqrt(dot(q, q)); }  // slide: √(q_v·q_v + q_w²)

double dot(const Quat& q, const Quat& r) { return glm::dot(q.v, r.v) + q.w * r.w; }

Quat inverse(const Quat& q) {
  const double n2 = dot(q, q);
  if (!(n2 > 0.0)) fail("inverse", "quaternion is zero (n(q) = 0)");
  return (1.0 / n2) * conj(q);  // slide: q̂⁻¹ = q̂*/n(q̂)²
}

Quat normalize(const Quat& q) {
  const double length = n(q);
  if (!(length > 0.0)) fail("normalize", "quaternion is zero (n(q) = 0)");
  return (1.0 / length) * q;
}

Quat quat_from_axis_angle(const vec3& axis, double angle) {
  const vec3 u = unit(axis, "quat_from_axis_angle", "axis");
  const double phi = angle / 2;               // the slide's φ: half the rotation angle
  return {std::sin(phi) * u, std::cos(phi)};  // slide: q̂ = (sin φ u_q, cos φ)
}

double rotation_angle(const Quat& q) {
  if (!(dot(q, q) > 0.0)) fail("rotation_angle", "quaternion is zero (n(q) = 0)");
  return 2.0 * std::atan2(glm::length(q.v), std::abs(q.w));
}

Quat exp_q(const Quat& q) {
  const double a = glm::length(q.v);
  const double e_w = std::exp(q.w);
  if (a == 0.0) return {vec3(0.0), e_w};
  return {e_w * (std::sin(a) / a) * q.v, e_w * std::cos(a)};  // slide: sin φ u + cos φ
}

namespace {

// q̂ = n (sin φ u, cos φ): the norm n, the angle φ ∈ [0, π] and the axis u.
struct Polar {
  double n, phi;
  vec3 u;
};

Polar polar(const Quat& q, const std::string& function) {
  const double length = n(q);
  if (!(length > 0.0)) fail(function, "quaternion is zero (n(q) = 0)");
  const double a = glm::length(q.v);
  if (a == 0.0) {
    if (q.w < 0.0) fail(function, "q is a negative real number: the axis u is undefined");
    return {length, 0.0, vec3(0.0)};  // q = n·1: φ = 0, any axis
  }
  return {length, std::atan2(a, q.w), q.v / a};
}

}  // namespace

Quat log_q(const Quat& q) {
  const Polar pq = polar(q, "log_q");
  return {pq.phi * pq.u, std::log(pq.n)};  // slide: log q̂ = φ u_q (unit q̂)
}

Quat pow_q(const Quat& q, double t) {
  const Polar pq = polar(q, "pow_q");
  const double n_t = std::pow(pq.n, t);
  // slide: q̂^t = sin(φ t) u_q + cos(φ t)
  return {n_t * std::sin(pq.phi * t) * pq.u, n_t * std::cos(pq.phi * t)};
}

vec3 rotate(const Quat& q, const vec3& p) {
  const Quat p_hat{p, 0.0};
  return (q * p_hat * inverse(q)).v;  // slide: q̂ p̂ q̂⁻¹
}

mat4 to_matrix(const Quat& q) {
  const double n2 = dot(q, q);
  if (!(n2 > 0.0)) fail("to_matrix", "quaternion is zero (n(q) = 0)");
  const double s = 2.0 / n2;  // erratum 13: s = 2/n(q̂)²
  const double x = q.v.x, y = q.v.y, z = q.v.z, w = q.w;
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y), 0},
      {s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x), 0},
      {s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y), 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat4 to_matrix_unit(const Quat& q) {
  require_unit(q, "to_matrix_unit", "q");
  const double x = q.v.x, y = q.v.y, z = q.v.z, w = q.w;
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 0},
      {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 0},  // e15
      {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

Quat from_matrix_trace(const mat4& M) {
  require_rotation_4x4(M, "from_matrix_trace");
  auto m = [&](int i, int j) { return at(M, i, j); };
  const double tr = trace(M);  // erratum 14: the 4×4 trace, m33 = 1, equals 4 q_w²
  if (!(tr > 0.0))
    fail("from_matrix_trace",
         "tr(M) = " + number(tr) + " (rotation by π, q_w = 0); use from_matrix_stable");
  const double q_w = 0.5 * std::sqrt(tr);         // slide: q_w = ½ √tr(M^q)
  return {vec3((m(2, 1) - m(1, 2)) / (4 * q_w),   // slide: q_x = (m21 − m12)/(4q_w)
               (m(0, 2) - m(2, 0)) / (4 * q_w),   //        q_y = (m02 − m20)/(4q_w)
               (m(1, 0) - m(0, 1)) / (4 * q_w)),  //        q_z = (m10 − m01)/(4q_w)
          q_w};
}

Quat from_matrix_stable(const mat4& M) {
  require_rotation_4x4(M, "from_matrix_stable");
  auto m = [&](int i, int j) { return at(M, i, j); };
  const double m00 = m(0, 0), m11 = m(1, 1), m22 = m(2, 2), m33 = m(3, 3);
  const double u = m00 + m11 + m22;               // slide: u = t + 2q_w²; m_ii = t + 2q_i²
  if (u >= m00 && u >= m11 && u >= m22) {         // q_w is the largest: the trace method
    const double q_w = 0.5 * std::sqrt(u + m33);  // 4q_w² = tr(M^q)
    const double k = 1 / (4 * q_w);
    return {vec3((m(2, 1) - m(1, 2)) * k, (m(0, 2) - m(2, 0)) * k, (m(1, 0) - m(0, 1)) * k),
            q_w};
  }
  if (m00 >= m11 && m00 >= m22) {                               // q_x is the largest
    const double q_x = 0.5 * std::sqrt(m00 - m11 - m22 + m33);  // 4q_x² = ...
    const double k = 1 / (4 * q_x);
    return {vec3(q_x, (m(0, 1) + m(1, 0)) * k, (m(0, 2) + m(2, 0)) * k),
            (m(2, 1) - m(1, 2)) * k};
  }
  if (m11 >= m22) {  // q_y is the largest
    const double q_y = 0.5 * std::sqrt(-m00 + m11 - m22 + m33);
    const double k = 1 / (4 * q_y);
    return {vec3((m(0, 1) + m(1, 0)) * k, q_y, (m(1, 2) + m(2, 1)) * k),
            (m(0, 2) - m(2, 0)) * k};
  }
  const double q_z = 0.5 * std::sqrt(-m00 - m11 + m22 + m33);  // q_z is the largest
  const double k = 1 / (4 * q_z);
  return {vec3((m(0, 2) + m(2, 0)) * k, (m(1, 2) + m(2, 1)) * k, q_z), (m(1, 0) - m(0, 1)) * k};
}

glm::dquat to_glm(const Quat& q) {
  glm::dquat g;
  g.x = q.v.x;
  g.y = q.v.y;
  g.z = q.v.z;
  g.w = q.w;
  return g;
}

Quat from_glm(const glm::dquat& q) { return {vec3(q.x, q.y, q.z), q.w}; }

}  // namespace slide
