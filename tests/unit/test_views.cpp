// Views: how a frame splits into columns and rows, and that every camera keeps its subject
// below the caption band and the heading (and uses the whole image with --plain).
#include "draw/view.hpp"
#include "math/slides.hpp"

#include <doctest/doctest.h>

namespace {

// The view over a whole image, as a Frame is, without the GL a Frame needs.
struct Whole : hg::View {
  explicit Whole(hg::Canvas& canvas) : View(canvas) {}
};

bool operator==(const hg::Viewport& a, const hg::Viewport& b) {
  return a.x == b.x && a.y == b.y && a.width == b.width && a.height == b.height;
}

// The highest image row (top-left origin) any of `points` lands on through `camera`.
double top_row(const hg::Camera& camera, const std::vector<glm::dvec3>& points, int height) {
  double top = 1e9;
  for (const glm::dvec3& p : points) {
    const glm::dvec4 clip = camera.projection * camera.view * glm::dvec4(p, 1);
    const hg::Viewport& v = camera.viewport;
    const glm::dvec3 w =
        slide::ndc_to_window(glm::dvec3(clip) / clip.w, v.x, v.y, v.width, v.height);
    top = std::min(top, height - w.y);
  }
  return top;
}

const std::vector<glm::dvec3> cube = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                      {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};

}  // namespace

TEST_CASE("views: columns split the scene left of the panel into equal parts") {
  hg::Canvas canvas(hg::Layout(1280, 720, false), "en");
  Whole whole(canvas);
  CHECK(whole.camera.viewport == hg::Viewport{0, 0, 860, 720});  // the panel is 420 wide
  auto [left, right] = whole.columns<2>();
  CHECK(left.camera.viewport == hg::Viewport{0, 0, 430, 720});
  CHECK(right.camera.viewport == hg::Viewport{430, 0, 430, 720});
}

TEST_CASE("views: rows share the height below the caption band equally") {
  hg::Canvas canvas(hg::Layout(1280, 720, false), "en");
  Whole whole(canvas);
  auto [top, bottom] = whole.rows<2>();
  const int band = 110, below = (720 - band) / 2;
  CHECK(bottom.camera.viewport == hg::Viewport{0, 0, 860, below});
  CHECK(top.camera.viewport == hg::Viewport{0, below, 860, below + band});  // owns the band
}

TEST_CASE("views: headings sit under the band in a top view, at the top of a lower one") {
  hg::Canvas canvas(hg::Layout(1280, 720, false), "hu");
  Whole whole(canvas);
  auto [top, bottom] = whole.rows<2>();
  top.heading({"top", "felső"});
  bottom.heading({"bottom", "alsó"});
  REQUIRE(canvas.labels.size() == 2);
  CHECK(canvas.labels[0].text == "felső");  // in --lang's language
  CHECK(canvas.labels[0].heading);
  CHECK(canvas.labels[0].pixel.y == 110 + 30);  // band, then the heading's baseline
  CHECK(canvas.labels[1].pixel.y == 720 - 305 + 30);
  CHECK(canvas.labels[0].pixel.x == 26);
}

TEST_CASE("views: fit and look_at keep the subject below the band and the heading") {
  hg::Canvas canvas(hg::Layout(1280, 720, false), "en");
  Whole whole(canvas);
  whole.fit(cube);
  CHECK(top_row(whole.camera, cube, 720) >= 110);
  auto [left, right] = whole.columns<2>();
  left.fit(cube, {.from = {0, 0.2, 1}, .fovy_degrees = 60});
  CHECK(top_row(left.camera, cube, 720) >= 110 + 40);
  right.look_at({0, 0, 6}, {0, 0, 0}, 40);
  // The centre is in the middle of the part below band and heading, not of the view.
  CHECK(top_row(right.camera, {{0, 0, 0}}, 720) == doctest::Approx(150 + (720 - 150) / 2.0));
}

TEST_CASE("views: --plain has no band, panel or heading room") {
  hg::Canvas canvas(hg::Layout(320, 180, true), "en");
  Whole whole(canvas);
  CHECK(whole.camera.viewport == hg::Viewport{0, 0, 320, 180});
  whole.look_at({0, 0, 6}, {0, 0, 0});
  CHECK(top_row(whole.camera, {{0, 0, 0}}, 180) == doctest::Approx(90));
  auto [top, bottom] = whole.rows<2>();
  CHECK(top.camera.viewport == hg::Viewport{0, 90, 320, 90});
  top.heading("nothing");
  CHECK(canvas.labels.empty());
}

TEST_CASE("views: through() letterboxes a camera's own screen, aspect kept, centred") {
  hg::Canvas canvas(hg::Layout(1280, 720, false), "en");
  Whole whole(canvas);
  auto [left, right] = whole.columns<2>();
  right.through(glm::dmat4(1.0), glm::dmat4(1.0), 4.0 / 3.0);
  const hg::Viewport& v = right.camera.viewport;
  CHECK(v.width == 430);  // as wide as the view; the height follows the aspect
  CHECK(v.height == int(430 / (4.0 / 3.0)));
  CHECK(v.x == 430);
  CHECK(v.y + v.height <= 720 - 110 - 40);  // below band and heading
}

TEST_CASE("views: a tall image puts the panel below the scene, across the whole width") {
  const hg::Layout tall(720, 1280, false);  // scale min(720/840, 1280/1280) = 6/7
  CHECK(tall.tall());
  CHECK(tall.scale() == doctest::Approx(720.0 / 840));
  const hg::Area panel = tall.panel();  // 400 px of the design, 343 here
  CHECK(panel.x == 0);
  CHECK(panel.width == 720);
  CHECK(panel.bottom() == 1280);
  CHECK(tall.scene() == hg::Viewport{0, panel.height, 720, 1280 - panel.height});
  // 1280x720 is the design itself; 3840x2160 is it three times over.
  CHECK(hg::Layout(1280, 720, false).scale() == 1);
  CHECK(hg::Layout(3840, 2160, false).panel().width == 3 * 420);
}

TEST_CASE("views: captions are refused below 640x360 (420x640 tall), never with --plain") {
  CHECK_FALSE(hg::captions_refused(640, 360));
  CHECK_FALSE(hg::captions_refused(420, 640));
  CHECK_FALSE(hg::captions_refused(16384, 16384));
  CHECK(hg::captions_refused(639, 360));
  CHECK(hg::captions_refused(640, 359));
  CHECK(hg::captions_refused(419, 640));
  CHECK(hg::captions_refused(64, 64));
  CHECK(hg::captions_refused(16, 4096)->rfind("--size 16x4096: captions need", 0) == 0);
  // --plain: the option checks ask only without it (tests/unit/test_cli.cpp).
  CHECK(hg::Layout(16, 4096, true).scene() == hg::Viewport{0, 0, 16, 4096});
}
