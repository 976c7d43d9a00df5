// rigid_normals.cpp: the rigid inverse, the adjoint and the inverse by it, the normal matrix.
#include "math/rigid_normals.hpp"

#include "math/decomposition.hpp"  // translation_of
#include "math/internal.hpp"       // fail, number, is_rotation, is_singular, cofactor
#include "math/translation.hpp"    // T

#include <cmath>

namespace slide {

bool is_rigid(const mat4& X, double tol) {
  const bool affine = std::abs(at(X, 3, 0)) <= tol && std::abs(at(X, 3, 1)) <= tol &&
                      std::abs(at(X, 3, 2)) <= tol && std::abs(at(X, 3, 3) - 1.0) <= tol;
  return affine && is_rotation(upper3x3(X), tol);
}

mat4 rigid_inverse(const mat4& X) {
  if (!is_rigid(X)) fail("rigid_inverse", "X is not rigid (X ≠ T(t) R)");
  const mat4 R = to_mat4(upper3x3(X));
  const vec3 t = translation_of(X);
  return glm::transpose(R) * T(-t);  // slide: X⁻¹ = Rᵀ T(−t)
}

mat4 rigid_inverse_block(const mat4& X) {
  if (!is_rigid(X)) fail("rigid_inverse_block", "X is not rigid (X ≠ T(t) R)");
  const mat3 R_bar_T = glm::transpose(upper3x3(X));
  const vec3 u = -(R_bar_T * translation_of(X));  // slide: −R̄ᵀ t
  const Rows3 Rt = rows(R_bar_T);
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {Rt[0][0], Rt[0][1], Rt[0][2], u.x},
      {Rt[1][0], Rt[1][1], Rt[1][2], u.y},
      {Rt[2][0], Rt[2][1], Rt[2][2], u.z},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

mat3 adjoint(const mat3& A) {
  // adj(A) has the rows a1 × a2, a2 × a0, a0 × a1 (a_j the columns of A): row i of it
  // is perpendicular to the two other columns, and a_i · (row i) = det A.
  const vec3 r0 = glm::cross(A[1], A[2]);
  const vec3 r1 = glm::cross(A[2], A[0]);
  const vec3 r2 = glm::cross(A[0], A[1]);
  // clang-format off: the matrix as the slide prints it
  return from_rows3({{
      {r0.x, r0.y, r0.z},
      {r1.x, r1.y, r1.z},
      {r2.x, r2.y, r2.z},
  }});
  // clang-format on
}

mat4 adjoint(const mat4& A) {
  mat4 adj(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) adj[j][i] = cofactor(A, j, i);  // adj(A)_ij = C_ji
  return adj;
}

mat4 inverse_adjoint(const mat4& M) {
  const double det = det4(M);
  if (is_singular(det, row_norm_product(M)))
    fail("inverse_adjoint", "matrix is singular (det = " + number(det) + ")");
  return adjoint(M) / det;  // slide: adjungált módszer, M⁻¹ = adj(M)/det(M)
}

mat3 inverse(const mat3& A) {
  const double det = det3(A);
  if (is_singular(det, row_norm_product(A)))
    fail("inverse", "matrix is singular (det = " + number(det) + ")");
  return adjoint(A) / det;
}

mat3 normal_matrix(const mat4& M) {
  const mat3 M_bar = upper3x3(M);
  const double det = det3(M_bar);
  if (is_singular(det, row_norm_product(M_bar)))
    fail("normal_matrix", "upper-left 3×3 of M is singular (det = " + number(det) + ")");
  return glm::transpose(inverse(M_bar));  // slide: N = (M⁻¹)ᵀ
}

mat3 normal_matrix_adjoint(const mat4& M) {
  const mat3 M_bar = upper3x3(M);
  const double det = det3(M_bar);
  if (is_singular(det, row_norm_product(M_bar)))
    fail("normal_matrix_adjoint",
         "upper-left 3×3 of M is singular (det = " + number(det) + ")");
  const double sign = det > 0.0 ? 1.0 : -1.0;    // erratum 20
  return glm::transpose(adjoint(M_bar)) * sign;  // slide: adj(M)ᵀ, times sign(det)
}

}  // namespace slide
