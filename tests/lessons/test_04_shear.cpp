// 04_shear: the JSON's H is the slide's H_ij(s) (or H'(s, t) with --t), |H| = 1, the deck
// is drawn with H and its ghost with the identity, s runs from 0 along the animation.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <sstream>

using namespace hg::test;

TEST_CASE("04_shear: H in the JSON is H_ij(s) for --shear and --s") {
  const std::vector<std::pair<std::string, double>> cases = {
      {"xy", 0.8}, {"xz", -1.2}, {"yx", 3}, {"yz", 0.25}, {"zx", -3}, {"zy", 1.5}};
  for (const auto& [ij, s] : cases) {
    TempDir dir;
    const hg::json::Value doc =
        lesson_json("04_shear", dir, {"--shear", ij, "--s", std::to_string(s)});
    const hg::json::Value& values = doc.at("frames").at(0).at("values");
    const auto [i, j] = slide::shear_pair(ij);
    const std::string where = "--shear " + ij + " --s " + std::to_string(s);
    INFO(where);
    CHECK(hg::json::to_mat4(values.at("H")) == slide::H(i, j, s));
    CHECK(hg::json::to_mat4(values.at("H_inv")) == slide::H(i, j, -s));  // H_ij(s)⁻¹ = H_ij(−s)
  }
}

TEST_CASE("04_shear: --shear xz puts s at row 0, column 2, as the slide's H_xz(s)") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("04_shear", dir, {"--shear", "xz", "--s", "0.5"});
  // Expected: the slide's matrix written out; P' = (p_x + s p_z, p_y, p_z).
  const glm::dmat4 expected =
      slide::from_rows({{{1, 0, 0.5, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}});
  CHECK(hg::json::to_mat4(doc.at("frames").at(0).at("values").at("H")) == expected);
}

TEST_CASE("04_shear: det in the JSON is |H| = 1 (shear keeps volume)") {
  for (const char* args : {"xy 0.8 0", "zx -3 0", "xz 0.8 0.5", "yx -2 3"}) {
    std::istringstream in(args);
    std::string ij, s, t;
    in >> ij >> s >> t;
    TempDir dir;
    const hg::json::Value doc =
        lesson_json("04_shear", dir, {"--shear", ij, "--s", s, "--t", t});
    const hg::json::Value& values = doc.at("frames").at(0).at("values");
    INFO(args);
    CHECK(values.at("det").get<double>() == doctest::Approx(1.0).epsilon(1e-15));
    CHECK(values.at("det").get<double>() == slide::det4(hg::json::to_mat4(values.at("H"))));
  }
}

TEST_CASE("04_shear: --t gives H'_im(s, t) = H_ij(s) H_mj(t), the slide's H'_xy for xz") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("04_shear", dir, {"--shear", "xz", "--s", "0.8", "--t", "-0.5"});
  const glm::dmat4 H = hg::json::to_mat4(doc.at("frames").at(0).at("values").at("H"));
  // Expected: the slide's H'_xy(s, t), rows [1 0 s 0], [0 1 t 0], [0 0 1 0].
  CHECK(H == slide::from_rows({{{1, 0, 0.8, 0}, {0, 1, -0.5, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}}));
  CHECK(H == slide::H2(slide::Axis::x, slide::Axis::y, 0.8, -0.5));
  CHECK(H == slide::H_xz(0.8) * slide::H_yz(-0.5));
  CHECK(slide::max_abs_diff(
            hg::json::to_mat4(doc.at("frames").at(0).at("values").at("H_inv")) * H,
            glm::dmat4(1.0)) < 1e-15);
}

TEST_CASE("04_shear: --t with another pair shears the third coordinate by the same j") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("04_shear", dir, {"--shear", "zy", "--s", "-1", "--t", "0.6"});
  // i = z, j = y, m = x: H'_zx(s, t) = H_zy(s) H_xy(t).
  CHECK(hg::json::to_mat4(doc.at("frames").at(0).at("values").at("H")) ==
        slide::H_zy(-1) * slide::H_xy(0.6));
}

TEST_CASE("04_shear: the deck is drawn with H, its ghost with the identity") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("04_shear", dir, {"--shear", "yx", "--s", "-1.2"});
  const hg::json::Value& frame = doc.at("frames").at(0);
  const hg::json::Value& deck = object(frame, "deck");
  CHECK(hg::json::to_mat4(deck.at("model")) == slide::H_yx(-1.2));
  CHECK(model_of(frame, "deck (object space)") == glm::dmat4(1.0));
  // The deck is a unit cube whose first card lies on the fixed plane j = x = 0.
  const glm::dvec3 lo = vec3(deck.at("aabb").at(0)), hi = vec3(deck.at("aabb").at(1));
  CHECK(lo.x == 0);
  CHECK(hi.x == doctest::Approx(1).epsilon(1e-6));
  CHECK(glm::length(hi - lo - glm::dvec3(1)) < 1e-6);
}

TEST_CASE("04_shear: no axis runs through the deck, sheared or not (issue 9)") {
  const std::vector<std::vector<std::string>> cases = {
      {"--shear", "xz"},
      {"--shear", "xz", "--s", "0.8", "--t", "0.5"},
      {"--shear", "yx", "--s", "-1.2"},
      {"--shear", "zy", "--s", "3"},
      {"--shear", "xy", "--s", "-3", "--t", "-3"},
      {"--shear", "yz", "--s", "-3", "--t", "3"},
      {"--shear", "zx", "--s", "2", "--t", "-2"}};
  for (const std::vector<std::string>& args : cases) {
    TempDir dir;
    const hg::json::Value frame = lesson_json("04_shear", dir, args).at("frames").at(0);
    const hg::json::Value& deck = object(frame, "deck");
    const glm::dvec3 lo = vec3(deck.at("aabb").at(0)), hi = vec3(deck.at("aabb").at(1));
    const glm::dmat4 H = hg::json::to_mat4(deck.at("model"));
    // A world point p is in the sheared deck where H⁻¹ p is in its box (here with 0.02 to
    // spare). The lesson draws its axes 0.5 long; the check runs further, to 0.8.
    int inside = 0;
    for (const glm::dmat4& M : {glm::dmat4(1.0), glm::inverse(H)})
      for (int a = 0; a < 3; ++a)
        for (int k = 0; k <= 80; ++k) {
          glm::dvec3 p(0.0);
          p[a] = k / 100.0;
          const glm::dvec3 q = slide::transform_point(M, p);
          inside +=
              glm::all(glm::greaterThan(q, lo - 0.02)) && glm::all(glm::lessThan(q, hi + 0.02));
        }
    std::string shown;
    for (const std::string& arg : args) shown += " " + arg;
    INFO(shown);
    CHECK(inside == 0);
  }
}

TEST_CASE("04_shear: the arrow is the top card's shift s along i") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("04_shear", dir, {"--shear", "xy", "--s", "2"});
  // The arrow mesh runs along +y from 0 to 1, so the model's column 1 is the arrow vector.
  const glm::dmat4 model = model_of(doc.at("frames").at(0), "shift of the top card");
  CHECK(glm::length(glm::dvec3(model[1]) - glm::dvec3(2, 0, 0)) < 1e-12);
}

TEST_CASE("04_shear: the animation runs s (and t) from 0 to the given values") {
  TempDir dir;
  const hg::json::Value doc = lesson_json(
      "04_shear", dir, {"--shear", "xz", "--s", "-1.2", "--t", "0.4", "--frames", "5"});
  for (size_t k = 0; k < 5; ++k) {
    const double t = double(k) / 4;  // frame k of N = 5 has t = k/(N-1)
    const hg::json::Value& values = doc.at("frames").at(k).at("values");
    CHECK(values.at("s").get<double>() == doctest::Approx(-1.2 * t));
    CHECK(slide::max_abs_diff(hg::json::to_mat4(values.at("H")),
                              slide::H2(slide::Axis::x, slide::Axis::y, -1.2 * t, 0.4 * t)) <
          1e-15);
  }
  CHECK(hg::json::to_mat4(doc.at("frames").at(0).at("values").at("H")) ==
        glm::dmat4(1.0));  // s = 0
}

TEST_CASE("04_shear: bad --shear, --s and --t values exit 2 and touch no file") {
  // Junk and NaN are common/'s (tests/unit/test_cli.cpp); here the shear names and ranges.
  for (const char* bad : {"xx", "xyz", "XY"}) check_rejected("04_shear", {"--shear", bad}, 2);
  for (const char* bad : {"3.01", "-4"}) check_rejected("04_shear", {"--s", bad}, 2);
  check_rejected("04_shear", {"--t", "-3.5"}, 2);
}
