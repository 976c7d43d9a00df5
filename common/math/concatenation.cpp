// concatenation.cpp: the products of the composition of transformations, as written.
#include "math/concatenation.hpp"

namespace slide {

std::string product_text(std::string_view factors) {
  std::string text;
  for (const char F : factors) text += (text.empty() ? "" : " ") + std::string(1, F);
  return text;
}

}  // namespace slide
