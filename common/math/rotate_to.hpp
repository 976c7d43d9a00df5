// rotate_to.hpp: Egy vektor forgatása egy másikba (rotating a vector onto another).
#pragma once

#include "math/quaternion.hpp"  // Quat

namespace slide {

// The unit quaternion turning direction s into direction t (both normalised first):
//   e = s·t = cos 2φ (erratum 18: the slide prints a·t),
//   q̂ = ( (s × t)/√(2(1 + e)),  √(2(1 + e))/2 )
// √(2(1 + e)) is computed as ‖s + t‖ (equal for unit s, t; exact near e = −1).
// Opposite vectors (‖s + t‖ < 1e-8): a rotation by π about the perpendicular axis
// orthonormal_basis(s).s. Equals glm::rotation. Throws std::domain_error if s or t is 0.
Quat rotation_between(const vec3& s, const vec3& t);

// e = s·t = cos 2φ of s and t normalised, clamped to [−1, 1]: rounding can take the dot
// product of two unit vectors just past ±1 (s = (1, 1, 1)/√3, t = −s gives
// −1.0000000000000002), where arccos e and √(1 − e²) have no value and 1 + e < 0.
// Throws std::domain_error if s or t is 0.
double e_between(const vec3& s, const vec3& t);

// The same rotation as the printed matrix R(s, t) (from s to t, erratum 18):
//   ( e + h v_x²       h v_x v_y − v_z  h v_x v_z + v_y  0 )
//   ( h v_x v_y + v_z  e + h v_y²       h v_y v_z − v_x  0 )
//   ( h v_x v_z − v_y  h v_y v_z + v_x  e + h v_z²       0 )
//   ( 0                0                0                1 )
// v = s × t, e = s·t (e_between), h = (1 − e)/(v·v) = 1/(1 + e) (1 + e computed as ‖s + t‖²/2).
// Opposite vectors: 2uuᵀ − I with u = orthonormal_basis(s).s. Throws if s or t is 0.
mat4 R_between(const vec3& s, const vec3& t);

}  // namespace slide
