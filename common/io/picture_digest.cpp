// picture_digest.cpp: zlib's CRC-32 of a picture's pixels.
#include "io/picture_digest.hpp"

#include <zlib.h>

#include <climits>
#include <cstdio>

namespace hg {

std::string picture_digest(const Image& image) {
  uLong crc = crc32(0, Z_NULL, 0);
  const unsigned char* at = image.pixels.data();
  for (size_t left = image.pixels.size(); left > 0;) {  // crc32 takes at most a uInt at once
    const uInt n = left > UINT_MAX ? UINT_MAX : uInt(left);
    crc = crc32(crc, at, n);
    at += n, left -= n;
  }
  char text[9];
  std::snprintf(text, sizeof text, "%08lx", crc);
  return text;
}

}  // namespace hg
