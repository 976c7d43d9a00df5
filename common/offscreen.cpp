#include "offscreen.hpp"

#include "error.hpp"
#include "gl.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace hg {

int max_samples() {
  GLint value = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &value);
  return value;
}

int max_renderbuffer_size() {
  GLint value = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &value);
  return value;
}

namespace {

unsigned make_renderbuffer(GLenum format, int samples, int width, int height) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 0)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  HG_GL_CHECK();
  return rb;
}

unsigned make_framebuffer(unsigned colour, unsigned depth) {
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (depth)
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw ResourceError("framebuffer incomplete (status 0x" + [&] {
      char hex[16];
      std::snprintf(hex, sizeof hex, "%04X", status);
      return std::string(hex);
    }() + ")");
  return fbo;
}

}  // namespace

Offscreen::Offscreen(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
  if (const int limit = max_samples(); samples > limit)
    throw UsageError("--samples " + std::to_string(samples) +
                     " is above this context's GL_MAX_SAMPLES (" + std::to_string(limit) + ")");
  if (const int limit = max_renderbuffer_size(); std::max(width, height) > limit)
    throw UsageError("--size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is above this context's GL_MAX_RENDERBUFFER_SIZE (" +
                     std::to_string(limit) + ")");
  colour_rb_ = make_renderbuffer(GL_RGBA8, samples, width, height);
  depth_rb_ = make_renderbuffer(GL_DEPTH_COMPONENT24, samples, width, height);
  draw_fbo_ = make_framebuffer(colour_rb_, depth_rb_);
  if (samples > 0) {
    resolve_rb_ = make_renderbuffer(GL_RGBA8, 0, width, height);
    resolve_fbo_ = make_framebuffer(resolve_rb_, 0);
  }
  glDisable(GL_DITHER);  // dithering would make pixels differ between drivers
  HG_GL_CHECK();
}

Offscreen::~Offscreen() {
  const GLuint fbos[] = {draw_fbo_, resolve_fbo_};
  const GLuint rbs[] = {colour_rb_, depth_rb_, resolve_rb_};
  glDeleteFramebuffers(2, fbos);
  glDeleteRenderbuffers(3, rbs);
}

void Offscreen::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  glViewport(0, 0, width_, height_);
}

void flip_rows(unsigned char* pixels, int row_bytes, int rows) {
  for (int top = 0, bottom = rows - 1; top < bottom; ++top, --bottom)
    std::swap_ranges(pixels + size_t(top) * row_bytes, pixels + size_t(top + 1) * row_bytes,
                     pixels + size_t(bottom) * row_bytes);
}

OIIO::ImageBuf Offscreen::read_rgb() {
  GLuint source = draw_fbo_;
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    source = resolve_fbo_;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);  // RGB rows of odd widths are not 4-byte aligned
  OIIO::ImageBuf image(OIIO::ImageSpec(width_, height_, 3, OIIO::TypeDesc::UINT8));
  auto* pixels = static_cast<unsigned char*>(image.localpixels());
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, pixels);
  HG_GL_CHECK();
  flip_rows(pixels, width_ * 3, height_);
  return image;
}

}  // namespace hg
