// The OSMesa backend: Mesa's software renderer without EGL (gone from Mesa 25.1 on).
#include "context_backends.hpp"

#ifdef HOMOGEN_HAVE_OSMESA
#include <GL/osmesa.h>  // declares GL 1.x prototypes too: this file calls none of them

#include <array>

namespace hg {

bool osmesa_available() {
  return true;
}

namespace {

struct OsmesaContext : GLContext::Impl {
  OSMesaContext context = nullptr;
  std::array<unsigned char, 4> pixel{};  // OSMesa wants a buffer; lessons draw into FBOs

  OsmesaContext() : Impl("osmesa") {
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
    context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) throw ContextError("osmesa: OSMesaCreateContextAttribs(3.3 core) failed");
    if (!OSMesaMakeCurrent(context, pixel.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      OSMesaDestroyContext(context);
      throw ContextError("osmesa: OSMesaMakeCurrent failed");
    }
    try {
      load_gl(reinterpret_cast<void (*(*)(const char*))()>(OSMesaGetProcAddress));
      require_gl33(backend);
    } catch (...) {
      OSMesaDestroyContext(context);
      throw;
    }
  }

  ~OsmesaContext() override { OSMesaDestroyContext(context); }
};

}  // namespace

std::unique_ptr<GLContext::Impl> make_osmesa() {
  return std::make_unique<OsmesaContext>();
}

}  // namespace hg

#else

namespace hg {

bool osmesa_available() {
  return false;
}

std::unique_ptr<GLContext::Impl> make_osmesa() {
  throw ContextError("osmesa: not built in (OSMesa was not found when homogen was built)");
}

}  // namespace hg

#endif
