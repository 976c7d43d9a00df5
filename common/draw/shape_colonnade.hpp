// The scene a projection is shown on: two rows of five identical columns along −z and the
// floor strip under them, so that the rows are parallel lines, which P_o keeps parallel
// and P_p makes meet; and the camera looking down them, big enough to see from outside.
#pragma once

#include "base/text.hpp"
#include "draw/mesh.hpp"
#include "draw/view.hpp"

#include <string>

namespace hg {

namespace mesh {
// Built once, on first use, in world space: the columns 1 high at x = ±1.4 from z = −1.6
// every 2.2 to z = −10.4, and the floor strip under them.
const Mesh& colonnade();
const Mesh& colonnade_floor();
}  // namespace mesh

// The columns and their floor, lesson objects "columns" + which and "floor" + which.
void colonnade(View& view, const std::string& which);

// The camera of view V seen from outside: a box with its lens down −z, standing where V
// puts the eye (model V⁻¹), a lesson object `name` in `colour`.
void camera_from_outside(View& view, const std::string& name, const glm::dmat4& V,
                         glm::vec3 colour);

}  // namespace hg
