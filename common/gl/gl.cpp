// gl.cpp: the GL functions, loaded through the active context's GetProcAddress.
#include "gl/gl.hpp"

#include "base/error.hpp"

#include <cstring>

namespace hg::gl {

#define HG_GL_DEFINE(type, name) type name = nullptr;
HG_GL_FUNCTIONS(HG_GL_DEFINE)
#undef HG_GL_DEFINE

void load(ProcResolver resolve) {
#define HG_GL_RESOLVE(type, name) name = reinterpret_cast<type>(resolve(#name));
  HG_GL_FUNCTIONS(HG_GL_RESOLVE)
#undef HG_GL_RESOLVE
}

bool has_extension(const char* name) {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* ext = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
    if (ext && std::strcmp(ext, name) == 0) return true;
  }
  return false;
}

namespace {

GLuint compile(GLenum stage, const char* source, const std::string& what) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = "";
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    glDeleteShader(shader);
    throw ResourceError(what + (stage == GL_VERTEX_SHADER ? ": the vertex" : ": the fragment") +
                        " shader does not compile: " + one_line(log));
  }
  return shader;
}

}  // namespace

GLuint link_program(const char* vertex_source, const char* fragment_source,
                    const std::string& what) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, what);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment_source, what);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);  // freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = "";
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    glDeleteProgram(program);
    throw ResourceError(what + " do not link: " + one_line(log));
  }
  return program;
}

const char* error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

const char* framebuffer_status_name(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_COMPLETE: return "GL_FRAMEBUFFER_COMPLETE";
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
      return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
    case 0: return "0, glCheckFramebufferStatus itself failed";
    default: return "unknown framebuffer status";
  }
}

namespace {

std::string last_debug_message;  // the newest KHR_debug error, reported by check_site

[[maybe_unused]] void APIENTRY on_debug_message(GLenum, GLenum type, GLuint, GLenum,
                                                GLsizei length, const GLchar* message,
                                                const void*) {
  if (type == GL_DEBUG_TYPE_ERROR) last_debug_message.assign(message, size_t(length));
}

}  // namespace

void check_site(const char* file, int line) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  std::string what =
      std::string("GL error ") + error_name(error) + " at " + file + ":" + std::to_string(line);
  if (!last_debug_message.empty()) what += " (" + last_debug_message + ")";
  last_debug_message.clear();
  throw ResourceError(what);
}

void enable_debug_output() {
#ifdef HOMOGEN_GL_CHECKS
  if (!has_extension("GL_KHR_debug")) return;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(on_debug_message, nullptr);
#endif
}

}  // namespace hg::gl
