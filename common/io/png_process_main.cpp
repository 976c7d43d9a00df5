// homogen-png: a lesson's still as a PNG, in a process of its own (png_process.hpp).
// It answers the lesson's requests on descriptor 3 (png_process_wire.hpp) until the
// lesson closes its end, and writes no file: the lesson writes the bytes it answers.
#include "base/image.hpp"
#include "base/memory_sink.hpp"
#include "io/png.hpp"
#include "io/png_process_wire.hpp"

#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace wire = hg::png_wire;

namespace {

bool answer(char status, const void* data, uint64_t size) {
  return wire::send_all(wire::descriptor, &status, 1) &&
         wire::send_all(wire::descriptor, &size, sizeof size) &&
         wire::send_all(wire::descriptor, data, size);
}

}  // namespace

int main() {
  for (char kind = 0; wire::receive(wire::descriptor, &kind, 1);) {
    int32_t size[2] = {0, 0};
    if (kind != 'P' || !wire::receive(wire::descriptor, size, sizeof size)) return 2;
    if (size[0] <= 0 || size[1] <= 0 || int64_t(size[0]) * size[1] > wire::most_pixels)
      return 2;
    hg::Image image(size[0], size[1]);
    if (!wire::receive(wire::descriptor, image.pixels.data(), image.pixels.size())) return 2;
    std::vector<unsigned char> bytes;
    hg::MemorySink sink(bytes);
    try {
      hg::encode_png(image, sink);
    } catch (const std::exception& error) {
      if (!answer('-', error.what(), std::strlen(error.what()))) return 2;
      continue;
    }
    if (!answer('+', bytes.data(), bytes.size())) return 2;
  }
  return 0;  // the lesson closed its end
}
