// What every lesson draws with: meshes, shader programs, and the renderer that puts
// them on screen with one visual language (lit objects, grey ghosts, RGB axes, a grid).
#pragma once

#include <glm/glm.hpp>

#include <functional>
#include <map>
#include <span>
#include <string>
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

namespace mesh {
const Mesh& cube();      // the unit cube [-0.5, 0.5]^3, one soft colour
const Mesh& arrow();     // +y from 0 to 1: shaft and head
const Mesh& airplane();  // nose at -z, wings along x, fin up +y: orientation at a glance
const Mesh& sphere();    // unit sphere
}  // namespace mesh

// The palette: calm colours that survive a projector. x red, y green, z blue.
namespace color {
inline constexpr glm::vec3 white{1.0f};  // the tint for meshes with their own colours
inline constexpr glm::vec3 background{0.965f, 0.960f, 0.945f};
inline constexpr glm::vec3 panel{0.905f, 0.900f, 0.885f};
inline constexpr glm::vec3 text{0.12f, 0.13f, 0.15f};
inline constexpr glm::vec3 muted{0.38f, 0.39f, 0.42f};
inline constexpr glm::vec3 grid{0.80f, 0.80f, 0.78f};
inline constexpr glm::vec3 x{0.84f, 0.23f, 0.20f};
inline constexpr glm::vec3 y{0.25f, 0.62f, 0.26f};
inline constexpr glm::vec3 z{0.22f, 0.42f, 0.80f};
inline constexpr glm::vec3 object{0.33f, 0.55f, 0.78f};
inline constexpr glm::vec3 accent{0.93f, 0.58f, 0.20f};
inline constexpr glm::vec3 ghost{0.55f, 0.56f, 0.60f};
}  // namespace color

// A GLSL program from two files in the shaders/ folder. ResourceError if one is missing,
// does not compile or does not link (with the compiler's log).
class Program {
 public:
  Program(const std::string& vertex_file, const std::string& fragment_file);
  ~Program();
  Program(Program&& other) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  Program& operator=(Program&&) = delete;

  void use() const;
  // Setters by uniform name; a name the program does not use is ignored, as in GL.
  void set(const char* name, const glm::mat4& value) const;
  void set(const char* name, const glm::mat3& value) const;
  void set(const char* name, const glm::vec4& value) const;
  void set(const char* name, const glm::vec3& value) const;
  void set(const char* name, float value) const;
  void set(const char* name, std::span<const glm::mat4> values) const;

 private:
  unsigned id_ = 0;
};

// Where a view is drawn: GL viewport, origin bottom-left, as glViewport takes it.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

struct Camera {
  glm::dmat4 view{1.0};        // world -> eye
  glm::dmat4 projection{1.0};  // eye -> clip
  Viewport viewport;
  glm::dvec3 eye() const;  // the camera position in world space
};

// A perspective camera at `eye` looking at `center`, +y up, vertical field of view fovy.
Camera look_at(glm::dvec3 eye, glm::dvec3 center, Viewport viewport, double fovy_degrees = 32);

// A camera looking at `points` from direction `from` (default: the lessons' three-quarter
// view from +x, +y, +z), with `up` up in its image, just far enough back that every point
// fits inside 90% of its view: for options that carry objects far from the origin. The
// top `top_margin` pixels are kept clear (for captions) with an asymmetric frustum.
Camera look_at_points(const std::vector<glm::dvec3>& points, Viewport viewport,
                      glm::dvec3 from = {4.6, 3.35, 7.6}, glm::dvec3 up = {0, 1, 0},
                      double fovy_degrees = 32, int top_margin = 0);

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
