// mesh.cpp: a mesh and its builders: triangles, boxes, tubes, tori, paths.
#include "draw/mesh.hpp"

#include "gl/gl.hpp"
#include "math/slides.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <utility>

namespace hg {

GpuMesh::GpuMesh(GpuMesh&& other) noexcept
    : owner_(std::move(other.owner_)),
      vao_(std::exchange(other.vao_, 0)),
      vbo_(std::exchange(other.vbo_, 0)),
      count_(std::exchange(other.count_, 0)),
      revision_(std::exchange(other.revision_, 0)) {}

GpuMesh& GpuMesh::operator=(GpuMesh&& other) noexcept {
  if (this != &other) {
    release();
    owner_ = std::move(other.owner_);
    vao_ = std::exchange(other.vao_, 0);
    vbo_ = std::exchange(other.vbo_, 0);
    count_ = std::exchange(other.count_, 0);
    revision_ = std::exchange(other.revision_, 0);
  }
  return *this;
}

void GpuMesh::release() noexcept {
  if (vao_ && !owner_.expired()) {  // expired: the names died with their context
    glDeleteVertexArrays(1, &vao_);
    glDeleteBuffers(1, &vbo_);
  }
  owner_.reset();
  vao_ = vbo_ = 0;
  count_ = 0;
  revision_ = 0;
}

Mesh::Mesh(const Mesh& other)
    : vertices(other.vertices),
      aabb_min(other.aabb_min),
      aabb_max(other.aabb_max),
      revision_(other.revision_) {}

Mesh& Mesh::operator=(const Mesh& other) {
  if (this != &other) {
    vertices = other.vertices;
    aabb_min = other.aabb_min;
    aabb_max = other.aabb_max;
    ++revision_;  // this mesh's GPU copy, if any, holds the old vertices
  }
  return *this;
}

void Mesh::add_triangle(Vertex a, Vertex b, Vertex c) {
  if (a.normal == glm::vec3(0.0f)) {
    const glm::vec3 n =
        glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
    a.normal = b.normal = c.normal = n;
  }
  vertices.insert(vertices.end(), {a, b, c});
  ++revision_;
}

void Mesh::add_box(glm::vec3 center, glm::vec3 half, glm::vec3 colour) {
  // Each face: its normal axis n and two in-plane axes u, v with u x v = n.
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int axis = 0; axis < 3; ++axis) {
    for (float side : {-1.0f, 1.0f}) {
      const glm::vec3 n = side * axes[axis];
      const glm::vec3 u = axes[(axis + 1) % 3] * side, v = axes[(axis + 2) % 3];
      auto corner = [&](float a, float b) {
        return Vertex{center + half * (n + a * u + b * v), n, colour};
      };
      add_triangle(corner(-1, -1), corner(1, -1), corner(1, 1));
      add_triangle(corner(-1, -1), corner(1, 1), corner(-1, 1));
    }
  }
}

void Mesh::add_torus(glm::vec3 a, glm::vec3 b, float radius, float tube, glm::vec3 colour,
                     int segments, int sides) {
  const glm::vec3 n = glm::cross(a, b);
  auto vertex = [&](int i, int j) {
    const float theta = 2 * glm::pi<float>() * float(i) / float(segments);
    const float phi = 2 * glm::pi<float>() * float(j) / float(sides);
    const glm::vec3 u = std::cos(theta) * a + std::sin(theta) * b;  // radial direction
    const glm::vec3 normal = std::cos(phi) * u + std::sin(phi) * n;
    return Vertex{radius * u + tube * normal, normal, colour};
  };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      add_triangle(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      add_triangle(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    }
}

void Mesh::add_tube_along(int axis, float from, float to, float r0, float r1, glm::vec3 colour,
                          int sides) {
  Mesh tube;
  tube.add_tube(from, to, r0, r1, colour, sides);
  for (Vertex v : tube.vertices) {
    for (glm::vec3* w : {&v.position, &v.normal})
      *w = axis == 0   ? glm::vec3(w->y, w->z, w->x)
           : axis == 2 ? glm::vec3(w->z, w->x, w->y)
                       : *w;
    vertices.push_back(v);
  }
  ++revision_;
}

void Mesh::add_tube(float y0, float y1, float r0, float r1, glm::vec3 colour, int sides) {
  const float slope = (r0 - r1) / (y1 - y0);  // the side normal tilts up for a cone
  for (int i = 0; i < sides; ++i) {
    const float a0 = 2.0f * glm::pi<float>() * float(i) / float(sides);
    const float a1 = 2.0f * glm::pi<float>() * float(i + 1) / float(sides);
    auto ring = [](float a, float r, float y) {
      return glm::vec3(r * std::cos(a), y, -r * std::sin(a));
    };
    auto normal = [&](float a) {
      return glm::normalize(glm::vec3(std::cos(a), slope, -std::sin(a)));
    };
    const Vertex p00{ring(a0, r0, y0), normal(a0), colour},
        p01{ring(a1, r0, y0), normal(a1), colour};
    const Vertex p10{ring(a0, r1, y1), normal(a0), colour},
        p11{ring(a1, r1, y1), normal(a1), colour};
    add_triangle(p00, p01, p11);
    if (r1 > 0) add_triangle(p00, p11, p10);  // a cone's apex needs one triangle only
    const glm::vec3 down{0, -1, 0}, up{0, 1, 0};
    if (r0 > 0)
      add_triangle({{0, y0, 0}, down, colour}, {p01.position, down, colour},
                   {p00.position, down, colour});
    if (r1 > 0)
      add_triangle({{0, y1, 0}, up, colour}, {p10.position, up, colour},
                   {p11.position, up, colour});
  }
}

void Mesh::add_path(const std::vector<glm::vec3>& points, float radius, glm::vec3 colour,
                    int sides) {
  for (size_t k = 0; k + 1 < points.size(); ++k) {
    const glm::vec3 a = points[k], b = points[k + 1];
    if (glm::length(b - a) < 1e-6f) continue;
    // A ring of normals around the segment: e1, e2 of the slide's basis of its direction.
    const slide::Basis basis = slide::orthonormal_basis(glm::dvec3(b - a));
    const glm::vec3 e1(basis.s), e2(basis.t);
    auto normal = [&](int i) {
      const float phi = 2 * glm::pi<float>() * float(i) / float(sides);
      return std::cos(phi) * e1 + std::sin(phi) * e2;
    };
    for (int i = 0; i < sides; ++i) {
      const glm::vec3 n0 = normal(i), n1 = normal(i + 1);
      const Vertex a0{a + radius * n0, n0, colour}, a1{a + radius * n1, n1, colour};
      const Vertex b0{b + radius * n0, n0, colour}, b1{b + radius * n1, n1, colour};
      add_triangle(a0, b0, b1);
      add_triangle(a0, b1, a1);
    }
  }
}

void Mesh::finish() {
  ++revision_;                   // also marks vertices edited by hand
  if (vertices.empty()) return;  // an empty path: its box stays at the origin
  aabb_min = glm::dvec3(vertices.front().position);
  aabb_max = aabb_min;
  for (const Vertex& v : vertices) {
    aabb_min = glm::min(aabb_min, glm::dvec3(v.position));
    aabb_max = glm::max(aabb_max, glm::dvec3(v.position));
  }
}

}  // namespace hg
