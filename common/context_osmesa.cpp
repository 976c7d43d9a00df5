// The OSMesa backend: Mesa's software renderer without EGL (gone from Mesa 25.1 on).
#include "context_backends.hpp"

#ifdef HOMOGEN_HAVE_OSMESA
#include <GL/osmesa.h>  // declares GL 1.x prototypes too: this file calls none of them

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <string>

namespace hg {

bool osmesa_available() { return true; }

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

// Why the probe: a broken OSMesa does not fail, it crashes the process, and a crash
// cannot be caught. With GALLIUM_DRIVER naming a driver it lacks, OSMesaCreateContextAttribs
// dereferences a null screen; a MESA_GLSL_VERSION_OVERRIDE below 330 crashes it as well
// (in context creation on Mesa 22.3, in glCompileShader on others). `auto` reaches OSMesa
// exactly when EGL has already failed, so the driver is the likely suspect. The first
// steps of a real run therefore go first in a forked child, and one that dies by a signal,
// hangs or fails becomes a one-line ContextError here. The fork is sound because nothing
// of a driver runs in this process yet: `--backend osmesa` has touched none, and `auto`
// has terminated every EGL display it tried. The cost (a fork, a context and two tiny
// shaders, a few tens of milliseconds) is paid only when OSMesa is tried.
constexpr std::chrono::seconds probe_timeout{20};

void write_all(int fd, const std::string& text) {
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += size_t(n);
  }
}

// In the child: each step is announced on `report` before it is tried, so a crash can be
// pinned to it; a clean failure sends its message. Exits without running destructors or
// atexit handlers, which belong to the parent (its staged outputs, its stdio buffers).
[[noreturn]] void run_probe(int report) {
  int status = 0;
  try {
    write_all(report, "step:making a GL 3.3 core context\n");
    OsmesaContext context;
    write_all(report, "step:compiling and linking a #version 330 core shader pair\n");
    require_glsl330(context.backend);
    write_all(report, "step:destroying the context\n");
  } catch (const std::exception& e) {
    write_all(report, std::string("error:") + e.what() + "\n");
    status = 1;
  }
  _exit(status);
}

std::string signal_name(int signal) {
  if (const char* abbreviation = sigabbrev_np(signal)) return std::string("SIG") + abbreviation;
  return "signal " + std::to_string(signal);
}

// The first lines Mesa printed, joined into one and cut short: a hint, not a log.
std::string mesa_said(const std::string& stderr_text) {
  std::string said;
  size_t start = 0;
  while (start < stderr_text.size() && said.size() < 160) {
    size_t end = stderr_text.find('\n', start);
    if (end == std::string::npos) end = stderr_text.size();
    std::string line = stderr_text.substr(start, end - start);
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) said += (said.empty() ? "" : " | ") + line;
    start = end + 1;
  }
  if (said.size() > 160) said = said.substr(0, 157) + "...";
  return said.empty() ? "" : " (Mesa said: " + said + ")";
}

// Reads `fd` to its end or until `deadline`; false if the deadline came first.
bool read_until(int fd, std::string& text, std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd ready{fd, POLLIN, 0};
    const int n = poll(&ready, 1, int(left.count()));
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) return false;
    char buffer[4096];
    const ssize_t got = n < 0 ? -1 : read(fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return true;  // end of file: the child has closed it, by exiting
    if (text.size() < 65536) text.append(buffer, size_t(got));
  }
}

void probe_osmesa() {
  int errors[2], report[2];  // the child's stderr (Mesa's messages), its step reports
  if (pipe2(errors, O_CLOEXEC) != 0) throw ContextError("osmesa: no pipe for the probe");
  if (pipe2(report, O_CLOEXEC) != 0) {
    close(errors[0]);
    close(errors[1]);
    throw ContextError("osmesa: no pipe for the probe");
  }
  const pid_t child = fork();
  if (child == 0) {
    dup2(errors[1], STDERR_FILENO);
    close(errors[0]);
    close(report[0]);
    run_probe(report[1]);
  }
  close(errors[1]);
  close(report[1]);
  if (child < 0) {
    close(errors[0]);
    close(report[0]);
    throw ContextError(std::string("osmesa: cannot fork the probe: ") + std::strerror(errno));
  }
  // The reports are a few short lines, within a pipe's buffer, so stderr is drained first.
  const auto deadline = std::chrono::steady_clock::now() + probe_timeout;
  std::string mesa, reports;
  const bool finished =
      read_until(errors[0], mesa, deadline) && read_until(report[0], reports, deadline);
  if (!finished) kill(child, SIGKILL);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  close(errors[0]);
  close(report[0]);

  std::string step = "starting", error;
  for (size_t start = 0; start < reports.size();) {
    const size_t end = std::min(reports.find('\n', start), reports.size());
    const std::string line = reports.substr(start, end - start);
    if (line.rfind("step:", 0) == 0) step = line.substr(5);
    if (line.rfind("error:", 0) == 0) error = line.substr(6);
    start = end + 1;
  }
  if (!finished)
    throw ContextError("osmesa: the driver hung (no answer in " +
                       std::to_string(probe_timeout.count()) + " s) while " + step +
                       mesa_said(mesa));
  if (WIFSIGNALED(status))
    throw ContextError("osmesa: the driver crashed (" + signal_name(WTERMSIG(status)) +
                       ") while " + step + mesa_said(mesa));
  if (!error.empty()) throw ContextError(error);
  if (WEXITSTATUS(status) != 0)
    throw ContextError("osmesa: the driver exited with status " +
                       std::to_string(WEXITSTATUS(status)) + " while " + step +
                       mesa_said(mesa));
}

}  // namespace

std::unique_ptr<GLContext::Impl> make_osmesa() {
  probe_osmesa();
  return std::make_unique<OsmesaContext>();
}

}  // namespace hg

#else

namespace hg {

bool osmesa_available() { return false; }

std::unique_ptr<GLContext::Impl> make_osmesa() {
  throw ContextError("osmesa: not built in (OSMesa was not found when homogen was built)");
}

}  // namespace hg

#endif
