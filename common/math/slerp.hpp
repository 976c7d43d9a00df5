// slerp.hpp: Gömbi lineáris interpoláció (spherical linear interpolation) and squad.
#pragma once

#include "math/quaternion.hpp"  // Quat

#include <vector>

namespace slide {

// slerp by the slide's software formula, on the arc from q̂ to r̂ AS GIVEN (no sign flip):
//   slerp(q̂, r̂, t) = sin(φ(1 − t))/sin φ · q̂ + sin(φ t)/sin φ · r̂   (erratum 17: the
//   slide prints sin(φ(q − t)))
// with cos φ = q̂·r̂; φ is computed as 2 atan2(‖q̂ − r̂‖, ‖q̂ + r̂‖), the same angle but
// accurate near 0. For φ < 1e-6 it falls back to normalised lerp (sin φ → 0; the
// difference is O(φ³)). Throws std::domain_error unless q̂, r̂ are unit, or if r̂ ≈ −q̂
// (π − φ < 1e-6: no unique arc).
Quat slerp_formula(const Quat& q, const Quat& r, double t);

// slerp on the SHORT path: if q̂·r̂ < 0, r̂ is replaced by −r̂ (the same rotation) so the
// interpolation turns by at most π. Equals glm::slerp. Throws like slerp_formula.
Quat slerp(const Quat& q, const Quat& r, double t);

// The algebraic form ŝ(q̂, r̂, t) = (r̂ q̂⁻¹)^t q̂, for comparison: equals slerp_formula
// (no short path). Throws std::domain_error for r̂ = −q̂ ((−1)^t has no unique axis).
Quat slerp_algebraic(const Quat& q, const Quat& r, double t);

// Keys with consecutive signs aligned (q_i · q_{i+1} ≥ 0, each later key negated where
// needed): the same rotations, and squad then takes the short way between keys.
std::vector<Quat> align_signs(std::vector<Quat> keys);

// The squad control point ("érintőleges irányítottság") of key q̂_i:
//   â_i = q̂_i exp[ −(log(q̂_i⁻¹ q̂_{i−1}) + log(q̂_i⁻¹ q̂_{i+1})) / 4 ]
// q̂_{i−1} and q̂_{i+1} are first negated where needed to lie on q̂_i's side
// (q̂_i · q̂_{i±1} ≥ 0). Equals glm::intermediate for such keys. At the ends of a
// sequence pass q̂_prev = q̂_i (or q̂_next = q̂_i).
Quat squad_control(const Quat& q_prev, const Quat& q_i, const Quat& q_next);
// â_i of every key q̂_i, the ends taking the end key itself for the missing neighbour
// (q̂_{−1} = q̂_0, q̂_n = q̂_{n−1}), which the slide leaves open: so â_0 ≠ q̂_0.
std::vector<Quat> squad_controls(const std::vector<Quat>& keys);

// squad(q̂_i, q̂_{i+1}, â_i, â_{i+1}, t)
//   = slerp(slerp(q̂_i, q̂_{i+1}, t), slerp(â_i, â_{i+1}, t), 2t(1 − t))
// All three slerps are slerp_formula (no short path, like glm::squad): flipping signs
// inside would tear the curve between segments. Align the keys once beforehand
// (align_signs) and build â_i with squad_control. Passes through q̂_i at t = 0 and
// q̂_{i+1} at t = 1.
Quat squad(const Quat& q_i, const Quat& q_ip1, const Quat& a_i, const Quat& a_ip1, double t);

// Keys q̂_0 … q̂_{n−1} run through in equal shares as `along` goes from 0 to 1: the segment
// from q̂_i to q̂_{i+1} that `along` falls on, and its own t (along = 1: the last, t = 1).
struct Segment {
  size_t i;
  double t;
};
Segment segment_at(size_t keys, double along);

}  // namespace slide
