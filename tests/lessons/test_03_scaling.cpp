// 03_scaling: the JSON's S is the slide's S(s) and glm::scale's, det = s_x s_y s_z, mirror
// iff an odd number of factors is negative (erratum 1), two negatives are a rotation by π,
// the uniform S and diag(1, 1, 1, 1/s) agree only after the divide (erratum 19), and
// F S(s) Fᵀ stretches along f^x; s runs from (1, 1, 1) to --s along the animation.
#include "../support/lesson.hpp"
#include "../support/png.hpp"  // read_png, colour_at
#include "math/slides.hpp"

#include <glm/gtc/matrix_transform.hpp>  // glm::scale, glm::rotate: the references

using namespace hg::test;

TEST_CASE("03_scaling: S is S(s) at every frame, s from (1, 1, 1) to --s; det and mirror") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("03_scaling", dir, {"--s", "1.5,-0.5,2", "--frames", "3"});
  // Frame k of 3 has s = (1 − k/2)(1, 1, 1) + k/2 --s.
  const glm::dvec3 s[3] = {{1, 1, 1}, {1.25, 0.25, 1.5}, {1.5, -0.5, 2}};
  for (size_t k = 0; k < 3; ++k) {
    const hg::json::Value& frame = doc.at("frames").at(k);
    INFO("frame " << k);
    const glm::dmat4 S = value(frame, "S");
    CHECK(slide::max_abs_diff(S, slide::S(s[k])) < 1e-15);
    CHECK(slide::max_abs_diff(S, glm::scale(glm::dmat4(1.0), s[k])) < 1e-15);  // GLM's
    const double det = frame.at("values").at("det").get<double>();
    CHECK(det == doctest::Approx(s[k].x * s[k].y * s[k].z).epsilon(1e-15));
    CHECK(frame.at("values").at("mirror").get<bool>() == (k == 2));  // one negative: mirror
    CHECK(model_of(frame, "F") == S);  // the letter is drawn with S
  }
}

TEST_CASE("03_scaling: two negatives are a rotation by π, three a mirror (erratum 1)") {
  TempDir dir;
  const hg::json::Value two = lesson_json("03_scaling", dir, {"--s", "-1,-1,1"});
  const hg::json::Value& frame = two.at("frames").at(0);
  CHECK_FALSE(frame.at("values").at("mirror").get<bool>());
  CHECK(frame.at("values").at("det").get<double>() == doctest::Approx(1.0));
  // Independent: GLM's rotation by π about z.
  const glm::dmat4 R_pi = glm::rotate(glm::dmat4(1.0), glm::pi<double>(), {0, 0, 1});
  CHECK(slide::max_abs_diff(value(frame, "S"), R_pi) < 1e-15);

  const hg::json::Value three = lesson_json("03_scaling", dir, {"--s", "-2,-1,-0.5"});
  CHECK(three.at("frames").at(0).at("values").at("mirror").get<bool>());
  CHECK(three.at("frames").at(0).at("values").at("det").get<double>() == doctest::Approx(-1));
}

TEST_CASE(
    "03_scaling: diag(5,5,5,1) and diag(1,1,1,1/5) differ, their points agree (erratum 19)") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("03_scaling", dir, {"--s", "5,5,5"});
  const glm::dmat4 S = value(doc.at("frames").at(0), "S");
  const glm::dmat4 S_w = value(doc.at("frames").at(0), "S_w");
  // Expected: the slide's right-hand matrix written out.
  CHECK(S_w == slide::from_rows({{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0.2}}}));
  CHECK(S != S_w);
  const glm::dvec4 p{1.5, 1.8, 0.7, 1};
  CHECK(slide::max_abs_diff(slide::homogeneous_divide(S_w * p), S * p) < 1e-14);
}

TEST_CASE("03_scaling: --frame u: F is orthonormal with f^x = u/|u|, F S Fᵀ stretches u") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("03_scaling", dir, {"--s", "2,1,1", "--frame", "1,1,0"});
  const hg::json::Value& frame = doc.at("frames").at(0);
  const glm::dmat3 F = slide::upper3x3(value(frame, "F"));
  CHECK(slide::max_abs_diff(glm::transpose(F) * F, glm::dmat3(1.0)) < 1e-15);  // FᵀF = I
  CHECK(slide::det3(F) == doctest::Approx(1.0));  // right-handed: F alone mirrors nothing
  const glm::dvec3 u = glm::normalize(glm::dvec3(1, 1, 0));
  CHECK(slide::max_abs_diff(F[0], u) < 1e-15);
  const glm::dmat4 X = value(frame, "F_S_Ft");
  CHECK(slide::max_abs_diff(X, slide::scale_along(F, {2, 1, 1})) < 1e-15);
  // Independent: the slide's identity X u = 2u, and X w = w for w ⊥ u.
  CHECK(slide::max_abs_diff(slide::transform_direction(X, u), 2.0 * u) < 1e-14);
  CHECK(slide::max_abs_diff(slide::transform_direction(X, {1, -1, 0}), {1, -1, 0}) < 1e-14);
  CHECK(slide::max_abs_diff(slide::transform_direction(X, {0, 0, 1}), {0, 0, 1}) < 1e-14);
  CHECK(slide::max_abs_diff(model_of(frame, "F"), X) < 1e-15);
}

TEST_CASE("03_scaling: a zero factor or a zero --frame exits 2 and touches no file") {
  check_rejected("03_scaling", {"--s", "1,0,1"}, 2);
  CHECK(check_rejected("03_scaling", {"--frame", "0,0,0"}, 2)
            .err.find("--frame: \"0,0,0\" has no direction (") != std::string::npos);
}

TEST_CASE("03_scaling: a --frame however short has its direction: 1e-300,0,0 is f^x = x") {
  // Field report (issue 23): this was "the direction 0,0,0 has no direction".
  const glm::dmat3 F =
      slide::upper3x3(value(still("03_scaling", {"--frame", "1e-300,0,0"}), "F"));
  CHECK(F[0] == glm::dvec3(1, 0, 0));
}

TEST_CASE("03_scaling: the frame's fˣ and the world's y show over the F that holds them") {
  // The frame variant (lessons/variants.cmake): fˣ = (1, 1, 0)/√2 runs into the F; with
  // --s 2,2,2 the F is drawn round the y axis. Each shaft, near its tip, shows its colour.
  {
    TempDir dir;
    const hg::json::Value frame =
        captioned_still("03_scaling", dir, {"--s", "1.8,1,1", "--frame", "1,1,0"})
            .at("frames")
            .at(0);
    const hg::Image image = read_png(dir.path / "x.png");
    const hg::json::Value& fx = object(frame, "fx");
    const glm::dmat4 model = hg::json::to_mat4(fx.at("model"));  // the arrow mesh runs along y
    const glm::dvec3 near_tip = slide::transform_point(model, {0, 0.7, 0});
    const glm::dvec3 c = colour_at(image, pixel_of(frame, "fx", near_tip, 720));
    CHECK(c.r - c.b > 0.35);  // the accent orange, not the F's cream (r − b 0.15)
  }
  {
    TempDir dir;
    const hg::json::Value frame =
        captioned_still("03_scaling", dir, {"--s", "2,2,2"}).at("frames").at(0);
    const hg::Image image = read_png(dir.path / "x.png");
    const glm::dvec3 c = colour_at(image, pixel_of(frame, "F", {0, 1.1, 0}, 720));
    INFO("rgb " << c.r << " " << c.g << " " << c.b);
    CHECK((c.g - c.r > 0.04 && c.g - c.b > 0.04));  // green under the ghost; the F: r > g
  }
}
