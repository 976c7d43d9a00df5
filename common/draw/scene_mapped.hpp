// A mesh with every vertex moved by a map: a model seen in another space (clip space, NDC)
// where the map is not a matrix the renderer can apply, e.g. the divide by each vertex's w.
#pragma once

#include "draw/mesh.hpp"

#include <glm/glm.hpp>

#include <functional>

namespace hg {

// Each triangle of `mesh` with its vertices moved by `map`, its normals from the new
// winding; faces stay flat where `map` is projective (a matrix, then the divide by w).
Mesh mapped(const Mesh& mesh, const std::function<glm::dvec3(glm::dvec3)>& map);

}  // namespace hg
