// rigid_normals.hpp: Merevtest-transzformáció (rigid-body transform), inverz (inverse),
// normálvektorok (normals).
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

namespace slide {

// X = T(t) R = ( r00 r01 r02 t_x )
//              ( r10 r11 r12 t_y )
//              ( r20 r21 r22 t_z )
//              ( 0   0   0   1   )
// True when the last row is (0 0 0 1) and R̄ (the upper 3×3) is a rotation:
// |R̄ᵀR̄ − I| ≤ tol entry-wise and det R̄ > 0 (so no mirror, no scale, no shear).
bool is_rigid(const mat4& X, double tol = rotation_tol);

// X⁻¹ = (T(t) R)⁻¹ = R⁻¹ T(t)⁻¹ = Rᵀ T(−t). Throws std::domain_error if X is not rigid.
mat4 rigid_inverse(const mat4& X);

// The block form: X = ( R̄  t )   X⁻¹ = ( R̄ᵀ  −R̄ᵀ t )
//                     ( 0ᵀ 1 )         ( 0ᵀ   1     )
// (the rows r_0,, r_1,, r_2, of R̄ become the columns of X⁻¹). Throws if X is not rigid.
mat4 rigid_inverse_block(const mat4& X);

// adj(A), the adjugate ("adjungált"): the transposed matrix of cofactors, so that
// A adj(A) = det(A) I. Defined for every A, singular or not.
mat3 adjoint(const mat3& A);
mat4 adjoint(const mat4& A);

// General inverse by the adjoint method ("Adjungált módszer", Cramer's rule):
//   M⁻¹ = adj(M) / det(M), det by cofactors.
// Throws std::domain_error "inverse_adjoint: matrix is singular (det = ...)" when
// |det| ≤ singular_tol · Π‖row_i‖ (the Hadamard bound, so the test is scale-free).
mat4 inverse_adjoint(const mat4& M);
mat3 inverse(const mat3& A);  // the same method, 3×3
inline mat4 inverse(const mat4& M) { return inverse_adjoint(M); }

// Normal matrix N = (M⁻¹)ᵀ, built from the upper-left 3×3 of M only (a 4×4 (M⁻¹)ᵀ
// applied to (n, 0) leaves a stray w). N n stays perpendicular to every transformed
// tangent M t; renormalise afterwards. Throws std::domain_error if the 3×3 is singular.
mat3 normal_matrix(const mat4& M);

// The slide's shortcut "the transposed adjoint of the upper 3×3, no division needed":
//   N = adj(M̄)ᵀ · sign(det M̄)
// Erratum 20: adj(M̄)ᵀ = det(M̄) (M̄⁻¹)ᵀ, so without sign(det) a mirror (det < 0) flips
// every normal inward. Same direction as normal_matrix, different length. Throws
// std::domain_error if M̄ is singular (then no normal direction exists).
mat3 normal_matrix_adjoint(const mat4& M);

}  // namespace slide
