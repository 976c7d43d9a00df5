// One step of a product in a view of its own: the object before the step as a grey ghost,
// its own axes grey lines; the object after the step, its own axes arrows drawn over
// everything (x red, y green, z blue). The arrows are the images of the object's x, y, z
// axes, the columns of the 3×3 so far: a scale stretches them, a shear tilts them apart,
// a reflection makes the frame left-handed.
#pragma once

#include "draw/view.hpp"

#include <string>

namespace hg {

// The ghost `name before` + suffix, the object `name` + suffix, the arrows "frame x",
// "frame y", "frame z" + suffix, each axis `axis` long in object space (longer than the
// object, so that its tip shows).
void draw_step(View& view, const std::string& name, const Mesh& mesh, const glm::dmat4& before,
               const glm::dmat4& after, double axis, const std::string& suffix = "");

}  // namespace hg
