// convert_image IN OUT: IN rewritten in the format OUT's extension names (.jpg, .bmp, ...),
// through OpenImageIO, so that the compare test has real images of other formats to give
// homogen-compare without a converter installed (Debian's oiiotool is a separate package).
#include <OpenImageIO/imagebuf.h>

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: convert_image IN OUT\n");
    return 2;
  }
  OIIO::ImageBuf image(argv[1]);
  if (!image.read() || !image.write(argv[2])) {
    std::fprintf(stderr, "convert_image: %s\n", image.geterror().c_str());
    return 3;
  }
  return 0;
}
