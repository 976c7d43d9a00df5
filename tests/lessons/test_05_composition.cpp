// 05_composition: T, R, S in the JSON are the slide's matrices, each order's M is their
// product in that order (right to left, checked against GLM), T R ≠ R T while rotations
// about one axis commute (erratum 2), and the animation applies one factor after another.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <glm/gtc/matrix_transform.hpp>  // glm::translate, rotate, scale: the reference

#include <cmath>

using namespace hg::test;

TEST_CASE("05_composition: by default T R S beside R T S, products of the slide's T, R, S") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("05_composition", dir, {});
  const hg::json::Value& frame = doc.at("frames").at(0);
  const hg::json::Value& values = frame.at("values");
  // Defaults: t = (2.2, 0, 1.2), φ = 90° about y, s = (1.5, 1, 0.7).
  const glm::dvec3 t(2.2, 0, 1.2), s(1.5, 1, 0.7);
  const double phi = glm::radians(90.0);
  CHECK(value(frame, "T") == slide::T(t));
  CHECK(value(frame, "R") == slide::Ry(phi));
  CHECK(value(frame, "S") == slide::S(s));
  // Expected from GLM, built independently of slides.hpp: translate · rotate · scale.
  const glm::dmat4 I(1.0);
  const glm::dmat4 T = glm::translate(I, t), R = glm::rotate(I, phi, {0, 1, 0}),
                   S = glm::scale(I, s);
  CHECK(slide::max_abs_diff(value(frame, "TRS"), T * R * S) < 1e-15);
  CHECK(slide::max_abs_diff(value(frame, "RTS"), R * T * S) < 1e-15);
  // T R S puts the centre at t; R T S swings it about y: Ry(90°) (2.2, 0, 1.2) = (1.2, 0, −2.2).
  CHECK(slide::max_abs_diff(slide::translation_of(value(frame, "TRS")), t) < 1e-15);
  CHECK(slide::max_abs_diff(slide::translation_of(value(frame, "RTS")), {1.2, 0, -2.2}) <
        1e-15);
  CHECK(values.at("TR_RT_max_diff").get<double>() == doctest::Approx(3.4));  // |t − R t|, z
  // Erratum 2: Ry(φ) Ry(30°) = Ry(30°) Ry(φ) (exactly, up to rounding).
  CHECK(values.at("same_axis_max_diff").get<double>() < 1e-15);
  // The airplane is drawn with each order's M, its ghosts with the products so far.
  for (const std::string order : {"TRS", "RTS"}) {
    CHECK(model_of(frame, "airplane (" + order + ")") == value(frame, order));
  }
  CHECK(slide::max_abs_diff(model_of(frame, "T S (RTS)"), T * S) < 1e-15);
  CHECK(slide::max_abs_diff(model_of(frame, "R S (TRS)"), R * S) < 1e-15);
}

TEST_CASE("05_composition: --order names the two products, --axis picks R") {
  TempDir dir;
  const hg::json::Value doc = lesson_json(
      "05_composition", dir,
      {"--order", "TRS,SRT", "--axis", "z", "--phi", "45", "--t", "0,0,1.5", "--s", "2,1,0.5"});
  const hg::json::Value& frame = doc.at("frames").at(0);
  const hg::json::Value& values = frame.at("values");
  const glm::dmat4 I(1.0);
  const glm::dmat4 T = glm::translate(I, {0, 0, 1.5}),
                   R = glm::rotate(I, glm::radians(45.0), {0, 0, 1}),
                   S = glm::scale(I, {2, 1, 0.5});
  CHECK(slide::max_abs_diff(value(frame, "R"), R) < 1e-15);
  CHECK(slide::max_abs_diff(value(frame, "TRS"), T * R * S) < 1e-15);
  CHECK(slide::max_abs_diff(value(frame, "SRT"), S * R * T) < 1e-15);
  CHECK(!values.contains("RTS"));
  // t lies on R's axis, so R t = t and T R = R T: the slide's NM ≠ MN is "in general".
  CHECK(values.at("TR_RT_max_diff").get<double>() < 1e-15);
}

TEST_CASE("05_composition: the animation applies the factors one after another") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("05_composition", dir, {"--frames", "3"});
  const glm::dvec3 t(2.2, 0, 1.2), s(1.5, 1, 0.7);
  const double phi = glm::radians(90.0);
  // Frame k of N = 3 is 3k/2 steps along: 0, 1.5 (S done, the second factor half way), 3.
  const hg::json::Value& first = doc.at("frames").at(0);
  const hg::json::Value& middle = doc.at("frames").at(1);
  const hg::json::Value& last = doc.at("frames").at(2);
  CHECK(value(first, "TRS") == glm::dmat4(1.0));
  CHECK(middle.at("values").at("steps").get<double>() == 1.5);
  CHECK(slide::max_abs_diff(value(middle, "TRS"), slide::Ry(phi / 2) * slide::S(s)) < 1e-15);
  CHECK(slide::max_abs_diff(value(middle, "RTS"), slide::T(t / 2.0) * slide::S(s)) < 1e-15);
  CHECK(slide::max_abs_diff(value(last, "RTS"), slide::Ry(phi) * slide::T(t) * slide::S(s)) <
        1e-15);
  CHECK(value(middle, "T") == slide::T(t));  // T, R, S are the whole factors in every frame
}

TEST_CASE("05_composition: bad --order and --s exit 2 and touch no file") {
  check_rejected("05_composition", {"--order", "TRS,TRS"}, 2);
  check_rejected("05_composition", {"--order", "TRX,RTS"}, 2);
  check_rejected("05_composition", {"--s", "1,0,1"}, 2);
}

TEST_CASE("05_composition: the nose's way through the T step keeps off the x axis") {
  // After R S (Ry(90°)) the nose (0, 0, −0.9) points along −x; a t along x would drag its
  // way under the red x axis (drawn 1.6 long) for its whole length.
  TempDir dir;
  const hg::json::Value frame = lesson_json("05_composition", dir, {}).at("frames").at(0);
  const glm::dvec3 nose{0, 0, -0.9};  // the lesson's traced point
  const glm::dvec3 from = slide::transform_point(model_of(frame, "R S (TRS)"), nose);
  const glm::dvec3 to = slide::transform_point(model_of(frame, "airplane (TRS)"), nose);
  double under = 0;  // the length of the way within 0.15 of the axis' arrow
  for (int k = 0; k < 100; ++k) {
    const glm::dvec3 p = glm::mix(from, to, (k + 0.5) / 100);
    if (p.x > 0 && p.x < 1.6 && std::hypot(p.y, p.z) < 0.15)
      under += glm::length(to - from) / 100;
  }
  CHECK(under < 0.3);  // crossing the axis, not running along it
}
