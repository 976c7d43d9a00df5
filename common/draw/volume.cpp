// volume.cpp: a camera's view volume from V and P: edges, planes, near and far labels.
#include "draw/volume.hpp"

#include "draw/meshes.hpp"  // mesh::cube, the planes' slab
#include "math/slides.hpp"  // view_volume, transform_point, T, S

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

void volume_labels(View& view, const glm::dmat4& V, const glm::dmat4& P) {
  const glm::dmat4 to_world = slide::view_volume(V, P);
  view.label(slide::transform_point(to_world, {0, 1, -1}), {"near", "közeli"});
  view.label(slide::transform_point(to_world, {0, 1, 1}), {"far", "távoli"});
}

}  // namespace hg
