// image.hpp: a picture in memory, as the readback, the captions and the encoders pass it:
// 8-bit RGB, rows packed, row 0 at the top.
#pragma once

#include <algorithm>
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

// Where the picture shows a drawn object: 1 on an object's pixels (a ghost's too) and a
// line's, 0 on the background and the ground grid; rows as an Image's. Labels are placed
// off it.
struct Coverage {
  int width = 0, height = 0;
  std::vector<unsigned char> covered;  // width × height, empty when nothing was read

  // How many pixels of the box x, y, w × h (clipped to the picture) are covered.
  int count(int x, int y, int w, int h) const {
    if (covered.empty()) return 0;
    int n = 0;
    for (int row = std::max(y, 0); row < std::min(y + h, height); ++row)
      for (int column = std::max(x, 0); column < std::min(x + w, width); ++column)
        n += covered[size_t(row) * size_t(width) + size_t(column)];
    return n;
  }
};

}  // namespace hg
