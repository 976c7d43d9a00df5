// 07_projection: the JSON's P_o, P_p (drawn) and P_p_printed are the slide's matrices (with
// errata 4-5), every panel is drawn with its own P, and the animation widens the view.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>

using namespace hg::test;

namespace {

constexpr double deg = std::numbers::pi / 180;
constexpr double aspect = 4.0 / 3.0;  // the lesson's camera screen for a symmetric frustum

}  // namespace

TEST_CASE(
    "07_projection: P_p, drawn, is the slide's frustum matrix for --fovy, --near, --far") {
  for (double fovy : {45.0, 15.0, 120.0}) {  // the default, narrow and very wide
    TempDir dir;
    const std::string fovy_text = std::to_string(fovy);
    const auto doc = lesson_json("07_projection", dir,
                                 {"--fovy", fovy_text, "--near", "0.5", "--far", "30"});
    const auto& frame = doc.at("frames").at(0);
    const slide::Frustum p = slide::frustum_from_fovy(fovy * deg, aspect, 0.5);
    INFO("fovy " << fovy);
    CHECK(slide::test::close(value(frame, "P_p"), slide::P_p_gl(p.l, p.r, p.b, p.t, 0.5, 30),
                             1e-12));
    // Erratum 5: the signed-plane form with n = −N, f = −F is the same matrix.
    CHECK(slide::test::close(value(frame, "P_p"),
                             slide::minus_P_p(p.l, p.r, p.b, p.t, -0.5, -30), 1e-12));
    CHECK_FALSE(frame.at("values").contains("P_p_slide"));  // one key per matrix
    // An independent oracle: glm::perspective is the symmetric frustum of fovy (errata notes).
    CHECK(slide::test::close(value(frame, "P_p"),
                             glm::perspective(fovy * deg, aspect, 0.5, 30.0), 1e-12));
    CHECK(frame.at("values").at("fovy").get<double>() == doctest::Approx(fovy).epsilon(1e-12));
  }
}

TEST_CASE("07_projection: P_p_printed is the slide as printed, −P_p (erratum 4)") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("07_projection", dir, {"--near", "2", "--far", "9"});
  const auto& frame = doc.at("frames").at(0);
  const glm::dmat4 printed = value(frame, "P_p_printed"), P_p = value(frame, "P_p");
  const slide::Frustum p = slide::frustum_from_fovy(45 * deg, aspect, 2);
  CHECK(slide::test::close(printed, slide::P_p_printed(p.l, p.r, p.b, p.t, -2, -9), 1e-12));
  CHECK(slide::test::close(printed, -P_p, 1e-12));
  // A visible point between the planes: the printed matrix gives w < 0, the drawn one w > 0.
  const glm::dvec4 point{0.1, 0.2, -5, 1};
  CHECK((printed * point).w < 0);
  CHECK((P_p * point).w > 0);
}

TEST_CASE("07_projection: --frustum gives the asymmetric P_p of l,r,b,t at the near plane") {
  TempDir dir;
  const hg::json::Value doc = lesson_json(
      "07_projection", dir, {"--frustum", "-0.3,0.9,-0.4,0.5", "--near", "1", "--far", "16"});
  const auto& frame = doc.at("frames").at(0);
  const glm::dmat4 P_p = value(frame, "P_p");
  CHECK(slide::test::close(P_p, slide::P_p_gl(-0.3, 0.9, -0.4, 0.5, 1, 16), 1e-12));
  CHECK(
      slide::test::close(P_p, glm::frustum(-0.3, 0.9, -0.4, 0.5, 1.0, 16.0), 1e-12));  // RH_NO
  CHECK(slide::at(P_p, 0, 2) == doctest::Approx(0.5));  // (r + l)/(r − l) ≠ 0: off-centre
  // The near rectangle's corners land on the corners of NDC (l,b,−N) → (−1,−1,−1).
  CHECK(slide::test::close(slide::transform_point(P_p, {-0.3, -0.4, -1}), {-1, -1, -1}, 1e-12));
  CHECK(slide::test::close(slide::transform_point(P_p, {0.9, 0.5, -1}), {1, 1, -1}, 1e-12));
}

TEST_CASE("07_projection: P_o is S(s)T(t) of the box with the frustum's section at d") {
  for (const char* extra : {"--fovy=45", "--frustum=-0.3,0.9,-0.4,0.5"}) {
    TempDir dir;
    const std::string option = extra;
    const auto eq = option.find('=');
    const hg::json::Value doc = lesson_json("07_projection", dir,
                                            {"--mode", "ortho", "--near", "1.5", "--far", "20",
                                             option.substr(0, eq), option.substr(eq + 1)});
    const auto& frame = doc.at("frames").at(0);
    INFO(extra);
    const double d = frame.at("values").at("d").get<double>(), k = d / 1.5;
    const auto& f = frame.at("values").at("frustum");
    const double l = k * f.at(0).get<double>(), r = k * f.at(1).get<double>(),
                 b = k * f.at(2).get<double>(), t = k * f.at(3).get<double>();
    const glm::dmat4 P_o = value(frame, "P_o");
    CHECK(slide::test::close(P_o, slide::P_o(l, r, b, t, -1.5, -20), 1e-12));
    CHECK(slide::test::close(P_o, value(frame, "S") * value(frame, "T"),
                             1e-12));  // P_o = S(s)T(t)
    CHECK(slide::test::close(P_o, glm::ortho(l, r, b, t, 1.5, 20.0), 1e-12));
    CHECK_FALSE(frame.at("values").contains("P_p"));  // --mode ortho shows only the box
  }
}

TEST_CASE(
    "07_projection: each camera view is drawn with its own P, the views from outside "
    "are not") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("07_projection", dir, {});
  const auto& frame = doc.at("frames").at(0);
  const auto& ortho = object(frame, "columns (orthographic, camera)");
  const auto& persp = object(frame, "columns (perspective, camera)");
  CHECK(hg::json::to_mat4(ortho.at("projection")) == value(frame, "P_o"));
  CHECK(hg::json::to_mat4(persp.at("projection")) == value(frame, "P_p"));
  CHECK(hg::json::to_mat4(ortho.at("view")) ==
        hg::json::to_mat4(persp.at("view")));  // same camera
  CHECK(ortho.at("viewport").at(0).get<double>() <
        persp.at("viewport").at(0).get<double>());  // side by side
  const auto& outside = object(frame, "columns (perspective, outside)");
  CHECK(hg::json::to_mat4(outside.at("projection")) != value(frame, "P_p"));
}

TEST_CASE("07_projection: the near and far planes drawn are P⁻¹ of the cube's faces z = ∓1") {
  TempDir dir;
  const hg::json::Value doc = lesson_json("07_projection", dir, {"--mode", "perspective"});
  const auto& frame = doc.at("frames").at(0);
  const glm::dmat4 P_p = value(frame, "P_p");
  const glm::dmat4 V =
      hg::json::to_mat4(object(frame, "columns (perspective, camera)").at("view"));
  for (const auto& [plane, z] : {std::pair{"near", -1.0}, std::pair{"far", 1.0}}) {
    const std::string name = std::string(plane) + " plane: perspective (perspective, outside)";
    const glm::dmat4 M = model_of(frame, name);
    for (glm::dvec3 c : {glm::dvec3(-0.5, -0.5, 0), {0.5, -0.5, 0}, {0.5, 0.5, 0}})
      CHECK(slide::test::close(slide::transform_point(P_p * V * M, c), {2 * c.x, 2 * c.y, z},
                               1e-6));
  }
}

TEST_CASE("07_projection: --mode stereo draws two off-axis frusta, eyes --separation apart") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("07_projection", dir,
                  {"--mode", "stereo", "--fovy", "50", "--separation", "0.8", "--convergence",
                   "6", "--near", "0.5", "--far", "20"});
  const auto& frame = doc.at("frames").at(0);
  for (const auto& [key, offset] : {std::pair{"P_p_left", -0.4}, std::pair{"P_p_right", 0.4}}) {
    const slide::Frustum e = slide::stereo_frustum(50 * deg, aspect, 0.5, 6, offset);
    CHECK(e.r != doctest::Approx(-e.l));  // asymmetric
    CHECK(slide::test::close(value(frame, key), slide::P_p_gl(e.l, e.r, e.b, e.t, 0.5, 20),
                             1e-12));
  }
  const glm::dmat4 V_left =
      hg::json::to_mat4(object(frame, "columns (left eye, camera)").at("view"));
  const glm::dmat4 V_right =
      hg::json::to_mat4(object(frame, "columns (right eye, camera)").at("view"));
  // Each eye's view is T(−offset, 0, 0) V, so V_left V_right⁻¹ = T(0.8, 0, 0).
  CHECK(slide::test::close(V_left * slide::rigid_inverse(V_right), slide::T(0.8, 0, 0), 1e-12));
  CHECK(hg::json::to_mat4(object(frame, "columns (left eye, camera)").at("projection")) ==
        value(frame, "P_p_left"));
}

TEST_CASE("07_projection: the animation widens fovy from fovy/3 to --fovy") {
  TempDir dir;
  const auto doc = lesson_json("07_projection", dir, {"--fovy", "60", "--frames", "4"});
  for (size_t k = 0; k < 4; ++k) {
    const double t = double(k) / 3, fovy = 60 * (1 + 2 * t) / 3;  // frame k: t = k/(N−1)
    const auto& frame = doc.at("frames").at(k);
    CHECK(frame.at("values").at("fovy").get<double>() == doctest::Approx(fovy).epsilon(1e-12));
    CHECK(slide::test::close(value(frame, "P_p"),
                             glm::perspective(fovy * deg, aspect, 1.0, 16.0), 1e-12));
  }
}

TEST_CASE("07_projection: with --frustum the animation grows the near rectangle to l,r,b,t") {
  TempDir dir;
  const auto doc =
      lesson_json("07_projection", dir, {"--frustum", "-0.3,0.9,-0.4,0.5", "--frames", "3"});
  const double corners[4] = {-0.3, 0.9, -0.4, 0.5};
  for (size_t k = 0; k < 3; ++k) {
    const double widen = (1 + 2 * (double(k) / 2)) / 3;  // 1/3, 2/3, 1
    for (size_t i = 0; i < 4; ++i)
      CHECK(doc.at("frames").at(k).at("values").at("frustum").at(i).get<double>() ==
            doctest::Approx(widen * corners[i]));
  }
}

TEST_CASE("07_projection: bad --fovy, --near, --far, --frustum and --mode exit 2") {
  const std::vector<std::vector<std::string>> cases = {
      {"--fovy", "180"},
      {"--near", "0"},
      {"--near", "2", "--far", "2"},
      {"--frustum", "0.9,-0.3,-0.4,0.5"},
      {"--frustum", "-0.3,0.9,0.5,0.5"},
      {"--mode", "stereo", "--frustum", "-1,1,-1,1"}};
  for (const auto& args : cases) check_rejected("07_projection", args, 2);
}

TEST_CASE("07_projection: --separation 0 gives both eyes the camera's own symmetric view") {
  TempDir dir;
  const hg::json::Value doc =
      lesson_json("07_projection", dir, {"--mode", "stereo", "--separation", "0"});
  const auto& frame = doc.at("frames").at(0);
  const glm::dmat4 V_left =
      hg::json::to_mat4(object(frame, "columns (left eye, camera)").at("view"));
  CHECK(V_left == hg::json::to_mat4(object(frame, "columns (right eye, camera)").at("view")));
  // With no offset stereo_frustum is the symmetric frustum of fovy: glm::perspective.
  CHECK(slide::test::close(value(frame, "P_p_left"),
                           glm::perspective(45 * deg, aspect, 1.0, 16.0), 1e-12));
}
