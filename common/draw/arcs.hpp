// Arcs swept by a rotation, paths and ticks along them: how a picture shows that something
// turned, which way, and how far. An Arc is the point `from` turned about the axis through
// `centre` by every angle from 0 to φ with slide::R_goldman, the slides' rotation about an
// arbitrary axis (X = T(c) R(axis, a) T(−c)); stroke() makes the tube a view draws, with an
// arrowhead at its end where asked; add_ticks() marks equal steps along any path, e.g.
//   const hg::Arc arc{c, axis, nose, phi};
//   view.draw("arc of φ", frame.mesh(hg::stroke(arc.points(64), {0.02f, hg::color::accent,
//             .head = 0.16, .head_width = 0.07})), glm::dmat4(1.0), hg::color::white);
//   view.label(arc.middle(), "φ");
#pragma once

#include "draw/mesh.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <functional>
#include <vector>

namespace hg {

struct Arc {
  glm::dvec3 centre;  // a point of the axis
  glm::dvec3 axis;    // the axis' direction, any length (R_goldman normalises it)
  glm::dvec3 from;    // the point turned: where the arc starts
  double phi;         // the angle swept, radians: counter-clockwise seen from the axis' tip

  glm::dvec3 at(double angle) const;  // c + R(axis, angle) (from − c)
  glm::dvec3 middle() const { return at(phi / 2); }
  glm::dvec3 end() const { return at(phi); }
  // steps + 1 points from `from` to end(), at the angles φ k/steps.
  std::vector<glm::vec3> points(int steps) const;
  // The same as the point pairs View::lines draws (a whole circle with φ = 2π).
  std::vector<glm::vec3> edges(int steps) const;
};

// How many equal steps of at most `most` radians sweep `angle`: 2 or more, so it bends.
int steps_of(double angle, double most);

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
