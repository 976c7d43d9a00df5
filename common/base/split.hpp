// split.hpp: a text cut at each separator, empty fields kept ("1,,2" is three fields), so a
// parser can name the empty one; a reader of words skips the empty ones itself.
#pragma once

#include <string_view>
#include <vector>

namespace hg {

inline std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (size_t start = 0;;) {
    const size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

}  // namespace hg
