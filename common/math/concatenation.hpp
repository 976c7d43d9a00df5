// concatenation.hpp: Transzformációk összefűzése (composition of transformations).
#pragma once

#include "math/matrix.hpp"  // mat3

#include <string>
#include <string_view>

namespace slide {

// A product acts right to left, T R S p = T(R(S p)): S first, then R, then T; and in
// general N M ≠ M N (erratum 2: not for every N, M; rotations about one axis commute).
// The product of one-letter factors as the slide writes it: "TRS" → "T R S". The last
// k factors, factors.substr(n − k), are the product after its first k steps.
std::string product_text(std::string_view factors);

// Whether M's columns stay at right angles to each other (MᵀM diagonal, to rounding): true
// for R S, a rotation after a scaling; false for S R with a non-uniform S after a rotation,
// which shears what it draws.
bool keeps_right_angles(const mat3& M);

}  // namespace slide
