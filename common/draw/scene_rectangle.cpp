// scene_rectangle.cpp: a rectangle's outline as line pairs.
#include "draw/scene_rectangle.hpp"

#include "math/slides.hpp"  // transform_point

namespace hg {

std::vector<glm::vec3> rectangle_edges(const glm::dmat4& to, double l, double r, double b,
                                       double t, double z) {
  const glm::dvec2 loop[5] = {{l, b}, {r, b}, {r, t}, {l, t}, {l, b}};
  std::vector<glm::vec3> points;
  for (int i = 0; i < 4; ++i)
    for (glm::dvec2 c : {loop[i], loop[i + 1]})
      points.push_back(glm::vec3(slide::transform_point(to, {c.x, c.y, z})));
  return points;
}

void rectangle(View& view, const glm::dmat4& to, double l, double r, double b, double t,
               double z, glm::vec3 colour, const Text& name) {
  view.lines(rectangle_edges(to, l, r, b, t, z), glm::vec4(colour, 1));
  view.label(slide::transform_point(to, {r, t, z}), name, colour);
}

}  // namespace hg
