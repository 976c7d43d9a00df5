// 02_rotation: the JSON's R is the slide's Rx, Ry or Rz(φ) and glm::rotate's, with
// R⁻¹ = Rᵀ, |R| = 1 and tr = 1 + 2 cos φ of the 3×3; X = T(p) R T(−p) keeps p fixed and is
// R when p is the origin; φ runs from 0 to --phi along the animation.
#include "../support/lesson.hpp"
#include "../support/panel.hpp"  // captioned
#include "draw/camera.hpp"       // hg::corners
#include "math/slides.hpp"

#include <glm/gtc/matrix_transform.hpp>  // glm::rotate, glm::translate: the references

#include <cmath>

using namespace hg::test;

TEST_CASE("02_rotation: R is Rx(φ) at every frame; R⁻¹ = Rᵀ, det 1, trace 1 + 2 cos φ") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("02_rotation", dir, {"--axis", "x", "--phi", "30", "--frames", "3"});
  for (size_t k = 0; k < 3; ++k) {
    const hg::json::Value& frame = doc.at("frames").at(k);
    const double phi = glm::radians(15.0 * double(k));  // frame k of 3: φ = k/2 · 30°
    INFO("frame " << k);
    CHECK(frame.at("values").at("phi").get<double>() == doctest::Approx(15.0 * double(k)));
    const glm::dmat4 R = value(frame, "R");
    CHECK(slide::max_abs_diff(R, slide::Rx(phi)) < 1e-15);
    // Independent: GLM's rotation about +x, and the slide's identities.
    CHECK(slide::max_abs_diff(R, glm::rotate(glm::dmat4(1.0), phi, {1, 0, 0})) < 1e-15);
    CHECK(slide::max_abs_diff(value(frame, "R_inv"), glm::transpose(R)) < 1e-15);
    CHECK(slide::max_abs_diff(glm::transpose(R) * R, glm::dmat4(1.0)) < 1e-15);
    CHECK(frame.at("values").at("det").get<double>() == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(frame.at("values").at("trace").get<double>() ==
          doctest::Approx(1 + 2 * std::cos(phi)).epsilon(1e-15));
    CHECK(value(frame, "X") == R);  // no --pivot: p is the origin, X = R
  }
}

TEST_CASE("02_rotation: Ry(φ) at the slide's entries, sin φ at row 0, column 2") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("02_rotation", dir, {"--axis", "y", "--phi", "90"});
  // Expected: the slide's Ry(90°) written out: x → −z, z → x.
  const glm::dmat4 expected =
      slide::from_rows({{{0, 0, 1, 0}, {0, 1, 0, 0}, {-1, 0, 0, 0}, {0, 0, 0, 1}}});
  CHECK(slide::max_abs_diff(value(doc.at("frames").at(0), "R"), expected) < 1e-15);
}

TEST_CASE("02_rotation: X = T(p) Rz(φ) T(−p) keeps p fixed; the airplane is drawn with it") {
  TempDir dir;
  const glm::dvec3 p{2, 1, -0.5};
  const double phi = glm::radians(120.0);
  const hg::json::Value doc =
      lesson_json("02_rotation", dir, {"--axis", "z", "--phi", "120", "--pivot", "2,1,-0.5"});
  const hg::json::Value& frame = doc.at("frames").at(0);
  const glm::dmat4 X = value(frame, "X");
  CHECK(slide::max_abs_diff(X, slide::rotate_about_point(p, phi)) < 1e-14);
  // Independent: GLM's translate, rotate, translate back.
  const glm::dmat4 reference = glm::translate(glm::dmat4(1.0), p) *
                               glm::rotate(glm::dmat4(1.0), phi, {0, 0, 1}) *
                               glm::translate(glm::dmat4(1.0), -p);
  CHECK(slide::max_abs_diff(X, reference) < 1e-14);
  CHECK(slide::max_abs_diff(slide::transform_point(X, p), p) < 1e-14);    // the pivot stays
  CHECK(slide::max_abs_diff(value(frame, "R"), slide::Rz(phi)) < 1e-15);  // R: about the origin
  // The airplane starts at p (T(p), scaled 1.25); the right view turns it with X, the left
  // one with R alone.
  const glm::dmat4 start = slide::T(p) * slide::S(1.25, 1.25, 1.25);
  CHECK(slide::max_abs_diff(model_of(frame, "airplane"), X * start) < 1e-14);
  CHECK(slide::max_abs_diff(model_of(frame, "airplane (about the origin)"),
                            slide::Rz(phi) * start) < 1e-14);
}

TEST_CASE("02_rotation: X about a pivot on the x axis, --axis x, is T(p) Rx(φ) T(−p)") {
  TempDir dir;
  const glm::dvec3 p{0, 1.5, 1};
  const double phi = glm::radians(-45.0);
  const hg::json::Value doc =
      lesson_json("02_rotation", dir, {"--axis", "x", "--phi", "-45", "--pivot", "0,1.5,1"});
  const glm::dmat4 X = value(doc.at("frames").at(0), "X");
  const glm::dmat4 reference = glm::translate(glm::dmat4(1.0), p) *
                               glm::rotate(glm::dmat4(1.0), phi, {1, 0, 0}) *
                               glm::translate(glm::dmat4(1.0), -p);
  CHECK(slide::max_abs_diff(X, reference) < 1e-14);
}

TEST_CASE("02_rotation: by default the airplane is clear of the world axes, the arc large") {
  // The axes x, y, z are drawn 2.4 long from the origin (the lesson's `axes`); none may
  // run through the airplane's box (object space) at its start or at φ.
  TempDir dir;
  const hg::json::Value frame = lesson_json("02_rotation", dir, {}).at("frames").at(0);
  for (const std::string name : {"airplane", "airplane (start)"}) {
    const hg::json::Value& o = object(frame, name);
    const glm::dmat4 to_object = slide::inverse(hg::json::to_mat4(o.at("model")));
    const glm::dvec3 lo = vec3(o.at("aabb").at(0)), hi = vec3(o.at("aabb").at(1));
    for (int i = 0; i < 3; ++i) {
      int pierced = 0;  // of 241 points along the axis
      for (int k = 0; k <= 240; ++k) {
        glm::dvec3 on_axis(0);
        on_axis[i] = 2.4 * k / 240;
        const glm::dvec3 p = slide::transform_point(to_object, on_axis);
        pierced += glm::all(glm::greaterThan(p, lo)) && glm::all(glm::lessThan(p, hi));
      }
      INFO(name << ", axis " << std::string(1, "xyz"[i]));
      CHECK(pierced == 0);
    }
  }
  // The arc of φ, seen on the 1280x720 still: at least 250 pixels corner to corner (it
  // was 150, hard to read from the back of a lecture hall).
  const hg::json::Value still = captioned("02_rotation", "1280x720").at("frames").at(0);
  const hg::json::Value& arc = object(still, "arc of φ");
  glm::dvec2 lo(1e9), hi(-1e9);
  for (const glm::dvec3& c :
       hg::corners(vec3(arc.at("aabb").at(0)), vec3(arc.at("aabb").at(1)))) {
    const glm::dvec2 p = pixel_of(still, "arc of φ", c, 720);
    lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  CHECK(glm::distance(lo, hi) >= 250);
}

TEST_CASE("02_rotation: a bad --axis, --phi or --pivot exits 2 and touches no file") {
  check_rejected("02_rotation", {"--axis", "w"}, 2);
  check_rejected("02_rotation", {"--phi", "400"}, 2);
  check_rejected("02_rotation", {"--pivot", "1,2"}, 2);
}
