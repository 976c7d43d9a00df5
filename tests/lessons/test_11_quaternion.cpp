// 11_quaternion: the JSON's q, q_inv, p_rotated and M_q are the slide's unit quaternion,
// its inverse, q p q⁻¹ and M^q, checked against slides.hpp and GLM; −q turns alike, q⁻¹
// turns back, φ grows over the animation; a zero axis and a too large angle exit 2.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>  // glm::rotate(M, φ, u): Goldman's matrix
#include <glm/gtx/quaternion.hpp>        // glm::angleAxis, glm::mat4_cast, glm::rotate(q, v)

#include <cmath>

using namespace hg::test;
using slide::Quat;

namespace {

// Every identity of one frame, for the axis and the vector p given on the command line.
// `phi_degrees` is --phi, the full turn θ = 2φ: the JSON names it theta, and phi is the
// slide's φ = θ/2 (issue 22: one convention with lesson 13).
void check_frame(const hg::json::Value& values, glm::dvec3 axis, double phi_degrees,
                 glm::dvec3 p) {
  const double phi = glm::radians(phi_degrees);
  const glm::dvec3 u = glm::normalize(axis);
  INFO("phi = " << phi_degrees);
  CHECK(values.at("theta").get<double>() == doctest::Approx(phi_degrees).epsilon(1e-12));
  CHECK(values.at("phi").get<double>() == doctest::Approx(phi_degrees / 2).epsilon(1e-12));
  const Quat q = quat(values.at("q"));
  // The slide's q = (sin φ u, cos φ) with φ = θ/2; GLM's angleAxis(θ, u) is the same.
  CHECK(slide::test::close(q, slide::quat_from_axis_angle(axis, phi), 1e-15));
  CHECK(slide::test::close(q, slide::from_glm(glm::angleAxis(phi, u)), 1e-15));
  CHECK(slide::n(q) == doctest::Approx(1.0).epsilon(1e-15));
  // q⁻¹ = q* for a unit q; glm::inverse agrees.
  const Quat q_inv = quat(values.at("q_inv"));
  CHECK(slide::test::close(q_inv, slide::conj(q), 1e-15));
  CHECK(slide::test::close(q_inv, slide::from_glm(glm::inverse(slide::to_glm(q))), 1e-15));
  CHECK(slide::test::close(vec3(values.at("p")), p, 0));
  // p′ = q p q⁻¹: glm::rotate(q, p) and Goldman's matrix (glm::rotate(φ, u)) agree.
  const glm::dvec3 p_rotated = vec3(values.at("p_rotated"));
  CHECK(slide::test::close(p_rotated, glm::rotate(slide::to_glm(q), p), 1e-14));
  CHECK(slide::test::close(
      p_rotated, slide::transform_direction(glm::rotate(slide::mat4(1.0), phi, u), p), 1e-14));
  // −q turns p alike (erratum 12); q⁻¹ turns it back.
  CHECK(slide::test::close(vec3(values.at("p_rotated_minus_q")), p_rotated, 1e-14));
  CHECK(slide::test::close(vec3(values.at("p_back")), p, 1e-14));
  // M^q: GLM's mat4_cast, the general form with s = 2/n(q)² (erratum 13) for 2q, a
  // rotation (det 1, tr = 1 + 2 cos φ of the 3×3), and M^q p = p′.
  const slide::mat4 M_q = hg::json::to_mat4(values.at("M_q"));
  CHECK(slide::test::close(M_q, glm::mat4_cast(slide::to_glm(q)), 1e-15));
  CHECK(slide::test::close(M_q, slide::to_matrix(2.0 * q), 1e-15));
  CHECK(slide::det4(M_q) == doctest::Approx(1.0).epsilon(1e-14));
  CHECK(slide::trace(slide::upper3x3(M_q)) == doctest::Approx(1 + 2 * std::cos(phi)));
  CHECK(slide::test::close(vec3(values.at("M_q_p")), p_rotated, 1e-14));
}

}  // namespace

TEST_CASE("11_quaternion: every frame's q, q_inv, p_rotated, M_q are the slide's; φ grows") {
  TempDir dir;
  // The defaults: --axis 0.25,1,0.35 --phi 120 --p 1.2,-0.2,1, over three frames.
  const hg::json::Value doc = lesson_json("11_quaternion", dir, {"--frames", "3"});
  for (int k = 0; k < 3; ++k)  // φ = k/2 · 120°: the middle frame turns by 60°
    check_frame(doc.at("frames").at(k).at("values"), {0.25, 1, 0.35}, 60.0 * k,
                {1.2, -0.2, 1.0});
}

TEST_CASE("11_quaternion: other axes, angles and vectors") {
  struct Case {
    glm::dvec3 axis;
    double phi;
    glm::dvec3 p;
  };
  for (const Case& c :
       {Case{{-1, 2, -3}, -250, {0.5, -2, 1}}, Case{{1, 0, 0}, 700, {0, 0, 3}},
        Case{{0, 1e-30, 0}, 90, {1, 0, 0}}}) {  // a short axis is one (issue 23)
    TempDir dir;
    const auto text = [](glm::dvec3 v) {
      return slide::test::number(v.x) + "," + slide::test::number(v.y) + "," +
             slide::test::number(v.z);
    };
    const hg::json::Value values =
        lesson_json("11_quaternion", dir,
                    {"--axis", text(c.axis), "--phi", slide::test::number(c.phi), "--p",
                     text(c.p), "--lang", "hu"})
            .at("frames")
            .at(0)
            .at("values");
    check_frame(values, c.axis, c.phi, c.p);
  }
}

TEST_CASE("11_quaternion: 90 degrees about z turns x into y: M^q = Rz(90)") {
  TempDir dir;
  const hg::json::Value values =
      lesson_json("11_quaternion", dir, {"--axis", "0,0,2", "--phi", "90", "--p", "1,0,0"})
          .at("frames")
          .at(0)
          .at("values");
  // Expected: q = (sin 45° (0, 0, 1), cos 45°), the slide's Rz(φ) and Rz(90°) e_x = e_y.
  const double h = std::sqrt(0.5);
  CHECK(slide::test::close(quat(values.at("q")), Quat{{0, 0, h}, h}, 1e-15));
  CHECK(slide::test::close(hg::json::to_mat4(values.at("M_q")),
                           slide::Rz(glm::half_pi<double>()), 1e-15));
  CHECK(slide::test::close(vec3(values.at("p_rotated")), {0, 1, 0}, 1e-15));
}

TEST_CASE("11_quaternion: a full turn is q = -1, the same rotation as 1: M^q = I") {
  TempDir dir;
  const hg::json::Value values =
      lesson_json("11_quaternion", dir, {"--phi", "360"}).at("frames").at(0).at("values");
  // Expected: q = (sin 180° u, cos 180°) = (0, −1) = −î, and M^(−î) = M^î = I.
  CHECK(slide::test::close(quat(values.at("q")), -slide::identity_quat(), 1e-15));
  CHECK(slide::test::close(hg::json::to_mat4(values.at("M_q")), slide::mat4(1.0), 1e-15));
  CHECK(slide::test::close(vec3(values.at("p_rotated")), {1.2, -0.2, 1.0}, 1e-14));
}

TEST_CASE("11_quaternion: a zero axis and an angle out of range exit 2") {
  CHECK(check_rejected("11_quaternion", {"--axis", "0,0,0"}, 2)
            .err.find("--axis: \"0,0,0\" has no direction (") != std::string::npos);
  check_rejected("11_quaternion", {"--phi", "800"}, 2);
}
