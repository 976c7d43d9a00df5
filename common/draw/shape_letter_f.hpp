// The letter F: a solid that shows a mirror at a glance. Its front face reads "F" and
// carries an arrow turning counter-clockwise; under a reflection the F reads backwards,
// the arrow turns clockwise, or the grey back face comes to the front.
#pragma once

#include "draw/mesh.hpp"

namespace hg::shape {

constexpr glm::vec3 letter_front{0.98f, 0.90f, 0.74f};  // the front face's paint, cream
constexpr glm::vec3 letter_back{0.50f, 0.51f, 0.54f};   // the back face's paint, grey

// The F, 1.2 wide, 1.8 high and 0.4 deep, standing on the ground beside the origin (x
// from 0.3, z from 0.3): stem, top bar, middle bar, in `body`. Its front face (z = 0.7)
// is painted letter_front with the winding arrow, its back face (z = 0.3) letter_back.
Mesh letter_f(glm::vec3 body);

}  // namespace hg::shape
