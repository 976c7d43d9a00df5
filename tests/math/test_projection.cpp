// test_projection.cpp: Vetítés (projection): P_O, P_o and its inverse, the simple
// perspective P_p onto z = −d, the frustum matrix (signed planes and positive distances),
// field of view, symmetric and stereo frusta, viewport and depth range.
// Tolerance 1e-12 for identities on O(1) entries; 1e-10 where planes up to 100 enter.
#include "math/slides.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>  // glm::ortho, frustum, perspective, project

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

using namespace slide;
using namespace slide::test;

namespace {

// A random view box with the slides' signed planes: l < r, b < t, 0 > n > f.
struct Box {
  double l, r, b, t, n, f;
};

Box random_box(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(0.1, 3.0);
  const double l = -U(rng), r = U(rng), b = -U(rng), t = U(rng);
  const double n = -U(rng);
  const double f = n - 10 * U(rng);
  return {l, r, b, t, n, f};
}

vec3 ndc(const mat4& P, const vec3& p) { return vec3(homogeneous_divide(P * point(p))); }

}  // namespace

TEST_CASE("P_O: drops z and keeps x, y") {
  CHECK(close(transform_point(P_O(), vec3(1, 2, 3)), vec3(1, 2, 0), 0.0));
}

TEST_CASE("P_O: singular, |P_O| = 0, so the inverse is rejected") {
  CHECK(det4(P_O()) == 0.0);
  CHECK_THROWS_AS(inverse_adjoint(P_O()), std::domain_error);
}

TEST_CASE("P_o: maps (l, b, n) to (−1, −1, −1) and (r, t, f) to (1, 1, 1)") {
  std::mt19937 rng(301);  // fixed seed: the same inputs on every run
  for (int k = 0; k < 30; ++k) {
    const Box v = random_box(rng);
    const mat4 P = P_o(v.l, v.r, v.b, v.t, v.n, v.f);
    CHECK(close(transform_point(P, vec3(v.l, v.b, v.n)), vec3(-1, -1, -1), exact));
    CHECK(close(transform_point(P, vec3(v.r, v.t, v.f)), vec3(1, 1, 1), exact));
  }
}

TEST_CASE("P_o: equals the factored form S(s) T(t)") {
  std::mt19937 rng(302);
  const Box v = random_box(rng);
  const mat4 factored = S(2 / (v.r - v.l), 2 / (v.t - v.b), 2 / (v.f - v.n)) *
                        T(-(v.r + v.l) / 2, -(v.t + v.b) / 2, -(v.f + v.n) / 2);
  CHECK(close(P_o(v.l, v.r, v.b, v.t, v.n, v.f), factored, exact));
}

TEST_CASE("P_o_inverse: P_o P_o⁻¹ = I") {
  std::mt19937 rng(303);
  for (int k = 0; k < 30; ++k) {
    const Box v = random_box(rng);
    const mat4 P = P_o(v.l, v.r, v.b, v.t, v.n, v.f);
    const mat4 P_inv = P_o_inverse(v.l, v.r, v.b, v.t, v.n, v.f);
    CHECK(close(P * P_inv, mat4(1.0), exact));
    CHECK(close(P_inv * P, mat4(1.0), exact));
  }
}

TEST_CASE("P_o_inverse: the printed T(−t) negates P_o's translation, not the top plane") {
  // Not in docs/SLIDE_ERRATA.md: read with t the top plane, T(−t) is wrong.
  const double l = -1, r = 3, b = -2, t = 1, n = -1, f = -9;
  const mat4 misread = T(0, -t, 0) * S((r - l) / 2, (t - b) / 2, (f - n) / 2);
  const mat4 P = P_o(l, r, b, t, n, f);
  CHECK_FALSE(close(P * misread, mat4(1.0), 1e-3));
  const vec3 t_of_P_o(-(r + l) / 2, -(t + b) / 2, -(f + n) / 2);  // P_o = S(s) T(t)
  const mat4 as_meant = T(-t_of_P_o) * S((r - l) / 2, (t - b) / 2, (f - n) / 2);
  CHECK(close(P * as_meant, mat4(1.0), exact));
}

TEST_CASE("P_o: glm::ortho(l, r, b, t, N, F) = P_o(l, r, b, t, −N, −F)") {
  std::mt19937 rng(304);
  for (int k = 0; k < 30; ++k) {
    const Box v = random_box(rng);
    const double N = -v.n, F = -v.f;  // positive distances
    CHECK(
        close(glm::ortho(v.l, v.r, v.b, v.t, N, F), P_o(v.l, v.r, v.b, v.t, v.n, v.f), exact));
  }
}

TEST_CASE("P_o: a degenerate box (r = l, t = b, f = n) is rejected") {
  CHECK_THROWS_AS(P_o(1, 1, -1, 1, -1, -2), std::domain_error);
  CHECK_THROWS_AS(P_o(-1, 1, 2, 2, -1, -2), std::domain_error);
  CHECK_THROWS_AS(P_o(-1, 1, -1, 1, -3, -3), std::domain_error);
  CHECK_THROWS_AS(P_o_inverse(1, 1, -1, 1, -1, -2), std::domain_error);
}

TEST_CASE("P_simple: q = (−d p_x/p_z, −d p_y/p_z, −d) after the divide") {
  std::mt19937 rng(305);
  std::uniform_real_distribution<double> U(-5.0, 5.0), D(0.1, 4.0);
  for (int k = 0; k < 30; ++k) {
    const double d = D(rng);
    const vec3 p{U(rng), U(rng), -D(rng)};
    const vec4 clip = P_simple(d) * point(p);
    CHECK(close(clip, vec4(p, -p.z / d), exact));  // slide: (p_x, p_y, p_z, −p_z/d)
    const vec3 q(-d * p.x / p.z, -d * p.y / p.z, -d);
    CHECK(close(vec3(homogeneous_divide(clip)), q, exact));
  }
}

TEST_CASE("P_simple: d ≤ 0 is rejected") {
  CHECK_THROWS_AS(P_simple(0.0), std::domain_error);
  CHECK_THROWS_AS(P_simple(-1.0), std::domain_error);
}

TEST_CASE("P_p: z = n maps to −1 and z = f to +1, with w > 0") {
  std::mt19937 rng(306);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < 30; ++k) {
    const Box v = random_box(rng);
    const mat4 P = minus_P_p(v.l, v.r, v.b, v.t, v.n, v.f);
    for (const double z : {v.n, v.f}) {
      const vec4 clip = P * vec4{U(rng), U(rng), z, 1.0};
      CHECK(clip.w > 0);
      CHECK(std::abs(clip.z / clip.w - (z == v.n ? -1.0 : 1.0)) <= 1e-10);
    }
  }
}

TEST_CASE("P_p: the near rectangle (l, b, n)–(r, t, n) maps to x, y = ±1") {
  std::mt19937 rng(307);
  for (int k = 0; k < 30; ++k) {
    const Box v = random_box(rng);
    const mat4 P = minus_P_p(v.l, v.r, v.b, v.t, v.n, v.f);
    CHECK(close(ndc(P, vec3(v.l, v.b, v.n)), vec3(-1, -1, -1), 1e-10));
    CHECK(close(ndc(P, vec3(v.r, v.t, v.n)), vec3(1, 1, -1), 1e-10));
    // the far corners lie on the same rays, scaled by f/n
    const double k_far = v.f / v.n;
    CHECK(close(ndc(P, k_far * vec3(v.r, v.b, v.n)), vec3(1, -1, 1), 1e-10));
  }
}

TEST_CASE("P_p: points inside the frustum pass the clip test −w ≤ x, y, z ≤ w") {
  std::mt19937 rng(308);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const Box v = random_box(rng);
  const mat4 P = minus_P_p(v.l, v.r, v.b, v.t, v.n, v.f);
  for (int k = 0; k < 100; ++k) {
    const double z = v.n + (v.f - v.n) * U(rng);
    const double x = (v.l + (v.r - v.l) * U(rng)) * z / v.n;
    const double y = (v.b + (v.t - v.b) * U(rng)) * z / v.n;
    const vec4 c = P * vec4(x, y, z, 1);
    CHECK((std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && std::abs(c.z) <= c.w));
  }
}

TEST_CASE("P_p: signed planes must satisfy 0 > n and 0 > f") {
  CHECK_THROWS_AS(minus_P_p(-1, 1, -1, 1, 1, 10), std::domain_error);
  CHECK_THROWS_AS(minus_P_p(-1, 1, -1, 1, -1, -1), std::domain_error);
  CHECK_THROWS_AS(minus_P_p(-1, -1, -1, 1, -1, -10), std::domain_error);
}

TEST_CASE("P_p_gl: equals glm::frustum, symmetric and asymmetric") {
  std::mt19937 rng(309);
  for (int k = 0; k < 30; ++k) {
    const Box v = random_box(rng);  // asymmetric in general
    const double N = -v.n, F = -v.f;
    CHECK(
        close(P_p_gl(v.l, v.r, v.b, v.t, N, F), glm::frustum(v.l, v.r, v.b, v.t, N, F), exact));
    CHECK(close(P_p_gl(-v.r, v.r, -v.t, v.t, N, F), glm::frustum(-v.r, v.r, -v.t, v.t, N, F),
                exact));
  }
}

TEST_CASE("P_p_gl: P_p_gl(l, r, b, t, N, F) = minus_P_p(l, r, b, t, −N, −F)") {
  std::mt19937 rng(310);
  for (int k = 0; k < 30; ++k) {
    const Box v = random_box(rng);
    CHECK(close(P_p_gl(v.l, v.r, v.b, v.t, -v.n, -v.f), minus_P_p(v.l, v.r, v.b, v.t, v.n, v.f),
                exact));
  }
}

TEST_CASE("P_p_gl: distances must be positive") {
  CHECK_THROWS_AS(P_p_gl(-1, 1, -1, 1, -1, -10), std::domain_error);
  CHECK_THROWS_AS(P_p_gl(-1, 1, -1, 1, 0, 10), std::domain_error);
  CHECK_THROWS_AS(P_p_gl(-1, 1, -1, 1, 2, 2), std::domain_error);
}

TEST_CASE("perspective: glm::perspective is the frustum with t = N tan(fovy/2)") {
  for (const double fovy : {0.3, 1.0, 2.5})
    for (const double aspect : {0.5, 1.0, 16.0 / 9.0}) {
      const double N = 0.25, F = 80.0;
      const Frustum fr = frustum_from_fovy(fovy, aspect, N);
      CHECK(std::abs(fr.t - N * std::tan(fovy / 2)) <= exact);
      CHECK(close(P_p_gl(fr.l, fr.r, fr.b, fr.t, N, F), glm::perspective(fovy, aspect, N, F),
                  exact));
    }
}

TEST_CASE("fov: φ = 2 arctan(w/(2d)) and gives back frustum_from_fovy's angle") {
  CHECK(std::abs(fov(2.0, 1.0) - pi / 2) <= exact);  // w = 2d: a right angle
  const double fovy = 1.1, N = 0.5;
  const Frustum fr = frustum_from_fovy(fovy, 1.5, N);
  CHECK(std::abs(fov(fr.t - fr.b, N) - fovy) <= exact);
}

TEST_CASE("fov, frustum_from_fovy: bad arguments are rejected") {
  CHECK_THROWS_AS(fov(1.0, 0.0), std::domain_error);
  CHECK_THROWS_AS(frustum_from_fovy(0.0, 1.0, 1.0), std::domain_error);
  CHECK_THROWS_AS(frustum_from_fovy(pi, 1.0, 1.0), std::domain_error);
  CHECK_THROWS_AS(frustum_from_fovy(1.0, 0.0, 1.0), std::domain_error);
  CHECK_THROWS_AS(frustum_from_fovy(1.0, 1.0, -1.0), std::domain_error);
}

TEST_CASE("stereo_frustum: no eye offset gives the symmetric frustum") {
  const Frustum a = stereo_frustum(1.0, 1.5, 0.1, 5.0, 0.0);
  const Frustum b = frustum_from_fovy(1.0, 1.5, 0.1);
  CHECK(std::abs(a.l - b.l) <= exact);
  CHECK(std::abs(a.r - b.r) <= exact);
  CHECK(std::abs(a.b - b.b) <= exact);
  CHECK(std::abs(a.t - b.t) <= exact);
}

TEST_CASE("stereo_frustum: both eyes frame the same rectangle at the convergence plane") {
  const double fovy = 0.9, aspect = 1.6, N = 0.1, C = 4.0, half_ipd = 0.032;
  const double a = aspect * C * std::tan(fovy / 2);  // screen half-width
  for (const double e : {-half_ipd, half_ipd}) {
    const Frustum fr = stereo_frustum(fovy, aspect, N, C, e);
    CHECK(fr.r != -fr.l);  // asymmetric
    // Edges through the near plane, extended to z = −C, in world x (eye at x = e):
    CHECK(std::abs(e + fr.l * C / N - (-a)) <= exact);
    CHECK(std::abs(e + fr.r * C / N - a) <= exact);
  }
}

TEST_CASE("viewport: NDC corners go to window corners, depth to [n_d, f_d]") {
  const double x = 10, y = 20, w = 640, h = 480;
  CHECK(close(ndc_to_window(vec3(-1, -1, -1), x, y, w, h), vec3(x, y, 0), exact));
  CHECK(close(ndc_to_window(vec3(1, 1, 1), x, y, w, h), vec3(x + w, y + h, 1), exact));
  CHECK(std::abs(depth_range(0.0, 0.25, 0.75) - 0.5) <= exact);
  CHECK(std::abs(depth_range(-1.0, 0.25, 0.75) - 0.25) <= exact);
}

TEST_CASE("viewport: the 4×4 matrix equals ndc_to_window") {
  std::mt19937 rng(311);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const mat4 V = viewport(5, 7, 300, 200, 0.1, 0.9);
  for (int k = 0; k < 20; ++k) {
    const vec3 p{U(rng), U(rng), U(rng)};
    CHECK(close(transform_point(V, p), ndc_to_window(p, 5, 7, 300, 200, 0.1, 0.9), 1e-10));
  }
}

TEST_CASE("viewport: P, divide and window mapping equal glm::project") {
  const glm::dvec4 vp(0, 0, 1280, 720);
  const mat4 P = glm::perspective(1.0, 1280.0 / 720.0, 0.1, 100.0);
  const vec3 p(0.3, -0.2, -4.0);
  const vec3 expected = glm::project(p, mat4(1.0), P, vp);  // depth range [0, 1]
  const vec3 window = ndc_to_window(transform_point(P, p), 0, 0, 1280, 720);
  CHECK(close(window, expected, 1e-9));
}

TEST_CASE("viewport: w ≤ 0 or h ≤ 0 is rejected") {
  CHECK_THROWS_AS(viewport(0, 0, 0, 10), std::domain_error);
  CHECK_THROWS_AS(ndc_to_window(vec3(0), 0, 0, 10, -1), std::domain_error);
}

TEST_CASE("view_volume: V⁻¹ P⁻¹ takes the NDC cube's corners to the frustum's in world space") {
  // A camera at e looking down its −z: the near corner (−1, −1, −1) is (l, b, −N) in eye
  // space, the far corner (1, 1, 1) is (r, t, −N)·F/N, each then moved by V⁻¹ = T(e).
  const double l = -0.4, r = 0.6, b = -0.3, t = 0.5, N = 1.0, F = 8.0;
  const vec3 e(1, 2, 3);
  const mat4 V = T(-e), P = minus_P_p(l, r, b, t, -N, -F);
  const mat4 to_world = view_volume(V, P);
  CHECK(close(transform_point(to_world, {-1, -1, -1}), e + vec3(l, b, -N), 1e-12));
  CHECK(close(transform_point(to_world, {1, 1, 1}), e + vec3(r, t, -N) * (F / N), 1e-10));
  CHECK_THROWS_AS(view_volume(S(2, 1, 1), P), std::domain_error);  // V not rigid
}
