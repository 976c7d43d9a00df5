// blending.cpp: vertex blending, u(t) = Σ w_i B_i(t) M_i⁻¹ p, and its matrix.
#include "math/blending.hpp"

#include "math/homogeneous.hpp"  // point
#include "math/internal.hpp"     // fail, bad_argument, number

#include <cmath>
#include <string>

namespace slide {

namespace {

// The weights of vertex blending: as many as bones, w_i ≥ 0, Σ w_i = 1.
void require_weights(const std::vector<Bone>& bones, const std::vector<double>& w) {
  if (bones.empty()) bad_argument("blend", "no bones");
  if (bones.size() != w.size())
    bad_argument("blend", std::to_string(bones.size()) + " bones but " +
                              std::to_string(w.size()) + " weights");
  double sum = 0.0;
  for (const double w_i : w) {
    if (!std::isfinite(w_i) || w_i < 0.0)
      bad_argument("blend", "weight " + number(w_i) + " is not ≥ 0 (w_i ≥ 0)");
    sum += w_i;
  }
  if (std::abs(sum - 1.0) > 1e-9)
    bad_argument("blend", "weights sum to " + number(sum) + ", not 1 (Σ w_i = 1)");
}

}  // namespace

mat4 blend_matrix(const std::vector<Bone>& bones, const std::vector<double>& w) {
  require_weights(bones, w);
  mat4 sum(0.0);
  for (std::size_t i = 0; i < bones.size(); ++i)
    sum += w[i] * (bones[i].B * bones[i].M_inv);  // Σ w_i B_i(t) M_i⁻¹
  return sum;
}

vec3 blend(const std::vector<Bone>& bones, const std::vector<double>& w, const vec3& p) {
  const vec4 u = blend_matrix(bones, w) * point(p);  // slide: u(t) = Σ w_i B_i M_i⁻¹ p
  if (std::abs(u.w - 1.0) > 1e-9)
    fail("blend", "result has w = " + number(u.w) + ": a bone is not affine");
  return vec3(u);
}

}  // namespace slide
