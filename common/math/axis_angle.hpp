// axis_angle.hpp: Forgatás tetszőleges tengely körül (rotation about an arbitrary axis).
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

namespace slide {

struct Basis {
  vec3 r, s, t;  // orthonormal and right-handed: t = r × s
};

// v/‖v‖, the direction of any non-zero finite v however short or long: v is first scaled
// by a power of 2 that brings its largest |component| to [1, 2) (exact), so that ‖v‖² does
// not underflow (v = (1e-300, 1e-300, 0)) or overflow (1e300). Every function here that
// normalises an axis or a direction does it this way. Throws std::domain_error for v = 0
// (or a non-finite v).
vec3 unit(const vec3& v);

// The slide's stable basis: r normalised; s̄ = r with its smallest-|.| component set to
// 0, the other two swapped and the first of them negated:
//   |r_x| smallest: s̄ = (0, −r_z, r_y);  |r_y|: s̄ = (−r_z, 0, r_x);  |r_z|: (−r_y, r_x, 0)
// (ties go to the earlier axis); then s = s̄/‖s̄‖ (erratum 11: ‖s̄‖ ∈ [√(2/3), 1]) and
// t = r × s. Throws std::domain_error if r is zero (or not finite).
Basis orthonormal_basis(const vec3& r);

// X = Mᵀ Rx(α) M, M = ( rᵀ ; sᵀ ; tᵀ ) (rows r, s, t) from orthonormal_basis(r):
// M takes r to the x axis, Rx turns by α, Mᵀ takes it back. r need not be unit length
// (it is normalised); throws std::domain_error if r is zero.
mat4 R_axis_basis(const vec3& r, double alpha);

// Goldman's matrix, rotation by φ about the (normalised) axis r (equals glm::rotate);
// written with c = cos φ, s = sin φ, k = 1 − cos φ:
//   ( c + k r_x²          k r_x r_y − r_z s    k r_x r_z + r_y s )
//   ( k r_x r_y + r_z s    c + k r_y²          k r_y r_z − r_x s )
//   ( k r_x r_z − r_y s    k r_y r_z + r_x s    c + k r_z²       )
// Throws std::domain_error if r is zero.
mat4 R_goldman(const vec3& r, double phi);

}  // namespace slide
