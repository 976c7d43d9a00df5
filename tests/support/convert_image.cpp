// convert_image IN OUT [--nudge PERCENT]: IN rewritten in the format OUT's extension names
// (.jpg, .bmp, ...), through OpenImageIO, so that the compare test has real images of other
// formats to give homogen-compare without a converter installed (Debian's oiiotool is a
// separate package). --nudge moves the red channel of PERCENT % of the pixels (every
// 100/PERCENT-th) by one level in 255: the smallest change a golden must still catch.
#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::strcmp(argv[3], "--nudge") == 0)) {
    std::fprintf(stderr, "usage: convert_image IN OUT [--nudge PERCENT]\n");
    return 2;
  }
  OIIO::ImageBuf image(argv[1]);
  if (!image.read(0, 0, true, OIIO::TypeDesc::UINT8)) {
    std::fprintf(stderr, "convert_image: %s\n", image.geterror().c_str());
    return 3;
  }
  if (argc == 5) {
    const long every = std::lround(100.0 / std::atof(argv[4]));
    auto* pixels = static_cast<unsigned char*>(image.localpixels());
    const long count = long(image.spec().width) * image.spec().height;
    for (long p = 0; p < count; p += every) {
      unsigned char& red = pixels[p * image.spec().nchannels];
      red = red == 255 ? 254 : red + 1;
    }
  }
  if (!image.write(argv[2])) {
    std::fprintf(stderr, "convert_image: %s\n", image.geterror().c_str());
    return 3;
  }
  return 0;
}
