// The backends behind GLContext: private to common/, shared by context.cpp,
// context_osmesa.cpp and diagnose_probe.cpp (which makes each backend's context in a probe).
#pragma once

#include "gl/context.hpp"

namespace hg {

struct ContextBackend {
  explicit ContextBackend(std::string name) : backend(std::move(name)) {}
  virtual ~ContextBackend() = default;
  virtual void make_current() = 0;  // again, after another context was (a live window's)
  std::string backend;
};

// Each one returns a current 3.3 core context with GL loaded, or throws ContextError.
std::unique_ptr<ContextBackend> make_egl_device(std::optional<int> device);
std::unique_ptr<ContextBackend> make_egl_surfaceless();
// OSMesa first tries its steps in a probe of its own (context_osmesa.cpp says why), unless
// `in_probe`: the caller already runs it in one (diagnose_probe.cpp). context_osmesa.cpp,
// or a stub.
std::unique_ptr<ContextBackend> make_osmesa(bool in_probe = false);

// EGL's name for an eglGetError() code, e.g. "EGL_NOT_INITIALIZED".
const char* egl_error_name(int error);

// Whether the space-separated extension list `list` (NULL: none) holds `word` whole.
bool has_word(const char* list, const char* word);

// Loads GL through the backend's resolver (gl.hpp cannot meet GL/osmesa.h in one file).
void load_gl(void (*(*resolve)(const char*))());

// After a backend made its context current: checks GL 3.3 core and readies debug output.
void require_gl33(const std::string& backend);

// Compiles and links a trivial #version 330 core vertex and fragment shader pair, the
// first thing every lesson does; a failure is a ContextError naming the backend.
void require_glsl330(const std::string& backend);

}  // namespace hg
