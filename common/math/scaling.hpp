// scaling.hpp: Skálázás (scaling), tükrözés (reflection).
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

namespace slide {

// S(s) = ( s_x 0   0   0 )      S(s)⁻¹ = S(1/s_x, 1/s_y, 1/s_z)
//        ( 0   s_y 0   0 )
//        ( 0   0   s_z 0 )
//        ( 0   0   0   1 )
// The slide asks s_x, s_y, s_z ≠ 0; S accepts 0 (a flattening, not invertible) because
// the lessons show what that does to normals. A reflection ("tükröző mátrix") needs an
// ODD number of negative factors (erratum 1); two negatives are a rotation by π.
mat4 S(const vec3& s);
inline mat4 S(double s_x, double s_y, double s_z) { return S(vec3(s_x, s_y, s_z)); }

// Uniform scaling by s through w:
//   S_w(s) = ( 1 0 0 0   )
//            ( 0 1 0 0   )
//            ( 0 0 1 0   )
//            ( 0 0 0 1/s )
// Erratum 19: the slide writes diag(5,5,5,1) = diag(1,1,1,1/5). The matrices differ;
// the POINTS they produce are equal only after homogeneous_divide. Throws if s = 0.
mat4 S_w(double s);

// Scaling along three orthonormal directions f^x, f^y, f^z (the COLUMNS of F):
//   F = ( f^x f^y f^z 0 )        X = F S(s) Fᵀ
//       ( 0   0   0   1 )
// Throws std::domain_error if F is not orthonormal (tolerance rotation_tol).
mat4 scale_along(const mat3& F, const vec3& s);
mat4 scale_along(const vec3& f_x, const vec3& f_y, const vec3& f_z, const vec3& s);
// Scaling by k along the single direction u (normalised), 1 across it:
//   F = (u s t) from orthonormal_basis(u), X = F S(k, 1, 1) Fᵀ.
mat4 scale_along(const vec3& u, double k);

// Erratum 1: two negative factors are no mirror but a half turn. With i the axis of the
// one positive factor (0, 1, 2 for x, y, z), S(s) = R_i(π) S(|s|). half_turn_axis returns
// that i; it throws std::invalid_argument unless exactly two factors are negative.
int half_turn_axis(const vec3& s);
mat4 R_half_turn(int i);  // R_i(π): Rx(π), Ry(π) or Rz(π)

}  // namespace slide
