// same_as_window WINDOW_ID IMAGE.ppm: whether an X window shows IMAGE (a binary PPM, P6)
// pixel for pixel, read back from the X server (XGetImage): exit 0 if so, 1 with the
// number of pixels that differ (or a size that does not match), 2 on bad arguments.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {

// The next number of a PPM header, past whitespace and # comments.
long header_number(std::istream& in) {
  for (;;) {
    const int c = in.peek();
    if (c == '#') {
      std::string comment;
      std::getline(in, comment);
    } else if (c == ' ' || c == '\n' || c == '\r' || c == '\t') {
      in.get();
    } else {
      break;
    }
  }
  long value = -1;
  in >> value;
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: same_as_window WINDOW_ID IMAGE.ppm\n");
    return 2;
  }
  std::ifstream in(argv[2], std::ios::binary);
  std::string magic;
  in >> magic;
  const long width = header_number(in), height = header_number(in), top = header_number(in);
  in.get();  // the one whitespace before the pixels
  if (!in || magic != "P6" || width <= 0 || height <= 0 || top != 255) {
    std::fprintf(stderr, "same_as_window: %s is not an 8-bit binary PPM\n", argv[2]);
    return 2;
  }
  std::vector<unsigned char> pixels(size_t(width) * size_t(height) * 3);
  if (!in.read(reinterpret_cast<char*>(pixels.data()), std::streamsize(pixels.size()))) {
    std::fprintf(stderr, "same_as_window: %s is cut short\n", argv[2]);
    return 2;
  }
  Display* display = XOpenDisplay(nullptr);
  if (!display) {
    std::fprintf(stderr, "same_as_window: cannot open the display\n");
    return 2;
  }
  const auto window = static_cast<::Window>(std::strtoul(argv[1], nullptr, 0));
  XWindowAttributes attributes{};
  if (!XGetWindowAttributes(display, window, &attributes)) {
    std::fprintf(stderr, "same_as_window: no window %s\n", argv[1]);
    return 2;
  }
  if (attributes.width != width || attributes.height != height) {
    std::printf("the window is %dx%d, the image %ldx%ld\n", attributes.width, attributes.height,
                width, height);
    return 1;
  }
  XImage* image =
      XGetImage(display, window, 0, 0, unsigned(width), unsigned(height), AllPlanes, ZPixmap);
  if (!image) {
    std::fprintf(stderr, "same_as_window: cannot read window %s\n", argv[1]);
    return 2;
  }
  // Each channel from its mask: 8 bits each on a 24-bit visual.
  const auto channel = [](unsigned long pixel, unsigned long mask) {
    int shift = 0;
    while (mask && !(mask & 1)) mask >>= 1, ++shift;
    return static_cast<unsigned char>((pixel >> shift) & mask);
  };
  long differ = 0;
  for (long y = 0; y < height; ++y)
    for (long x = 0; x < width; ++x) {
      const unsigned long pixel = XGetPixel(image, int(x), int(y));
      const unsigned char* want = pixels.data() + (size_t(y) * size_t(width) + size_t(x)) * 3;
      differ += channel(pixel, image->red_mask) != want[0] ||
                channel(pixel, image->green_mask) != want[1] ||
                channel(pixel, image->blue_mask) != want[2];
    }
  XDestroyImage(image);
  XCloseDisplay(display);
  if (differ) std::printf("%ld of %ld pixels differ\n", differ, width * height);
  return differ ? 1 : 0;
}
