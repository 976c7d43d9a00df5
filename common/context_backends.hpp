// The backends behind GLContext: private to context.cpp and context_osmesa.cpp, which
// share GLContext::Impl; no header includes this one (the driver tests do, for
// offers_device_enumeration).
#pragma once

#include "context.hpp"

namespace hg {

struct GLContext::Impl {
  explicit Impl(std::string name) : backend(std::move(name)) {}
  virtual ~Impl() = default;
  std::string backend;
};

// Each one returns a current 3.3 core context with GL loaded, or throws ContextError.
std::unique_ptr<GLContext::Impl> make_egl_device(std::optional<int> device);
std::unique_ptr<GLContext::Impl> make_egl_surfaceless();
std::unique_ptr<GLContext::Impl> make_osmesa();  // context_osmesa.cpp, or a stub

// Loads GL through the backend's resolver (gl.hpp cannot meet GL/osmesa.h in one file).
void load_gl(void (*(*resolve)(const char*))());

// After a backend made its context current: checks GL 3.3 core and readies debug output.
void require_gl33(const std::string& backend);

// Compiles and links a trivial #version 330 core vertex and fragment shader pair, the
// first thing every lesson does; a failure is a ContextError naming the backend.
void require_glsl330(const std::string& backend);

// Whether EGL's client extensions give eglQueryDevicesEXT: EGL_EXT_device_enumeration,
// or EGL_EXT_device_base, which bundles it (some NVIDIA drivers list only that one).
bool offers_device_enumeration(const char* client_extensions);

}  // namespace hg
