// A deck of cards: a unit cube cut into thin slabs stacked along one axis, so that a
// shear along that axis shows as cards sliding over each other, each keeping its
// thickness (the volume stays the same).
#pragma once

#include "draw/mesh.hpp"
#include "math/shear.hpp"  // slide::Axis

namespace hg::shape {

// The unit cube around `centre` as `cards` slabs stacked along axis j, the first one's
// bottom face at centre_j − 0.5. Alternate cards are lighter (white and light grey,
// tinted by the colour they are drawn with), so each card can be followed.
Mesh deck(slide::Axis j, glm::dvec3 centre, int cards);

}  // namespace hg::shape
