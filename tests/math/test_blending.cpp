// test_blending.cpp: Vertex keveredés (vertex blending): u(t) = Σ w_i B_i(t) M_i⁻¹ p.
// Tolerance 1e-12 for identities on O(1) entries.
#include "math/slides.hpp"
#include "support.hpp"

#include <doctest/doctest.h>

#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

using namespace slide;
using namespace slide::test;

namespace {

// An upper and a lower arm: bones with bind poses M_i along x and a bent current pose.
std::vector<Bone> arm(double bend) {
  const mat4 M_0 = mat4(1.0), M_1 = T(1, 0, 0);  // bind pose: bone 1 starts at x = 1
  const mat4 B_0 = mat4(1.0), B_1 = T(1, 0, 0) * Rz(bend);
  return {{B_0, inverse_adjoint(M_0)}, {B_1, inverse_adjoint(M_1)}};
}

}  // namespace

TEST_CASE("blend: u = Σ w_i B_i M_i⁻¹ p, term by term") {
  std::mt19937 rng(701);  // fixed seed: the same inputs on every run
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const std::vector<Bone> bones = arm(0.8);
  for (int k = 0; k < 20; ++k) {
    const double w_0 = U(rng);
    const std::vector<double> w{w_0, 1 - w_0};
    const vec3 p{2 * U(rng), U(rng) - 0.5, U(rng) - 0.5};
    vec4 u(0.0);
    for (std::size_t i = 0; i < bones.size(); ++i)
      u += w[i] * (bones[i].B * (bones[i].M_inv * point(p)));
    CHECK(close(blend(bones, w, p), vec3(u), exact));
  }
}

TEST_CASE("blend: a single bone of weight 1 moves the vertex rigidly with it") {
  const std::vector<Bone> bones = arm(pi / 2);
  const vec3 p(2, 0, 0);  // one unit along the lower arm
  CHECK(close(blend(bones, {0, 1}, p), vec3(1, 1, 0), exact));
  CHECK(close(blend(bones, {1, 0}, p), p, exact));
}

TEST_CASE("blend: in the bind pose (B_i = M_i) every vertex stays where it is") {
  const std::vector<Bone> bones = arm(0.0);
  CHECK(close(blend(bones, {0.3, 0.7}, vec3(1.2, 0.1, -0.3)), vec3(1.2, 0.1, -0.3), exact));
}

TEST_CASE("blend: the elbow vertex with equal weights lies between the rigid results") {
  const std::vector<Bone> bones = arm(pi / 2);
  const vec3 p(1.5, 0, 0);
  const vec3 rigid_0 = blend(bones, {1, 0}, p), rigid_1 = blend(bones, {0, 1}, p);
  CHECK(close(blend(bones, {0.5, 0.5}, p), 0.5 * (rigid_0 + rigid_1), exact));
}

TEST_CASE("blend_matrix: blend(p) = (Σ w_i B_i M_i⁻¹) p") {
  const std::vector<Bone> bones = arm(1.1);
  const std::vector<double> w{0.25, 0.75};
  const vec3 p(1.3, 0.2, 0.0);
  CHECK(close(transform_point(blend_matrix(bones, w), p), blend(bones, w, p), exact));
}

TEST_CASE("blend: weights that do not sum to 1 are rejected") {
  CHECK_THROWS_AS(blend(arm(0.5), {0.5, 0.6}, vec3(0)), std::invalid_argument);
}

TEST_CASE("blend: a negative weight is rejected") {
  CHECK_THROWS_AS(blend(arm(0.5), {1.5, -0.5}, vec3(0)), std::invalid_argument);
}

TEST_CASE("blend: as many weights as bones, at least one") {
  CHECK_THROWS_AS(blend(arm(0.5), {1.0}, vec3(0)), std::invalid_argument);
  CHECK_THROWS_AS(blend({}, {}, vec3(0)), std::invalid_argument);
}

TEST_CASE("blend: a non-affine bone is rejected") {
  const std::vector<Bone> bones{{P_simple(1.0), mat4(1.0)}};
  CHECK_THROWS_AS(blend(bones, {1.0}, vec3(0, 0, -2)), std::domain_error);
}
