// test_quaternion.cpp: Kvaterniók (quaternions): algebra, rotation, matrix conversions,
// slerp, squad and the rotation of one vector onto another, against GLM where GLM has
// the same operation. Tolerance 1e-12 for identities on unit quaternions; looser ones
// are explained where they are used.
#include "math/slides.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate
#include <glm/gtc/quaternion.hpp>        // glm::slerp, mat4_cast, quat_cast, angleAxis
#include <glm/gtx/quaternion.hpp>        // glm::rotation, squad, intermediate

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

using namespace slide;
using namespace slide::test;

namespace {

// A random quaternion of any length (components in [−2, 2]).
Quat random_quat(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  const vec3 v{U(rng), U(rng), U(rng)};
  const double w = U(rng);
  return {v, w};
}

// q and −q are one rotation: the distance up to sign.
double sign_free_diff(const Quat& a, const Quat& b) {
  return std::min(max_abs_diff(a, b), max_abs_diff(a, -b));
}

// The angle of the rotation that takes q to r (shortest, in [0, π]).
double angle_between(const Quat& q, const Quat& r) { return rotation_angle(r * inverse(q)); }

}  // namespace

TEST_CASE("Quat product: i² = j² = k² = −1, jk = i, ki = j, ij = k, ji = −k") {
  const Quat i{vec3(1, 0, 0), 0}, j{vec3(0, 1, 0), 0}, k{vec3(0, 0, 1), 0};
  const Quat minus_one{vec3(0), -1};
  CHECK(close(i * i, minus_one, 0.0));
  CHECK(close(j * j, minus_one, 0.0));
  CHECK(close(k * k, minus_one, 0.0));
  CHECK(close(j * k, i, 0.0));
  CHECK(close(k * i, j, 0.0));
  CHECK(close(i * j, k, 0.0));
  CHECK(close(j * i, -k, 0.0));
}

TEST_CASE("Quat product: the vector form equals the slide's i, j, k expansion") {
  std::mt19937 rng(601);  // fixed seed: the same inputs on every run
  for (int n_case = 0; n_case < 50; ++n_case) {
    const Quat q = random_quat(rng), r = random_quat(rng);
    const vec3 a = q.v, b = r.v;
    const Quat expanded{vec3(a.y * b.z - a.z * b.y + r.w * a.x + q.w * b.x,
                             a.z * b.x - a.x * b.z + r.w * a.y + q.w * b.y,
                             a.x * b.y - a.y * b.x + r.w * a.z + q.w * b.z),
                        q.w * r.w - a.x * b.x - a.y * b.y - a.z * b.z};
    CHECK(close(q * r, expanded, exact));
  }
}

TEST_CASE("Quat product: not commutative, q r ≠ r q in general") {
  std::mt19937 rng(602);
  const Quat q = random_unit(rng), r = random_unit(rng);
  CHECK_FALSE(close(q * r, r * q, 1e-3));
}

TEST_CASE("Quat: conjugation rules (q*)* = q, (q + r)* = q* + r*, (q r)* = r* q*") {
  std::mt19937 rng(603);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_quat(rng), r = random_quat(rng);
    CHECK(close(conj(conj(q)), q, 0.0));
    CHECK(close(conj(q + r), conj(q) + conj(r), exact));
    CHECK(close(conj(q * r), conj(r) * conj(q), exact));
  }
}

TEST_CASE("Quat: norm rules n(q*) = n(q), n(q r) = n(q) n(r), n(q)² = q q*") {
  std::mt19937 rng(604);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_quat(rng), r = random_quat(rng);
    CHECK(std::abs(n(conj(q)) - n(q)) <= exact);
    CHECK(std::abs(n(q * r) - n(q) * n(r)) <= 1e-11);
    CHECK(close(q * conj(q), Quat{vec3(0), n(q) * n(q)}, 1e-11));
    CHECK(close(conj(q) * q, Quat{vec3(0), n(q) * n(q)}, 1e-11));
  }
}

TEST_CASE("Quat: linearity and associativity") {
  std::mt19937 rng(605);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  for (int k = 0; k < 30; ++k) {
    const Quat p = random_quat(rng), q = random_quat(rng), r = random_quat(rng);
    const double s = U(rng), t = U(rng);
    CHECK(close(p * (s * q + t * r), s * (p * q) + t * (p * r), 1e-11));
    CHECK(close((s * p + t * q) * r, s * (p * r) + t * (q * r), 1e-11));
    CHECK(close(p * (q * r), (p * q) * r, 1e-11));
  }
}

TEST_CASE("inverse: q q⁻¹ = q⁻¹ q = 1 for any q ≠ 0") {
  std::mt19937 rng(606);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_quat(rng);
    CHECK(close(q * inverse(q), identity_quat(), exact));
    CHECK(close(inverse(q) * q, identity_quat(), exact));
  }
}

TEST_CASE("inverse, normalize, to_matrix, rotate: the zero quaternion is rejected") {
  const Quat zero{vec3(0), 0};
  CHECK_THROWS_AS(inverse(zero), std::domain_error);
  CHECK_THROWS_AS(normalize(zero), std::domain_error);
  CHECK_THROWS_AS(to_matrix(zero), std::domain_error);
  CHECK_THROWS_AS(rotate(zero, vec3(1, 0, 0)), std::domain_error);
  CHECK_THROWS_AS(log_q(zero), std::domain_error);
}

TEST_CASE("quat_from_axis_angle: equals glm::angleAxis; φ is half the angle") {
  std::mt19937 rng(607);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 30; ++k) {
    const vec3 u = glm::normalize(vec3{U(rng), U(rng), U(rng)});
    const double angle = 2 * pi * U(rng);
    const Quat q = quat_from_axis_angle(u, angle);
    CHECK(close(q, from_glm(glm::angleAxis(angle, u)), exact));
    CHECK(close(q, Quat{std::sin(angle / 2) * u, std::cos(angle / 2)}, exact));
    CHECK(std::abs(n(q) - 1) <= exact);  // sin² φ + cos² φ = 1
  }
}

TEST_CASE("quat_from_axis_angle: a zero axis is rejected") {
  CHECK_THROWS_AS(quat_from_axis_angle(vec3(0), 1.0), std::domain_error);
}

TEST_CASE("rotate: q p̂ q⁻¹ turns p by 2φ about u, as Goldman's matrix does") {
  std::mt19937 rng(608);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const vec3 u{U(rng), U(rng), U(rng)}, p{U(rng), U(rng), U(rng)};
    const double angle = pi * U(rng);
    const Quat q = quat_from_axis_angle(u, angle);  // φ = angle/2
    CHECK(close(rotate(q, p), transform_direction(R_goldman(u, angle), p), exact));
  }
}

TEST_CASE("rotate: a non-unit q rotates like its normalisation (q p̂ q⁻¹)") {
  std::mt19937 rng(609);
  const Quat q = random_quat(rng);
  const vec3 p(0.3, -1.2, 2.0);
  CHECK(close(rotate(q, p), rotate(normalize(q), p), exact));
}

TEST_CASE("compose: r (q p̂ q*) r* = (r q) p̂ (r q)*, first q then r") {
  std::mt19937 rng(610);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_unit(rng), r = random_unit(rng);
    const vec3 p(1.0, 2.0, -0.5);
    CHECK(close(rotate(r, rotate(q, p)), rotate(compose(r, q), p), exact));
    CHECK(close(to_matrix_unit(compose(r, q)), to_matrix_unit(r) * to_matrix_unit(q), exact));
  }
}

TEST_CASE("exp_q, log_q: log q = (φ u, 0) for a unit q and exp(log q) = q") {
  std::mt19937 rng(611);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 30; ++k) {
    const vec3 u = glm::normalize(vec3{U(rng), U(rng), U(rng)});
    const double phi = 0.99 * pi * std::abs(U(rng));  // φ ∈ [0, π)
    const Quat q{std::sin(phi) * u, std::cos(phi)};
    CHECK(close(log_q(q), Quat{phi * u, 0.0}, 1e-11));
    CHECK(close(exp_q(log_q(q)), q, exact));
    const Quat any = random_quat(rng);  // the general forms invert each other too
    CHECK(close(exp_q(log_q(any)), any, 1e-11));
  }
  CHECK(close(exp_q(Quat{vec3(0), 0}), identity_quat(), 0.0));
}

TEST_CASE("pow_q: q^t = (sin(φt) u, cos(φt)), q¹ = q, q⁰ = 1, q^a q^b = q^(a+b)") {
  std::mt19937 rng(612);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 30; ++k) {
    const vec3 u = glm::normalize(vec3{U(rng), U(rng), U(rng)});
    const double phi = 0.99 * pi * std::abs(U(rng));
    const Quat q{std::sin(phi) * u, std::cos(phi)};
    const double t = 2 * U(rng), a = U(rng), b = U(rng);
    CHECK(close(pow_q(q, t), Quat{std::sin(phi * t) * u, std::cos(phi * t)}, 1e-11));
    CHECK(close(pow_q(q, 1.0), q, exact));
    CHECK(close(pow_q(q, 0.0), identity_quat(), 0.0));
    CHECK(close(pow_q(q, a) * pow_q(q, b), pow_q(q, a + b), 1e-11));
  }
}

TEST_CASE("log_q, pow_q: a negative real q (axis undefined) is rejected") {
  const Quat minus_one{vec3(0), -1};
  CHECK_THROWS_AS(log_q(minus_one), std::domain_error);
  CHECK_THROWS_AS(pow_q(minus_one, 0.5), std::domain_error);
}

TEST_CASE("to_matrix: s = 2/n(q)² gives the rotation of q for any length") {
  std::mt19937 rng(613);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_quat(rng);
    const mat4 M = to_matrix(q);
    CHECK(close(M, to_matrix_unit(normalize(q)), exact));
    CHECK(is_rigid(M));
  }
}

TEST_CASE("to_matrix_unit: equals glm::mat4_cast and rotates like q p̂ q*") {
  std::mt19937 rng(614);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_unit(rng);
    CHECK(close(to_matrix_unit(q), glm::mat4_cast(to_glm(q)), exact));
    const vec3 p(0.5, -1, 2);
    CHECK(close(transform_direction(to_matrix_unit(q), p), rotate(q, p), exact));
  }
}

TEST_CASE("to_matrix_unit: a non-unit q is rejected") {
  CHECK_THROWS_AS(to_matrix_unit(Quat{vec3(1, 1, 0), 1}), std::domain_error);
}

TEST_CASE("to_matrix: q and −q give one matrix") {
  std::mt19937 rng(615);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_unit(rng);
    CHECK(close(to_matrix_unit(q), to_matrix_unit(-q), 0.0));
  }
}

TEST_CASE("from_matrix_trace: recovers q up to sign away from 180°") {
  std::mt19937 rng(616);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const vec3 axis{U(rng), U(rng), U(rng)};
    const double angle = 0.9 * pi * U(rng);  // q_w ≥ cos(0.45π) ≈ 0.16
    const Quat q = quat_from_axis_angle(axis, angle);
    CHECK(sign_free_diff(from_matrix_trace(to_matrix_unit(q)), q) <= exact);
  }
}

TEST_CASE("from_matrix_stable: recovers q up to sign for every angle, 180° included") {
  std::mt19937 rng(617);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const vec3 axis{U(rng), U(rng), U(rng)};
    const double angle = k < 20 ? pi : pi * U(rng);
    const Quat q = quat_from_axis_angle(axis, angle);
    const Quat back = from_matrix_stable(to_matrix_unit(q));
    CHECK(sign_free_diff(back, q) <= exact);
    CHECK(std::abs(n(back) - 1) <= exact);
  }
}

TEST_CASE("from_matrix_stable: equals glm::quat_cast up to sign") {
  std::mt19937 rng(618);
  for (int k = 0; k < 50; ++k) {
    const mat4 M = to_matrix_unit(random_unit(rng));
    CHECK(sign_free_diff(from_matrix_stable(M), from_glm(glm::quat_cast(M))) <= exact);
  }
}

TEST_CASE("from_matrix near 180°: the trace method loses accuracy, the stable one not") {
  // Rotations by π − 2e-7: q_w = sin(1e-7). tr(M^q) = 4q_w² ≈ 4e-14 carries the
  // rounding of the diagonal (a few 1e-16), so q_w, and every q_i divided by it, is off
  // by about 1 % (1e-2 measured; docs/SLIDE_ERRATA.md saw 0.3 closer to π). The stable
  // method divides by the largest component (≥ 1/2) instead.
  std::mt19937 rng(619);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double worst_trace = 0.0, worst_stable = 0.0;
  for (int k = 0; k < 50; ++k) {
    const vec3 axis{U(rng), U(rng), U(rng)};
    const Quat q = quat_from_axis_angle(axis, pi - 2e-7);
    const mat4 M = to_matrix_unit(q);
    worst_trace = std::max(worst_trace, sign_free_diff(from_matrix_trace(M), q));
    worst_stable = std::max(worst_stable, sign_free_diff(from_matrix_stable(M), q));
  }
  CHECK(worst_stable <= 1e-12);
  CHECK(worst_trace >= 1e-6);  // a million times worse, at least
}

TEST_CASE("from_matrix_trace: exactly 180° (tr = 0) is rejected") {
  const mat4 M = to_matrix_unit(Quat{vec3(0, 0, 1), 0});  // Rz(π)
  CHECK_THROWS_AS(from_matrix_trace(M), std::domain_error);
  CHECK(sign_free_diff(from_matrix_stable(M), Quat{vec3(0, 0, 1), 0}) <= exact);
}

TEST_CASE("from_matrix: a matrix that is not a rotation is rejected") {
  CHECK_THROWS_AS(from_matrix_stable(S(2, 2, 2)), std::domain_error);
  CHECK_THROWS_AS(from_matrix_trace(S(1, 1, -1)), std::domain_error);
  CHECK_THROWS_AS(from_matrix_stable(S_w(2.0)), std::domain_error);  // m33 ≠ 1
}

TEST_CASE("slerp: t = 0 gives q, t = 1 gives r") {
  std::mt19937 rng(620);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_unit(rng), r0 = random_unit(rng);
    const Quat r = dot(q, r0) < 0 ? -r0 : r0;  // on q's side, so the endpoint is r
    CHECK(close(slerp(q, r, 0.0), q, exact));
    CHECK(close(slerp(q, r, 1.0), r, exact));
  }
}

TEST_CASE("slerp: equals glm::slerp (short path)") {
  std::mt19937 rng(621);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Quat q = random_unit(rng), r = random_unit(rng);
    const double t = U(rng);
    CHECK(close(slerp(q, r, t), from_glm(glm::slerp(to_glm(q), to_glm(r), t)), exact));
  }
}

TEST_CASE("slerp: stays unit length along the path") {
  std::mt19937 rng(622);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_unit(rng), r = random_unit(rng);
    for (int i = 0; i <= 10; ++i) CHECK(std::abs(n(slerp(q, r, i / 10.0)) - 1) <= exact);
  }
}

TEST_CASE("slerp: constant angular speed (equal angles between equal steps)") {
  std::mt19937 rng(623);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_unit(rng), r = random_unit(rng);
    const double total = angle_between(q, r);
    Quat previous = q;
    for (int i = 1; i <= 10; ++i) {
      const Quat current = slerp(q, r, i / 10.0);
      CHECK(std::abs(angle_between(previous, current) - total / 10) <= 1e-9);
      previous = current;
    }
  }
}

TEST_CASE("slerp: equal keys give the key, no NaN") {
  std::mt19937 rng(624);
  const Quat q = random_unit(rng);
  for (const double t : {0.0, 0.3, 0.5, 1.0}) CHECK(close(slerp(q, q, t), q, exact));
}

TEST_CASE("slerp: keys 1e-9 apart (φ below the lerp threshold) stay unit and finite") {
  const Quat q = quat_from_axis_angle(vec3(1, 2, 3), 0.5);
  const Quat r = quat_from_axis_angle(vec3(1, 2, 3), 0.5 + 2e-9);
  const Quat middle = slerp(q, r, 0.5);
  CHECK(std::abs(n(middle) - 1) <= exact);
  CHECK(close(middle, quat_from_axis_angle(vec3(1, 2, 3), 0.5 + 1e-9), exact));
}

TEST_CASE("slerp: antipodal keys take the short path") {
  std::mt19937 rng(625);
  for (int k = 0; k < 30; ++k) {
    const Quat q = random_unit(rng), r = random_unit(rng);
    // q and −q are one rotation: the path stays at it.
    for (const double t : {0.25, 0.5, 0.75}) CHECK(sign_free_diff(slerp(q, -q, t), q) <= exact);
    // r and −r give the same path of rotations, at most π away from q.
    const Quat a = slerp(q, r, 0.5), b = slerp(q, -r, 0.5);
    CHECK(sign_free_diff(a, b) <= exact);
    CHECK(std::abs(angle_between(q, a) - angle_between(q, r) / 2) <= 1e-9);
  }
}

TEST_CASE("slerp_formula: no sign flip; r = −q has no unique arc and is rejected") {
  const Quat q = quat_from_axis_angle(vec3(0, 1, 0), 0.4);
  CHECK_THROWS_AS(slerp_formula(q, -q, 0.5), std::domain_error);
  // for q·r < 0 the formula takes the long way round (more than π of rotation)
  const Quat r = -quat_from_axis_angle(vec3(0, 1, 0), 0.8);
  const Quat mid = slerp_formula(q, r, 0.5);
  CHECK(angle_between(q, mid) > 0.5 * pi);
}

TEST_CASE("slerp: non-unit keys are rejected") {
  CHECK_THROWS_AS(slerp(Quat{vec3(0), 2}, identity_quat(), 0.5), std::domain_error);
}

TEST_CASE("slerp_algebraic: (r q⁻¹)^t q equals the slide's software formula") {
  std::mt19937 rng(626);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Quat q = random_unit(rng), r = random_unit(rng);
    const double t = U(rng);
    CHECK(close(slerp_algebraic(q, r, t), slerp_formula(q, r, t), 1e-11));
  }
}

TEST_CASE("slerp_algebraic: r = −q is rejected ((−1)^t has no unique axis)") {
  const Quat q = quat_from_axis_angle(vec3(1, 0, 0), 0.4);
  CHECK_THROWS_AS(slerp_algebraic(q, -q, 0.5), std::domain_error);
}

TEST_CASE("align_signs: consecutive keys get q_i · q_i+1 ≥ 0, same rotations") {
  std::mt19937 rng(627);
  std::vector<Quat> keys;
  for (int k = 0; k < 10; ++k) keys.push_back(random_unit(rng));
  const std::vector<Quat> aligned = align_signs(keys);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    CHECK(sign_free_diff(aligned[i], keys[i]) == 0.0);
    if (i > 0) CHECK(dot(aligned[i - 1], aligned[i]) >= 0);
  }
}

TEST_CASE("squad: passes through its keys at t = 0 and t = 1") {
  std::mt19937 rng(628);
  std::vector<Quat> raw;
  for (int k = 0; k < 6; ++k) raw.push_back(random_unit(rng));
  const std::vector<Quat> q = align_signs(raw);
  for (std::size_t i = 1; i + 2 < q.size(); ++i) {
    const Quat a_i = squad_control(q[i - 1], q[i], q[i + 1]);
    const Quat a_ip1 = squad_control(q[i], q[i + 1], q[i + 2]);
    CHECK(close(squad(q[i], q[i + 1], a_i, a_ip1, 0.0), q[i], exact));
    CHECK(close(squad(q[i], q[i + 1], a_i, a_ip1, 1.0), q[i + 1], exact));
    for (int s = 0; s <= 10; ++s) {
      const Quat mid = squad(q[i], q[i + 1], a_i, a_ip1, s / 10.0);
      CHECK(std::abs(n(mid) - 1) <= exact);
    }
  }
}

TEST_CASE("segment_at: equal shares of the keys, each segment's own t from 0 to 1") {
  struct Case {
    std::size_t keys;
    double along;
    std::size_t i;
    double t;
  };
  for (const Case c :
       {Case{2, 0.0, 0, 0.0}, Case{2, 0.3, 0, 0.3}, Case{2, 1.0, 0, 1.0}, Case{3, 0.25, 0, 0.5},
        Case{3, 0.5, 1, 0.0}, Case{3, 1.0, 1, 1.0}, Case{5, 0.6, 2, 0.4}}) {
    INFO(c.keys << " keys at " << c.along);
    const Segment s = segment_at(c.keys, c.along);
    CHECK(s.i == c.i);
    CHECK(std::abs(s.t - c.t) <= 1e-12);
  }
}

TEST_CASE("squad_control, squad: equal glm::intermediate and glm::squad") {
  std::mt19937 rng(629);
  std::vector<Quat> raw;
  for (int k = 0; k < 4; ++k) raw.push_back(random_unit(rng));
  const std::vector<Quat> q = align_signs(raw);
  const Quat a1 = squad_control(q[0], q[1], q[2]);
  const Quat a2 = squad_control(q[1], q[2], q[3]);
  const glm::dquat g1 = glm::intermediate(to_glm(q[0]), to_glm(q[1]), to_glm(q[2]));
  const glm::dquat g2 = glm::intermediate(to_glm(q[1]), to_glm(q[2]), to_glm(q[3]));
  CHECK(close(a1, from_glm(g1), 1e-10));
  CHECK(close(a2, from_glm(g2), 1e-10));
  for (const double t : {0.1, 0.5, 0.8}) {
    const glm::dquat g = glm::squad(to_glm(q[1]), to_glm(q[2]), g1, g2, t);
    CHECK(close(squad(q[1], q[2], a1, a2, t), from_glm(g), 1e-10));
  }
}

TEST_CASE("squad_control: the signs of the neighbours do not matter") {
  std::mt19937 rng(630);
  const Quat q0 = random_unit(rng), q1 = random_unit(rng), q2 = random_unit(rng);
  const Quat a = squad_control(q0, q1, q2);
  CHECK(close(squad_control(-q0, q1, -q2), a, exact));
}

TEST_CASE("squad: the orientation turns smoothly through a key (C¹)") {
  // One-sided difference quotients on both sides of key q_2 agree to O(step).
  std::mt19937 rng(631);
  std::vector<Quat> raw;
  for (int k = 0; k < 5; ++k) raw.push_back(random_unit(rng));
  const std::vector<Quat> q = align_signs(raw);
  std::vector<Quat> a;
  for (std::size_t i = 1; i + 1 < q.size(); ++i)
    a.push_back(squad_control(q[i - 1], q[i], q[i + 1]));  // a[0] belongs to q[1]
  const double step = 1e-6;
  const Quat before = squad(q[1], q[2], a[0], a[1], 1 - step);  // segment q1 → q2
  const Quat after = squad(q[2], q[3], a[1], a[2], step);       // segment q2 → q3
  const Quat d_left = (1 / step) * (q[2] - before);
  const Quat d_right = (1 / step) * (after - q[2]);
  CHECK(close(d_left, d_right, 1e-4 * std::max(1.0, n(d_left))));
}

TEST_CASE("rotation_between: turns s onto t, unit, equals glm::rotation") {
  std::mt19937 rng(632);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const vec3 s = glm::normalize(vec3{U(rng), U(rng), U(rng)});
    const vec3 t = glm::normalize(vec3{U(rng), U(rng), U(rng)});
    const Quat q = rotation_between(s, t);
    CHECK(std::abs(n(q) - 1) <= exact);
    CHECK(close(rotate(q, s), t, exact));
    CHECK(close(q, from_glm(glm::rotation(s, t)), exact));
    // the axis is s × t: the smallest rotation, by the angle between s and t
    CHECK(std::abs(rotation_angle(q) - std::acos(std::clamp(glm::dot(s, t), -1., 1.))) <= 1e-9);
  }
}

TEST_CASE("rotation_between: non-unit inputs are normalised first") {
  const Quat q = rotation_between(vec3(3, 0, 0), vec3(0, 0, 0.5));
  CHECK(close(rotate(q, vec3(1, 0, 0)), vec3(0, 0, 1), exact));
}

TEST_CASE("rotation_between: parallel vectors give the identity") {
  CHECK(close(rotation_between(vec3(1, 2, 3), vec3(2, 4, 6)), identity_quat(), exact));
}

TEST_CASE("rotation_between: opposite vectors give a finite unit rotation by π") {
  for (const vec3 s : {vec3(1, 0, 0), vec3(0, 0, -1), vec3(1, 2, 3), vec3(-0.3, 0.9, 0.1)}) {
    const vec3 su = glm::normalize(s);
    const Quat q = rotation_between(s, -s);
    CHECK(std::isfinite(q.w));
    CHECK(std::abs(n(q) - 1) <= exact);
    CHECK(close(rotate(q, su), -su, exact));
    CHECK(close(transform_direction(R_between(s, -s), su), -su, exact));
    CHECK(is_rigid(R_between(s, -s)));
  }
}

TEST_CASE("rotation_between: a zero vector is rejected") {
  CHECK_THROWS_AS(rotation_between(vec3(0), vec3(1, 0, 0)), std::domain_error);
  CHECK_THROWS_AS(R_between(vec3(1, 0, 0), vec3(0)), std::domain_error);
}

TEST_CASE("e_between: s·t of unit vectors stays in [−1, 1] where rounding takes it past") {
  // s = (1, 1, 1)/√3 and t = −s: the dot product rounds to −1.0000000000000002, where
  // arccos e and √(1 − e²) are NaN (field report, issue 23). The premise first:
  const vec3 s = glm::normalize(vec3(1, 1, 1));
  REQUIRE(glm::dot(s, -s) < -1.0);
  CHECK(e_between(vec3(1, 1, 1), vec3(-1, -1, -1)) == -1.0);
  CHECK(std::isfinite(std::acos(e_between(vec3(1, 1, 1), vec3(-1, -1, -1)))));
  // The same at +1, and e = cos 2φ elsewhere (here 90°: e = 0 exactly).
  for (const vec3& v : {vec3(1, 1, 1), vec3(0.3, -0.7, 0.2), vec3(1e-300, 1e-300, 0)}) {
    CHECK(std::abs(e_between(v, v)) <= 1.0);
    CHECK(std::abs(e_between(v, -v)) <= 1.0);
  }
  CHECK(e_between(vec3(2, 0, 0), vec3(0, 0, 3)) == 0.0);
}

TEST_CASE("R_between: the printed R(s, t) equals the matrix of rotation_between") {
  std::mt19937 rng(633);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const vec3 s{U(rng), U(rng), U(rng)}, t{U(rng), U(rng), U(rng)};
    const mat4 R = R_between(s, t);
    CHECK(close(R, to_matrix_unit(rotation_between(s, t)), 1e-11));
    CHECK(close(transform_direction(R, glm::normalize(s)), glm::normalize(t), 1e-11));
  }
}

TEST_CASE("to_glm, from_glm: w is the real part; glm::dquat(w, x, y, z) takes w first") {
  const Quat q{vec3(1, 2, 3), 4};
  const glm::dquat g = to_glm(q);
  CHECK(g.x == 1);
  CHECK(g.y == 2);
  CHECK(g.z == 3);
  CHECK(g.w == 4);
  CHECK(g == glm::dquat(4, 1, 2, 3));  // GLM's constructor: w first
  CHECK(close(from_glm(g), q, 0.0));
}
