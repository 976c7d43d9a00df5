// test_euler.cpp: Euler-transzformáció (Euler transform), gimbal lock and Paraméterek
// kinyerése (extracting h, p, r). Tolerance 1e-12 for identities; angles recovered from
// a matrix are compared to 1e-9 (asin near ±1 amplifies rounding); near the gimbal lock
// the contract is E(extracted) ≈ F to 1e-6.
#include "math/slides.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <glm/gtx/euler_angles.hpp>  // glm::eulerAngleZXY, glm::yawPitchRoll

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

using namespace slide;
using namespace slide::test;

namespace {

// The matrix F printed on the extraction slide, written out term by term (3×3).
mat3 printed_F(double h, double p, double r) {
  const double ch = std::cos(h), sh = std::sin(h), cp = std::cos(p), sp = std::sin(p);
  const double cr = std::cos(r), sr = std::sin(r);
  // clang-format off: the matrix as the slide prints it
  return from_rows3({{
      {cr * ch - sr * sp * sh, -sr * cp, cr * sh + sr * sp * ch},
      {sr * ch + cr * sp * sh, cr * cp, sr * sh - cr * sp * ch},
      {-cp * sh, sp, cp * ch},
  }});
  // clang-format on
}

}  // namespace

TEST_CASE("E: Rz(r) Rx(p) Ry(h) equals the printed F matrix") {
  std::mt19937 rng(401);  // fixed seed: the same inputs on every run
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 50; ++k) {
    const double h = U(rng), p = U(rng), r = U(rng);
    CHECK(close(upper3x3(E(h, p, r)), printed_F(h, p, r), exact));
    CHECK(close(E(h, p, r), Rz(r) * Rx(p) * Ry(h), 0.0));
  }
}

TEST_CASE("E: E(h, p, r) = glm::eulerAngleZXY(r, p, h)") {
  std::mt19937 rng(402);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 50; ++k) {
    const double h = U(rng), p = U(rng), r = U(rng);
    CHECK(close(E(h, p, r), glm::eulerAngleZXY(r, p, h), exact));
  }
}

TEST_CASE("E: differs from glm::yawPitchRoll(h, p, r) = Ry Rx Rz in general") {
  const double h = 0.4, p = 0.3, r = 0.9;
  CHECK(close(glm::yawPitchRoll(h, p, r), Ry(h) * Rx(p) * Rz(r), exact));
  CHECK_FALSE(close(glm::yawPitchRoll(h, p, r), E(h, p, r), 1e-3));
}

TEST_CASE("E: orthogonal, E⁻¹ = Eᵀ = Ry(−h) Rx(−p) Rz(−r)") {
  std::mt19937 rng(403);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 50; ++k) {
    const double h = U(rng), p = U(rng), r = U(rng);
    CHECK(close(E_inverse(h, p, r), glm::transpose(E(h, p, r)), exact));
    CHECK(close(E_inverse(h, p, r) * E(h, p, r), mat4(1.0), exact));
  }
}

TEST_CASE("extract_euler: recovers h, p, r inside their ranges") {
  std::mt19937 rng(404);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const double h = pi * U(rng), p = 0.49 * pi * U(rng), r = pi * U(rng);
    const Euler e = extract_euler(E(h, p, r));
    CHECK_FALSE(e.gimbal_lock);
    CHECK(std::abs(e.h - h) <= 1e-9);
    CHECK(std::abs(e.p - p) <= 1e-9);
    CHECK(std::abs(e.r - r) <= 1e-9);
  }
}

TEST_CASE("extract_euler: E(extracted) reproduces F for any rotation") {
  // p outside [−π/2, π/2] gives another (h, p, r) triple, but the same matrix.
  std::mt19937 rng(405);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 200; ++k) {
    const double h = U(rng), p = U(rng), r = U(rng);
    const mat4 F = E(h, p, r);
    const Euler e = extract_euler(F);
    CHECK(close(E(e.h, e.p, e.r), F, 1e-9));
    CHECK((e.p >= -pi / 2 && e.p <= pi / 2));
  }
}

TEST_CASE("extract_euler: gimbal lock exactly, p = ±π/2, sets h = 0 and keeps F") {
  std::mt19937 rng(406);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (const double p : {pi / 2, -pi / 2}) {
    for (int k = 0; k < 20; ++k) {
      const double h = U(rng), r = U(rng);
      const mat4 F = E(h, p, r);
      const Euler e = extract_euler(F);
      CHECK(e.gimbal_lock);
      CHECK(e.h == 0.0);
      CHECK(std::abs(e.p - p) <= 1e-7);  // asin(1 − 1e-16) is π/2 − 1.5e-8
      CHECK(close(E(e.h, e.p, e.r), F, 1e-7));
    }
  }
}

TEST_CASE("extract_euler: within 1e-7 of the gimbal lock, E(extracted) ≈ F to 1e-6") {
  std::mt19937 rng(407);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (const double p : {pi / 2 - 1e-7, pi / 2 + 1e-7, -pi / 2 + 1e-7, -pi / 2 - 1e-7}) {
    for (int k = 0; k < 20; ++k) {
      const double h = U(rng), r = U(rng);
      const mat4 F = E(h, p, r);
      // the default tolerance (1e-8) takes the ordinary branch here ...
      const Euler e = extract_euler(F);
      CHECK_FALSE(e.gimbal_lock);
      CHECK(close(E(e.h, e.p, e.r), F, 1e-6));
      // ... a coarser one takes the lock branch; both reproduce F.
      const Euler locked = extract_euler(F, 1e-6);
      CHECK(locked.gimbal_lock);
      CHECK(close(E(locked.h, locked.p, locked.r), F, 1e-6));
    }
  }
}

TEST_CASE("extract_euler: an angle of −π comes back as π, h and r stay in (−π, π]") {
  // Convention 4 (docs/SLIDE_ERRATA.md): h, r ∈ (−π, π]. atan2 gives −π when its y is −0
  // or a rounding step below 0, as sin(−π) = −1.2e-16 is; these matrices do that.
  const Euler roll = extract_euler(E(pi, glm::radians(89.9), -pi));  // r = atan2(−f01, f11)
  CHECK(roll.r == pi);
  const Euler head = extract_euler(E(-pi, 0, 0));  // h = atan2(−f20, f22)
  CHECK(head.h == pi);
  const Euler locked = extract_euler(E(0, pi / 2, -pi));  // lock: r = atan2(f10, f00)
  CHECK(locked.gimbal_lock);
  CHECK(locked.r == pi);
}

TEST_CASE("extract_euler: f21 a rounding step beyond 1 is clamped, no NaN") {
  mat3 F = upper3x3(E(0.3, pi / 2, 0.2));
  F[1][2] = std::nextafter(1.0, 2.0);  // slide f21 = 1 + 2.2e-16
  const Euler e = extract_euler(F);
  CHECK(e.gimbal_lock);
  CHECK(e.p == pi / 2);
  CHECK(std::isfinite(e.r));
}

TEST_CASE("extract_euler: a matrix that is not a rotation is rejected") {
  CHECK_THROWS_AS(extract_euler(S(2, 1, 1)), std::domain_error);
  CHECK_THROWS_AS(extract_euler(S(1, -1, 1)), std::domain_error);  // a mirror
}

TEST_CASE("E_gimbal_lock: equals E(h, ±π/2, r)") {
  std::mt19937 rng(408);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 20; ++k) {
    const double h = U(rng), r = U(rng);
    CHECK(close(E_gimbal_lock(h, r, +1), E(h, pi / 2, r), exact));
    CHECK(close(E_gimbal_lock(h, r, -1), E(h, -pi / 2, r), exact));
  }
}

TEST_CASE("E_gimbal_lock: sin p must be +1 or −1") {
  CHECK_THROWS_AS(E_gimbal_lock(0.1, 0.2, 0), std::invalid_argument);
  CHECK_THROWS_AS(E_gimbal_lock(0.1, 0.2, 2), std::invalid_argument);
}

TEST_CASE("gimbal lock: at p = π/2 only r + h matters") {
  // E(h, π/2, r) = E(h + δ, π/2, r − δ): one degree of freedom is lost.
  const double h = 0.7, r = -0.2, delta = 0.45;
  CHECK(close(E(h, pi / 2, r), E(h + delta, pi / 2, r - delta), exact));
}
