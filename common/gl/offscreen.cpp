// offscreen.cpp: the render target: MSAA framebuffer, resolve, colour and stencil readback.
#include "gl/offscreen.hpp"

#include "base/error.hpp"
#include "gl/gl.hpp"

#include <algorithm>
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

// "a 640x360 framebuffer with 4x MSAA": what a renderbuffer is for, in its errors.
std::string describe(int width, int height, int samples) {
  return "a " + std::to_string(width) + "x" + std::to_string(height) + " framebuffer " +
         (samples > 0 ? "with " + std::to_string(samples) + "x MSAA" : "without MSAA");
}

unsigned make_renderbuffer(GLenum format, int samples, int width, int height,
                           const std::string& framebuffer) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  if (samples > 0)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  // Read here in every build, not only by HG_GL_CHECK in debug ones: running out of memory
  // is the user's size, not a bug. The spec says GL_OUT_OF_MEMORY; Mesa sets no error and
  // leaves the renderbuffer 0x0, which would otherwise surface as an incomplete framebuffer.
  const GLenum error = glGetError();
  GLint allocated_width = 0;
  glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &allocated_width);
  if (error == GL_OUT_OF_MEMORY)
    throw ResourceError("not enough graphics memory for " + framebuffer +
                        " (GL_OUT_OF_MEMORY)");
  if (error != GL_NO_ERROR)
    throw ResourceError("glRenderbufferStorage for " + framebuffer +
                        " failed: " + gl::error_name(error));
  if (allocated_width != width)
    throw ResourceError("not enough graphics memory for " + framebuffer +
                        ": the driver gave a " + std::to_string(allocated_width) +
                        "-pixel-wide renderbuffer");
  return rb;
}

unsigned make_framebuffer(unsigned colour, unsigned depth, const std::string& framebuffer) {
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (depth)
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              depth);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw ResourceError(framebuffer + " is incomplete: " + gl::framebuffer_status_name(status));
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
  const std::string draw = describe(width, height, samples);
  colour_rb_ = make_renderbuffer(GL_RGBA8, samples, width, height, draw);
  depth_rb_ = make_renderbuffer(GL_DEPTH24_STENCIL8, samples, width, height, draw);
  draw_fbo_ = make_framebuffer(colour_rb_, depth_rb_, draw);
  if (samples > 0) {
    const std::string resolve = describe(width, height, 0) + ", the MSAA resolve target";
    resolve_rb_ = make_renderbuffer(GL_RGBA8, 0, width, height, resolve);
    resolve_depth_rb_ = make_renderbuffer(GL_DEPTH24_STENCIL8, 0, width, height, resolve);
    resolve_fbo_ = make_framebuffer(resolve_rb_, resolve_depth_rb_, resolve);
  }
  glDisable(GL_DITHER);  // dithering would make pixels differ between drivers
  HG_GL_CHECK();
}

Offscreen::~Offscreen() {
  const GLuint fbos[] = {draw_fbo_, resolve_fbo_};
  const GLuint rbs[] = {colour_rb_, depth_rb_, resolve_rb_, resolve_depth_rb_};
  glDeleteFramebuffers(2, fbos);
  glDeleteRenderbuffers(4, rbs);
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

void Offscreen::resolve(unsigned buffers) {
  GLuint source = draw_fbo_;
  if (samples_ > 0) {  // a stencil resolves by taking one sample of each pixel
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, buffers, GL_NEAREST);
    source = resolve_fbo_;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);  // RGB rows of odd widths are not 4-byte aligned
}

Image Offscreen::read_rgb() {
  resolve(GL_COLOR_BUFFER_BIT);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  Image image(width_, height_);
  unsigned char* pixels = image.pixels.data();
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, pixels);
  HG_GL_CHECK();
  flip_rows(pixels, width_ * 3, height_);
  return image;
}

Coverage Offscreen::read_coverage() {
  resolve(GL_STENCIL_BUFFER_BIT);
  Coverage coverage{width_, height_, std::vector<unsigned char>(size_t(width_) * height_)};
  glReadPixels(0, 0, width_, height_, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE,
               coverage.covered.data());
  HG_GL_CHECK();
  flip_rows(coverage.covered.data(), width_, height_);
  return coverage;
}

}  // namespace hg
