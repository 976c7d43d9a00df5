// The renderer that puts meshes on screen with one visual language: lit objects, grey
// ghosts, RGB axes, a grid.
#pragma once

#include "camera.hpp"
#include "mesh.hpp"
#include "program.hpp"

#include <glm/glm.hpp>

#include <functional>
#include <map>
#include <span>
#include <string>

namespace hg {

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Lit, with the tint's alpha (ghosts are translucent and drawn after opaque objects).
  // The tint multiplies the mesh's vertex colours. A mesh is uploaded once and again
  // only when its vertices change, so a lesson may rebuild a mesh between frames.
  // `program` replaces the lit program (it gets the same uniforms), e.g. for skinning.
  void draw(const Mesh& mesh, const glm::dmat4& model, const Camera& camera, glm::vec4 tint,
            const Program* program = nullptr,
            const std::function<void(const Program&)>& uniforms = {});
  // GL_LINES between consecutive pairs of points, world space.
  void lines(std::span<const glm::vec3> points, const Camera& camera, glm::vec4 tint);

  // A program from shaders/, compiled on first use and kept for the run.
  const Program& program(const std::string& vertex_file, const std::string& fragment_file);

  // After each frame: frees the GPU copies of meshes the frame did not draw (a frame's
  // own meshes die with it; a later mesh at the same address is uploaded anew).
  void end_frame();

 private:
  struct Gpu {
    unsigned vao = 0, vbo = 0;
    int count = 0;
    size_t fingerprint = 0;  // of the vertices last uploaded
    bool drawn = false;      // since the last end_frame()
  };
  const Gpu& upload(const Mesh& mesh);

  Program lit_, flat_;
  std::map<std::string, Program> programs_;
  std::map<const Mesh*, Gpu> meshes_;
  Gpu lines_;
};

// The normal matrix the renderer gives the shaders: slide::normal_matrix_adjoint, i.e.
// adj(M)^T sign(det M) of the upper-left 3x3 (the shader normalises); for a singular M
// (a flattened object) the plain adjoint, which still exists.
glm::mat3 normal_matrix(const glm::dmat4& model);

}  // namespace hg
