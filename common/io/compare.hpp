// Two images compared channel by channel, the way the golden tests judge a lesson's
// picture (tests/golden/golden.cpp) and homogen-compare (tools/compare/) judges any pair.
#pragma once

#include "base/image.hpp"

#include <OpenImageIO/imagebuf.h>

#include <filesystem>

namespace hg {

// The golden tests' limits, and homogen-compare's defaults. Same Mesa, any backend or
// thread count: bit-identical pixels (docs/HEADLESS.md), so both are far above what a
// correct render shows and far below a wrong one.
// max: an antialiased edge pixel of a neighbouring Mesa release may move by about a
// third of the object/background contrast; a missing or misplaced object differs by
// 0.6 or more (object blue vs background in red, arrow orange vs background in blue).
inline constexpr double golden_max = 0.5;
// mean: the ghost alone (alpha 0.28, about 0.15 per channel over a few % of the image)
// moves the mean by ~0.004; one level in 255 over the whole image is 0.004.
inline constexpr double golden_mean = 0.002;

// |a − b| per channel, channel values in [0, 1].
struct Difference {
  double max = 0;                             // the largest difference
  double mean = 0;                            // over every channel of every pixel
  int max_x = 0, max_y = 0, max_channel = 0;  // where the largest is (origin top-left)
  long long over = 0;                         // pixels with a channel over the max limit
};

// The PNG image in `path`, read whole; std::runtime_error naming the path and the reason,
// in one line: a missing file, another format (named from its first bytes: "a JPEG file,
// not a PNG"), a truncated or damaged PNG (libpng's own error line is kept off stderr).
OIIO::ImageBuf read_image(const std::filesystem::path& path);

// True if a and b have the same width, height and channel count (else nothing compares).
bool same_shape(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b);

// Compares two images of the same shape; `over` counts against `max_limit`.
Difference compare(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, double max_limit);

bool within(const Difference& d, double max_limit, double mean_limit);

// The colour channels as 8-bit RGB.
Image to_image(const OIIO::ImageBuf& image);

// |a − b| × 4 of the colour channels: small differences made visible.
Image difference_image(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b);

}  // namespace hg
