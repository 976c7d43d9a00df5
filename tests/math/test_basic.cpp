// test_basic.cpp: rows and entries, homogeneous coordinates, Eltolás (translation),
// Forgatás (rotation), Skálázás (scaling), Nyírás (shear), Összefűzés (concatenation).
// Tolerance 1e-12 for identities that hold exactly up to rounding of O(1) entries.
#include "math/slides.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate, glm::translate, glm::scale

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

using namespace slide;
using namespace slide::test;

TEST_CASE("from_rows: the source reads as the slide, at(M, i, j) is row i, column j") {
  // m_ij = 10 i + j, written row by row
  // clang-format off: the matrix as the slide prints it
  const mat4 M = from_rows({{
      {0, 1, 2, 3},
      {10, 11, 12, 13},
      {20, 21, 22, 23},
      {30, 31, 32, 33},
  }});
  // clang-format on
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      CHECK(at(M, i, j) == 10 * i + j);
      CHECK(M[j][i] == 10 * i + j);  // GLM is column-major: m_ij = M[j][i]
    }
}

TEST_CASE("rows: inverts from_rows (4×4 and 3×3)") {
  const Rows4 r4{{{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10, 11, 12}, {13, 14, 15, 16}}};
  CHECK(rows(from_rows(r4)) == r4);
  const Rows3 r3{{{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}};
  CHECK(rows(from_rows3(r3)) == r3);
}

TEST_CASE("trace and det4: agree with glm::determinant on random matrices") {
  std::mt19937 rng(101);  // fixed seed: the same inputs on every run
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  for (int k = 0; k < 50; ++k) {
    mat4 M;
    for (int j = 0; j < 4; ++j) M[j] = vec4{U(rng), U(rng), U(rng), U(rng)};
    CHECK(std::abs(det4(M) - glm::determinant(M)) <= exact);
    CHECK(std::abs(det3(upper3x3(M)) - glm::determinant(mat3(M))) <= exact);
    CHECK(trace(M) == at(M, 0, 0) + at(M, 1, 1) + at(M, 2, 2) + at(M, 3, 3));
  }
}

TEST_CASE("homogeneous_divide: (x, y, z, w) becomes (x/w, y/w, z/w, 1)") {
  CHECK(close(homogeneous_divide(vec4(2, 4, 6, 2)), vec4(1, 2, 3, 1), 0.0));
}

TEST_CASE("homogeneous: (hx, hy, hz, hw) is the same point for every h ≠ 0") {
  const vec4 q(1.5, -2.0, 0.25, 1.0);
  for (const double h : {-3.0, -0.5, 0.125, 7.0})
    CHECK(close(homogeneous_divide(h * q), q, exact));
}

TEST_CASE("homogeneous_divide: w = 0 (a point at infinity) is rejected") {
  CHECK_THROWS_AS(homogeneous_divide(vec4(1, 2, 3, 0)), std::domain_error);
}

TEST_CASE("T: moves p to (p_x + t_x, p_y + t_y, p_z + t_z, 1)") {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-10.0, 10.0);
  for (int k = 0; k < 20; ++k) {
    const vec3 p{U(rng), U(rng), U(rng)}, t{U(rng), U(rng), U(rng)};
    CHECK(close(T(t) * point(p), point(p + t), exact));  // slide: p' = p + t
  }
}

TEST_CASE("T: T(t)⁻¹ = T(−t)") {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(-10.0, 10.0);
  for (int k = 0; k < 20; ++k) {
    const vec3 t{U(rng), U(rng), U(rng)};
    CHECK(close(T(t) * T(-t), mat4(1.0), exact));
    CHECK(close(inverse_adjoint(T(t)), T(-t), exact));
  }
}

TEST_CASE("T: directions (w = 0) are not moved") {
  CHECK(close(T(1, 2, 3) * direction(vec3(4, 5, 6)), direction(vec3(4, 5, 6)), 0.0));
}

TEST_CASE("T: equals glm::translate") {
  CHECK(close(T(1, -2, 3), glm::translate(mat4(1.0), vec3(1, -2, 3)), 0.0));
}

TEST_CASE("Rx, Ry, Rz: equal glm::rotate about the x, y and z axes") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 20; ++k) {
    const double phi = U(rng);
    CHECK(close(Rx(phi), glm::rotate(mat4(1.0), phi, vec3(1, 0, 0)), exact));
    CHECK(close(Ry(phi), glm::rotate(mat4(1.0), phi, vec3(0, 1, 0)), exact));
    CHECK(close(Rz(phi), glm::rotate(mat4(1.0), phi, vec3(0, 0, 1)), exact));
  }
}

TEST_CASE("R: a positive angle turns counter-clockwise (right-hand rule)") {
  // A quarter turn takes x to y about z, y to z about x, z to x about y.
  CHECK(close(transform_direction(Rz(pi / 2), vec3(1, 0, 0)), vec3(0, 1, 0), exact));
  CHECK(close(transform_direction(Rx(pi / 2), vec3(0, 1, 0)), vec3(0, 0, 1), exact));
  CHECK(close(transform_direction(Ry(pi / 2), vec3(0, 0, 1)), vec3(1, 0, 0), exact));
}

TEST_CASE("R: tr of the 3×3 is 1 + 2 cos φ for every axis") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 20; ++k) {
    const double phi = U(rng);
    const double expected = 1 + 2 * std::cos(phi);  // slide: tr(R) = 1 + 2 cos φ
    CHECK(std::abs(trace(upper3x3(Rx(phi))) - expected) <= exact);
    CHECK(std::abs(trace(upper3x3(Ry(phi))) - expected) <= exact);
    CHECK(std::abs(trace(upper3x3(Rz(phi))) - expected) <= exact);
  }
}

TEST_CASE("R: det R = 1") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 20; ++k) {
    const double phi = U(rng);
    CHECK(std::abs(det4(Rx(phi)) - 1) <= exact);
    CHECK(std::abs(det4(Ry(phi)) - 1) <= exact);
    CHECK(std::abs(det4(Rz(phi)) - 1) <= exact);
  }
}

TEST_CASE("R: R⁻¹ = Rᵀ (orthogonal)") {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 20; ++k) {
    const double phi = U(rng);
    for (const mat4& R : {Rx(phi), Ry(phi), Rz(phi)})
      CHECK(close(inverse_adjoint(R), glm::transpose(R), exact));
  }
}

TEST_CASE("R: R_i(−φ) = R_i(φ)⁻¹") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 20; ++k) {
    const double phi = U(rng);
    CHECK(close(Rx(-phi) * Rx(phi), mat4(1.0), exact));
    CHECK(close(Ry(-phi) * Ry(phi), mat4(1.0), exact));
    CHECK(close(Rz(-phi) * Rz(phi), mat4(1.0), exact));
  }
}

TEST_CASE("rotate_about_point: the point p stays, others turn by φ about it") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> U(-5.0, 5.0);
  for (int k = 0; k < 20; ++k) {
    const vec3 p{U(rng), U(rng), U(rng)}, q{U(rng), U(rng), U(rng)};
    const double phi = U(rng);
    const mat4 X = rotate_about_point(p, phi);
    CHECK(close(transform_point(X, p), p, exact));
    // q − p turns as a vector about z: X q = p + Rz(φ)(q − p)
    CHECK(close(transform_point(X, q), p + transform_direction(Rz(phi), q - p), exact));
  }
}

TEST_CASE("rotate_about_point: equals glm translate · rotate · translate back") {
  const vec3 p(1, 2, 3);
  const mat4 expected = glm::translate(mat4(1.0), p) *
                        glm::rotate(mat4(1.0), 0.7, vec3(0, 0, 1)) *
                        glm::translate(mat4(1.0), -p);  // slide: T(p) Rz(φ) T(−p)
  CHECK(close(rotate_about_point(p, 0.7), expected, exact));
}

TEST_CASE("S: scales each coordinate by its factor") {
  CHECK(close(transform_point(S(2, 3, -4), vec3(1, 1, 1)), vec3(2, 3, -4), 0.0));
  CHECK(close(S(2, 3, -4), glm::scale(mat4(1.0), vec3(2, 3, -4)), 0.0));
}

TEST_CASE("S: S⁻¹(s) = S(1/s_x, 1/s_y, 1/s_z)") {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(0.1, 5.0);
  for (int k = 0; k < 20; ++k) {
    const vec3 s{U(rng), -U(rng), U(rng)};
    CHECK(close(S(s) * S(1.0 / s), mat4(1.0), exact));
  }
}

TEST_CASE("S_w: s = 0 is rejected") { CHECK_THROWS_AS(S_w(0.0), std::domain_error); }

TEST_CASE("scale_along: X = F S(s) Fᵀ scales f^x, f^y, f^z by s_x, s_y, s_z") {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 20; ++k) {
    const double h = U(rng), p = U(rng) / 2, r = U(rng);
    const mat3 F = upper3x3(E(h, p, r));  // a random orthonormal F
    const vec3 s{U(rng), U(rng), U(rng)};
    const mat4 X = scale_along(F, s);
    for (int a = 0; a < 3; ++a)  // F[a] is column a: f^x, f^y, f^z
      CHECK(close(transform_direction(X, F[a]), s[a] * F[a], exact));
    CHECK(close(scale_along(F[0], F[1], F[2], s), X, 0.0));
  }
}

TEST_CASE("scale_along: a non-orthonormal F is rejected") {
  CHECK_THROWS_AS(scale_along(mat3(2.0), vec3(1, 2, 3)), std::domain_error);
}

TEST_CASE("scale_along(u, k): stretches along u only") {
  const vec3 u = glm::normalize(vec3(1, 2, 2));
  const mat4 X = scale_along(vec3(1, 2, 2), 3.0);  // non-unit u is normalised
  CHECK(close(transform_direction(X, u), 3.0 * u, exact));
  const vec3 across = glm::normalize(glm::cross(u, vec3(0, 0, 1)));
  CHECK(close(transform_direction(X, across), across, exact));
}

TEST_CASE("H: s sits at row i, column j for all six shears") {
  const Axis axes[] = {Axis::x, Axis::y, Axis::z};
  for (const Axis i : axes)
    for (const Axis j : axes) {
      if (i == j) continue;
      mat4 expected(1.0);
      expected[index(j)][index(i)] = 0.5;  // m_ij = s
      CHECK(close(H(i, j, 0.5), expected, 0.0));
    }
  CHECK(close(H_xy(0.5), H(Axis::x, Axis::y, 0.5), 0.0));
  CHECK(close(H_zy(0.5), H(Axis::z, Axis::y, 0.5), 0.0));
}

TEST_CASE("H_xz: equals the printed matrix and maps p to (p_x + s p_z, p_y, p_z)") {
  const double s = 0.75;
  // clang-format off: the matrix as the slide prints it
  const mat4 printed = from_rows({{
      {1, 0, s, 0},
      {0, 1, 0, 0},
      {0, 0, 1, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
  CHECK(close(H_xz(s), printed, 0.0));
  const vec3 p(1, 2, 3);
  CHECK(close(transform_point(H_xz(s), p), vec3(p.x + s * p.z, p.y, p.z), exact));
}

TEST_CASE("H: |H| = 1, shear preserves volume") {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> U(-3.0, 3.0);
  for (int k = 0; k < 10; ++k) {
    const double s = U(rng);
    CHECK(std::abs(det4(H_xy(s)) - 1) <= exact);
    CHECK(std::abs(det4(H_yz(s)) - 1) <= exact);
    CHECK(std::abs(det4(H_zx(s)) - 1) <= exact);
  }
}

TEST_CASE("H: H_ij(s)⁻¹ = H_ij(−s)") {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> U(-3.0, 3.0);
  for (int k = 0; k < 10; ++k) {
    const double s = U(rng);
    CHECK(close(H_xz(s) * H_xz(-s), mat4(1.0), exact));
    CHECK(close(H_yx(s) * H_yx(-s), mat4(1.0), exact));
    CHECK(close(inverse_adjoint(H_zy(s)), H_zy(-s), exact));
  }
}

TEST_CASE("H2: H'_ij(s, t) = H_ik(s) H_jk(t), and H'_xy is the printed matrix") {
  const double s = 0.3, t = -1.2;
  // clang-format off: the matrix as the slide prints it
  const mat4 printed = from_rows({{
      {1, 0, s, 0},
      {0, 1, t, 0},
      {0, 0, 1, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
  CHECK(close(H2(Axis::x, Axis::y, s, t), printed, 0.0));
  CHECK(close(H2(Axis::x, Axis::y, s, t), H_xz(s) * H_yz(t), exact));
  CHECK(close(H2(Axis::y, Axis::z, s, t), H_yx(s) * H_zx(t), exact));
  CHECK(close(H2(Axis::z, Axis::x, s, t), H_zy(s) * H_xy(t), exact));
  CHECK(std::abs(det4(H2(Axis::x, Axis::y, s, t)) - 1) <= exact);
}

TEST_CASE("H, H2: i = j is rejected") {
  CHECK_THROWS_AS(H(Axis::x, Axis::x, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(H2(Axis::z, Axis::z, 1.0, 2.0), std::invalid_argument);
}

TEST_CASE("shear_pair: parses the six names of the --shear option") {
  CHECK(shear_pair("xy") == std::pair{Axis::x, Axis::y});
  CHECK(shear_pair("xz") == std::pair{Axis::x, Axis::z});
  CHECK(shear_pair("yx") == std::pair{Axis::y, Axis::x});
  CHECK(shear_pair("yz") == std::pair{Axis::y, Axis::z});
  CHECK(shear_pair("zx") == std::pair{Axis::z, Axis::x});
  CHECK(shear_pair("zy") == std::pair{Axis::z, Axis::y});
}

TEST_CASE("shear_pair: bad names are rejected") {
  for (const char* bad : {"", "x", "xx", "zz", "xyz", "XZ", "ab", "x z"})
    CHECK_THROWS_AS(shear_pair(bad), std::invalid_argument);
}

TEST_CASE("composition: T R S p = T(R(S p))") {
  const vec4 p(1, 2, 3, 1);
  const mat4 Tm = T(1, 0, -2), Rm = Ry(0.4), Sm = S(2, 1, 0.5);
  CHECK(close((Tm * Rm * Sm) * p, Tm * (Rm * (Sm * p)), exact));
}

TEST_CASE("composition: the order matters in general, T R ≠ R T") {
  CHECK_FALSE(close(T(1, 0, 0) * Rz(pi / 2), Rz(pi / 2) * T(1, 0, 0), 1e-3));
}

TEST_CASE("composition: a non-uniform S after a rotation shears, before it does not") {
  const mat3 R = upper3x3(Ry(std::numbers::pi / 3)), S = upper3x3(slide::S({1.5, 1, 0.7}));
  CHECK(keeps_right_angles(R * S));        // S first: the axes scaled, then turned
  CHECK_FALSE(keeps_right_angles(S * R));  // S after R: the turned axes no longer at 90°
  CHECK(keeps_right_angles(upper3x3(slide::S({2, 2, 2})) * R));  // a uniform S commutes
}
