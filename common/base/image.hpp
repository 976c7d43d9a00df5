// image.hpp: a picture in memory, as the readback, the captions and the encoders pass it:
// 8-bit RGB, rows packed, row 0 at the top.
#pragma once

#include <cstddef>
#include <vector>

namespace hg {

struct Image {
  Image() = default;
  Image(int w, int h) : width(w), height(h), pixels(size_t(w) * size_t(h) * 3) {}

  unsigned char* at(int x, int y) {
    return pixels.data() + (size_t(y) * size_t(width) + size_t(x)) * 3;
  }
  const unsigned char* at(int x, int y) const {
    return pixels.data() + (size_t(y) * size_t(width) + size_t(x)) * 3;
  }

  int width = 0, height = 0;
  std::vector<unsigned char> pixels;  // width × height × 3 bytes
};

}  // namespace hg
