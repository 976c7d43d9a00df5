// The OSMesa backend: Mesa's software renderer without EGL (gone from Mesa 25.1 on).
#include "gl/context_backends.hpp"

#ifdef HOMOGEN_HAVE_OSMESA
#include <GL/osmesa.h>  // declares GL 1.x prototypes too: this file calls none of them

#include "gl/context_probe.hpp"

#include <dlfcn.h>

#include <array>
#include <chrono>
#include <string>

namespace hg {

bool osmesa_available() { return true; }

namespace {

// libOSMesa is opened when this backend is tried, not linked: it links Mesa's LLVM, whose
// loading and relocation would otherwise be paid by every start of every lesson.
constexpr const char* osmesa_library = "libOSMesa.so.8";

struct OsmesaFunctions {
  decltype(&::OSMesaCreateContextAttribs) create_context_attribs;
  decltype(&::OSMesaMakeCurrent) make_current;
  decltype(&::OSMesaDestroyContext) destroy_context;
  decltype(&::OSMesaGetProcAddress) get_proc_address;
};

const OsmesaFunctions& osmesa() {
  static const OsmesaFunctions functions = [] {
    void* library = dlopen(osmesa_library, RTLD_NOW | RTLD_LOCAL);  // kept to the end
    if (!library) throw ContextError(one_line(std::string("osmesa: cannot load ") + dlerror()));
    const auto find = [library](const char* name) {
      void* function = dlsym(library, name);
      if (!function)
        throw ContextError(std::string("osmesa: ") + osmesa_library + " has no " + name);
      return function;
    };
    return OsmesaFunctions{
        reinterpret_cast<decltype(&::OSMesaCreateContextAttribs)>(
            find("OSMesaCreateContextAttribs")),
        reinterpret_cast<decltype(&::OSMesaMakeCurrent)>(find("OSMesaMakeCurrent")),
        reinterpret_cast<decltype(&::OSMesaDestroyContext)>(find("OSMesaDestroyContext")),
        reinterpret_cast<decltype(&::OSMesaGetProcAddress)>(find("OSMesaGetProcAddress"))};
  }();
  return functions;
}

struct OsmesaContext : ContextBackend {
  OSMesaContext context = nullptr;
  std::array<unsigned char, 4> pixel{};  // OSMesa wants a buffer; lessons draw into FBOs

  OsmesaContext() : ContextBackend("osmesa") {
    // clang-format off: name, value pairs
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    // clang-format on
    context = osmesa().create_context_attribs(attributes, nullptr);
    if (!context) throw ContextError("osmesa: OSMesaCreateContextAttribs(3.3 core) failed");
    if (!osmesa().make_current(context, pixel.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      osmesa().destroy_context(context);
      throw ContextError("osmesa: OSMesaMakeCurrent failed");
    }
    try {
      load_gl(reinterpret_cast<void (*(*)(const char*))()>(osmesa().get_proc_address));
      require_gl33(backend);
    } catch (...) {
      osmesa().destroy_context(context);
      throw;
    }
  }

  void make_current() override {
    if (!osmesa().make_current(context, pixel.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw ContextError("osmesa: OSMesaMakeCurrent failed");
  }

  ~OsmesaContext() override { osmesa().destroy_context(context); }
};

// Why the probe: a broken OSMesa does not fail, it crashes the process, and a crash
// cannot be caught. With GALLIUM_DRIVER naming a driver it lacks, OSMesaCreateContextAttribs
// dereferences a null screen; a MESA_GLSL_VERSION_OVERRIDE below 330 crashes it as well
// (in context creation on Mesa 22.3, in glCompileShader on others). `auto` reaches OSMesa
// exactly when EGL has already failed, so the driver is the likely suspect. The first
// steps of a real run therefore go first in a probe (context_probe.hpp), and one that dies
// by a signal, hangs or fails becomes a one-line ContextError here. The fork is sound because nothing
// of a driver runs in this process yet: `--backend osmesa` has touched none, and `auto`
// has terminated every EGL display it tried. The cost (a fork, a context and two tiny
// shaders, a few tens of milliseconds) is paid only when OSMesa is tried.
constexpr std::chrono::seconds probe_timeout{20};

void probe_osmesa() {
  const Probe probe = run_probe(
      [](ProbeReport& report) {
        report.step("making a GL 3.3 core context");
        OsmesaContext context;
        report.step("compiling and linking a #version 330 core shader pair");
        require_glsl330(context.backend);
        report.step("destroying the context");
      },
      probe_timeout);
  if (probe.ok()) return;
  if (probe.end == Probe::End::failed) throw ContextError(probe.error);  // names osmesa
  const std::string said = first_lines(probe.output);
  throw ContextError("osmesa: " + probe.why() +
                     (said.empty() ? "" : " (Mesa said: " + said + ")"));
}

}  // namespace

std::unique_ptr<ContextBackend> make_osmesa(bool in_probe) {
  if (!in_probe) probe_osmesa();
  return std::make_unique<OsmesaContext>();
}

}  // namespace hg

#else

namespace hg {

bool osmesa_available() { return false; }

std::unique_ptr<ContextBackend> make_osmesa(bool) {
  throw ContextError("osmesa: not built in (OSMesa was not found when homogen was built)");
}

}  // namespace hg

#endif
