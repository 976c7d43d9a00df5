// A sphere about the origin as the picture of directions and orientations: where a
// rotation turns a vector, or the nose of an airplane, is a point on it, e.g.
//   hg::sphere_view(view, radius, room, {0, 1, 0}, {.from = seen_from});
//   hg::key_orientation(view, "key q0", M_0, nose, 0.25, "q₀");  // a key, grey, named
//   hg::pointing(view, "", M, nose, 0.5);  // the airplane now and where its nose points
#pragma once

#include "base/text.hpp"
#include "draw/camera.hpp"  // Fit
#include "draw/view.hpp"

#include <string>

namespace hg {

// The view fitted round the sphere of `radius` seen from how.from, with `room` about it
// for what stands out of it and for the labels of the points on it; and (skipped with
// --plain) its outline and the great circle with normal `great_circle`, in grid grey.
void sphere_view(View& view, double radius, double room, glm::dvec3 great_circle,
                 const Fit& how);

// An orientation M as the point M nose on the sphere (`nose` is a point of the airplane's
// nose axis, on the sphere): a small grey airplane there, turned by M and scaled by
// `size`, the ghost `name`, with `label` beside it.
void key_orientation(View& view, const std::string& name, const glm::dmat4& M, glm::dvec3 nose,
                     double size, const Text& label);

// The orientation M now: the airplane at the centre turned by M and scaled by `size`
// ("airplane" + which), the red line from its nose (z = −0.9 in the mesh) out to the
// sphere ("nose direction" + which) and the red dot there ("nose at t" + which).
void pointing(View& view, const std::string& which, const glm::dmat4& M, glm::dvec3 nose,
              double size);

}  // namespace hg
