// Subscript digits, as the slides write indices: subscript(12) is "₁₂" (q₁₂, a₀).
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

}  // namespace hg
