// test_errata.cpp: one regression test per erratum of docs/SLIDE_ERRATA.md. Where the
// printed formula is computable it is written out here, inline, and shown to fail; the
// corrected one (the library's) is shown to hold. Where the erratum corrects a claim in
// words, the corrected claim is tested. Tolerance 1e-12 unless stated.
#include "math/slides.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>  // glm::frustum

#include <cmath>
#include <numbers>
#include <random>

using namespace slide;
using namespace slide::test;

namespace {

// RᵀR = I and det R = 1 for the upper 3×3.
bool is_rotation3(const mat4& M, double tol) {
  const mat3 R = upper3x3(M);
  return bool(close(glm::transpose(R) * R, mat3(1.0), tol)) && std::abs(det3(R) - 1) <= tol;
}

// The printed quaternion matrix M^q with a free s (slide "Kvaterniók → mátrix").
mat4 printed_Mq(const Quat& q, double s) {
  const double x = q.v.x, y = q.v.y, z = q.v.z, w = q.w;
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1 - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y), 0},
      {s * (x * y + w * z), 1 - s * (x * x + z * z), s * (y * z - w * x), 0},
      {s * (x * z - w * y), s * (y * z + w * x), 1 - s * (x * x + y * y), 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

}  // namespace

TEST_CASE("erratum 1: two negative scale factors are a rotation; one or three mirror") {
  // Printed: "a reflection if one of the three values is negative".
  CHECK(close(S(-1, -1, 1), Rz(pi), exact));  // two negatives: a rotation by π
  CHECK_FALSE(is_reflection(S(-1, -1, 1)));
  CHECK(is_reflection(S(-1, 1, 1)));
  CHECK(is_reflection(S(-2, -3, -4)));
  CHECK(det4(S(2, -3, -4)) > 0);
}

TEST_CASE("erratum 2: NM ≠ MN only in general; two rotations about one axis commute") {
  CHECK(close(Rz(0.3) * Rz(1.1), Rz(1.1) * Rz(0.3), exact));
  CHECK(close(T(1, 2, 3) * T(-4, 0, 2), T(-4, 0, 2) * T(1, 2, 3), exact));
  CHECK(close(S(2, 3, 4) * S(0.5, 1, 7), S(0.5, 1, 7) * S(2, 3, 4), exact));
  CHECK_FALSE(close(Rx(0.3) * Ry(1.1), Ry(1.1) * Rx(0.3), 1e-3));
}

TEST_CASE("erratum 3: an orthogonal M has M⁻¹ = Mᵀ, not M = Mᵀ") {
  const mat4 M = E(0.3, -0.4, 1.2);
  CHECK_FALSE(close(M, glm::transpose(M), 1e-3));              // printed: M = Mᵀ
  CHECK(close(inverse_adjoint(M), glm::transpose(M), exact));  // corrected
}

TEST_CASE("erratum 4: the printed P_p gives w < 0 and fails clipping; −P_p does not") {
  const double l = -1, r = 1.5, b = -0.8, t = 1, n = -1, f = -20;
  const mat4 printed = P_p_printed(l, r, b, t, n, f);
  const mat4 fixed = minus_P_p(l, r, b, t, n, f);
  CHECK(close(fixed, -1.0 * printed, 0.0));
  const vec4 visible(0.2, -0.1, -5, 1);  // inside the frustum
  const vec4 c_printed = printed * visible, c_fixed = fixed * visible;
  // the same NDC point: the slide's z = n → −1, z = f → +1 holds for both
  CHECK(close(homogeneous_divide(c_printed), homogeneous_divide(c_fixed), exact));
  // but OpenGL keeps −w ≤ x, y, z ≤ w, impossible for w < 0
  CHECK(c_printed.w < 0);
  CHECK_FALSE(std::abs(c_printed.z) <= c_printed.w);
  CHECK(c_fixed.w > 0);
  CHECK((std::abs(c_fixed.x) <= c_fixed.w && std::abs(c_fixed.y) <= c_fixed.w &&
         std::abs(c_fixed.z) <= c_fixed.w));
}

TEST_CASE("erratum 5: glm::frustum = P_p_printed(N, F)·S(1, 1, −1) = −P_p_printed(−N, −F)") {
  const double l = -0.3, r = 0.5, b = -0.2, t = 0.4, N = 0.5, F = 40;  // asymmetric
  const mat4 gl = glm::frustum(l, r, b, t, N, F);
  CHECK(close(P_p_printed(l, r, b, t, N, F) * S(1, 1, -1), gl, exact));
  CHECK(close(-1.0 * P_p_printed(l, r, b, t, -N, -F), gl, exact));
  CHECK(close(P_p_gl(l, r, b, t, N, F), gl, exact));
  // "first multiply by S(1, 1, −1)" read as a product on the left does not give it
  CHECK_FALSE(close(S(1, 1, -1) * P_p_printed(l, r, b, t, N, F), gl, 1e-3));
}

TEST_CASE("erratum 6: F = Rz(r) Rx(p) Ry(h) is E(h, p, r), not E(r, p, h)") {
  const double h = 0.3, p = -0.6, r = 1.4;
  const mat4 F = Rz(r) * Rx(p) * Ry(h);
  CHECK(close(E(h, p, r), F, exact));
  CHECK_FALSE(close(E(r, p, h), F, 1e-3));  // printed: E(r, p, h)
}

TEST_CASE("erratum 7: simplified E(h, π/2, r) has −cos(r + h) at (1, 2)") {
  std::mt19937 rng(801);  // fixed seed: the same inputs on every run
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 20; ++k) {
    const double h = U(rng), r = U(rng);
    const double ch = std::cos(h), sh = std::sin(h), cr = std::cos(r), sr = std::sin(r);
    const double c = std::cos(r + h), s = std::sin(r + h);
    const mat4 unsimplified = from_rows({{
        // printed first: right
        {cr * ch - sr * sh, 0, cr * sh + sr * ch, 0},
        {sr * ch + cr * sh, 0, sr * sh - cr * ch, 0},
        {0, 1, 0, 0},
        {0, 0, 0, 1},
    }});
    const mat4 printed = from_rows({{
        // printed simplification: (1, 2) = cos(r + h)
        {c, 0, s, 0},
        {s, 0, c, 0},
        {0, 1, 0, 0},
        {0, 0, 0, 1},
    }});
    const mat4 F = E(h, pi / 2, r);
    CHECK(close(unsimplified, F, exact));
    CHECK_FALSE(close(printed, F, 1e-6));
    CHECK(close(E_gimbal_lock(h, r, +1), F, exact));
    CHECK(std::abs(at(F, 1, 2) - (-c)) <= exact);
  }
}

TEST_CASE("erratum 8: the cos p = 0 matrix is [[c, 0, ±s], [s, 0, ∓c], [0, ±1, 0]]") {
  std::mt19937 rng(802);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (int k = 0; k < 20; ++k) {
    const double h = U(rng), r = U(rng);
    for (const int sigma : {+1, -1}) {
      const double pm = sigma;  // the slide's ±
      const double c = std::cos(r + pm * h), s = std::sin(r + pm * h);
      // clang-format off: the matrix as the slide prints it
      const mat4 printed = from_rows({{
          {c, 0, s, 0},
          {s, 0, c, 0},
          {0, pm, 0, 0},
          {0, 0, 0, 1},
      }});
      // clang-format on
      const mat4 F = E(h, sigma * pi / 2, r);
      CHECK_FALSE(close(printed, F, 1e-6));
      CHECK(close(E_gimbal_lock(h, r, sigma), F, exact));
    }
  }
}

TEST_CASE("erratum 9: arctan loses the quadrant in about 3 of 4 cases; atan2 does not") {
  std::mt19937 rng(803);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const int cases = 400;
  int printed_wrong = 0, fixed_wrong = 0;
  for (int k = 0; k < cases; ++k) {
    const double h = pi * U(rng), p = 0.49 * pi * U(rng), r = pi * U(rng);
    const mat4 F = E(h, p, r);
    auto f = [&](int i, int j) { return at(F, i, j); };
    // printed: h = arctan(−f20/f22), p = arcsin(f21), r = arctan(−f01/f11)
    const double h_printed = std::atan(-f(2, 0) / f(2, 2));
    const double r_printed = std::atan(-f(0, 1) / f(1, 1));
    const double p_printed = std::asin(f(2, 1));
    if (!close(E(h_printed, p_printed, r_printed), F, 1e-9)) ++printed_wrong;
    const Euler e = extract_euler(F);
    if (!close(E(e.h, e.p, e.r), F, 1e-9)) ++fixed_wrong;
  }
  CHECK(fixed_wrong == 0);
  CHECK(printed_wrong > cases / 2);  // expected 3/4: wrong unless cos h > 0 and cos r > 0
  CHECK(printed_wrong < cases * 9 / 10);
}

TEST_CASE("erratum 9: in the lock, r = arctan(f10/f00) fails where atan2 holds") {
  const double h = 0.0, r = 2.5;  // cos r < 0: arctan returns r − π
  const mat4 F = E(h, pi / 2, r);
  const double r_printed = std::atan(at(F, 1, 0) / at(F, 0, 0));
  CHECK_FALSE(close(E(0, pi / 2, r_printed), F, 1e-6));
  const Euler e = extract_euler(F);
  CHECK(close(E(e.h, e.p, e.r), F, exact));
}

TEST_CASE("erratum 10: at p = π/2 h and r both turn about world z; world y is lost") {
  const double h = 0.4, r = -1.1, eps = 0.2;
  // E(h, π/2, r) = Rz(r + h) Rx(π/2): the head rotation has become a world-z rotation.
  CHECK(close(E(h, pi / 2, r), Rz(r + h) * Rx(pi / 2), exact));
  // A world-z turn is still available (it is just more roll) ...
  CHECK(close(Rz(eps) * E(h, pi / 2, r), E(h, pi / 2, r + eps), exact));
  // ... but a world-y turn of E(0, π/2, 0) leaves p = π/2: f21 = cos ε < 1, while every
  // E(h', π/2, r') has f21 = 1.
  const mat4 turned = Ry(eps) * E(0, pi / 2, 0);
  CHECK(std::abs(at(turned, 2, 1) - std::cos(eps)) <= exact);
  CHECK(at(E(0.7, pi / 2, -0.3), 2, 1) == 1.0);
}

TEST_CASE("erratum 11: s̄ must be normalised (‖s̄‖ ∈ [√(2/3), 1])") {
  const vec3 r = glm::normalize(vec3(1, 1, 1));
  const vec3 s_bar(0, -r.z, r.y);  // printed: zero, swap, negate; not normalised
  CHECK(std::abs(glm::length(s_bar) - std::sqrt(2.0 / 3.0)) <= exact);
  const vec3 t_bar = glm::cross(r, s_bar);
  // clang-format off: the matrix as the slide prints it
  const mat4 M_printed = from_rows({{
      {r.x, r.y, r.z, 0},
      {s_bar.x, s_bar.y, s_bar.z, 0},
      {t_bar.x, t_bar.y, t_bar.z, 0},
      {0, 0, 0, 1},
  }});
  // clang-format on
  const double alpha = 0.9;
  CHECK_FALSE(is_rotation3(glm::transpose(M_printed) * Rx(alpha) * M_printed, 1e-3));
  CHECK(is_rotation3(R_axis_basis(r, alpha), exact));
  CHECK(close(R_axis_basis(r, alpha), R_goldman(r, alpha), exact));
  // the length range over random axes
  std::mt19937 rng(804);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const vec3 a = glm::normalize(vec3{U(rng), U(rng), U(rng)});
    const vec3 m = glm::abs(a);
    const vec3 sb = (m.x <= m.y && m.x <= m.z) ? vec3(0, -a.z, a.y)
                    : (m.y <= m.z)             ? vec3(-a.z, 0, a.x)
                                               : vec3(-a.y, a.x, 0);
    CHECK(glm::length(sb) >= std::sqrt(2.0 / 3.0) - exact);
    CHECK(glm::length(sb) <= 1 + exact);
    CHECK(close(orthonormal_basis(a).s, glm::normalize(sb), exact));
  }
}

TEST_CASE("erratum 12: q and −q give the same rotation; q⁻¹ gives the inverse one") {
  std::mt19937 rng(805);
  for (int k = 0; k < 20; ++k) {
    const Quat q = random_unit(rng);
    const vec3 p(0.3, 1.0, -2.0);
    CHECK(close(rotate(-q, p), rotate(q, p), exact));
    CHECK(close(rotate(inverse(q), rotate(q, p)), p, exact));
    CHECK(close(to_matrix_unit(inverse(q)), glm::transpose(to_matrix_unit(q)), exact));
  }
  const Quat q = quat_from_axis_angle(vec3(0, 0, 1), 1.0);  // printed: q⁻¹ ≡ q
  CHECK_FALSE(close(rotate(inverse(q), vec3(1, 0, 0)), rotate(q, vec3(1, 0, 0)), 1e-3));
}

TEST_CASE("erratum 13: s = 2/n(q)² makes M^q a rotation for any q; 2/n(q) does not") {
  std::mt19937 rng(806);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    const vec3 axis{U(rng), U(rng), U(rng)};
    const double angle = 0.5 + 2.5 * std::abs(U(rng));         // not near 0: M^q ≠ I
    const Quat q = 1.7 * quat_from_axis_angle(axis, angle);    // n(q) = 1.7
    CHECK_FALSE(is_rotation3(printed_Mq(q, 2 / n(q)), 1e-3));  // printed
    CHECK(is_rotation3(printed_Mq(q, 2 / (n(q) * n(q))), exact));
    CHECK(close(to_matrix(q), to_matrix_unit(normalize(q)), exact));
  }
}

TEST_CASE("erratum 14: tr(M^q) = 4 q_w²/n(q)², the 4×4 trace with m33 = 1") {
  std::mt19937 rng(807);
  for (int k = 0; k < 20; ++k) {
    const Quat q = 0.6 * random_unit(rng);  // n(q) = 0.6
    const mat4 M = to_matrix(q);
    const double n2 = n(q) * n(q);
    CHECK(std::abs(trace(M) - 4 * q.w * q.w / n2) <= exact);
    CHECK(std::abs(trace(M) - 4 * q.w * q.w / n(q)) > 1e-3);  // printed: /n(q)
    // and the 3×3 trace is one less: the 4×4 one is meant
    CHECK(std::abs(trace(upper3x3(M)) - (4 * q.w * q.w / n2 - 1)) <= exact);
  }
}

TEST_CASE("erratum 15: the unit-quaternion matrix has 2, not s, at entry (1, 1)") {
  // The unit form defines no s; the matrix is a rotation only when that entry reads 2.
  std::mt19937 rng(808);
  for (int k = 0; k < 20; ++k) {
    const Quat q = random_unit(rng);
    mat4 printed = printed_Mq(q, 2);
    const double s_undefined = 1.0;  // any value other than 2
    printed[1][1] = 1 - s_undefined * (q.v.x * q.v.x + q.v.z * q.v.z);  // slide (1, 1)
    if (q.v.x * q.v.x + q.v.z * q.v.z > 1e-2) CHECK_FALSE(is_rotation3(printed, 1e-4));
    const mat4 M = to_matrix_unit(q);
    CHECK(std::abs(at(M, 1, 1) - (1 - 2 * (q.v.x * q.v.x + q.v.z * q.v.z))) <= exact);
    CHECK(is_rotation3(M, exact));
  }
}

TEST_CASE("erratum 16: with t = q_w² − q_x² − q_y² − q_z², m_ii = t + 2q_i²") {
  // The printed "t = q − w² − ..." is not a formula; the corrected t makes the
  // diagonal identities hold, and the largest of m00, m11, m22, u names the largest
  // component, as the stable method needs.
  std::mt19937 rng(809);
  for (int k = 0; k < 50; ++k) {
    const Quat q = random_unit(rng);
    const double x = q.v.x, y = q.v.y, z = q.v.z, w = q.w;
    const double t = w * w - x * x - y * y - z * z;
    const mat4 M = to_matrix_unit(q);
    CHECK(std::abs(at(M, 0, 0) - (t + 2 * x * x)) <= exact);
    CHECK(std::abs(at(M, 1, 1) - (t + 2 * y * y)) <= exact);
    CHECK(std::abs(at(M, 2, 2) - (t + 2 * z * z)) <= exact);
    CHECK(std::abs(trace(upper3x3(M)) - (t + 2 * w * w)) <= exact);
    // the t without its first term (−w² − x² − y² − z² = −1) does not
    const double t_misread = -w * w - x * x - y * y - z * z;
    CHECK(std::abs(at(M, 0, 0) - (t_misread + 2 * x * x)) > 1e-6);
  }
}

TEST_CASE("erratum 17: slerp weighs q by sin(φ(1 − t))/sin φ") {
  // Printed: sin(φ(q − t)). Read with q's only scalar, q_w, it misses q at t = 0.
  std::mt19937 rng(810);
  int printed_misses = 0;
  for (int k = 0; k < 20; ++k) {
    const Quat q = random_unit(rng), r0 = random_unit(rng);
    const Quat r = dot(q, r0) < 0 ? -r0 : r0;
    const double phi = std::acos(dot(q, r));
    auto printed = [&](double t) {
      return (std::sin(phi * (q.w - t)) / std::sin(phi)) * q +
             (std::sin(phi * t) / std::sin(phi)) * r;
    };
    if (!close(printed(0.0), q, 1e-6)) ++printed_misses;
    CHECK(close(slerp(q, r, 0.0), q, exact));
    CHECK(close(slerp(q, r, 1.0), r, exact));
    const double t = 0.3;  // the corrected weights, written out
    const Quat written =
        (std::sin(phi * (1 - t)) / std::sin(phi)) * q + (std::sin(phi * t) / std::sin(phi)) * r;
    CHECK(close(slerp(q, r, t), written, 1e-10));
  }
  CHECK(printed_misses == 20);
}

TEST_CASE("erratum 18: e = s·t, and the rotation goes from s to t") {
  std::mt19937 rng(811);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    const vec3 s = glm::normalize(vec3{U(rng), U(rng), U(rng)});
    const vec3 t = glm::normalize(vec3{U(rng), U(rng), U(rng)});
    const double e = glm::dot(s, t);  // corrected: e = s·t (printed: a·t, no a)
    const Quat q{glm::cross(s, t) / std::sqrt(2 * (1 + e)), std::sqrt(2 * (1 + e)) / 2};
    CHECK(close(q, rotation_between(s, t), 1e-10));
    CHECK(close(rotate(q, s), t, 1e-10));
    CHECK(close(transform_direction(R_between(s, t), s), t, 1e-10));  // s → t
  }
}

TEST_CASE("erratum 19: diag(5,5,5,1) ≠ diag(1,1,1,1/5); the points agree after dividing") {
  const mat4 printed_left = S(5, 5, 5), printed_right = S_w(5);
  CHECK(max_abs_diff(printed_left, printed_right) >= 4.0);  // not equal matrices
  const vec3 p(1.0, -2.0, 0.5);
  CHECK(printed_right * point(p) != printed_left * point(p));  // w = 1/5 vs 1
  CHECK(close(transform_point(printed_right, p), transform_point(printed_left, p), exact));
}

TEST_CASE("erratum 20: adj(M)ᵀ flips normals under a mirror; sign(det) fixes it") {
  const mat4 M = E(0.3, 0.5, -0.2) * S(2, 1, -1);  // det < 0
  const vec3 n_in = glm::normalize(vec3(0.2, 0.4, 1.0));
  const vec3 reference = glm::normalize(normal_matrix(M) * n_in);  // (M⁻¹)ᵀ n
  const vec3 printed = glm::normalize(glm::transpose(adjoint(upper3x3(M))) * n_in);
  CHECK(close(printed, -reference, exact));  // points inward
  CHECK(close(glm::normalize(normal_matrix_adjoint(M) * n_in), reference, exact));
}

TEST_CASE("erratum 21: the translation is the last column of a rigid 4×4, not orthogonal") {
  const vec3 t(1, -2, 3);
  const mat4 X = T(t) * E(0.4, -0.2, 0.9);
  CHECK_FALSE(close(glm::transpose(X) * X, mat4(1.0), 1e-3));  // X is not orthogonal
  CHECK(close(translation_of(X), t, exact));
  CHECK(close(translation_of(E(0.4, -0.2, 0.9)), vec3(0), exact));  // the orthogonal R
}
