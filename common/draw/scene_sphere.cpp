// scene_sphere.cpp: a sphere of directions, and orientations shown as points on it.
#include "draw/scene_sphere.hpp"

#include "draw/meshes.hpp"  // mesh::airplane
#include "draw/palette.hpp"
#include "draw/scene_dot.hpp"  // dot
#include "math/slides.hpp"     // T, S, transform_point

namespace hg {

void sphere_view(View& view, double radius, double room, glm::dvec3 great_circle,
                 const Fit& how) {
  const std::vector<glm::vec3> seen = circle_edges(how.from, radius + room);
  view.fit({seen.begin(), seen.end()}, how);
  if (view.plain()) return;
  for (glm::dvec3 normal : {how.from, great_circle})
    view.lines(circle_edges(normal, radius), glm::vec4(color::grid, 1));
}

void key_orientation(View& view, const std::string& name, const glm::dmat4& M, glm::dvec3 nose,
                     double size, const Text& label) {
  const glm::dvec3 tip = slide::transform_point(M, nose);
  view.ghost(name, mesh::airplane(), slide::T(tip) * M * slide::S(size, size, size));
  view.label(tip, label);
}

void pointing(View& view, const std::string& which, const glm::dmat4& M, glm::dvec3 nose,
              double size) {
  view.draw("airplane" + which, mesh::airplane(), M * slide::S(size, size, size), color::white);
  const glm::dvec3 on_sphere = slide::transform_point(M, nose);
  const glm::dvec3 from = slide::transform_point(M, 0.9 * size / glm::length(nose) * nose);
  view.path("nose direction" + which, {glm::vec3(from), glm::vec3(on_sphere)},
            {.radius = 0.012f, .colour = color::x});
  dot(view, "nose at t" + which, on_sphere, 0.07, color::x);
}

}  // namespace hg
