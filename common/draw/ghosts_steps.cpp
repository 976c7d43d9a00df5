// ghosts_steps.cpp: a product shown step by step in one view, a ghost after each step.
#include "draw/ghosts_steps.hpp"

#include "math/concatenation.hpp"  // product_text
#include "math/homogeneous.hpp"    // transform_point

#include <vector>

namespace hg {

Mesh step_path(const Steps& steps, glm::dvec3 point) {
  constexpr int pieces = 24;  // a step's pieces: an arc of a rotation reads smooth
  const int all = pieces * int(steps.factors.size());
  std::vector<glm::vec3> path;
  for (int k = 0; k <= all && k <= pieces * steps.done; ++k)
    path.push_back(glm::vec3(slide::transform_point(steps.product(k / double(pieces)), point)));
  path.push_back(glm::vec3(slide::transform_point(steps.product(steps.done), point)));
  Mesh mesh;
  mesh.add_path(path, 0.025f, color::accent);
  return mesh;
}

void draw_steps(View& view, const std::string& name, const Mesh& mesh, const Steps& steps,
                glm::dvec3 point, const std::string& suffix) {
  const int n = int(steps.factors.size());
  for (int k = 1; k < n && k <= steps.done; ++k) {
    const glm::dmat4 M_k = steps.product(k);
    const std::string so_far = slide::product_text(steps.factors.substr(n - k));
    view.ghost(so_far + suffix, mesh, M_k);
    view.label(slide::transform_point(M_k, point), so_far);
  }
  const glm::dmat4 M = steps.product(steps.done);
  view.draw(name + suffix, mesh, M, color::white);
  if (steps.done >= n)
    view.label(slide::transform_point(M, point), slide::product_text(steps.factors));
}

}  // namespace hg
