// 00_pipeline: one vertex through M, V, P, the divide and the viewport, checked against the
// slide's formulas and GLM (lookAt, perspective, project); p_window is where p is drawn.
#include "../support/lesson.hpp"
#include "math/slides.hpp"

#include <glm/gtc/matrix_transform.hpp>  // glm::lookAt, perspective, project
#include "../support/png.hpp"

#include <cmath>
#include <numbers>

using namespace hg::test;

namespace {

constexpr double deg = std::numbers::pi / 180;
// The lesson's camera and model placement (its header comment and panel).
const glm::dvec3 eye{2.8, 1.6, 0.8}, centre{1.4, 0.45, -1.2}, t{1.4, 0.5, -1.2};
constexpr double fovy = 40 * deg, aspect = 4.0 / 3.0, N = 0.6, F = 4.2;

glm::dvec4 vec4(const hg::json::Value& v) { return {vec3(v), v.at(3).get<double>()}; }

// Every stage of one frame against the slides and GLM, for model angle phi (degrees).
void check_pipeline(const hg::json::Value& frame, glm::dvec3 p, double phi) {
  const hg::json::Value& values = frame.at("values");
  CHECK(values.at("phi").get<double>() == doctest::Approx(phi).epsilon(1e-12));
  const glm::dmat4 M = value(frame, "M"), V = value(frame, "V"), P = value(frame, "P");
  // M = T(t) Ry(φ); as GLM builds it: translate, then rotate about y.
  CHECK(slide::test::close(M, slide::T(t) * slide::Ry(phi * deg), 1e-12));
  CHECK(slide::test::close(
      M, glm::rotate(glm::translate(glm::dmat4(1.0), t), phi * deg, {0, 1, 0}), 1e-12));
  CHECK(slide::test::close(V, glm::lookAt(eye, centre, {0, 1, 0}), 1e-12));
  CHECK(slide::is_rigid(V));  // "eltolás és elforgatás"
  CHECK(slide::test::close(P, glm::perspective(fovy, aspect, N, F), 1e-12));
  const slide::Frustum fr = slide::frustum_from_fovy(fovy, aspect, N);
  CHECK(slide::test::close(P, slide::minus_P_p(fr.l, fr.r, fr.b, fr.t, -N, -F),
                           1e-12));  // erratum 4

  CHECK(vec3(values.at("p_object")) == p);
  const glm::dvec4 world = M * slide::point(p), eye_p = V * world, q = P * eye_p;
  CHECK(slide::test::close(vec3(values.at("p_world")), glm::dvec3(world), 1e-12));
  CHECK(slide::test::close(vec3(values.at("p_eye")), glm::dvec3(eye_p), 1e-12));
  const glm::dvec4 clip = vec4(values.at("p_clip"));
  CHECK(slide::test::close(clip, q, 1e-12));
  CHECK(clip.w == doctest::Approx(-eye_p.z).epsilon(1e-12));  // P's last row (0, 0, −1, 0)
  CHECK(clip.w > 0);
  const glm::dvec3 ndc = vec3(values.at("p_ndc"));
  CHECK(slide::test::close(ndc, glm::dvec3(clip) / clip.w, 1e-12));  // the divide by w

  // The window: the slide's viewport mapping, and glm::project (depth range [0, 1]).
  const hg::json::Value& vp = values.at("viewport");
  const glm::dvec4 viewport{vp.at(0).get<double>(), vp.at(1).get<double>(),
                            vp.at(2).get<double>(), vp.at(3).get<double>()};
  const glm::dvec3 window = vec3(values.at("p_window"));
  CHECK(slide::test::close(window, glm::project(p, V * M, P, viewport), 1e-9));
  CHECK(slide::test::close(
      glm::dvec4(window, 1.0),
      slide::viewport(viewport[0], viewport[1], viewport[2], viewport[3]) * glm::dvec4(ndc, 1),
      1e-9));
  // p_window is where the window view draws p: its marker's centre, through its own camera.
  const hg::json::Value& marker = object(frame, "p (window)");
  CHECK(hg::json::to_mat4(marker.at("view")) == V);
  CHECK(hg::json::to_mat4(marker.at("projection")) == P);
  CHECK(marker.at("viewport") == vp);
  const glm::dvec3 centre_drawn = slide::translation_of(hg::json::to_mat4(marker.at("model")));
  CHECK(slide::test::close(glm::project(centre_drawn, V, P, viewport), window, 1e-9));

  // The same M on a point (w = 1) and a direction (w = 0): only the point is moved.
  CHECK(slide::test::close(vec4(values.at("o_world")), glm::dvec4(t, 1), 1e-12));
  CHECK(slide::test::close(vec4(values.at("x_world")),
                           glm::dvec4(std::cos(phi * deg), 0, -std::sin(phi * deg), 0), 1e-12));
}

}  // namespace

TEST_CASE("00_pipeline: every stage is M, V, P, the divide by w and the viewport") {
  TempDir dir;
  const glm::dvec3 p{-0.3, 0.8, 1};
  const hg::json::Value doc =
      lesson_json("00_pipeline", dir, {"--point", "-0.3,0.8,1", "--frames", "3"});
  for (size_t k = 0; k < 3; ++k) {
    INFO("frame " << k);
    check_pipeline(doc.at("frames").at(k), p, 30 + 360 * double(k) / 2);  // φ: 30° → 390°
  }
  // The model turns, the vertex in object space does not: its world position moves.
  const auto& values = doc.at("frames").at(1).at("values");  // the middle frame, φ = 210°
  CHECK(vec3(values.at("p_object")) == p);
  CHECK(glm::length(vec3(values.at("p_world")) -
                    vec3(doc.at("frames").at(0).at("values").at("p_world"))) > 0.5);
}

TEST_CASE("00_pipeline: the default vertex is drawn, orange, at p_window") {
  TempDir dir;
  const Run r = run({lesson("00_pipeline"), "--plain", "--size", "640x360", "--out",
                     (dir.path / "r.png").string(), "--json", (dir.path / "r.json").string()});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const hg::json::Value frame = hg::json::parse(slurp(dir.path / "r.json")).at("frames").at(0);
  check_pipeline(frame, {0.5, 0.5, 0.5}, 390);  // a still is the animation's last frame
  const glm::dvec3 window = vec3(frame.at("values").at("p_window"));
  const hg::Image image = read_png(dir.path / "r.png");
  // GL rows run up from the bottom, image rows down from the top
  const unsigned char* pixel = image.at(int(window.x), 360 - 1 - int(window.y));
  const float rgb[3] = {pixel[0] / 255.0f, pixel[1] / 255.0f, pixel[2] / 255.0f};
  // hg::color::accent (0.93, 0.58, 0.20), lit or not: red > green > blue, red over 1.5 blue;
  // the cube (0.33, 0.55, 0.78) and the background (0.965, 0.96, 0.945) are neither.
  INFO("rgb " << rgb[0] << " " << rgb[1] << " " << rgb[2]);
  CHECK(rgb[0] > 1.5f * rgb[2]);
  CHECK(rgb[1] > rgb[2]);
}

TEST_CASE("00_pipeline: --point outside [-1, 1]³ or malformed exits 2") {
  check_rejected("00_pipeline", {"--point", "0,1.5,0"}, 2);
  check_rejected("00_pipeline", {"--point", "0.5,0.5"}, 2);
}
