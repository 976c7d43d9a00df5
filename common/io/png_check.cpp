// png_check.cpp: a PNG checked whole with zlib alone: chunks, CRCs, image data.
#include "io/png_check.hpp"

#include <zlib.h>

#include <cstring>
#include <fstream>
#include <vector>

namespace hg {

namespace {

unsigned long big_endian(const unsigned char* bytes) {
  return (unsigned long)bytes[0] << 24 | (unsigned long)bytes[1] << 16 |
         (unsigned long)bytes[2] << 8 | bytes[3];
}

// Whether the zlib stream `data` inflates to exactly `height` rows of `row_bytes`, each
// after a filter byte of 0 to 4.
bool inflates_to_rows(const std::vector<unsigned char>& data, size_t row_bytes, size_t height) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return false;
  z.next_in = const_cast<unsigned char*>(data.data());
  z.avail_in = uInt(data.size());
  std::vector<unsigned char> row(1 + row_bytes);
  bool whole = true;
  for (size_t y = 0; whole && y < height; ++y) {
    z.next_out = row.data();
    z.avail_out = uInt(row.size());
    const int status = inflate(&z, Z_SYNC_FLUSH);
    whole = z.avail_out == 0 && row[0] <= 4 &&
            (status == Z_OK || (status == Z_STREAM_END && y + 1 == height));
  }
  if (whole) {  // nothing after the last row
    unsigned char extra;
    z.next_out = &extra;
    z.avail_out = 1;
    whole = inflate(&z, Z_FINISH) == Z_STREAM_END && z.avail_out == 1;
  }
  inflateEnd(&z);
  return whole;
}

}  // namespace

PngCheck check_png(const std::filesystem::path& file) {
  PngCheck png;
  const auto faulty = [&png](const char* why) {
    png.fault = why;
    png.rgb8 = false;
    return png;
  };
  std::ifstream in(file, std::ios::binary);
  if (!in) return faulty("it cannot be read");
  constexpr unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), 8) || std::memcmp(head, signature, 8) != 0)
    return faulty("it is not a PNG file");
  std::vector<unsigned char> chunk, image_data;
  for (bool first = true;; first = false) {
    // A chunk: 4-byte big-endian length, 4-byte type, the data, a CRC of type and data.
    unsigned char length_bytes[4];
    if (!in.read(reinterpret_cast<char*>(length_bytes), 4)) return faulty("it is truncated");
    const unsigned long length = big_endian(length_bytes);
    if (length > 0x7fffffffUL) return faulty("it is damaged");
    chunk.resize(4 + length + 4);
    if (!in.read(reinterpret_cast<char*>(chunk.data()), std::streamsize(chunk.size())))
      return faulty("it is truncated");
    if (crc32(0, chunk.data(), uInt(4 + length)) != big_endian(chunk.data() + 4 + length))
      return faulty("it is damaged");
    const std::string type(reinterpret_cast<const char*>(chunk.data()), 4);
    const unsigned char* data = chunk.data() + 4;
    if (first) {
      if (type != "IHDR" || length != 13) return faulty("it is damaged");
      png.width = int(big_endian(data) & 0x7fffffff);
      png.height = int(big_endian(data + 4) & 0x7fffffff);
      // bit depth 8, colour type 2 (RGB), deflate, adaptive filters, no interlace
      png.rgb8 = data[8] == 8 && data[9] == 2 && data[10] == 0 && data[11] == 0 &&
                 data[12] == 0 && png.width > 0 && png.height > 0;
    }
    if (type == "IDAT" && png.rgb8) image_data.insert(image_data.end(), data, data + length);
    if (type == "IEND") break;
  }
  if (png.rgb8)
    png.rgb8 = inflates_to_rows(image_data, size_t(png.width) * 3, size_t(png.height));
  return png;
}

}  // namespace hg
