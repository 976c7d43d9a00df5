// program.cpp: a GLSL program from the built-in shaders, its errors named.
#include "gl/program.hpp"

#include "base/error.hpp"
#include "gl/gl.hpp"
#include "gl/shaders.hpp"

#include <glm/gtc/type_ptr.hpp>

namespace hg {

namespace {

// The text of shaders/`file`, as built into the executable.
std::string read_shader(const std::string& file) {
  for (const EmbeddedShader& shader : embedded_shaders())
    if (shader.name == file) return std::string(shader.source);
  throw ResourceError("no shader " + file + " is built in (shaders/ holds the ones there are)");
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

Program::Program(Program&& other) noexcept : id_(other.id_) { other.id_ = 0; }

void Program::use() const { glUseProgram(id_); }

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

}  // namespace hg
