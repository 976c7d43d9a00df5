// A mesh: the vertices a lesson builds from boxes, tubes, paths and triangles.
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace hg {

// A triangle soup (GL_TRIANGLES, no index buffer, so each face keeps its own normal).
struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec3 color{1.0f};
  glm::vec4 weights{0.0f};  // w_i of bones 0..3, for vertex blending (skinning)
};

struct Mesh {
  std::vector<Vertex> vertices;
  glm::dvec3 aabb_min{0.0}, aabb_max{0.0};  // object-space bounding box

  void add_triangle(Vertex a, Vertex b, Vertex c);  // normals from the winding if zero
  void add_box(glm::vec3 center, glm::vec3 half_size, glm::vec3 color);
  // A cylinder or cone along +y from y0 to y1 (radius r0 at y0, r1 at y1).
  void add_tube(float y0, float y1, float r0, float r1, glm::vec3 color, int sides = 24);
  // A thin tube along a polyline: a path that reads on a projector (GL lines are 1 px).
  void add_path(const std::vector<glm::vec3>& points, float radius, glm::vec3 color,
                int sides = 8);
  void finish();  // computes the bounding box
};

}  // namespace hg
