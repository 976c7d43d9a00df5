// One space of the pipeline in a cell of the picture: the heading that names the space and
// the point in it, a camera framing what the space holds, its ground and its axes; or the
// image of a camera of the slides, on its screen, e.g.
//   auto [object, world, eye, clip, ndc, window] = frame.grid<2, 3>();
//   hg::space_cell(eye, {"eye space: V M p", "kameratér: V M p"}, volume,
//                  {.from = {1.6, 0.8, -0.4}, .axes = 0.5});
#pragma once

#include "base/text.hpp"
#include "draw/view.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace hg {

struct SpaceCell {
  glm::dvec3 from;           // the direction its camera looks from (Fit::from)
  double fovy_degrees = 30;  // one perspective for every cell, so that the spaces compare
  double ground = 0;         // the half extent of its ground grid (View::ground); 0: none
  double axes = 0;           // the length of its axes x, y, z (View::axes); 0: none
};

// The heading, then the camera that keeps every point of `framed` in view (View::fit),
// then the ground and the axes (both skipped with --plain).
void space_cell(View& cell, const Text& heading, const std::vector<glm::dvec3>& framed,
                const SpaceCell& how);

// The last cell, the window: the heading, then what a camera of the slides sees, through V
// and P on a screen of width/height `aspect` as large as fits (View::through), the screen's
// border in `border` and a ground grid of half extent `ground` (both skipped with --plain).
void camera_cell(View& cell, const Text& heading, const glm::dmat4& V, const glm::dmat4& P,
                 double aspect, glm::vec3 border, double ground);

}  // namespace hg
