// A PNG read into an hg::Image (8-bit RGB) with libpng's simplified API, for the tests
// that look at a lesson's pixels: libpng is light, where OpenImageIO would add its 260
// libraries to the start of every lesson test.
#pragma once

#include "base/image.hpp"

#include <png.h>
#include <glm/glm.hpp>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace hg::test {

inline Image read_png(const std::filesystem::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error("cannot read " + path.string() + ": " + png.message);
  png.format = PNG_FORMAT_RGB;
  Image image(int(png.width), int(png.height));
  if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr))
    throw std::runtime_error("cannot read " + path.string() + ": " + png.message);
  return image;
}

// The colour of the pixel at `p` (top-left origin, as pixel_of gives), channels in [0, 1].
inline glm::dvec3 colour_at(const Image& image, glm::dvec2 p) {
  const unsigned char* rgb = image.at(int(p.x), int(p.y));
  return glm::dvec3(rgb[0], rgb[1], rgb[2]) / 255.0;
}

}  // namespace hg::test
