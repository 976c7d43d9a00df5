#include "scene.hpp"

#include "error.hpp"
#include "gl.hpp"
#include "slides.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace hg {

void Mesh::add_triangle(Vertex a, Vertex b, Vertex c) {
  if (a.normal == glm::vec3(0.0f)) {
    const glm::vec3 n =
        glm::normalize(glm::cross(b.position - a.position, c.position - a.position));
    a.normal = b.normal = c.normal = n;
  }
  vertices.insert(vertices.end(), {a, b, c});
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
  if (vertices.empty()) return;  // an empty path: its box stays at the origin
  aabb_min = glm::dvec3(vertices.front().position);
  aabb_max = aabb_min;
  for (const Vertex& v : vertices) {
    aabb_min = glm::min(aabb_min, glm::dvec3(v.position));
    aabb_max = glm::max(aabb_max, glm::dvec3(v.position));
  }
}

namespace mesh {

const Mesh& cube() {
  static const Mesh m = [] {
    Mesh cube;
    cube.add_box({0, 0, 0}, glm::vec3(0.5f), glm::vec3(1.0f));
    cube.finish();
    return cube;
  }();
  return m;
}

const Mesh& arrow() {
  static const Mesh m = [] {
    Mesh arrow;
    arrow.add_tube(0.0f, 0.78f, 0.035f, 0.035f, glm::vec3(1.0f), 16);
    arrow.add_tube(0.78f, 1.0f, 0.085f, 0.0f, glm::vec3(1.0f), 24);
    arrow.finish();
    return arrow;
  }();
  return m;
}

const Mesh& airplane() {
  static const Mesh m = [] {
    const glm::vec3 body{0.33f, 0.55f, 0.78f}, wing{0.92f, 0.92f, 0.90f};
    const glm::vec3 fin = color::accent, nose{0.84f, 0.23f, 0.20f};
    Mesh plane;
    plane.add_box({0, 0, 0.05f}, {0.14f, 0.14f, 0.75f}, body);       // fuselage along z
    plane.add_box({0, 0, -0.82f}, {0.09f, 0.09f, 0.08f}, nose);      // red nose at -z
    plane.add_box({0, 0.0f, -0.05f}, {0.95f, 0.035f, 0.22f}, wing);  // wings along x
    plane.add_box({0, 0.0f, 0.68f}, {0.38f, 0.03f, 0.11f}, wing);    // tail plane
    plane.add_box({0, 0.30f, 0.70f}, {0.03f, 0.18f, 0.11f}, fin);    // fin up +y
    plane.finish();
    return plane;
  }();
  return m;
}

const Mesh& sphere() {
  static const Mesh m = [] {
    Mesh s;
    const int rings = 24, segments = 48;
    auto point = [&](int i, int j) {
      const double theta = glm::pi<double>() * i / rings,
                   phi = 2 * glm::pi<double>() * j / segments;
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      return Vertex{p, p, glm::vec3(1.0f)};
    };
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < segments; ++j) {
        if (i > 0) s.add_triangle(point(i, j), point(i + 1, j), point(i, j + 1));
        if (i < rings - 1)
          s.add_triangle(point(i, j + 1), point(i + 1, j), point(i + 1, j + 1));
      }
    s.finish();
    return s;
  }();
  return m;
}

}  // namespace mesh

namespace {

std::string read_shader(const std::string& file) {
  const std::string path = std::string(HOMOGEN_SHADER_DIR) + "/" + file;
  std::ifstream in(path);
  if (!in) throw ResourceError("cannot read shader " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

Program::Program(const std::string& vertex_file, const std::string& fragment_file) {
  id_ = gl::link_program(read_shader(vertex_file).c_str(), read_shader(fragment_file).c_str(),
                         "shaders " + vertex_file + " + " + fragment_file);
  HG_GL_CHECK();
}

Program::~Program() {
  if (id_) glDeleteProgram(id_);
}

Program::Program(Program&& other) noexcept : id_(other.id_) {
  other.id_ = 0;
}

void Program::use() const {
  glUseProgram(id_);
}

void Program::set(const char* name, const glm::mat4& value) const {
  glUniformMatrix4fv(glGetUniformLocation(id_, name), 1, GL_FALSE, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::mat3& value) const {
  glUniformMatrix3fv(glGetUniformLocation(id_, name), 1, GL_FALSE, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::vec4& value) const {
  glUniform4fv(glGetUniformLocation(id_, name), 1, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::vec3& value) const {
  glUniform3fv(glGetUniformLocation(id_, name), 1, glm::value_ptr(value));
}
void Program::set(const char* name, float value) const {
  glUniform1f(glGetUniformLocation(id_, name), value);
}
void Program::set(const char* name, std::span<const glm::mat4> values) const {
  glUniformMatrix4fv(glGetUniformLocation(id_, name), GLsizei(values.size()), GL_FALSE,
                     glm::value_ptr(values[0]));
}

glm::dvec3 Camera::eye() const {
  return glm::dvec3(glm::inverse(view)[3]);
}

Camera look_at(glm::dvec3 eye, glm::dvec3 center, Viewport viewport, double fovy_degrees) {
  const double aspect = double(viewport.width) / double(viewport.height);
  return {glm::lookAt(eye, center, glm::dvec3(0, 1, 0)),
          glm::perspective(glm::radians(fovy_degrees), aspect, 0.1, 100.0), viewport};
}

Camera look_at_points(const std::vector<glm::dvec3>& points, Viewport viewport,
                      glm::dvec3 from, glm::dvec3 up, double fovy_degrees, int top_margin) {
  glm::dvec3 lo = points.front(), hi = points.front();
  for (const glm::dvec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::dvec3 center = (lo + hi) / 2.0;
  // The points are fitted into the viewport below the margin, with vertical field fovy.
  const double height = viewport.height - top_margin;
  const double tan_half = std::tan(glm::radians(fovy_degrees) / 2);
  const double ty = 0.9 * tan_half, tx = ty * viewport.width / height;
  // In the camera's axes a point at (x, y, z) from the centre is in view once the camera
  // is back by distance - z >= |x|/tx and >= |y|/ty.
  const glm::dmat4 turn = glm::lookAt(glm::dvec3(0), -from, up);
  double distance = 0;
  for (const glm::dvec3& p : points) {
    const glm::dvec3 e(turn * glm::dvec4(p - center, 0));
    distance = std::max(distance, e.z + std::max(std::abs(e.x) / tx, std::abs(e.y) / ty));
  }
  // The frustum of the fitted part, its top raised over the margin: r = -l, t != -b.
  const double N = distance / 50, F = 4 * distance;
  const double b = -N * tan_half, r = N * tan_half * viewport.width / height;
  const double t = b + 2 * N * tan_half * viewport.height / height;
  return {glm::lookAt(center + distance * glm::normalize(from), center, up),
          slide::P_p_gl(-r, r, b, t, N, F), viewport};
}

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
