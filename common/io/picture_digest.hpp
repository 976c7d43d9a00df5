// picture_digest.hpp: a picture's digest, as --json's "picture" gives it: zlib's CRC-32 of
// its 8-bit RGB bytes, rows from the top (as a decoder reads them from the PNG), as 8 hex
// digits. Two pictures with the same digest are, but for a chance of one in 4 billion, the
// same pixels; zlib's CRC runs at memory speed in any build of the lessons.
#pragma once

#include "base/image.hpp"

#include <string>

namespace hg {

std::string picture_digest(const Image& image);

}  // namespace hg
