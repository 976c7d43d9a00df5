#include "renderer.hpp"

#include "error.hpp"
#include "gl.hpp"
#include "slides.hpp"

#include <stdexcept>

namespace hg {

glm::mat3 normal_matrix(const glm::dmat4& model) {
  try {
    return glm::mat3(slide::normal_matrix_adjoint(model));
  } catch (const std::domain_error&) {
    // A flattened object (det 0, e.g. S(1, 0, 1)) has no inverse, but its adjoint still
    // gives the normals of the surviving faces.
    return glm::mat3(glm::transpose(slide::adjoint(slide::upper3x3(model))));
  }
}

Renderer::Renderer() : lit_("lit.vert", "lit.frag"), flat_("flat.vert", "flat.frag") {
  glGenVertexArrays(1, &lines_.vao);
  glGenBuffers(1, &lines_.vbo);
  glBindVertexArray(lines_.vao);
  glBindBuffer(GL_ARRAY_BUFFER, lines_.vbo);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glEnableVertexAttribArray(0);
  glEnable(GL_DEPTH_TEST);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  HG_GL_CHECK();
}

Renderer::~Renderer() {
  for (auto& [mesh, gpu] : meshes_) {
    glDeleteVertexArrays(1, &gpu.vao);
    glDeleteBuffers(1, &gpu.vbo);
  }
  glDeleteVertexArrays(1, &lines_.vao);
  glDeleteBuffers(1, &lines_.vbo);
}

void Renderer::end_frame() {
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    Gpu& gpu = it->second;
    if (gpu.drawn) {
      gpu.drawn = false;
      ++it;
      continue;
    }
    glDeleteVertexArrays(1, &gpu.vao);
    glDeleteBuffers(1, &gpu.vbo);
    it = meshes_.erase(it);
  }
}

namespace {

// FNV-1a over the vertex bytes: tells a changed mesh from the one uploaded before.
size_t fingerprint(const Mesh& mesh) {
  size_t hash = 1469598103934665603ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(mesh.vertices.data());
  for (size_t i = 0; i < mesh.vertices.size() * sizeof(Vertex); ++i)
    hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

}  // namespace

const Renderer::Gpu& Renderer::upload(const Mesh& mesh) {
  auto [it, added] = meshes_.try_emplace(&mesh);
  Gpu& gpu = it->second;
  gpu.drawn = true;
  const size_t current = fingerprint(mesh);
  if (!added && gpu.fingerprint == current) return gpu;
  if (added) {
    glGenVertexArrays(1, &gpu.vao);
    glGenBuffers(1, &gpu.vbo);
  }
  gpu.fingerprint = current;
  glBindVertexArray(gpu.vao);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(Vertex)),
               mesh.vertices.data(), GL_STATIC_DRAW);
  auto attribute = [](GLuint location, int size, size_t offset) {
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offset));
    glEnableVertexAttribArray(location);
  };
  attribute(0, 3, offsetof(Vertex, position));
  attribute(1, 3, offsetof(Vertex, normal));
  attribute(2, 3, offsetof(Vertex, color));
  attribute(3, 4, offsetof(Vertex, weights));
  gpu.count = int(mesh.vertices.size());
  HG_GL_CHECK();
  return gpu;
}

namespace {

void set_camera(const Program& program, const Camera& camera) {
  const Viewport& v = camera.viewport;
  glViewport(v.x, v.y, v.width, v.height);
  program.set("u_view", glm::mat4(camera.view));
  program.set("u_projection", glm::mat4(camera.projection));
}

}  // namespace

const Program& Renderer::program(const std::string& vertex_file,
                                 const std::string& fragment_file) {
  const std::string key = vertex_file + "+" + fragment_file;
  if (auto it = programs_.find(key); it != programs_.end()) return it->second;
  return programs_.emplace(key, Program(vertex_file, fragment_file)).first->second;
}

void Renderer::draw(const Mesh& mesh, const glm::dmat4& model, const Camera& camera,
                    glm::vec4 tint, const Program* program,
                    const std::function<void(const Program&)>& uniforms) {
  const Program& p = program ? *program : lit_;
  const Gpu& gpu = upload(mesh);
  p.use();
  set_camera(p, camera);
  p.set("u_model", glm::mat4(model));
  p.set("u_normal_matrix", normal_matrix(model));
  p.set("u_tint", tint);
  p.set("u_light", glm::normalize(glm::vec3(0.30f, 0.85f, 0.45f)));
  p.set("u_eye", glm::vec3(camera.eye()));
  if (uniforms) uniforms(p);
  const bool translucent = tint.a < 1.0f;
  if (translucent) {
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
  }
  glBindVertexArray(gpu.vao);
  glDrawArrays(GL_TRIANGLES, 0, gpu.count);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  HG_GL_CHECK();
}

void Renderer::lines(std::span<const glm::vec3> points, const Camera& camera, glm::vec4 tint) {
  flat_.use();
  set_camera(flat_, camera);
  flat_.set("u_model", glm::mat4(1.0f));
  flat_.set("u_tint", tint);
  glEnable(GL_BLEND);
  glBindVertexArray(lines_.vao);
  glBindBuffer(GL_ARRAY_BUFFER, lines_.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points.size_bytes()), points.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_LINES, 0, GLsizei(points.size()));
  glDisable(GL_BLEND);
  HG_GL_CHECK();
}

}  // namespace hg
