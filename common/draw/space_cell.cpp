// space_cell.cpp: a space of the pipeline in its cell (heading, framing, ground, axes).
#include "draw/space_cell.hpp"

namespace hg {

void space_cell(View& cell, const Text& heading, const std::vector<glm::dvec3>& framed,
                const SpaceCell& how) {
  cell.heading(heading);
  cell.fit(framed, {.from = how.from, .fovy_degrees = how.fovy_degrees});
  if (how.ground > 0) cell.ground(how.ground);
  if (how.axes > 0) cell.axes(how.axes);
}

void camera_cell(View& cell, const Text& heading, const glm::dmat4& V, const glm::dmat4& P,
                 double aspect, glm::vec3 border, double ground) {
  cell.heading(heading);
  cell.through(V, P, aspect);
  cell.border(border);
  cell.ground(ground);
}

}  // namespace hg
