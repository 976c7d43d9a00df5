// scene_mapped.cpp: a mesh with every vertex moved by a map.
#include "draw/scene_mapped.hpp"

namespace hg {

Mesh mapped(const Mesh& mesh, const std::function<glm::dvec3(glm::dvec3)>& map) {
  Mesh out;
  for (size_t i = 0; i + 2 < mesh.vertices.size(); i += 3) {
    Vertex v[3] = {mesh.vertices[i], mesh.vertices[i + 1], mesh.vertices[i + 2]};
    for (Vertex& x : v) x.position = glm::vec3(map(glm::dvec3(x.position))), x.normal = {};
    out.add_triangle(v[0], v[1], v[2]);  // normals from the winding
  }
  out.finish();
  return out;
}

}  // namespace hg
