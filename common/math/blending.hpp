// blending.hpp: Vertex keveredés (vertex blending, skinning).
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

#include <vector>

namespace slide {

struct Bone {
  mat4 B;      // B_i(t): the bone's world transform in the current frame
  mat4 M_inv;  // M_i⁻¹: from model space into the bone's own space (bind pose inverse)
};

// u(t) = Σ_i w_i B_i(t) M_i⁻¹ p,   Σ w_i = 1, w_i ≥ 0.
// p is a point (w = 1). The bones must be affine (last row 0 0 0 1), so u has w = 1.
// Throws std::invalid_argument if bones and w differ in size or are empty, if a weight
// is negative or not finite, or if |Σ w_i − 1| > 1e-9; std::domain_error if the
// result's w is not 1 (a bone is not affine).
vec3 blend(const std::vector<Bone>& bones, const std::vector<double>& w, const vec3& p);

// The per-vertex blended matrix Σ_i w_i B_i(t) M_i⁻¹ ("in practice B_i and M_i⁻¹ are
// concatenated"): blend(bones, w, p) = blend_matrix(bones, w) p. Same checks on w.
mat4 blend_matrix(const std::vector<Bone>& bones, const std::vector<double>& w);

}  // namespace slide
