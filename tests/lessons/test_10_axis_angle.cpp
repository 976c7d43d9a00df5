// 10_axis_angle: the JSON's basis r, s, t, the basis matrix M, the basis method's
// X = Mᵀ Rx(α) M and Goldman's R are the slide's, equal glm::rotate, and grow with the
// animation; a zero axis or an angle out of range exits 2.
#include "../support/lesson.hpp"
#include "../support/png.hpp"  // read_png, colour_at
#include "math/slides.hpp"

#include <glm/gtc/matrix_transform.hpp>  // glm::rotate, the independent reference

#include <algorithm>
#include <cmath>

using namespace hg::test;

TEST_CASE("10_axis_angle: r, s, t follow the slide's rule, normalised (erratum 11)") {
  TempDir dir;
  const hg::json::Value frame =
      lesson_json("10_axis_angle", dir, {"--axis", "3,1,2", "--phi", "-75"}).at("frames").at(0);
  const hg::json::Value& values = frame.at("values");
  const glm::dvec3 r = vec3(values.at("r")), s = vec3(values.at("s")), t = vec3(values.at("t"));
  // Expected by hand: r = (3, 1, 2)/√14; |r_y| is the smallest, so s̄ = (−r_z, 0, r_x),
  // s = s̄/‖s̄‖; t = r × s.
  const glm::dvec3 r_expected = glm::dvec3(3, 1, 2) / std::sqrt(14.0);
  CHECK(slide::test::close(r, r_expected, 1e-15));
  CHECK(
      slide::test::close(s, glm::normalize(glm::dvec3(-r_expected.z, 0, r_expected.x)), 1e-15));
  CHECK(slide::test::close(t, glm::cross(r, s), 1e-15));
  CHECK(std::abs(glm::length(s) - 1) < 1e-15);
  CHECK(std::abs(glm::dot(r, s)) < 1e-15);
  // M holds them as rows, so M r = x, M s = y, M t = z (the slide's sentence).
  const glm::dmat4 M = value(frame, "M");
  CHECK(slide::test::close(slide::transform_direction(M, r), {1, 0, 0}, 1e-15));
  CHECK(slide::test::close(slide::transform_direction(M, s), {0, 1, 0}, 1e-15));
  CHECK(slide::test::close(slide::transform_direction(M, t), {0, 0, 1}, 1e-15));
  // X = Mᵀ Rx(α) M and Goldman's R are glm::rotate(−75°, axis), which normalises the axis.
  const glm::dmat4 expected =
      glm::rotate(glm::dmat4(1.0), glm::radians(-75.0), {3.0, 1.0, 2.0});
  CHECK(slide::test::close(value(frame, "R"), expected, 1e-15));
  CHECK(slide::test::close(value(frame, "R_goldman"), expected, 1e-15));
  CHECK(slide::test::close(value(frame, "R_goldman"), slide::R_goldman(r, glm::radians(-75.0)),
                           1e-15));
}

TEST_CASE("10_axis_angle: the animation runs α from 0 to --phi; stages drawn with M, X") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("10_axis_angle", dir, {"--frames", "3"});
  const glm::dvec3 axis(1, 1, -2);  // the default --axis
  for (size_t k = 0; k < 3; ++k) {
    const hg::json::Value& frame = doc.at("frames").at(k);
    const hg::json::Value& values = frame.at("values");
    const double phi = 60.0 * double(k);  // frame k of N = 3 has 120° · k/(N−1)
    INFO("frame " << k);
    CHECK(values.at("phi").get<double>() == doctest::Approx(phi));
    const glm::dmat4 X = value(frame, "R");
    CHECK(slide::test::close(X, glm::rotate(glm::dmat4(1.0), glm::radians(phi), axis), 1e-15));
    CHECK(slide::test::close(X, value(frame, "R_goldman"), 1e-15));
    // The slide's identities of a rotation: tr = 1 + 2 cos φ, det = 1, the axis stays.
    CHECK(std::abs(slide::trace(slide::upper3x3(X)) - (1 + 2 * std::cos(glm::radians(phi)))) <
          1e-15);
    CHECK(std::abs(slide::det4(X) - 1) < 1e-15);
    const glm::dvec3 r = vec3(values.at("r"));
    CHECK(slide::test::close(slide::transform_direction(X, r), r, 1e-15));
    // The airplane (scale 0.85) of stage 1 is drawn with M, of stage 3 with X.
    const glm::dmat4 scale = slide::S(0.85, 0.85, 0.85);
    CHECK(slide::test::close(model_of(frame, "airplane (1)"), value(frame, "M") * scale, 0.0));
    CHECK(slide::test::close(model_of(frame, "airplane (3)"), X * scale, 1e-15));
    CHECK(slide::test::close(model_of(frame, "airplane (2)"),
                             slide::Rx(glm::radians(phi)) * value(frame, "M") * scale, 1e-15));
  }
}

TEST_CASE("10_axis_angle: a zero axis or an angle out of range exits 2") {
  check_rejected("10_axis_angle", {"--axis", "0,0,0"}, 2);
  check_rejected("10_axis_angle", {"--phi", "400"}, 2);
}

TEST_CASE("10_axis_angle: an axis however short has its direction: 1e-300,1e-300,0 is x + y") {
  // Field report (issue 23): these were "0,0,0 has no direction". Expected: r = (1, 1, 0)/√2,
  // exactly as for --axis 1,1,0.
  for (const char* axis : {"1e-150,1e-150,0", "1e-300,1e-300,0"}) {
    INFO(std::string(axis));
    const glm::dvec3 r = vec3(still("10_axis_angle", {"--axis", axis}).at("values").at("r"));
    CHECK(slide::test::close(r, glm::dvec3(1, 1, 0) / std::sqrt(2.0), 2e-16));  // 1 rounding
  }
}

TEST_CASE("10_axis_angle: the zero axis's error quotes it as typed and states the limit") {
  const Run r = check_rejected("10_axis_angle", {"--axis", "0,0e3,-0"}, 2);
  CHECK(r.err.find("--axis: \"0,0e3,-0\" has no direction (") != std::string::npos);
  CHECK(r.err.find("at least 2.22507e-308") != std::string::npos);
  // --help states the same rule.
  CHECK(run({lesson("10_axis_angle"), "--help"}).out.find("at least 2.22507e-308") !=
        std::string::npos);
}

TEST_CASE("10_axis_angle: with r on x, the basis arrows show over the world axes they lie on") {
  // --axis 1,0,0: r = x, s = z (stage 0), M t = z (stage 1). A basis arrow drawn inside the
  // thicker world axis was hidden: its shaft, 0.7 along it, must show its own colour.
  TempDir dir;
  const hg::json::Value frame =
      captioned_still("10_axis_angle", dir, {"--axis", "1,0,0"}).at("frames").at(0);
  const hg::Image image = read_png(dir.path / "x.png");
  const glm::dvec3 s = vec3(frame.at("values").at("s"));
  const double basis = 1.25;  // the lesson's arrow length
  auto colour = [&](const std::string& arrow, glm::dvec3 along) {
    return colour_at(image, pixel_of(frame, arrow, 0.7 * basis * along, 720));
  };
  auto grey = [](glm::dvec3 c) {  // the muted grey of s and t, not the axis' blue
    return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) < 0.12;
  };
  CHECK(grey(colour("s (0)", s)));
  CHECK(grey(colour("t (1)", {0, 0, 1})));
  const glm::dvec3 r = colour("r (0)", {1, 0, 0});
  CHECK(r.g > 0.45 * r.r);  // the accent orange, not the x axis' red (g/r 0.27)
}
