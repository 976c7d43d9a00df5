// diagnose_probe.cpp: the driver calls of --diagnose, run in probes (diagnose_probe.hpp).
#include "gl/diagnose_probe.hpp"

#include "gl/context_backends.hpp"  // each backend's own maker, run inside a probe
#include "gl/gl.hpp"
#include "gl/offscreen.hpp"  // max_samples, max_renderbuffer_size

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <memory>
#include <string>

namespace hg {

namespace {

std::string egl_string(EGLDisplay display, EGLint name) {
  const char* text = eglQueryString(display, name);
  return text ? text : "";
}

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text ? text : "";
}

}  // namespace

void query_egl(ProbeReport& report) {
  report.step("eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)");
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client)
    report.value("client_extensions_error", egl_error_name(eglGetError()));
  else
    report.value("client_extensions", client);
  report.value("client_version", egl_string(EGL_NO_DISPLAY, EGL_VERSION));
  if (!offers_device_enumeration(client)) return;

  report.step("eglQueryDevicesEXT");
  const auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  const auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  EGLDeviceEXT devices[16];  // as many as make_egl_device looks at
  EGLint count = 0;
  if (!query_devices) {
    report.value("devices_error", "eglGetProcAddress(eglQueryDevicesEXT) returned NULL");
    return;
  }
  if (!query_devices(16, devices, &count)) {
    report.value("devices_error",
                 std::string("eglQueryDevicesEXT failed: ") + egl_error_name(eglGetError()));
    return;
  }
  report.value("devices", std::to_string(count));
  for (EGLint i = 0; i < count && query_string; ++i) {
    const std::string device = "device." + std::to_string(i) + ".";
    report.step("eglQueryDeviceStringEXT(device " + std::to_string(i) + ")");
    const char* extensions = query_string(devices[i], EGL_EXTENSIONS);
    report.value(device + "extensions", extensions ? extensions : "");
    if (has_word(extensions, "EGL_EXT_device_drm"))
      if (const char* file = query_string(devices[i], EGL_DRM_DEVICE_FILE_EXT))
        report.value(device + "drm_device_file", file);
    if (has_word(extensions, "EGL_EXT_device_drm_render_node"))
      if (const char* file = query_string(devices[i], EGL_DRM_RENDER_NODE_FILE_EXT))
        report.value(device + "drm_render_node_file", file);
  }
}

void query_default_display(ProbeReport& report) {
  report.step("eglGetDisplay(EGL_DEFAULT_DISPLAY)");
  const EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (display == EGL_NO_DISPLAY)
    throw ContextError(std::string("eglGetDisplay(EGL_DEFAULT_DISPLAY) failed: ") +
                       egl_error_name(eglGetError()));
  report.step("eglInitialize(the default display)");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
    throw ContextError(std::string("eglInitialize failed: ") + egl_error_name(eglGetError()));
  report.value("egl_vendor", egl_string(display, EGL_VENDOR));
  report.value("egl_version", egl_string(display, EGL_VERSION));
  eglTerminate(display);
}

void try_backend(ProbeReport& report, Backend backend, std::optional<int> device) {
  report.step(device ? "making a GL 3.3 core context on EGL device " + std::to_string(*device)
                     : std::string("making a GL 3.3 core context"));
  std::unique_ptr<ContextBackend> context =
      backend == Backend::egl_device        ? make_egl_device(device)
      : backend == Backend::egl_surfaceless ? make_egl_surfaceless()
                                            : make_osmesa(/*in_probe=*/true);
  report.value("context", "made");
  report.value("gl_renderer", gl_string(GL_RENDERER));
  report.value("gl_version", gl_string(GL_VERSION));
  report.value("glsl_version", gl_string(GL_SHADING_LANGUAGE_VERSION));
  report.value("gl_max_samples", std::to_string(max_samples()));
  report.value("gl_max_renderbuffer_size", std::to_string(max_renderbuffer_size()));
  if (backend != Backend::osmesa) {
    const EGLDisplay display = eglGetCurrentDisplay();
    report.value("egl_vendor", egl_string(display, EGL_VENDOR));
    report.value("egl_version", egl_string(display, EGL_VERSION));
    report.value("display_extensions", egl_string(display, EGL_EXTENSIONS));
  }
  report.step("compiling and linking a #version 330 core shader pair");
  require_glsl330(context->backend);
  report.step("destroying the context");
  context.reset();
}

}  // namespace hg
