// arcs.cpp: an arc swept by a rotation about an axis through a point (slide::R_goldman).
#include "draw/arcs.hpp"

#include "math/slides.hpp"

#include <algorithm>
#include <cmath>

namespace hg {

glm::dvec3 Arc::at(double angle) const {
  return centre + slide::transform_direction(slide::R_goldman(axis, angle), from - centre);
}

std::vector<glm::vec3> Arc::points(int steps) const {
  std::vector<glm::vec3> points;
  for (int k = 0; k <= steps; ++k) points.push_back(glm::vec3(at(phi * k / steps)));
  return points;
}

std::vector<glm::vec3> Arc::edges(int steps) const {
  const std::vector<glm::vec3> path = points(steps);
  std::vector<glm::vec3> pairs;
  for (size_t k = 0; k + 1 < path.size(); ++k)
    pairs.insert(pairs.end(), {path[k], path[k + 1]});
  return pairs;
}

int steps_of(double angle, double most) {
  return std::max(2, int(std::ceil(std::abs(angle) / most)));
}

}  // namespace hg
