// gif.hpp: an animated GIF written a frame at a time, in the lesson's own colours.
//
// Each frame gets its own palette of at most 256 colours from libimagequant. From the
// second frame on, only the pixels that differ from what the viewer already shows are
// stored: the rest are transparent (the frame before stays, disposal "do not dispose"),
// and the frame is cropped to the box around the changed pixels. giflib writes the file.
// Memory stays one frame's worth however long the animation.
//
// What a viewer shows stays close to the frame given: a kept pixel is within
// `keep_tolerance` levels of it on every channel, a stored one within libimagequant's
// quantisation error (no dithering: the lessons' flat colours and antialiased edges
// quantise well without it, and dithering noise would defeat the transparency).
#pragma once

#include "io/encoders.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace hg {

// Frame k is shown from round(100 k / fps) centiseconds on (GIF delays are whole
// centiseconds), so the delays alternate where 100 / fps is not whole (30 fps: 3, 3, 4
// cs) and the animation keeps its length. Browsers slow delays under 2 cs to 10 cs, so
// rates above 50 play slowly there; rates that divide 100 (25, 50) play evenly.
int gif_delay_cs(int k, double fps);

class GifWriter final : public AnimationWriter {
 public:
  static constexpr int keep_tolerance = 6;  // levels of 255, per channel

  // Writes into `sink` (from its current position): the header now, frames on add(),
  // the trailer on close(). Throws std::runtime_error naming giflib's or libimagequant's
  // error; a write error of the sink is left to the sink to report.
  GifWriter(Sink& sink, int width, int height, double fps);
  ~GifWriter() override;
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  // One frame, RGB (8 bits per channel) of the size given above.
  void add(const Image& frame) override;
  void close() override;

 private:
  struct Gif;  // giflib's file
  std::unique_ptr<Gif> gif_;
  int width_, height_;
  double fps_;
  int frames_ = 0;
  std::vector<uint8_t> shown_;  // RGB of what a viewer shows after the last frame
};

}  // namespace hg
