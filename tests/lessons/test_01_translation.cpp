// 01_translation: the JSON's T is the slide's T(t), in the still and along the animation.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

using namespace hg::test;

TEST_CASE("01_translation: T in the JSON is the slide's T(t) for --t") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("01_translation", dir, {"--t", "1.5,-2,0.25"});
  const hg::json::Value& frame = doc.at("frames").at(0);
  // Expected: the slide's matrix written out, rows [1 0 0 t_x], [0 1 0 t_y], [0 0 1 t_z].
  const glm::dmat4 expected =
      slide::from_rows({{{1, 0, 0, 1.5}, {0, 1, 0, -2}, {0, 0, 1, 0.25}, {0, 0, 0, 1}}});
  CHECK(hg::json::to_mat4(frame.at("values").at("T")) == expected);
  CHECK(hg::json::to_mat4(frame.at("values").at("T_inv")) == slide::T({-1.5, 2, -0.25}));
}

TEST_CASE("01_translation: the moved cube is drawn with T, the ghost with the identity") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("01_translation", dir, {"--t", "1,2,3"});
  bool cube = false, ghost = false;
  for (const hg::json::Value& object : doc.at("frames").at(0).at("objects")) {
    const glm::dmat4 model = hg::json::to_mat4(object.at("model"));
    if (object.at("name").get<std::string>() == "cube") cube = model == slide::T({1, 2, 3});
    if (object.at("name").get<std::string>() == "cube (object space)")
      ghost = model == glm::dmat4(1.0);
  }
  CHECK(cube);
  CHECK(ghost);
}

TEST_CASE("01_translation: the animation runs t from 0 to --t") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("01_translation", dir, {"--t", "2,0,-4", "--frames", "5"});
  for (size_t k = 0; k < 5; ++k) {
    const double t = double(k) / 4;  // frame k of N = 5 has t = k/(N-1)
    CHECK(slide::max_abs_diff(hg::json::to_mat4(doc.at("frames").at(k).at("values").at("T")),
                              slide::T({2 * t, 0, -4 * t})) < 1e-15);
  }
}

// The parser's answer to junk, NaN and the like is common/'s (tests/unit/test_cli.cpp);
// here only this option's own shape and range.
TEST_CASE("01_translation: bad --t values exit 2 and touch no file") {
  for (const char* bad : {"1,2", "9,0,0"}) check_rejected("01_translation", {"--t", bad}, 2);
}
