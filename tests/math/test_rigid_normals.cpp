// test_rigid_normals.cpp: Merevtest-transzformáció (rigid-body transform), inverz
// (inverse: adjoint method, by parameters) and normálvektorok (the normal matrix).
// Tolerances: 1e-12 for exact identities on O(1) entries; 1e-10 where a general inverse
// of a random (moderately conditioned) matrix is involved.
#include "math/slides.hpp"
#include "support.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

using namespace slide;
using namespace slide::test;

namespace {

// A random rigid X = T(t) E(h, p, r) from the generator.
mat4 random_rigid(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const vec3 t{5 * U(rng), 5 * U(rng), 5 * U(rng)};
  const double h = pi * U(rng), p = pi / 2 * U(rng), r = pi * U(rng);
  return T(t) * E(h, p, r);
}

// A unit normal n and two tangents spanning the plane perpendicular to it.
struct Surface {
  vec3 n, t1, t2;
};

Surface random_surface(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const Basis b = orthonormal_basis(vec3{U(rng), U(rng), U(rng)});
  return {b.r, b.s, b.t};
}

}  // namespace

TEST_CASE("is_rigid: T(t) R is rigid; scale, shear, mirror and projection are not") {
  std::mt19937 rng(201);  // fixed seed: the same inputs on every run
  CHECK(is_rigid(random_rigid(rng)));
  CHECK(is_rigid(mat4(1.0)));
  CHECK_FALSE(is_rigid(S(1, 1, 2)));
  CHECK_FALSE(is_rigid(H_xy(0.1)));
  CHECK_FALSE(is_rigid(S(1, 1, -1)));  // orthogonal, but a mirror
  CHECK_FALSE(is_rigid(P_simple(1.0)));
}

TEST_CASE("rigid_inverse: Rᵀ T(−t) equals the general inverse") {
  std::mt19937 rng(202);
  for (int k = 0; k < 50; ++k) {
    const mat4 X = random_rigid(rng);
    CHECK(close(rigid_inverse(X), inverse_adjoint(X), 1e-10));
    CHECK(close(rigid_inverse(X) * X, mat4(1.0), exact));
  }
}

TEST_CASE("rigid_inverse_block: the block form (R̄ᵀ, −R̄ᵀt) equals Rᵀ T(−t)") {
  std::mt19937 rng(203);
  for (int k = 0; k < 50; ++k) {
    const mat4 X = random_rigid(rng);
    CHECK(close(rigid_inverse_block(X), rigid_inverse(X), exact));
  }
}

TEST_CASE("rigid_inverse: a non-rigid X is rejected") {
  CHECK_THROWS_AS(rigid_inverse(S(2, 1, 1)), std::domain_error);
  CHECK_THROWS_AS(rigid_inverse_block(H_xz(0.5)), std::domain_error);
}

TEST_CASE("inverse by parameters: (T(t) R(φ))⁻¹ = R(−φ) T(−t)") {
  const vec3 t(1, -2, 3);
  const double phi = 0.8;
  CHECK(close(inverse_adjoint(T(t) * Ry(phi)), Ry(-phi) * T(-t), exact));
}

TEST_CASE("adjoint: A adj(A) = det(A) I for 3×3 and 4×4") {
  std::mt19937 rng(204);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  for (int k = 0; k < 30; ++k) {
    mat4 M;
    for (int j = 0; j < 4; ++j) M[j] = vec4{U(rng), U(rng), U(rng), U(rng)};
    CHECK(close(M * adjoint(M), det4(M) * mat4(1.0), 1e-11));
    const mat3 A = upper3x3(M);
    CHECK(close(A * adjoint(A), det3(A) * mat3(1.0), exact));
  }
}

TEST_CASE("adjoint: defined for a singular matrix too (A adj(A) = 0)") {
  const mat3 A = upper3x3(S(1, 0, 1));
  CHECK(close(A * adjoint(A), mat3(0.0), 0.0));
}

TEST_CASE("inverse_adjoint: M M⁻¹ = I and equals glm::inverse") {
  std::mt19937 rng(205);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  for (int k = 0; k < 30; ++k) {
    mat4 M;
    for (int j = 0; j < 4; ++j) M[j] = vec4{U(rng), U(rng), U(rng), U(rng)};
    if (std::abs(det4(M)) < 0.1) continue;  // keep the condition number moderate
    CHECK(close(M * inverse_adjoint(M), mat4(1.0), 1e-10));
    CHECK(close(inverse_adjoint(M), glm::inverse(M), 1e-10));
  }
}

TEST_CASE("inverse_adjoint: a rank-2 matrix is rejected, naming the cause") {
  // Row 2 = row 0 + row 1 and row 3 = row 0 − row 1: rank 2; det is ~0 by rounding only.
  // clang-format off: the matrix as the slide prints it
  const mat4 M = from_rows({{
      {0.3, 1.7, -2.1, 0.9},
      {1.1, -0.4, 0.6, 2.3},
      {1.4, 1.3, -1.5, 3.2},
      {-0.8, 2.1, -2.7, -1.4},
  }});
  // clang-format on
  CHECK_THROWS_AS(inverse_adjoint(M), std::domain_error);
  try {
    inverse_adjoint(M);
  } catch (const std::domain_error& e) {
    CHECK(std::string(e.what()).rfind("inverse_adjoint: matrix is singular", 0) == 0);
  }
}

TEST_CASE("inverse: a singular 3×3 is rejected") {
  CHECK_THROWS_AS(inverse(upper3x3(S(1, 0, 1))), std::domain_error);
}

TEST_CASE("inverse_adjoint: the singularity test does not depend on scale") {
  // A tiny but perfectly conditioned matrix is invertible.
  const mat4 M = S(1e-6, 1e-6, 1e-6);
  CHECK(close(inverse_adjoint(M) * M, mat4(1.0), exact));
}

TEST_CASE("normal_matrix: N n stays perpendicular to every transformed tangent") {
  // Non-angle-preserving matrices from the slide (scale, shear) and a mirror, each
  // composed with a rigid motion.
  std::mt19937 rng(206);
  const mat4 cases[] = {S(1, 3, 0.2), H_xy(1.5), H2(Axis::y, Axis::z, -0.7, 2.0), S(1, 1, -1),
                        S(-2, 0.5, 1) * H_zx(0.9)};
  for (const mat4& A : cases) {
    for (int k = 0; k < 20; ++k) {
      const mat4 before = random_rigid(rng), after = random_rigid(rng);
      const mat4 M = after * A * before;
      const Surface surf = random_surface(rng);
      const mat3 N = normal_matrix(M);
      const vec3 n_out = glm::normalize(N * surf.n);
      const vec3 t1_out = glm::normalize(transform_direction(M, surf.t1));
      const vec3 t2_out = glm::normalize(transform_direction(M, surf.t2));
      CHECK(std::abs(glm::dot(n_out, t1_out)) <= 1e-10);
      CHECK(std::abs(glm::dot(n_out, t2_out)) <= 1e-10);
    }
  }
}

TEST_CASE("normal_matrix: M itself would not keep normals perpendicular under shear") {
  // The reason the slide needs (M⁻¹)ᵀ: with M, H_xy tilts a normal off its surface.
  const mat4 M = H_xy(1.0);
  const vec3 n(0, 1, 0), t(1, 0, 0);  // the plane y = 0
  const vec3 t_out = transform_direction(M, t);
  CHECK(std::abs(glm::dot(transform_direction(M, n), t_out)) > 0.5);
  CHECK(std::abs(glm::dot(normal_matrix(M) * n, t_out)) <= exact);
}

TEST_CASE("normal_matrix: uses only the upper 3×3 (translation, last row ignored)") {
  const mat4 M = T(4, 5, 6) * S(2, 3, 4);
  CHECK(close(normal_matrix(M), normal_matrix(S(2, 3, 4)), 0.0));
  CHECK(close(normal_matrix(M), glm::transpose(glm::inverse(mat3(S(2, 3, 4)))), exact));
}

TEST_CASE("normal_matrix: a rotation is its own normal matrix, no renormalising") {
  std::mt19937 rng(207);
  const mat4 X = random_rigid(rng);
  CHECK(close(normal_matrix(X), upper3x3(X), exact));
}

TEST_CASE("normal_matrix: uniform scaling keeps the direction, divides the length by s") {
  const vec3 n = glm::normalize(vec3(1, 2, 3));
  CHECK(close(normal_matrix(S(4, 4, 4)) * n, n / 4.0, exact));
}

TEST_CASE("normal_matrix: a singular M, S(1, 0, 1), is rejected") {
  CHECK_THROWS_AS(normal_matrix(S(1, 0, 1)), std::domain_error);
  CHECK_THROWS_AS(normal_matrix_adjoint(S(1, 0, 1)), std::domain_error);
}

TEST_CASE("normal_matrix_adjoint: the same direction as normal_matrix, mirrors included") {
  std::mt19937 rng(208);
  for (const mat4& A : {S(1, 3, 0.2), S(1, 1, -1), S(-1, -2, -3), H_xz(2.0)}) {
    const mat4 M = random_rigid(rng) * A;
    const Surface surf = random_surface(rng);
    const vec3 a = glm::normalize(normal_matrix_adjoint(M) * surf.n);
    const vec3 b = glm::normalize(normal_matrix(M) * surf.n);
    CHECK(close(a, b, exact));
  }
}
