// decomposition.hpp: Mátrix felbontás (matrix decomposition): translation, scale,
// mirror and the rotation without shear.
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

namespace slide {

// The translation of an affine matrix: its last column (m03, m13, m23). Erratum 21: the
// slide says "the last column of the orthogonal matrix"; a 4×4 rigid matrix with t ≠ 0
// is not orthogonal.
vec3 translation_of(const mat4& M);

// The scale factors of M = T R S(s) (no shear): the lengths of the upper 3×3 columns,
// so always ≥ 0; a mirror shows up in is_reflection instead.
vec3 scale_of(const mat4& M);

// A mirror was applied: det of the upper 3×3 < 0, i.e. an odd number of negative scale
// factors (erratum 1).
bool is_reflection(const mat4& M);

// The rotation left after removing scale and shear ("a nyírások eltávolítása"): the
// upper 3×3 columns a0, a1, a2 orthonormalised by Gram–Schmidt,
//   q0 = a0/‖a0‖,  q1 ∝ a1 − (a1·q0) q0,  q2 ∝ a2 − (a2·q0) q0 − (a2·q1) q1,
// i.e. the Q of M̄ = Q U (U upper triangular). It is exact when M̄ = R S H with S a
// positive scale and H any product of H_xy, H_xz, H_yz (upper-triangular shears).
// If det M̄ < 0 the result is −Q, so it is always a rotation (the mirror is left to the
// scale). Returned as a 4×4 with no translation. Throws std::domain_error if M̄ is
// singular.
mat4 rotation_without_shear(const mat4& M);

}  // namespace slide
