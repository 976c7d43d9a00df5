// renderer.cpp: meshes and lines drawn in the shared look, objects marked in the stencil.
#include "draw/renderer.hpp"

#include "base/error.hpp"
#include "draw/palette.hpp"
#include "gl/gl.hpp"
#include "math/slides.hpp"

#include <cstddef>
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
  glGenVertexArrays(1, &lines_vao_);
  glGenBuffers(1, &lines_vbo_);
  glBindVertexArray(lines_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, lines_vbo_);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glEnableVertexAttribArray(0);
  glEnable(GL_DEPTH_TEST);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  // Every object marks its pixels in the stencil (the Coverage labels are placed off), and
  // every line but a guide (Renderer::lines). The test always passes: no pixel changes.
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  HG_GL_CHECK();
}

Renderer::~Renderer() {
  glDeleteVertexArrays(1, &lines_vao_);
  glDeleteBuffers(1, &lines_vbo_);
}

void Renderer::clear() {
  glClearColor(color::background.r, color::background.g, color::background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

const GpuMesh& Renderer::upload(const Mesh& mesh) {
  GpuMesh& gpu = mesh.gpu_;
  const bool ours = gpu.owner_.lock() == self_;
  if (ours && gpu.revision_ == mesh.revision()) return gpu;
  if (!ours) {  // never uploaded, or by a renderer (and context) gone since
    gpu.release();
    glGenVertexArrays(1, &gpu.vao_);
    glGenBuffers(1, &gpu.vbo_);
    gpu.owner_ = self_;
  }
  gpu.revision_ = mesh.revision();
  glBindVertexArray(gpu.vao_);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo_);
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
  gpu.count_ = int(mesh.vertices.size());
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
                    const std::function<void(const Program&)>& uniforms, bool on_top) {
  const Program& p = program ? *program : lit_;
  const GpuMesh& gpu = upload(mesh);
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
  if (on_top) glDepthRange(0.0, 0.01);
  glBindVertexArray(gpu.vao_);
  glDrawArrays(GL_TRIANGLES, 0, gpu.count_);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthRange(0.0, 1.0);
  HG_GL_CHECK();
}

void Renderer::lines(std::span<const glm::vec3> points, const Camera& camera, glm::vec4 tint,
                     bool marked) {
  flat_.use();
  set_camera(flat_, camera);
  flat_.set("u_model", glm::mat4(1.0f));
  flat_.set("u_tint", tint);
  glEnable(GL_BLEND);
  if (!marked) glStencilMask(0);  // a guide: labels may cross it
  glBindVertexArray(lines_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, lines_vbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points.size_bytes()), points.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_LINES, 0, GLsizei(points.size()));
  glDisable(GL_BLEND);
  glStencilMask(0xff);
  HG_GL_CHECK();
}

}  // namespace hg
