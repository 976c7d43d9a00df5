// A headless OpenGL 3.3 core context: EGL device, EGL surfaceless, or OSMesa.
//
// There is no window and no default framebuffer: lessons render into an Offscreen
// target. `Backend::automatic` walks EGL device -> EGL surfaceless -> OSMesa and keeps
// the first that gives a current 3.3 core context; a named backend never falls back.
#pragma once

#include "base/error.hpp"
#include "gl/backend.hpp"

#include <memory>
#include <optional>
#include <string>

namespace hg {

// Every failure to make a context: names the backend, the call and the cause.
struct ContextError : Error {
  explicit ContextError(const std::string& what) : Error(Exit::no_context, what) {}
};

bool osmesa_available();  // whether the OSMesa backend was found at build time

// Whether EGL's client extensions give eglQueryDevicesEXT: EGL_EXT_device_enumeration,
// or EGL_EXT_device_base, which bundles it (some NVIDIA drivers list only that one).
bool offers_device_enumeration(const char* client_extensions);

struct ContextBackend;  // one backend's context (context_backends.hpp)

class GLContext {
 public:
  // device: the EGL device index; nullopt = the first that initialises. Backends without
  // devices (egl-surfaceless, osmesa) ignore it: the command line rejects that pairing.
  explicit GLContext(Backend backend = Backend::automatic,
                     std::optional<int> device = std::nullopt);
  ~GLContext();
  GLContext(GLContext&&) noexcept;
  GLContext& operator=(GLContext&&) noexcept;
  GLContext(const GLContext&) = delete;
  GLContext& operator=(const GLContext&) = delete;

  const std::string& backend_name() const;  // "egl-device", "egl-surfaceless", "osmesa"
  std::string gl_renderer() const;          // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, ...)"
  std::string gl_version() const;           // GL_VERSION
  void make_current();  // this context again on this thread, after another one (--live)

 private:
  std::unique_ptr<ContextBackend> impl_;
};

}  // namespace hg
