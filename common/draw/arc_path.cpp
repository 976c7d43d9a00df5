// arc_path.cpp: paths: a point traced under a family of transforms, stroked as a tube, ticked.
#include "draw/arc_path.hpp"

#include "math/slides.hpp"

namespace hg {

std::vector<glm::vec3> traced(const std::function<glm::dmat4(double)>& M, glm::dvec3 p,
                              int steps) {
  std::vector<glm::vec3> points;
  for (int k = 0; k <= steps; ++k)
    points.push_back(glm::vec3(slide::transform_point(M(double(k) / steps), p)));
  return points;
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
  for (size_t k = 0; how.ticks.every > 0 && k < points.size(); k += how.ticks.every)
    mesh.add_box(points[k], glm::vec3(how.ticks.half), how.ticks.colour);
  mesh.finish();
  return mesh;
}

}  // namespace hg
