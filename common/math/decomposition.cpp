// decomposition.cpp: translation, scale, mirror and rotation read off a matrix.
#include "math/decomposition.hpp"

#include "math/internal.hpp"  // fail, number, is_singular

namespace slide {

vec3 translation_of(const mat4& M) { return vec3(M[3]); }  // GLM column 3 = slide column 3

vec3 scale_of(const mat4& M) {
  return vec3(glm::length(vec3(M[0])), glm::length(vec3(M[1])), glm::length(vec3(M[2])));
}

bool is_reflection(const mat4& M) { return det3(upper3x3(M)) < 0.0; }

mat4 rotation_without_shear(const mat4& M) {
  const mat3 A = upper3x3(M);
  const double det = det3(A);
  if (is_singular(det, row_norm_product(A)))
    fail("rotation_without_shear", "upper 3×3 is singular (det = " + number(det) + ")");
  // Gram–Schmidt on the columns a0, a1, a2 (GLM's A[j] is column j).
  const vec3 q0 = glm::normalize(A[0]);
  const vec3 q1 = glm::normalize(A[1] - glm::dot(A[1], q0) * q0);
  vec3 q2 = A[2] - glm::dot(A[2], q0) * q0;
  q2 = glm::normalize(q2 - glm::dot(q2, q1) * q1);
  mat3 Q(q0, q1, q2);           // columns
  if (det < 0.0) Q = -1.0 * Q;  // a mirror: keep Q a rotation, the scale takes the sign
  return to_mat4(Q);
}

}  // namespace slide
