// test_axis_decomposition.cpp: Mátrix felbontás (decomposition) and Forgatás tetszőleges
// tengely körül (rotation about an arbitrary axis: the basis method, Goldman's matrix).
// Tolerance 1e-12 for identities on O(1) entries.
#include "math/slides.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

using namespace slide;
using namespace slide::test;

TEST_CASE("translation_of: the last column of T(t) R") {
  const vec3 t(1, -2, 3);
  CHECK(close(translation_of(T(t) * E(0.1, 0.2, 0.3)), t, 0.0));
}

TEST_CASE("scale_of: the column lengths recover s of T R S(s)") {
  std::mt19937 rng(501);  // fixed seed: the same inputs on every run
  std::uniform_real_distribution<double> U(0.1, 4.0), A(-pi, pi);
  for (int k = 0; k < 30; ++k) {
    const vec3 s{U(rng), U(rng), U(rng)}, t{U(rng), U(rng), U(rng)};
    const double h = A(rng), p = A(rng), r = A(rng);
    const mat4 M = T(t) * E(h, p, r) * S(s);
    CHECK(close(scale_of(M), s, exact));
  }
}

TEST_CASE("is_reflection: det of the upper 3×3 < 0") {
  CHECK(is_reflection(S(-1, 1, 1)));
  CHECK(is_reflection(T(1, 2, 3) * E(0.3, 0.2, 0.1) * S(2, -3, 1)));
  CHECK_FALSE(is_reflection(S(-1, -1, 1)));
  CHECK_FALSE(is_reflection(E(0.3, 0.2, 0.1)));
}

TEST_CASE("rotation_without_shear: recovers R from R S H (upper-triangular shears)") {
  std::mt19937 rng(502);
  std::uniform_real_distribution<double> U(0.2, 3.0), A(-pi, pi), Sh(-2.0, 2.0);
  for (int k = 0; k < 50; ++k) {
    const double h = A(rng), p = A(rng), r = A(rng);
    const double a = Sh(rng), b = Sh(rng), c = Sh(rng);
    const vec3 t{A(rng), A(rng), A(rng)}, s{U(rng), U(rng), U(rng)};
    const mat4 R = E(h, p, r);
    const mat4 M = T(t) * R * S(s) * H_xy(a) * H_xz(b) * H_yz(c);
    CHECK(close(rotation_without_shear(M), R, 1e-10));
  }
}

TEST_CASE("rotation_without_shear: a mirror still gives a rotation") {
  const mat4 R = E(0.4, -0.3, 1.2);
  const mat4 Q = rotation_without_shear(R * S(2, 3, -1) * H_xy(0.5));
  CHECK(is_rigid(Q));
  CHECK(std::abs(det4(Q) - 1) <= exact);
}

TEST_CASE("rotation_without_shear: a singular matrix is rejected") {
  CHECK_THROWS_AS(rotation_without_shear(S(1, 0, 1)), std::domain_error);
  CHECK_THROWS_AS(rotation_without_shear(P_O()), std::domain_error);
}

TEST_CASE("orthonormal_basis: r, s, t are orthonormal and right-handed") {
  std::mt19937 rng(503);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Basis b = orthonormal_basis(vec3{U(rng), U(rng), U(rng)});
    const mat3 M(b.r, b.s, b.t);  // columns
    CHECK(close(glm::transpose(M) * M, mat3(1.0), exact));
    CHECK(close(glm::cross(b.r, b.s), b.t, exact));
  }
  // axis-aligned r and ties between the smallest components
  for (const vec3 r : {vec3(1, 0, 0), vec3(0, -1, 0), vec3(0, 0, 1), vec3(1, 1, 1),
                       vec3(1, 1, 0), vec3(0, 1, 1)}) {
    const Basis b = orthonormal_basis(r);
    const mat3 M(b.r, b.s, b.t);
    CHECK(close(glm::transpose(M) * M, mat3(1.0), exact));
    CHECK(std::abs(det3(M) - 1) <= exact);
  }
}

TEST_CASE("orthonormal_basis: s follows the slide's rule") {
  // r = (3, 1, 2)/√14: |r_y| is the smallest, so s̄ = (−r_z, 0, r_x).
  const vec3 r = glm::normalize(vec3(3, 1, 2));
  const Basis b = orthonormal_basis(vec3(3, 1, 2));
  CHECK(close(b.r, r, exact));
  CHECK(close(b.s, glm::normalize(vec3(-r.z, 0, r.x)), exact));
  // r = (1, 2, 3)/√14: |r_x| smallest, s̄ = (0, −r_z, r_y); (2, 3, 1): s̄ = (−r_y, r_x, 0)
  const vec3 r2 = glm::normalize(vec3(1, 2, 3));
  CHECK(close(orthonormal_basis(r2).s, glm::normalize(vec3(0, -r2.z, r2.y)), exact));
  const vec3 r3 = glm::normalize(vec3(2, 3, 1));
  CHECK(close(orthonormal_basis(r3).s, glm::normalize(vec3(-r3.y, r3.x, 0)), exact));
}

TEST_CASE("unit: a vector however short or long has its direction") {
  // ‖v‖² of these underflows to 0 or overflows to ∞ (field report, issue 23): before,
  // "has no direction" or NaN. Expected: (1, 1, 0)/√2 and (0, 0.6, 0.8), to a rounding.
  for (const double k : {1e-150, 1e-300, 5e-320, 1e300})
    CHECK(close(unit(k * vec3(1, 1, 0)), vec3(1, 1, 0) / std::sqrt(2.0), exact));
  CHECK(close(unit(1e-300 * vec3(0, 3, 4)), vec3(0, 0.6, 0.8), exact));
  CHECK(close(orthonormal_basis(vec3(1e-300, 1e-300, 0)).r, vec3(1, 1, 0) / std::sqrt(2.0),
              exact));
  // Scaling by a power of 2 changes no digit: v/‖v‖ bit for bit, where that has a value.
  for (const vec3& v : {vec3(0.3, -0.7, 0.2), vec3(96, 1, -3), vec3(-1e-5, 0, 7e3)})
    CHECK(unit(v) == v / glm::length(v));
  CHECK_THROWS_AS(unit(vec3(0, 0, 0)), std::domain_error);
}

TEST_CASE("orthonormal_basis: a zero or non-finite axis is rejected") {
  CHECK_THROWS_AS(orthonormal_basis(vec3(0)), std::domain_error);
  CHECK_THROWS_AS(orthonormal_basis(vec3(std::nan(""), 0, 1)), std::domain_error);
  CHECK_THROWS_AS(R_axis_basis(vec3(0), 1.0), std::domain_error);
  CHECK_THROWS_AS(R_goldman(vec3(0), 1.0), std::domain_error);
}

TEST_CASE("R_axis_basis: M takes r to x, s to y, t to z") {
  const Basis b = orthonormal_basis(vec3(0.3, -0.8, 0.5));
  // clang-format off: the matrix as the slide prints it
  const mat3 M = from_rows3({{
      {b.r.x, b.r.y, b.r.z},
      {b.s.x, b.s.y, b.s.z},
      {b.t.x, b.t.y, b.t.z},
  }});
  // clang-format on
  CHECK(close(M * b.r, vec3(1, 0, 0), exact));
  CHECK(close(M * b.s, vec3(0, 1, 0), exact));
  CHECK(close(M * b.t, vec3(0, 0, 1), exact));
}

TEST_CASE("R_axis_basis: Mᵀ Rx(α) M = Goldman's matrix = glm::rotate") {
  std::mt19937 rng(504);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const vec3 r{U(rng), U(rng), U(rng)};
    const double alpha = pi * U(rng);
    const mat4 X = R_axis_basis(r, alpha);
    CHECK(close(X, R_goldman(r, alpha), exact));
    CHECK(close(X, glm::rotate(mat4(1.0), alpha, r), exact));  // glm normalises r too
  }
}

TEST_CASE("R_goldman: the axis is fixed and tr = 1 + 2 cos φ") {
  std::mt19937 rng(505);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const vec3 r = glm::normalize(vec3{U(rng), U(rng), U(rng)});
    const double phi = pi * U(rng);
    const mat4 R = R_goldman(r, phi);
    CHECK(close(transform_direction(R, r), r, exact));
    CHECK(std::abs(trace(upper3x3(R)) - (1 + 2 * std::cos(phi))) <= exact);
    CHECK(std::abs(det4(R) - 1) <= exact);
  }
}

TEST_CASE("R_goldman: a non-unit axis is normalised") {
  CHECK(close(R_goldman(vec3(0, 0, 5), 0.6), Rz(0.6), exact));
  CHECK(close(R_axis_basis(vec3(-3, 0, 0), 0.6), Rx(-0.6), exact));
}
