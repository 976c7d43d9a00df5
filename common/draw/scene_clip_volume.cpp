// scene_clip_volume.cpp: the view volume as clip space has it, a pyramid from the apex.
#include "draw/scene_clip_volume.hpp"

#include "draw/scene_rectangle.hpp"  // rectangle_edges

namespace hg {

glm::dvec3 clip_as_drawn(const glm::dvec4& q) { return {q.x, q.y, -q.w}; }

void clip_pyramid(View& view, double reach, const std::vector<double>& sections,
                  glm::vec3 colour) {
  std::vector<glm::vec3> lines;
  for (glm::dvec2 c : {glm::dvec2(-1, -1), {1, -1}, {1, 1}, {-1, 1}})
    lines.insert(lines.end(), {{0, 0, 0}, glm::vec3(clip_as_drawn({c * reach, 0, reach}))});
  for (double w : sections)
    for (glm::vec3 c : rectangle_edges(glm::dmat4(1.0), -w, w, -w, w, -w)) lines.push_back(c);
  view.lines(lines, glm::vec4(colour, 1));
}

}  // namespace hg
