// context.cpp: the headless GL context: EGL device, EGL surfaceless, OSMesa, in that order.
#include "gl/context_backends.hpp"
#include "gl/gl.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace hg {

const char* egl_error_name(int error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "unknown EGL error";
  }
}

bool has_word(const char* list, const char* word) {
  if (!list) return false;
  const size_t n = std::strlen(word);
  for (const char* p = std::strstr(list, word); p; p = std::strstr(p + 1, word))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

namespace {

[[noreturn]] void fail(const std::string& backend, const std::string& what) {
  throw ContextError(backend + ": " + what);
}

[[noreturn]] void fail_egl(const std::string& backend, const char* call) {
  fail(backend, std::string(call) + " failed: " + egl_error_name(eglGetError()));
}

template <typename F>
F egl_proc(const std::string& backend, const char* name) {
  auto proc = reinterpret_cast<F>(eglGetProcAddress(name));
  if (!proc) fail(backend, std::string("eglGetProcAddress(") + name + ") returned NULL");
  return proc;
}

void require_client_extension(const std::string& backend, const char* name) {
  if (!has_word(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), name))
    fail(backend, std::string("EGL client extension ") + name + " is missing");
}

struct EglContext : ContextBackend {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;

  // Takes an initialised display; makes a configless (or pbuffer) 3.3 core context.
  EglContext(std::string name, EGLDisplay initialised) : ContextBackend(std::move(name)) {
    display = initialised;
    if (!eglBindAPI(EGL_OPENGL_API)) fail_egl(backend, "eglBindAPI(EGL_OPENGL_API)");
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    const bool configless = has_word(extensions, "EGL_KHR_no_config_context");
    const bool surfaceless = has_word(extensions, "EGL_KHR_surfaceless_context");

    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!configless || !surfaceless) {
      // A config must allow pbuffers, or eglChooseConfig finds none without a window.
      // clang-format off: attribute lists read as name, value pairs
      const EGLint want[] = {EGL_SURFACE_TYPE,
                             EGL_PBUFFER_BIT,
                             EGL_RENDERABLE_TYPE,
                             EGL_OPENGL_BIT,
                             EGL_RED_SIZE,
                             8,
                             EGL_GREEN_SIZE,
                             8,
                             EGL_BLUE_SIZE,
                             8,
                             EGL_NONE};
      // clang-format on
      EGLint found = 0;
      if (!eglChooseConfig(display, want, &config, 1, &found))
        fail_egl(backend, "eglChooseConfig");
      if (found == 0) fail(backend, "eglChooseConfig found no pbuffer config");
    }
    context = create_context(config, debug_attributes(extensions));
    if (!surfaceless) {
      const EGLint size[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
      surface = eglCreatePbufferSurface(display, config, size);
      if (surface == EGL_NO_SURFACE) fail_egl(backend, "eglCreatePbufferSurface");
    }
    if (!eglMakeCurrent(display, surface, surface, context))
      fail_egl(backend, "eglMakeCurrent");
    gl::load(eglGetProcAddress);
    require_gl33(backend);
  }

  // A debug context makes KHR_debug explain the call-site checks' GL errors (debug builds).
  // It is asked for only where EGL offers it, in that EGL's spelling: EGL 1.5's boolean,
  // or EGL_KHR_create_context's flag bit before 1.5. None otherwise.
  std::vector<EGLint> debug_attributes([[maybe_unused]] const char* extensions) const {
#ifdef HOMOGEN_GL_CHECKS
    EGLint major = 0, minor = 0;
    const char* version = eglQueryString(display, EGL_VERSION);
    if (version && std::sscanf(version, "%d.%d", &major, &minor) == 2 &&
        major * 10 + minor >= 15)
      return {EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE};
    if (has_word(extensions, "EGL_KHR_create_context"))
      return {EGL_CONTEXT_FLAGS_KHR, EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR};
#endif
    return {};
  }

  // A refused debug context is retried without: Mesa's softpipe fails one with
  // EGL_BAD_ATTRIBUTE, and gl.cpp's glGetError checks work without KHR_debug.
  EGLContext create_context(EGLConfig config, const std::vector<EGLint>& debug) const {
    // clang-format off
    std::vector<EGLint> attributes = {
        EGL_CONTEXT_MAJOR_VERSION, 3,
        EGL_CONTEXT_MINOR_VERSION, 3,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT};
    // clang-format on
    attributes.insert(attributes.end(), debug.begin(), debug.end());
    attributes.push_back(EGL_NONE);
    EGLContext made = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes.data());
    if (made == EGL_NO_CONTEXT && !debug.empty()) return create_context(config, {});
    if (made == EGL_NO_CONTEXT) fail_egl(backend, "eglCreateContext(3.3 core)");
    return made;
  }

  void make_current() override {
    if (!eglMakeCurrent(display, surface, surface, context))
      fail_egl(backend, "eglMakeCurrent");
  }

  ~EglContext() override {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
    eglReleaseThread();
  }
};

std::unique_ptr<ContextBackend> make_on_display(const std::string& backend,
                                                EGLDisplay display) {
  if (display == EGL_NO_DISPLAY) fail_egl(backend, "eglGetPlatformDisplayEXT");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) fail_egl(backend, "eglInitialize");
  try {
    return std::make_unique<EglContext>(backend, display);
  } catch (...) {
    eglTerminate(display);
    throw;
  }
}

}  // namespace

bool offers_device_enumeration(const char* client_extensions) {
  return has_word(client_extensions, "EGL_EXT_device_enumeration") ||
         has_word(client_extensions, "EGL_EXT_device_base");
}

std::unique_ptr<ContextBackend> make_egl_device(std::optional<int> device) {
  const std::string backend = "egl-device";
  if (!offers_device_enumeration(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)))
    fail(backend,
         "EGL client extension EGL_EXT_device_enumeration (or EGL_EXT_device_base) "
         "is missing");
  require_client_extension(backend, "EGL_EXT_platform_device");
  auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>(backend, "eglQueryDevicesEXT");
  auto get_display =
      egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>(backend, "eglGetPlatformDisplayEXT");

  EGLDeviceEXT devices[16];
  EGLint count = 0;
  if (!query_devices(16, devices, &count)) fail_egl(backend, "eglQueryDevicesEXT");
  if (device) {
    if (*device >= count)
      fail(backend, "--device " + std::to_string(*device) + " but eglQueryDevicesEXT lists " +
                        std::to_string(count) + " device(s)");
    return make_on_display(backend,
                           get_display(EGL_PLATFORM_DEVICE_EXT, devices[*device], nullptr));
  }
  std::string errors;
  for (EGLint i = 0; i < count; ++i) {
    try {
      return make_on_display(backend,
                             get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
    } catch (const ContextError& e) {
      errors += std::string(errors.empty() ? "" : "; ") + "device " + std::to_string(i) + ": " +
                e.what();
    }
  }
  if (count == 0) fail(backend, "eglQueryDevicesEXT lists no device");
  throw ContextError(errors);
}

std::unique_ptr<ContextBackend> make_egl_surfaceless() {
  const std::string backend = "egl-surfaceless";
  require_client_extension(backend, "EGL_MESA_platform_surfaceless");
  auto get_display =
      egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>(backend, "eglGetPlatformDisplayEXT");
  return make_on_display(
      backend, get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
}

void load_gl(void (*(*resolve)(const char*))()) { gl::load(resolve); }

void require_gl33(const std::string& backend) {
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    fail(backend, std::string("GL 3.3 core needed, the context gives ") +
                      (version ? version : "no GL_VERSION"));
  }
  gl::enable_debug_output();
}

void require_glsl330(const std::string& backend) {
  const char* vertex = "#version 330 core\nvoid main() { gl_Position = vec4(0, 0, 0, 1); }\n";
  const char* fragment =
      "#version 330 core\nout vec4 colour;\nvoid main() { colour = vec4(1); }\n";
  try {
    glDeleteProgram(gl::link_program(vertex, fragment, "a trivial #version 330 core pair"));
  } catch (const ResourceError& e) {
    fail(backend, e.what());
  }
}

GLContext::GLContext(Backend backend, std::optional<int> device) {
  // Mesa's EGL prints "libEGL warning: ..." for each failed attempt, before the one line
  // that names them all. EGL_LOG_LEVEL is read at the first EGL call, so it is set here,
  // and never over a value the user chose to see those messages.
  setenv("EGL_LOG_LEVEL", "fatal", 0);
  using Maker = std::unique_ptr<ContextBackend> (*)(std::optional<int>);
  std::vector<Maker> order;
  const Maker device_maker = make_egl_device;
  const Maker surfaceless_maker = [](std::optional<int>) { return make_egl_surfaceless(); };
  const Maker osmesa_maker = [](std::optional<int>) { return make_osmesa(); };
  switch (backend) {
    case Backend::automatic:
      order = device ? std::vector{device_maker}
                     : std::vector{device_maker, surfaceless_maker, osmesa_maker};
      break;
    case Backend::egl:
      order = device ? std::vector{device_maker} : std::vector{device_maker, surfaceless_maker};
      break;
    case Backend::egl_device: order = {device_maker}; break;
    case Backend::egl_surfaceless: order = {surfaceless_maker}; break;
    case Backend::osmesa: order = {osmesa_maker}; break;
  }
  std::string errors;
  for (Maker make : order) {
    try {
      impl_ = make(device);
      return;
    } catch (const ContextError& e) {
      errors += std::string(errors.empty() ? "" : "; ") + e.what();
    }
  }
  throw ContextError(errors);
}

GLContext::~GLContext() = default;
void GLContext::make_current() { impl_->make_current(); }
GLContext::GLContext(GLContext&&) noexcept = default;
GLContext& GLContext::operator=(GLContext&&) noexcept = default;

const std::string& GLContext::backend_name() const { return impl_->backend; }

std::string GLContext::gl_renderer() const {
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

std::string GLContext::gl_version() const {
  return reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

}  // namespace hg
