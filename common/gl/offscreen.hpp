// The render target: an FBO with multisampled colour and depth-stencil renderbuffers,
// resolved by a blit into a single-sampled one and read back top row first. The stencil
// holds where objects were drawn (the renderer marks it), read back as the Coverage.
#pragma once

#include "base/image.hpp"

namespace hg {

class Offscreen {
 public:
  // samples 0 = no MSAA. Sizes or sample counts above the context's limits are usage
  // errors that name the limit; an incomplete framebuffer is a ResourceError.
  Offscreen(int width, int height, int samples);
  ~Offscreen();
  Offscreen(const Offscreen&) = delete;
  Offscreen& operator=(const Offscreen&) = delete;

  void bind();               // makes this the draw framebuffer
  Image read_rgb();          // resolves and reads back: 8-bit RGB, row 0 at the top
  Coverage read_coverage();  // the stencil, resolved and read back the same way

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  // Makes the read framebuffer the one that holds `buffers` (GL_*_BUFFER_BIT) single-
  // sampled: the draw framebuffer, or the resolve one after a blit into it.
  void resolve(unsigned buffers);

  int width_, height_, samples_;
  unsigned draw_fbo_ = 0, colour_rb_ = 0, depth_rb_ = 0;  // multisampled when samples_ > 0
  unsigned resolve_fbo_ = 0, resolve_rb_ = 0, resolve_depth_rb_ = 0;  // when samples_ > 0
};

// glReadPixels rows run bottom-up; images run top-down. Flips `rows` rows of `row_bytes`.
void flip_rows(unsigned char* pixels, int row_bytes, int rows);

// The GL limits that bound --size and --samples on this context.
int max_samples();
int max_renderbuffer_size();

}  // namespace hg
