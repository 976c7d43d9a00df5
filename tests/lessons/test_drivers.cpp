// Broken or unusual drivers: Mesa's environment variables stand in for a driver that
// fails, crashes or lacks a feature. Each failure must still be one line and exit 5.
#include "../support/lesson.hpp"

#include "gl/context.hpp"
#include "gl/gl.hpp"

using namespace hg::test;

namespace {

// setenv for the lessons run in its scope, unsetenv after, even when a REQUIRE fails: a
// leftover GALLIUM_DRIVER=bogus would break every later case.
struct ScopedEnv {
  const char* name;
  ScopedEnv(const char* variable, const char* value) : name(variable) {
    setenv(variable, value, 1);
  }
  ~ScopedEnv() { unsetenv(name); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;
};

// A lesson run with `variable=value` in its environment must be refused with `code`, one
// line naming `backend`; returns that line.
std::string rejected_with(const char* variable, const char* value,
                          const std::vector<std::string>& args, const std::string& backend,
                          int code = 5) {
  const ScopedEnv env(variable, value);  // inherited by the lesson run below
  const Run r = check_rejected("14_skinning", args, code);
  const std::string line = r.err_lines().empty() ? "" : r.err_lines()[0];
  CHECK_MESSAGE(line.find(backend + ": ") != std::string::npos, line);
  return line;
}

}  // namespace

// GALLIUM_DRIVER=bogus: EGL fails cleanly, OSMesa (Mesa 22 and 23) dereferences a null
// screen inside OSMesaCreateContextAttribs.
TEST_CASE("drivers: an OSMesa that crashes on a bad driver is an error, not a crash") {
  if (!hg::osmesa_available()) HOMOGEN_SKIP("osmesa", "this build has no OSMesa");
  const std::string line =
      rejected_with("GALLIUM_DRIVER", "bogus", {"--backend", "osmesa"}, "osmesa");
  CHECK_MESSAGE(line.find("SIGSEGV") != std::string::npos, line);
}

TEST_CASE("drivers: auto reports every backend when all fail and OSMesa crashes") {
  const std::string line = rejected_with("GALLIUM_DRIVER", "bogus", {}, "egl-device");
  if (hg::osmesa_available()) CHECK_MESSAGE(line.find("osmesa: ") != std::string::npos, line);
}

// MESA_GLSL_VERSION_OVERRIDE=120: EGL refuses a 3.3 core context, OSMesa crashes (Mesa
// 22.3 inside OSMesaCreateContextAttribs, others in glCompileShader).
TEST_CASE("drivers: an OSMesa that crashes compiling GLSL 3.30 is an error, not a crash") {
  if (!hg::osmesa_available()) HOMOGEN_SKIP("osmesa", "this build has no OSMesa");
  rejected_with("MESA_GLSL_VERSION_OVERRIDE", "120", {"--backend", "osmesa"}, "osmesa");
  rejected_with("MESA_GLSL_VERSION_OVERRIDE", "120", {}, "osmesa");
}

// Mesa's "libEGL warning: egl: failed to create dri2 screen" lines come before ours unless
// EGL_LOG_LEVEL keeps them quiet.
TEST_CASE("drivers: a failing EGL says one line, without Mesa's warnings") {
  rejected_with("GALLIUM_DRIVER", "bogus", {"--backend", "egl"}, "egl-surfaceless");
  rejected_with("GALLIUM_DRIVER", "bogus", {"--backend", "egl-device"}, "egl-device");
}

TEST_CASE("drivers: a user's own EGL_LOG_LEVEL still shows Mesa's messages") {
  TempDir dir;
  const ScopedEnv driver("GALLIUM_DRIVER", "bogus"), log_level("EGL_LOG_LEVEL", "warning");
  const Run r = run({lesson("01_translation"), "--backend", "egl", "--size", "64x36", "--plain",
                     "--out", (dir.path / "x.png").string()});
  CHECK(r.exit_code == 5);
  CHECK_MESSAGE(r.err_lines().size() > 1, r.err);
}

// 16384x16384 with 4x MSAA is 4 GiB of colour samples: llvmpipe refuses the storage at
// once (Mesa sets no GL error then, it leaves a 0x0 renderbuffer).
TEST_CASE("drivers: a framebuffer too big for memory exits 4 and says so") {
  TempDir dir;
  const Run r = run({lesson("01_translation"), "--size", "16384x16384", "--samples", "4",
                     "--out", (dir.path / "big.png").string()});
  CHECK(r.exit_code == 4);
  REQUIRE(r.err_lines().size() == 1);
  CHECK_MESSAGE(r.err_lines()[0].find(
                    "not enough graphics memory for a 16384x16384 framebuffer with 4x MSAA") !=
                    std::string::npos,
                r.err);
  CHECK(std::filesystem::is_empty(dir.path));
}

TEST_CASE("drivers: egl-device takes EGL_EXT_device_base as well as device_enumeration") {
  // Some NVIDIA drivers list only EGL_EXT_device_base, which includes enumeration.
  CHECK(hg::offers_device_enumeration("EGL_EXT_device_base EGL_EXT_platform_device"));
  CHECK(hg::offers_device_enumeration("EGL_EXT_device_enumeration EGL_EXT_device_query"));
  CHECK_FALSE(hg::offers_device_enumeration("EGL_EXT_device_query EGL_EXT_platform_device"));
  CHECK_FALSE(hg::offers_device_enumeration("EGL_EXT_device_base_x"));
  CHECK_FALSE(hg::offers_device_enumeration(nullptr));
}

TEST_CASE("drivers: an incomplete framebuffer is reported by its status name") {
  // 0x8CD6 is what llvmpipe answered for a renderbuffer it could not allocate.
  CHECK(std::string(hg::gl::framebuffer_status_name(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT)) ==
        "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT");
  CHECK(std::string(hg::gl::framebuffer_status_name(GL_FRAMEBUFFER_UNSUPPORTED)) ==
        "GL_FRAMEBUFFER_UNSUPPORTED");
}
