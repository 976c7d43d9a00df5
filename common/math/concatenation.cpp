// concatenation.cpp: the products of the composition of transformations, as written.
#include "math/concatenation.hpp"

#include <algorithm>
#include <cmath>

namespace slide {

std::string product_text(std::string_view factors) {
  std::string text;
  for (const char F : factors) text += (text.empty() ? "" : " ") + std::string(1, F);
  return text;
}

bool keeps_right_angles(const mat3& M) {
  const mat3 G = glm::transpose(M) * M;  // G[j][i] = a_i · a_j, the columns' dot products
  const double scale = std::max({G[0][0], G[1][1], G[2][2]});
  return std::max({std::abs(G[0][1]), std::abs(G[0][2]), std::abs(G[1][2])}) <= 1e-12 * scale;
}

}  // namespace slide
