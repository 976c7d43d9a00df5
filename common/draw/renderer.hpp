// The renderer that puts meshes on screen with one visual language: lit objects, grey
// ghosts, RGB axes, a grid.
#pragma once

#include "draw/camera.hpp"
#include "draw/mesh.hpp"
#include "gl/program.hpp"

#include <glm/glm.hpp>

#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>

namespace hg {

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Clears the bound target to color::background, and its depth: the start of a frame.
  void clear();

  // Lit, with the tint's alpha (ghosts are translucent and drawn after opaque objects).
  // The tint multiplies the mesh's vertex colours. A mesh is uploaded at its first draw
  // and again only when its revision() changed, so a lesson may rebuild a mesh between
  // frames; the upload is the mesh's own and is freed with it.
  // `program` replaces the lit program (it gets the same uniforms), e.g. for skinning.
  // `on_top` draws in front of everything drawn without it: depth squeezed into the
  // nearest 1% (glDepthRange(0, 0.01)), for an x-ray.
  void draw(const Mesh& mesh, const glm::dmat4& model, const Camera& camera, glm::vec4 tint,
            const Program* program = nullptr,
            const std::function<void(const Program&)>& uniforms = {}, bool on_top = false);
  // GL_LINES between consecutive pairs of points, world space; `marked`: in the stencil,
  // as objects are (a guide such as the ground grid is not).
  void lines(std::span<const glm::vec3> points, const Camera& camera, glm::vec4 tint,
             bool marked = true);

  // A program from shaders/, compiled on first use and kept for the run.
  const Program& program(const std::string& vertex_file, const std::string& fragment_file);

 private:
  const GpuMesh& upload(const Mesh& mesh);

  // Owns nothing; meshes' uploads point at it weakly, so that one outliving this renderer
  // (and its context) sees that its GL names are gone. Meshes still alive then keep their
  // objects until the context is destroyed, which frees them.
  std::shared_ptr<const Renderer> self_{this, [](const Renderer*) {}};
  Program lit_, flat_;
  std::map<std::string, Program> programs_;
  unsigned lines_vao_ = 0, lines_vbo_ = 0;  // lines(): positions only, streamed
};

// The normal matrix the renderer gives the shaders: slide::normal_matrix_adjoint, i.e.
// adj(M)^T sign(det M) of the upper-left 3x3 (the shader normalises); for a singular M
// (a flattened object) the plain adjoint, which still exists.
glm::mat3 normal_matrix(const glm::dmat4& model);

}  // namespace hg
