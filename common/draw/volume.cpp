// volume.cpp: a camera's view volume from V and P: edges, planes, labels, framing, the camera.
#include "draw/volume.hpp"

#include "draw/meshes.hpp"        // mesh::cube, the planes' slab
#include "draw/scene_camera.hpp"  // mesh::camera_body
#include "math/slides.hpp"        // view_volume, rigid_inverse, transform_point, T, S

namespace hg {

void volume(View& view, const glm::dmat4& V, const glm::dmat4& P, glm::vec3 colour,
            const std::string& name) {
  const glm::dmat4 to_world = slide::view_volume(V, P);  // NDC → world
  if (!name.empty())
    for (double z : {-1.0, 1.0})  // a thin slab of the unit cube, stretched to [−1, 1]² at z
      view.ghost((z < 0 ? "near plane: " : "far plane: ") + name, mesh::cube(),
                 to_world * slide::T(0, 0, z) * slide::S(2, 2, 1e-3));
  view.lines(cube_edges(to_world), glm::vec4(colour, 1));
}

std::vector<glm::dvec3> volume_framing(const glm::dmat4& V, const glm::dmat4& P,
                                       const std::vector<glm::dvec3>& also) {
  std::vector<glm::dvec3> points = also;
  for (glm::vec3 c : cube_edges(slide::view_volume(V, P))) points.push_back(c);
  return points;
}

void camera_in_world(View& view, const std::string& name, const glm::dmat4& V,
                     const glm::dmat4& P, glm::vec3 colour, const Text& label) {
  const glm::dmat4 V_inv = slide::rigid_inverse(V);  // eye → world: where the body stands
  view.draw(name, mesh::camera_body(), V_inv, color::ghost);
  volume(view, V, P, colour);
  view.label(slide::transform_point(V_inv, {0, 0, 0}), label);
}

void volume_labels(View& view, const glm::dmat4& V, const glm::dmat4& P) {
  const glm::dmat4 to_world = slide::view_volume(V, P);
  view.label(slide::transform_point(to_world, {0, 1, -1}), {"near", "közeli"});
  view.label(slide::transform_point(to_world, {0, 1, 1}), {"far", "távoli"});
}

}  // namespace hg
