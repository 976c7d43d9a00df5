// text_report.cpp: a text's words, and a report's lines wrapped at 96 columns.
#include "gl/text_report.hpp"

#include <algorithm>

namespace hg {

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  for (size_t start = 0; start <= text.size();) {
    const size_t end = std::min(text.find(separator, start), text.size());
    if (end > start) parts.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

void TextReport::wrapped(const std::string& start, const std::string& text, size_t hang) {
  out_ += start;
  size_t column = start.size();
  bool first = true;
  for (const std::string& word : split(text, ' ')) {
    if (!first && column + 1 + word.size() > width) {
      out_ += "\n" + std::string(hang, ' ');
      column = hang;
    } else if (!first) {
      out_ += ' ';
      ++column;
    }
    out_ += word;
    column += word.size();
    first = false;
  }
  out_ += "\n";
}

}  // namespace hg
