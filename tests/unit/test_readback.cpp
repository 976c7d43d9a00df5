// Readback orientation: image row 0 is the top of the picture on every backend; GL error
// reports.
#include "base/error.hpp"
#include "gl/context.hpp"
#include "gl/gl.hpp"
#include "gl/offscreen.hpp"

#include <doctest/doctest.h>

namespace {

// Clears the GL top-left quadrant (GL's origin is bottom-left) to red, the rest black.
hg::Image render_top_left_red(int width, int height, int samples) {
  hg::Offscreen target(width, height, samples);
  target.bind();
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, height / 2, width / 2, height - height / 2);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  return target.read_rgb();
}

float red(const hg::Image& image, int x, int y) { return image.at(x, y)[0] / 255.0f; }

}  // namespace

TEST_CASE("readback: the top-left of the picture is pixel (0, 0), odd width, no MSAA") {
  hg::GLContext context;
  const hg::Image image = render_top_left_red(7, 5, 0);  // 7*3 bytes: unaligned rows
  CHECK(red(image, 0, 0) == 1.0f);
  CHECK(red(image, 2, 0) == 1.0f);
  CHECK(red(image, 0, 4) == 0.0f);  // bottom-left
  CHECK(red(image, 6, 0) == 0.0f);  // top-right
}

TEST_CASE("readback: the MSAA resolve keeps the same orientation") {
  hg::GLContext context;
  const int samples = std::min(4, hg::max_samples());
  const hg::Image image = render_top_left_red(9, 6, samples);
  CHECK(red(image, 0, 0) == 1.0f);
  CHECK(red(image, 0, 5) == 0.0f);
  CHECK(red(image, 8, 0) == 0.0f);
}

TEST_CASE("readback: flip_rows reverses the row order") {
  unsigned char rows[] = {1, 1, 2, 2, 3, 3};  // three rows of two bytes
  hg::flip_rows(rows, 2, 3);
  CHECK(rows[0] == 3);
  CHECK(rows[2] == 2);
  CHECK(rows[4] == 1);
}

TEST_CASE("readback: --samples above GL_MAX_SAMPLES is a usage error naming the maximum") {
  hg::GLContext context;
  const int above = hg::max_samples() + 1;
  const std::string maximum = "GL_MAX_SAMPLES (" + std::to_string(above - 1) + ")";
  CHECK_THROWS_WITH_AS(hg::Offscreen(8, 8, above), doctest::Contains(maximum.c_str()),
                       hg::UsageError);
}

#ifdef HOMOGEN_GL_CHECKS
TEST_CASE("gl: a GL error is reported with its name and call site (debug builds)") {
  hg::GLContext context;
  glBindFramebuffer(GL_FRAMEBUFFER, 12345);  // not a framebuffer name: GL_INVALID_OPERATION
  try {
    HG_GL_CHECK();
    FAIL("no error reported");
  } catch (const hg::ResourceError& e) {
    const std::string what = e.what();
    CHECK(what.find("GL_INVALID_OPERATION") != std::string::npos);
    CHECK(what.find("test_readback.cpp:") != std::string::npos);
  }
}
#endif
