// slerp.cpp: slerp three ways, aligned keys, and squad with its control points.
#include "math/slerp.hpp"

#include "math/internal.hpp"  // fail, require_unit

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slide {

Quat slerp_formula(const Quat& q, const Quat& r, double t) {
  require_unit(q, "slerp", "q");
  require_unit(r, "slerp", "r");
  // cos φ = q̂·r̂; the same φ, accurate near 0 and π:
  const double phi = 2.0 * std::atan2(n(q - r), n(q + r));
  if (phi < 1e-6) return normalize((1 - t) * q + t * r);  // sin φ → 0: normalised lerp
  if (std::numbers::pi - phi < 1e-6)
    fail("slerp", "r = −q: the arc from q to r is not unique (use the short path)");
  const double sin_phi = std::sin(phi);
  // slide: slerp = sin(φ(1 − t))/sin φ q̂ + sin(φt)/sin φ r̂  (erratum 17: 1 − t)
  return (std::sin(phi * (1 - t)) / sin_phi) * q + (std::sin(phi * t) / sin_phi) * r;
}

Quat slerp(const Quat& q, const Quat& r, double t) {
  const Quat r_short = dot(q, r) < 0.0 ? -r : r;  // the short path: −r̂ is r̂'s rotation
  return slerp_formula(q, r_short, t);
}

Quat slerp_algebraic(const Quat& q, const Quat& r, double t) {
  return pow_q(r * inverse(q), t) * q;  // slide: ŝ(q̂, r̂, t) = (r̂ q̂⁻¹)^t q̂
}

std::vector<Quat> align_signs(std::vector<Quat> keys) {
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (dot(keys[i - 1], keys[i]) < 0.0) keys[i] = -keys[i];
  return keys;
}

Quat squad_control(const Quat& q_prev, const Quat& q_i, const Quat& q_next) {
  const Quat prev = dot(q_i, q_prev) < 0.0 ? -q_prev : q_prev;
  const Quat next = dot(q_i, q_next) < 0.0 ? -q_next : q_next;
  const Quat q_i_inv = inverse(q_i);
  // slide: â_i = q̂_i exp[−(log(q̂_i⁻¹ q̂_{i−1}) + log(q̂_i⁻¹ q̂_{i+1}))/4]
  return q_i * exp_q(-0.25 * (log_q(q_i_inv * prev) + log_q(q_i_inv * next)));
}

std::vector<Quat> squad_controls(const std::vector<Quat>& q) {
  std::vector<Quat> a;
  for (size_t i = 0, n = q.size(); i < n; ++i)
    a.push_back(squad_control(q[i == 0 ? 0 : i - 1], q[i], q[std::min(i + 1, n - 1)]));
  return a;
}

Quat squad(const Quat& q_i, const Quat& q_ip1, const Quat& a_i, const Quat& a_ip1, double t) {
  // slide: squad = slerp(slerp(q̂_i, q̂_{i+1}, t), slerp(â_i, â_{i+1}, t), 2t(1 − t))
  return slerp_formula(slerp_formula(q_i, q_ip1, t), slerp_formula(a_i, a_ip1, t),
                       2 * t * (1 - t));
}

Segment segment_at(size_t keys, double along) {
  const size_t i = std::min(size_t(along * double(keys - 1)), keys - 2);
  return {i, along * double(keys - 1) - double(i)};
}

}  // namespace slide
