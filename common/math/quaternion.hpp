// quaternion.hpp: Kvaterniók (quaternions): their algebra, the rotation they do, and
// quaternion ↔ matrix.
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

#include <glm/gtc/quaternion.hpp>  // glm::dquat, only for to_glm / from_glm

namespace slide {

// q̂ = (q_v, q_w) = i q_x + j q_y + k q_z + q_w. The vector part v comes FIRST and the
// real part w LAST, as on the slides and in the lessons' JSON [x, y, z, w]. Build one as
// Quat{vec3(x, y, z), w}; never as four bare numbers.
struct Quat {
  vec3 v;    // q_v = (q_x, q_y, q_z), the imaginary part
  double w;  // q_w, the real part
};

inline Quat identity_quat() { return {vec3(0.0), 1.0}; }  // "Egység": î = (0, 1)

// q̂ r̂ = (q_v × r_v + r_w q_v + q_w r_v,  q_w r_w − q_v · r_v)   (not commutative)
Quat operator*(const Quat& q, const Quat& r);
Quat operator+(const Quat& q, const Quat& r);  // (q_v + r_v, q_w + r_w)
Quat operator-(const Quat& q, const Quat& r);
Quat operator-(const Quat& q);  // −q̂: the same rotation (erratum 12)
Quat operator*(double s, const Quat& q);
Quat operator*(const Quat& q, double s);

Quat conj(const Quat& q);  // q̂* = (−q_v, q_w)
double n(const Quat& q);   // n(q̂) = √(q̂ q̂*) = √(q_v·q_v + q_w²), the norm
double dot(const Quat& q, const Quat& r);  // q_x r_x + q_y r_y + q_z r_z + q_w r_w

// q̂⁻¹ = q̂* / n(q̂)². Throws std::domain_error for q̂ = 0.
Quat inverse(const Quat& q);
// q̂ / n(q̂). Throws std::domain_error for q̂ = 0.
Quat normalize(const Quat& q);

// The unit quaternion that rotates by `angle` about `axis` (normalised):
//   q̂ = (sin(angle/2) u, cos(angle/2))
// The slides write q̂ = (sin φ u_q, cos φ) and say it rotates by 2φ: their φ is HALF the
// rotation angle. Equals glm::angleAxis(angle, u). Throws std::domain_error if axis = 0.
Quat quat_from_axis_angle(const vec3& axis, double angle);

// The rotation angle of q̂ (or −q̂), in [0, π]: 2 atan2(‖q_v‖, |q_w|).
// Throws std::domain_error for q̂ = 0.
double rotation_angle(const Quat& q);

// For a unit q̂ = (sin φ u, cos φ) = e^{φ u}:
//   log q̂ = (φ u, 0),   q̂^t = (sin(φ t) u, cos(φ t)),   exp((φ u, 0)) = q̂.
// The general forms (any q̂ ≠ 0) are used, which reduce to those for unit q̂:
//   exp(q̂) = e^{q_w} (sin‖q_v‖ q_v/‖q_v‖, cos‖q_v‖)
//   log(q̂) = (φ q_v/‖q_v‖, ln n(q̂)),  φ = atan2(‖q_v‖, q_w) ∈ [0, π]
//   q̂^t    = n(q̂)^t (sin(φ t) u, cos(φ t))
// φ ∈ [0, π], so for q_w < 0 the power takes the long way round. log and pow throw
// std::domain_error for q̂ = 0 and for a negative real q̂ (q_v = 0, q_w < 0), whose
// axis u is undefined.
Quat exp_q(const Quat& q);
Quat log_q(const Quat& q);
Quat pow_q(const Quat& q, double t);

// Rotates the point (or vector) p: q̂ p̂ q̂⁻¹ with p̂ = (p, 0). Any q̂ ≠ 0 works; a unit
// q̂ = (sin φ u, cos φ) turns p by 2φ about u. Throws std::domain_error for q̂ = 0.
vec3 rotate(const Quat& q, const vec3& p);

// First q̂, then r̂: r̂ (q̂ p̂ q̂*) r̂* = (r̂ q̂) p̂ (r̂ q̂)*, so the composition is c = r̂ q̂.
inline Quat compose(const Quat& r, const Quat& q) { return r * q; }

// Quaternion → matrix, any q̂ ≠ 0, s = 2/n(q̂)² (erratum 13: the slide prints 2/n(q̂)):
//   M^q = ( 1 − s(q_y² + q_z²)  s(q_x q_y − q_w q_z)  s(q_x q_z + q_w q_y)  0 )
//         ( s(q_x q_y + q_w q_z)  1 − s(q_x² + q_z²)  s(q_y q_z − q_w q_x)  0 )
//         ( s(q_x q_z − q_w q_y)  s(q_y q_z + q_w q_x)  1 − s(q_x² + q_y²)  0 )
//         ( 0                     0                     0                   1 )
// Throws std::domain_error for q̂ = 0.
mat4 to_matrix(const Quat& q);

// The same with s = 2 for a unit q̂ (erratum 15: entry (1,1) is 1 − 2(q_x² + q_z²), the
// slide prints s). Equals glm::mat4_cast. Throws std::domain_error unless
// |n(q̂)² − 1| ≤ unit_tol (use to_matrix for other lengths).
mat4 to_matrix_unit(const Quat& q);

// Matrix → quaternion by the trace (M^q a rotation, the 4×4 trace with m33 = 1,
// erratum 14: tr(M^q) = 4 q_w²/n(q̂)²):
//   q_w = ½ √tr(M^q),  q_x = (m21 − m12)/(4 q_w),  q_y = (m02 − m20)/(4 q_w),
//   q_z = (m10 − m01)/(4 q_w)
// Loses accuracy as the angle nears π (q_w → 0, division by a small number); throws
// std::domain_error when tr ≤ 0 or M is not a rotation with m33 = 1.
Quat from_matrix_trace(const mat4& M);

// The numerically stable method: with t = q_w² − q_x² − q_y² − q_z² (erratum 16),
//   m00 = t + 2q_x², m11 = t + 2q_y², m22 = t + 2q_z², u = m00 + m11 + m22 = t + 2q_w²,
// the largest of m00, m11, m22, u names the largest component; it comes from
//   4q_x² = +m00 − m11 − m22 + m33      4q_y² = −m00 + m11 − m22 + m33
//   4q_z² = −m00 − m11 + m22 + m33      4q_w² = tr(M^q)
// and the others from the sums and differences of symmetric entries divided by it.
// The largest component comes out positive. Equals glm::quat_cast up to sign.
// Throws std::domain_error unless M is a rotation with m33 = 1.
Quat from_matrix_stable(const mat4& M);

// Conversions to GLM. glm::dquat stores x, y, z, w but its 4-number constructor takes
// w FIRST: these copy the members by name, so no order is assumed.
glm::dquat to_glm(const Quat& q);
Quat from_glm(const glm::dquat& q);

}  // namespace slide
