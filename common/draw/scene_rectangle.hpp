// The outline of a rectangle, as the point pairs View::lines draws: a screen, a window, a
// cross-section of a view volume.
#pragma once

#include "base/text.hpp"
#include "draw/view.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace hg {

// The rectangle [l, r] × [b, t] on the plane z, mapped by `to` (and divided by w): its
// four edges from (l, b) to (r, b), (r, t), (l, t) and back, e.g. with to = V⁻¹ a screen
// at distance D in front of a camera, z = −D.
std::vector<glm::vec3> rectangle_edges(const glm::dmat4& to, double l, double r, double b,
                                       double t, double z);

// The same rectangle drawn: its outline in `colour` (with --plain too, like View::lines)
// and its name beside its corner (r, t), e.g. the screen two eyes share.
void rectangle(View& view, const glm::dmat4& to, double l, double r, double b, double t,
               double z, glm::vec3 colour, const Text& name);

}  // namespace hg
