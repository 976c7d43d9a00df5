// Whether a file is a whole PNG, read with zlib alone: before a decoder reads it (libpng,
// under OpenImageIO, prints a line of its own on stderr for a truncated or damaged file,
// so an error that should be one line would be two), and where no decoder is loaded (a
// frames folder is checked before the encoder module is).
#pragma once

#include <filesystem>
#include <string>

namespace hg {

struct PngCheck {
  // "" if the file has the PNG signature, every chunk whole with its CRC, and IEND last;
  // otherwise why not: "it is not a PNG file", "it is truncated", "it is damaged".
  std::string fault;
  int width = 0, height = 0;  // from its header
  // 8-bit RGB, not interlaced, as homogen writes: and its image data inflates to exactly
  // its rows, each behind a valid filter byte (so it decodes whole).
  bool rgb8 = false;
};
PngCheck check_png(const std::filesystem::path& file);

inline std::string png_fault(const std::filesystem::path& file) {
  return check_png(file).fault;
}

}  // namespace hg
