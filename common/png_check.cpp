#include "png_check.hpp"

#include <zlib.h>

#include <array>
#include <cstring>
#include <fstream>
#include <vector>

namespace hg {

std::string png_fault(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "it cannot be read";
  constexpr unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char head[8];
  if (!in.read(reinterpret_cast<char*>(head), 8) || std::memcmp(head, signature, 8) != 0)
    return "it is not a PNG file";
  std::vector<unsigned char> data;
  for (bool first = true;; first = false) {
    // A chunk: 4-byte big-endian length, 4-byte type, the data, a CRC of type and data.
    unsigned char length_bytes[4];
    if (!in.read(reinterpret_cast<char*>(length_bytes), 4)) return "it is truncated";
    const unsigned long length = (unsigned long)length_bytes[0] << 24 |
                                 (unsigned long)length_bytes[1] << 16 |
                                 (unsigned long)length_bytes[2] << 8 | length_bytes[3];
    if (length > 0x7fffffffUL) return "it is damaged";
    data.resize(4 + length + 4);
    if (!in.read(reinterpret_cast<char*>(data.data()), std::streamsize(data.size())))
      return "it is truncated";
    const unsigned char* crc_bytes = data.data() + 4 + length;
    const unsigned long crc = (unsigned long)crc_bytes[0] << 24 |
                              (unsigned long)crc_bytes[1] << 16 |
                              (unsigned long)crc_bytes[2] << 8 | crc_bytes[3];
    if (crc32(0, data.data(), uInt(4 + length)) != crc) return "it is damaged";
    const std::string type(reinterpret_cast<const char*>(data.data()), 4);
    if (first && type != "IHDR") return "it is damaged";
    if (type == "IEND") return "";
  }
}

}  // namespace hg
