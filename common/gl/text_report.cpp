// text_report.cpp: a text's words, and a report's lines wrapped at 96 columns.
#include "gl/text_report.hpp"

#include <algorithm>

namespace hg {

void TextReport::wrapped(const std::string& start, const std::string& text, size_t hang) {
  out_ += start;
  size_t column = start.size();
  bool first = true;
  for (const std::string_view word : split(text, ' ')) {
    if (word.empty()) continue;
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
