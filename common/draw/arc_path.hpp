// Paths: the way a point goes, drawn as a tube with an arrowhead at its end where asked,
// and ticks that mark equal steps along it. What an Arc (draw/arcs.hpp) is drawn with, and
// any other way a point goes (the nose under slerp), e.g.
//   view.path("nose path", hg::traced(M_of, nose, 100),  // View::path draws a stroke
//             {.radius = 0.02f, .colour = hg::color::accent,
//              .ticks = {.every = 10, .half = 0.032f, .colour = hg::color::muted}});
#pragma once

#include "draw/mesh.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <functional>
#include <vector>

namespace hg {

// The way a point p goes under a family of transforms: M(s) p at s = k/steps, k = 0 … steps
// (the nose's path under slerp(q, r, s), a corner's under an interpolated matrix).
std::vector<glm::vec3> traced(const std::function<glm::dmat4(double)>& M, glm::dvec3 p,
                              int steps);

// Ticks along a path: a cube of half size `half` on its first point and every `every`-th
// point after it (points[0], points[every], ...); every = 0: none.
struct Ticks {
  size_t every = 0;
  float half = 0;
  glm::vec3 colour{0};
};

// How a path is drawn: a tube, an arrowhead (a cone) at its last point where asked, and
// ticks where asked.
struct Stroke {
  float radius;           // the tube's, scene units
  glm::vec3 colour;       // the vertices' colour: draw the mesh with color::white
  double head = 0;        // the arrowhead's length; 0: none
  double head_width = 0;  // the radius of its base
  int head_steps = 1;     // it points along the chord of the path's last head_steps steps
  Ticks ticks = {};
};

// The finished mesh of a path through `points` in world space.
Mesh stroke(const std::vector<glm::vec3>& points, const Stroke& how);

}  // namespace hg
