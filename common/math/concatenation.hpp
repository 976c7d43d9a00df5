// concatenation.hpp: Transzformációk összefűzése (composition of transformations).
#pragma once

#include <string>
#include <string_view>

namespace slide {

// A product acts right to left, T R S p = T(R(S p)): S first, then R, then T; and in
// general N M ≠ M N (erratum 2: not for every N, M; rotations about one axis commute).
// The product of one-letter factors as the slide writes it: "TRS" → "T R S". The last
// k factors, factors.substr(n − k), are the product after its first k steps.
std::string product_text(std::string_view factors);

}  // namespace slide
