// The backends behind GLContext (internal to common/).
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

}  // namespace hg
