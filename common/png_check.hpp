// Whether a file is a whole PNG, checked before a decoder reads it: libpng, under
// OpenImageIO, prints a line of its own on stderr for a truncated or damaged file, so an
// error that should be one line would be two.
#pragma once

#include <filesystem>
#include <string>

namespace hg {

// "" if `file` has the PNG signature, every chunk whole with its CRC, and IEND last;
// otherwise why not: "it is not a PNG file", "it is truncated", "it is damaged".
std::string png_fault(const std::filesystem::path& file);

}  // namespace hg
