// An arc swept by a rotation: how a picture shows that something turned, which way, and
// how far. An Arc is the point `from` turned about the axis through `centre` by every angle
// from 0 to φ with slide::R_goldman, the slides' rotation about an arbitrary axis
// (X = T(c) R(axis, a) T(−c)); its points are drawn as a path (draw/arc_path.hpp), with an
// arrowhead at φ where asked, e.g.
//   const hg::Arc arc{c, axis, nose, phi};
//   const hg::Stroke how{.radius = 0.02f, .colour = hg::color::accent, .head = 0.16,
//                        .head_width = 0.07};
//   view.draw("arc of φ", frame.mesh(hg::stroke(arc.points(64), how)), glm::dmat4(1.0),
//             hg::color::white);
//   view.label(arc.middle(), "φ");
#pragma once

#include "draw/arc_path.hpp"  // hg::stroke, Stroke: what an arc is drawn with

#include <glm/glm.hpp>

#include <vector>

namespace hg {

struct Arc {
  glm::dvec3 centre;  // a point of the axis
  glm::dvec3 axis;    // the axis' direction, any length (R_goldman normalises it)
  glm::dvec3 from;    // the point turned: where the arc starts
  double phi;         // the angle swept, radians: counter-clockwise seen from the axis' tip

  glm::dvec3 at(double angle) const;  // c + R(axis, angle) (from − c)
  glm::dvec3 middle() const { return at(phi / 2); }
  // steps + 1 points from `from` to at(φ), at the angles φ k/steps.
  std::vector<glm::vec3> points(int steps) const;
  // The same as the point pairs View::lines draws (a whole circle with φ = 2π).
  std::vector<glm::vec3> edges(int steps) const;
};

// How many equal steps of at most `most` radians sweep `angle`: 2 or more, so it bends.
int steps_of(double angle, double most);

}  // namespace hg
