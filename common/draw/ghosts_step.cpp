// ghosts_step.cpp: one step of a product in its own view, the object before it as a ghost.
#include "draw/ghosts_step.hpp"

#include "math/homogeneous.hpp"  // transform_point

#include <array>

namespace hg {

void draw_step(View& view, const std::string& name, const Mesh& mesh, const glm::dmat4& before,
               const glm::dmat4& after, double axis, const std::string& suffix) {
  view.ghost(name + " before" + suffix, mesh, before);
  view.draw(name + suffix, mesh, after);
  // The frame's origin and the ends of its three axes, before and after.
  auto frame_of = [axis](const glm::dmat4& X) {
    return std::array<glm::dvec3, 4>{
        slide::transform_point(X, {0, 0, 0}), slide::transform_point(X, {axis, 0, 0}),
        slide::transform_point(X, {0, axis, 0}), slide::transform_point(X, {0, 0, axis})};
  };
  const std::array<glm::dvec3, 4> was = frame_of(before), is = frame_of(after);
  const glm::vec3 colour[3] = {color::x, color::y, color::z};
  for (int i = 0; i < 3; ++i) {
    view.lines({glm::vec3(was[0]), glm::vec3(was[i + 1])}, glm::vec4(color::ghost, 1));
    view.on_top().arrow("frame " + std::string(1, "xyz"[i]) + suffix, is[0], is[i + 1],
                        colour[i]);
  }
}

}  // namespace hg
