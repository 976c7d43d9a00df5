// The view volume in clip space, where P has taken the frustum to the pyramid
// |x_c|, |y_c| ≤ w_c (before the divide), drawn as (x_c, y_c, w_c) with w along −z, away
// from the viewer as the camera looks.
#pragma once

#include "draw/view.hpp"

#include <vector>

namespace hg {

// A point of clip space q = (x_c, y_c, z_c, w_c) where the picture draws it: (x_c, y_c, −w_c).
glm::dvec3 clip_as_drawn(const glm::dvec4& q);

// The pyramid's four edges from the apex out to w = `reach`, and its sections at the
// planes w = sections[k] (the near plane w = N, the plane of the divide w = 1), as lines
// in `colour` (drawn with --plain too, like View::lines).
void clip_pyramid(View& view, double reach, const std::vector<double>& sections,
                  glm::vec3 colour);

}  // namespace hg
