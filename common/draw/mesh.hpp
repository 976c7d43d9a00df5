// A mesh: the vertices a lesson builds from boxes, tubes, paths and triangles, and the
// copy of them the renderer keeps on the GPU.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace hg {

class Renderer;

// A triangle soup (GL_TRIANGLES, no index buffer, so each face keeps its own normal).
struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec3 color{1.0f};
  glm::vec4 weights{0.0f};  // w_i of bones 0..3, for vertex blending (skinning)
};

// A mesh's vertices on the GPU: a vertex array and its buffer, made by the renderer at
// the mesh's first draw and deleted with the mesh. Move-only, like the GL names it holds.
// The names live in the renderer's context; a mesh that outlives the renderer (a
// function-local static such as mesh::cube(), or a mesh a lesson builds before
// Lesson::run makes the context) forgets them without a GL call: the context took the
// objects with it, and a later context may give out the same names again.
class GpuMesh {
 public:
  GpuMesh() = default;
  ~GpuMesh() { release(); }
  GpuMesh(GpuMesh&& other) noexcept;
  GpuMesh& operator=(GpuMesh&& other) noexcept;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

 private:
  friend class Renderer;
  void release() noexcept;  // deletes the names while their renderer lives

  std::weak_ptr<const Renderer> owner_;  // the renderer that made the names
  unsigned vao_ = 0, vbo_ = 0;
  int count_ = 0;          // vertices in the buffer
  uint64_t revision_ = 0;  // the mesh's revision() they were uploaded at
};

struct Mesh {
  std::vector<Vertex> vertices;  // edited by hand? call finish() after, so it is uploaded
  glm::dvec3 aabb_min{0.0}, aabb_max{0.0};  // object-space bounding box

  Mesh() = default;
  // A copy has the geometry but not the GPU copy: it is uploaded at its own first draw.
  Mesh(const Mesh& other);
  Mesh& operator=(const Mesh& other);
  Mesh(Mesh&&) noexcept = default;
  Mesh& operator=(Mesh&&) noexcept = default;
  ~Mesh() = default;

  void add_triangle(Vertex a, Vertex b, Vertex c);  // normals from the winding if zero
  void add_box(glm::vec3 center, glm::vec3 half_size, glm::vec3 color);
  // A cylinder or cone along +y from y0 to y1 (radius r0 at y0, r1 at y1).
  void add_tube(float y0, float y1, float r0, float r1, glm::vec3 color, int sides = 24);
  // The same along the coordinate axis `axis` (0 x, 1 y, 2 z): y turned onto it by a
  // cyclic swap of the coordinates, so no rounding moves it.
  void add_tube_along(int axis, float from, float to, float r0, float r1, glm::vec3 color,
                      int sides = 24);
  // A torus about the origin in the plane of the unit, orthogonal axes a and b: its
  // centre line a circle of `radius`, its tube of radius `tube` (a gimbal's ring).
  void add_torus(glm::vec3 a, glm::vec3 b, float radius, float tube, glm::vec3 color,
                 int segments = 120, int sides = 14);
  // A thin tube along a polyline: a path that reads on a projector (GL lines are 1 px).
  void add_path(const std::vector<glm::vec3>& points, float radius, glm::vec3 color,
                int sides = 8);
  void finish();  // computes the bounding box

  // Counts the changes: every triangle added and every finish(). The renderer uploads
  // the mesh again when it differs from the revision on the GPU; nothing is hashed.
  uint64_t revision() const { return revision_; }

 private:
  friend class Renderer;
  uint64_t revision_ = 0;
  mutable GpuMesh gpu_;  // a cache of the vertices: drawing a const mesh may fill it
};

}  // namespace hg
