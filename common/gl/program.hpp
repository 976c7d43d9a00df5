// A GLSL program, read from the shaders/ folder at run time.
#pragma once

#include <glm/glm.hpp>

#include <span>
#include <string>

namespace hg {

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

}  // namespace hg
