// scene_dot.cpp: a named point: a small sphere with its label beside it.
#include "draw/scene_dot.hpp"

#include "draw/meshes.hpp"  // mesh::sphere
#include "math/slides.hpp"  // T, S

namespace hg {

void dot(View& view, const std::string& name, glm::dvec3 at, double radius, glm::vec3 colour,
         const Text& label) {
  view.draw(name, mesh::sphere(), slide::T(at) * slide::S(radius, radius, radius), colour);
  if (!label.en.empty()) view.label(at, label, colour);
}

}  // namespace hg
