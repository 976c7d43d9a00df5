// Lesson-like frames for the animation encoders' tests, how far a decoded frame is from
// the frame given, and a sink that keeps the bytes in memory.
#pragma once

#include "base/image.hpp"
#include "base/memory_sink.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace test_frames {

constexpr int W = 192, H = 108;

// A light background, a shaded (gradient) square moved right by `k` pixels, a fixed red
// line two pixels thick, and one antialiased-looking grey edge.
inline hg::Image frame(int k) {
  hg::Image image(W, H);
  std::vector<uint8_t>& rgb = image.pixels;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      uint8_t* p = &rgb[3 * (y * W + x)];
      p[0] = 245, p[1] = 245, p[2] = 240;
      if (y == 40 || y == 41) p[0] = 200, p[1] = 40, p[2] = 40;
      if (x >= 10 + k && x < 40 + k && y >= 8 && y < 38) {
        p[0] = uint8_t(40 + 2 * (x - 10 - k)), p[1] = uint8_t(80 + y), p[2] = 180;
      }
      if (x == 70) p[0] = p[1] = p[2] = uint8_t(128 + y);
    }
  return image;
}

// The share of the pixels of `shown` (RGB, W × H) more than 24 levels off `given` on
// some channel.
inline double share_off(const std::vector<uint8_t>& shown, const hg::Image& given) {
  const std::vector<uint8_t>& rgb = given.pixels;
  int off = 0;
  for (int i = 0; i < W * H; ++i)
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(shown[3 * i + c]) - int(rgb[3 * i + c])) > 24) {
        ++off;
        break;
      }
  return double(off) / (W * H);
}

using hg::MemorySink;  // an encoder's file in memory

}  // namespace test_frames
