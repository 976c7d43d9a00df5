// compare.cpp: two images compared channel by channel, as the golden tests judge them.
#include "io/compare.hpp"

#include "io/png_check.hpp"

#include <OpenImageIO/imagebufalgo.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace hg {

namespace IBA = OIIO::ImageBufAlgo;

namespace {

// What a file's first bytes say it is: "PNG" for PNG's signature, else the name of another
// image format, else empty.
std::string format_of(std::string_view head) {
  const struct {
    std::string_view magic, name;
  } formats[] = {{"\x89PNG\r\n\x1a\n", "PNG"},
                 {"\xff\xd8\xff", "a JPEG"},
                 {"BM", "a BMP"},
                 {"GIF8", "a GIF"},
                 {std::string_view("II*\0", 4), "a TIFF"},
                 {std::string_view("MM\0*", 4), "a TIFF"}};
  for (const auto& [magic, name] : formats)
    if (head.substr(0, magic.size()) == magic) return std::string(name);
  return "";
}

}  // namespace

OIIO::ImageBuf read_image(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + name + ": " + std::strerror(errno));
  char head[8] = {};
  in.read(head, sizeof head);
  const std::string format = format_of({head, size_t(in.gcount())});
  if (format != "PNG")
    throw std::runtime_error(name + ": " + (format.empty() ? "not" : format + " file, not") +
                             " a PNG (only PNG images are compared)");
  // A damaged PNG is told here: libpng, under OpenImageIO, would add a line of its own.
  if (const std::string fault = png_fault(path); !fault.empty())
    throw std::runtime_error("cannot read " + name + ": " + fault);
  OIIO::ImageBuf image(name);
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw std::runtime_error("cannot read " + name + ": " + image.geterror());
  return image;
}

bool same_shape(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
  const OIIO::ImageSpec &x = a.spec(), &y = b.spec();
  return x.width == y.width && x.height == y.height && x.nchannels == y.nchannels;
}

Difference compare(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, double max_limit) {
  // result.error only says that some pixel passed failthresh; the verdict is within().
  const IBA::CompareResults result = IBA::compare(a, b, float(max_limit), 0.0f);
  return {.max = result.maxerror,
          .mean = result.meanerror,
          .max_x = result.maxx,
          .max_y = result.maxy,
          .max_channel = result.maxc,
          .over = static_cast<long long>(result.nfail)};
}

bool within(const Difference& d, double max_limit, double mean_limit) {
  return d.max <= max_limit && d.mean <= mean_limit;
}

Image to_image(const OIIO::ImageBuf& image) {
  Image rgb(image.spec().width, image.spec().height);
  image.get_pixels(OIIO::ROI(0, rgb.width, 0, rgb.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8,
                   rgb.pixels.data());
  return rgb;
}

Image difference_image(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
  return to_image(IBA::mul(IBA::absdiff(a, b), 4.0f));
}

}  // namespace hg
