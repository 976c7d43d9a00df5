// Subscript digits, as the slides write indices: subscript(12) is "₁₂" (q₁₂, a₀); and a
// raised letter, as the slides write M^q: the captions draw superscript('q') ("^q") as a q
// raised and smaller (DejaVu has no superscript q glyph).
#pragma once

#include <cstddef>
#include <string>

namespace hg {

inline std::string subscript(size_t i) {
  static const char* const digits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string text = digits[i % 10];
  for (i /= 10; i > 0; i /= 10) text = digits[i % 10] + text;
  return text;
}

inline std::string superscript(char c) { return std::string("^") + c; }

}  // namespace hg
