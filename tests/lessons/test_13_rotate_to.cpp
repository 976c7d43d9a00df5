// 13_rotate_to: the JSON's s, t, e, u, q and R are the slide's rotation of s onto t,
// checked against slides.hpp, GLM's glm::rotation and the identities R s = t, RᵀR = I,
// det R = 1, R = M^q; near-opposite and opposite s, t; bad vectors exit 2.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <glm/gtx/quaternion.hpp>  // glm::rotation, glm::mat4_cast

#include <cmath>

using namespace hg::test;
using slide::Quat;

namespace {

// R s = t, R a rotation (RᵀR = I, det 1) and the matrix of the unit quaternion q.
void check_rotation(const hg::json::Value& values, double tol) {
  const glm::dvec3 s = vec3(values.at("s")), t = vec3(values.at("t"));
  const slide::mat4 R = hg::json::to_mat4(values.at("R"));
  const Quat q = quat(values.at("q"));
  CHECK(glm::length(s) == doctest::Approx(1.0).epsilon(1e-15));  // normalised
  CHECK(glm::length(t) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(slide::test::close(slide::transform_direction(R, s), t, tol));
  CHECK(slide::test::close(glm::transpose(R) * R, slide::mat4(1.0), tol));
  CHECK(slide::det4(R) == doctest::Approx(1.0).epsilon(tol));
  CHECK(slide::n(q) == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(slide::test::close(slide::to_matrix_unit(q), R, tol));  // R(s, t) = M^q
  CHECK(slide::test::close(slide::rotate(q, s), t, tol));       // q s q⁻¹ = t
  CHECK(values.at("error").get<double>() <= tol);               // |R s − t| as reported
}

}  // namespace

TEST_CASE("13_rotate_to: every frame's s, t, e, u, q, R; t runs along the arc") {
  TempDir dir;
  // The defaults --s 1,0.1,0.5 --t -0.3,1,0.15, over three frames.
  const hg::json::Value doc = lesson_json("13_rotate_to", dir, {"--frames", "3"});
  const glm::dvec3 s = glm::normalize(glm::dvec3(1, 0.1, 0.5));
  const glm::dvec3 t_end = glm::normalize(glm::dvec3(-0.3, 1, 0.15));
  const double angle_end = glm::degrees(std::acos(glm::dot(s, t_end)));
  for (int k = 0; k < 3; ++k) {
    const hg::json::Value& values = doc.at("frames").at(k).at("values");
    INFO("frame " << k);
    check_rotation(values, 1e-14);
    const glm::dvec3 t = vec3(values.at("t"));
    CHECK(slide::test::close(vec3(values.at("s")), s, 1e-15));
    // The animation: t turned by k/2 of the whole angle θ = 2φ, on the arc from s to --t;
    // phi is the slide's φ, half of it (as in lesson 11).
    CHECK(values.at("phi").get<double>() == values.at("theta").get<double>() / 2);
    CHECK(values.at("theta").get<double>() == doctest::Approx(angle_end * k / 2));
    CHECK(glm::dot(t, glm::cross(s, t_end)) == doctest::Approx(0.0).epsilon(1e-14));
    if (k == 2) CHECK(slide::test::close(t, t_end, 1e-15));
    // The slide's quantities: e = s·t, v = s × t, u = v/‖v‖ (k = 0: t = s, u = fallback).
    CHECK(values.at("e").get<double>() == doctest::Approx(glm::dot(s, t)).epsilon(1e-15));
    CHECK(slide::test::close(vec3(values.at("v")), glm::cross(s, t), 1e-15));
    if (k > 0)
      CHECK(slide::test::close(vec3(values.at("u")), glm::normalize(glm::cross(s, t)), 1e-12));
    // slides.hpp and GLM agree on q and R.
    const Quat q = quat(values.at("q"));
    CHECK(slide::test::close(q, slide::rotation_between(s, t), 1e-15));
    CHECK(slide::test::close(q, slide::from_glm(glm::rotation(s, t)), 1e-14));
    CHECK(slide::test::close(hg::json::to_mat4(values.at("R")), slide::R_between(s, t), 1e-15));
    CHECK(slide::test::close(hg::json::to_mat4(values.at("R")),
                             glm::mat4_cast(glm::rotation(s, t)), 1e-14));
  }
}

TEST_CASE("13_rotate_to: nearly opposite s and t: exact, where the printed 1 + e is not") {
  TempDir dir;
  const hg::json::Value values =
      lesson_json("13_rotate_to", dir, {"--s", "1,0,0", "--t", "-1,3e-7,0"})
          .at("frames")
          .at(0)
          .at("values");
  check_rotation(values, 1e-14);
  CHECK_FALSE(values.at("opposite").get<bool>());
  CHECK(slide::test::close(vec3(values.at("u")), {0, 0, 1}, 1e-12));  // s × t ∥ +z
  // The printed formula's q, with 1 + e taken from e ≈ −1 + 4.5e-14, is off by far more.
  CHECK(values.at("error_printed").get<double>() > 1e-6);
}

TEST_CASE("13_rotate_to: s, t 180 degrees less 1.5e-8 apart: 1 + s·t = 0, still exact") {
  TempDir dir;
  const hg::json::Value values =
      lesson_json("13_rotate_to", dir, {"--s", "1,0,0", "--t", "-1,1.5e-8,0"})
          .at("frames")
          .at(0)
          .at("values");
  check_rotation(values, 1e-14);
  CHECK_FALSE(values.at("opposite").get<bool>());  // ‖s + t‖ = 1.5e-8: no fallback
  CHECK(values.at("e").get<double>() == -1.0);     // 1 + e rounds to 0: the printed q is 0/0
  CHECK(values.at("error_printed").is_null());
}

TEST_CASE("13_rotate_to: opposite s and t turn by 180 degrees about the fallback axis") {
  TempDir dir;
  const hg::json::Value values =
      lesson_json("13_rotate_to", dir, {"--s", "0,1,0", "--t", "0,-2,0"})
          .at("frames")
          .at(0)
          .at("values");
  check_rotation(values, 1e-15);
  CHECK(values.at("opposite").get<bool>());
  CHECK(values.at("e").get<double>() == -1.0);
  CHECK(values.at("theta").get<double>() == doctest::Approx(180.0));
  // Expected: u = s̄/‖s̄‖ of the stable basis (slides.hpp), perpendicular to s; q = (u, 0);
  // R = 2uuᵀ − I.
  const glm::dvec3 u = slide::orthonormal_basis({0, 1, 0}).s;
  CHECK(slide::test::close(vec3(values.at("u")), u, 0));
  CHECK(glm::dot(u, glm::dvec3(0, 1, 0)) == 0.0);
  CHECK(slide::test::close(quat(values.at("q")), Quat{u, 0.0}, 1e-15));
  CHECK(slide::test::close(hg::json::to_mat4(values.at("R")),
                           slide::to_mat4(2.0 * glm::outerProduct(u, u) - slide::mat3(1.0)),
                           1e-15));
  CHECK(values.at("error_printed").is_null());  // 0/0: the printed formula has no value
}

TEST_CASE("13_rotate_to: t along s is no rotation: q = 1, R = I") {
  TempDir dir;
  const hg::json::Value values =
      lesson_json("13_rotate_to", dir, {"--s", "1,1,1", "--t", "2,2,2"})
          .at("frames")
          .at(0)
          .at("values");
  check_rotation(values, 1e-15);
  CHECK(slide::test::close(quat(values.at("q")), slide::identity_quat(), 1e-15));
  CHECK(values.at("theta").get<double>() == 0.0);
}

TEST_CASE("13_rotate_to: a zero or too long vector exits 2") {
  CHECK(check_rejected("13_rotate_to", {"--s", "0,0,0"}, 2)
            .err.find("--s: \"0,0,0\" has no direction (") != std::string::npos);
  check_rejected("13_rotate_to", {"--t", "0,20,0"}, 2);
}

TEST_CASE("13_rotate_to: vectors however short have their directions (issue 23)") {
  const hg::json::Value& values =
      still("13_rotate_to", {"--s", "1e-300,0,0", "--t", "0,1e-300,0"}).at("values");
  CHECK(vec3(values.at("s")) == glm::dvec3(1, 0, 0));
  CHECK(vec3(values.at("t")) == glm::dvec3(0, 1, 0));
  check_rotation(values, 1e-15);
}

TEST_CASE("13_rotate_to: e = s·t stays in [-1, 1] where rounding takes it past -1") {
  // Field report (issue 23): s = (1, 1, 1)/√3, t = −s gave e = −1.0000000000000002, where
  // arccos e and √(1 − e²) have no value. The premise, that the dot product rounds past −1:
  const glm::dvec3 s = glm::normalize(glm::dvec3(1, 1, 1));
  REQUIRE(glm::dot(s, -s) < -1.0);
  const hg::json::Value& values =
      still("13_rotate_to", {"--s", "1,1,1", "--t", "-1,-1,-1"}).at("values");
  const double e = values.at("e").get<double>();
  CHECK(e == -1.0);
  CHECK(std::isfinite(std::acos(e)));
  CHECK(values.at("theta").get<double>() == doctest::Approx(180.0));
  CHECK(values.at("opposite").get<bool>());
}
