#include "compare.hpp"

#include <OpenImageIO/imagebufalgo.h>

#include <stdexcept>

namespace hg {

namespace IBA = OIIO::ImageBufAlgo;

OIIO::ImageBuf read_image(const std::filesystem::path& path) {
  OIIO::ImageBuf image(path.string());
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT))
    throw std::runtime_error("cannot read " + path.string() + ": " + image.geterror());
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

OIIO::ImageBuf difference_image(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b) {
  return IBA::mul(IBA::absdiff(a, b), 4.0f).copy(OIIO::TypeDesc::UINT8);
}

}  // namespace hg
