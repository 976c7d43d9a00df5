// Paths: the way a point goes, drawn as a tube with an arrowhead at its end where asked,
// and ticks that mark equal steps along it. What an Arc (draw/arcs.hpp) is drawn with, and
// any other way a point goes (the nose under slerp), e.g.
//   const std::vector<glm::vec3> way = hg::traced(M_of, nose, 100);
//   hg::Mesh path = hg::stroke(way, {.radius = 0.02f, .colour = hg::color::accent});
//   hg::add_ticks(path, way, 10, 0.032f, hg::color::muted);  // every 0.1
//   view.draw("nose path", frame.mesh(std::move(path)), glm::dmat4(1.0), hg::color::white);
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

// How a path is drawn: a tube, and an arrowhead (a cone) at its last point where asked.
struct Stroke {
  float radius;           // the tube's, scene units
  glm::vec3 colour;       // the vertices' colour: draw the mesh with color::white
  double head = 0;        // the arrowhead's length; 0: none
  double head_width = 0;  // the radius of its base
  int head_steps = 1;     // it points along the chord of the path's last head_steps steps
};

// The finished mesh of a path through `points` in world space.
Mesh stroke(const std::vector<glm::vec3>& points, const Stroke& how);

// Ticks along a path: a cube of half size `half` on its first point and every `every`-th
// point after it (points[0], points[every], ...), added to `mesh`, which is finished again.
void add_ticks(Mesh& mesh, const std::vector<glm::vec3>& points, size_t every, float half,
               glm::vec3 colour);

}  // namespace hg
