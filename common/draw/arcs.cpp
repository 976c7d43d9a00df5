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

std::vector<glm::vec3> traced(const std::function<glm::dmat4(double)>& M, glm::dvec3 p,
                              int steps) {
  std::vector<glm::vec3> points;
  for (int k = 0; k <= steps; ++k)
    points.push_back(glm::vec3(slide::transform_point(M(double(k) / steps), p)));
  return points;
}

int steps_of(double angle, double most) {
  return std::max(2, int(std::ceil(std::abs(angle) / most)));
}

Mesh stroke(const std::vector<glm::vec3>& points, const Stroke& how) {
  Mesh mesh;
  mesh.add_path(points, how.radius, how.colour);
  if (how.head > 0 && points.size() > size_t(how.head_steps)) {
    // The unit cone (base radius 1 at y = 0, apex at y = 1) turned onto the head's
    // direction v at the last point: columns width t, v, width s of v's right-handed basis.
    const glm::dvec3 end(points.back()), before(points[points.size() - 1 - how.head_steps]);
    const glm::dvec3 v = how.head * glm::normalize(end - before);
    const slide::Basis b = slide::orthonormal_basis(v);
    const glm::dmat4 model{glm::dvec4(how.head_width * b.t, 0), glm::dvec4(v, 0),
                           glm::dvec4(how.head_width * b.s, 0), glm::dvec4(end, 1)};
    // In world space as the lit shader would place and light it drawn with that model.
    const glm::mat4 M(model);
    const glm::mat3 N(slide::normal_matrix_adjoint(model));
    Mesh cone;
    cone.add_tube(0.0f, 1.0f, 1.0f, 0.0f, how.colour, 20);
    for (size_t k = 0; k + 2 < cone.vertices.size(); k += 3) {
      Vertex corner[3];
      for (int i = 0; i < 3; ++i) {
        const Vertex& v_in = cone.vertices[k + i];
        corner[i] = {glm::vec3(M * glm::vec4(v_in.position, 1.0f)), N * v_in.normal,
                     v_in.color};
      }
      mesh.add_triangle(corner[0], corner[1], corner[2]);
    }
  }
  mesh.finish();
  return mesh;
}

void add_ticks(Mesh& mesh, const std::vector<glm::vec3>& points, size_t every, float half,
               glm::vec3 colour) {
  for (size_t k = 0; k < points.size(); k += every)
    mesh.add_box(points[k], glm::vec3(half), colour);
  mesh.finish();
}

}  // namespace hg
