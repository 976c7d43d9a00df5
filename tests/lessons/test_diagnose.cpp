// --diagnose (README, "Troubleshooting"): each backend's state and reason, in auto's order,
// on this machine and under the broken drivers of test_drivers.cpp, faked through Mesa's
// and glvnd's variables. Every run must write nothing, say nothing on stderr, never crash,
// and exit 0 when a backend works, 5 when none does.
#include "../support/lesson.hpp"

#include "gl/context.hpp"
#include "gl/diagnose.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <chrono>

using namespace hg::test;

namespace {

// The variables the diagnosis reports; each case starts with all of them unset.
const std::vector<std::string> steering = {"EGL_PLATFORM", "GALLIUM_DRIVER",
                                           "LIBGL_ALWAYS_SOFTWARE",
                                           "__EGL_VENDOR_LIBRARY_FILENAMES", "DISPLAY"};

// Runs `LESSON FORM` through env(1), with `settings` ("NAME=value") as the only steering
// variables, in an empty folder that must stay empty.
Run diagnose(const std::vector<std::string>& settings, const std::string& form,
             const std::string& name = "01_translation") {
  std::vector<std::string> command = {"/usr/bin/env"};
  for (const std::string& variable : steering) command.insert(command.end(), {"-u", variable});
  command.insert(command.end(), settings.begin(), settings.end());
  command.insert(command.end(), {lesson(name), form});
  TempDir dir;
  const Run r = run(command, dir.path.string());
  INFO(r.err);
  CHECK(std::filesystem::is_empty(dir.path));  // no image, no JSON, no out/ folder
  CHECK(r.err.empty());
  CHECK((r.exit_code == 0 || r.exit_code == 5));  // never a crash (128 + N) or a usage error
  return r;
}

// The JSON report, with the exit code it came with.
hg::json::Value report(const std::vector<std::string>& settings, int* exit_code = nullptr) {
  const Run r = diagnose(settings, "--diagnose=json");
  if (exit_code) *exit_code = r.exit_code;
  return hg::json::parse(r.out);
}

// The entry of `backend` (the first, for egl-device: device 0) in the report's list.
const hg::json::Value& entry(const hg::json::Value& report, const std::string& backend) {
  static const hg::json::Value none = hg::json::Value::object();  // .at() on it throws
  for (const hg::json::Value& b : report.at("backends"))
    if (b.at("backend") == backend) return b;
  FAIL_CHECK("no entry for " << backend);
  return none;
}

// The line of the text report that starts with `start` after its indent; "" if none.
std::string line_of(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(' ') != std::string::npos &&
        line.compare(line.find_first_not_of(' '), start.size(), start) == 0)
      return line;
  return "";
}

bool mentions(const hg::json::Value& hints, const std::string& text) {
  for (const hg::json::Value& hint : hints)
    if (hint.get<std::string>().find(text) != std::string::npos) return true;
  return false;
}

// Runs `01_translation --diagnose` with its stdout closed, or opened on `path`.
Run diagnose_into(const char* path) {
  TempDir dir;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (path)
    posix_spawn_file_actions_addopen(&actions, 1, path, O_WRONLY, 0);
  else
    posix_spawn_file_actions_addclose(&actions, 1);
  posix_spawn_file_actions_addopen(&actions, 2, (dir.path / "err").c_str(), O_WRONLY | O_CREAT,
                                   0600);
  const std::string program = lesson("01_translation");
  char* argv[] = {const_cast<char*>(program.c_str()), const_cast<char*>("--diagnose"), nullptr};
  pid_t pid = 0;
  Run r;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv, environ) == 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  posix_spawn_file_actions_destroy(&actions);
  r.err = slurp(dir.path / "err");
  return r;
}

}  // namespace

TEST_CASE("diagnose: on this machine every backend works and auto picks EGL device 0") {
  int code = -1;
  const hg::json::Value r = report({}, &code);
  CHECK(code == 0);
  for (const std::string& name : steering) CHECK(r.at("environment").at(name).is_null());
  const hg::json::Value& devices = r.at("egl").at("devices");
  REQUIRE(!devices.empty());  // docs/HEADLESS.md: Mesa lists its software device
  for (const hg::json::Value& device : devices) {
    const hg::json::Value& extensions = device.at("extensions");
    const bool software = std::find(extensions.begin(), extensions.end(),
                                    "EGL_MESA_device_software") != extensions.end();
    CHECK(device.at("kind") == (software ? "software" : "gpu"));
  }
  for (const char* backend : {"egl-device", "egl-surfaceless"}) {
    const hg::json::Value& b = entry(r, backend);
    INFO(backend);
    CHECK(b.at("state") == "works");
    CHECK(!b.at("gl_renderer").get<std::string>().empty());
    CHECK(b.at("gl_max_samples").is_number_integer());
    CHECK(b.at("gl_max_renderbuffer_size").get<int>() >= 4096);  // GL 3.3's least maximum
    CHECK(!b.at("display_extensions").empty());
  }
  const hg::json::Value& osmesa = entry(r, "osmesa");
  if (hg::osmesa_available())
    CHECK(osmesa.at("state") == "works");
  else
    CHECK(osmesa.at("reason").get<std::string>().find("not built in") != std::string::npos);
  CHECK(r.at("auto") == hg::json::parse(R"({"backend": "egl-device", "device": 0,
                                            "state": "works"})"));
  CHECK(r.at("hints").empty());
}

TEST_CASE("diagnose: the text form names each backend's state and auto's pick") {
  const Run r = diagnose({}, "--diagnose");
  CHECK(r.exit_code == 0);
  INFO(r.out);
  CHECK(line_of(r.out, "egl-device (device 0) ").find(" works") != std::string::npos);
  CHECK(line_of(r.out, "egl-surfaceless ").find(" works") != std::string::npos);
  CHECK(!line_of(r.out, "osmesa ").empty());
  CHECK(line_of(r.out, "GALLIUM_DRIVER ").find("(unset)") != std::string::npos);
  CHECK(line_of(r.out, "GL_RENDERER ").find("GL_RENDERER") != std::string::npos);
  CHECK(!line_of(r.out, "auto picks egl-device (device 0)").empty());
}

// softpipe: GL 3.3 core, no 4.x (docs/HEADLESS.md).
TEST_CASE("diagnose: under GALLIUM_DRIVER=softpipe every backend works, on softpipe at 3.3") {
  int code = -1;
  const hg::json::Value r = report({"GALLIUM_DRIVER=softpipe"}, &code);
  CHECK(code == 0);
  CHECK(r.at("environment").at("GALLIUM_DRIVER") == "softpipe");
  for (const hg::json::Value& b : r.at("backends")) {
    if (b.at("backend") == "osmesa" && !hg::osmesa_available()) continue;
    INFO(b.at("backend"));
    CHECK(b.at("state") == "works");
    CHECK(b.at("gl_renderer") == "softpipe");
    CHECK(b.at("gl_version").get<std::string>().rfind("3.3", 0) == 0);
  }
  CHECK(r.at("hints").empty());
}

// Mesa 22.3: both EGL paths fail in eglInitialize; OSMesa dereferences a null screen.
TEST_CASE("diagnose: GALLIUM_DRIVER=bogus fails EGL at eglInitialize, OSMesa crashes, exit 5") {
  int code = -1;
  const hg::json::Value r = report({"GALLIUM_DRIVER=bogus"}, &code);
  CHECK(code == 5);
  for (const hg::json::Value& b : r.at("backends")) {
    INFO(b.at("backend"));
    if (b.at("backend") == "osmesa") {
      if (!hg::osmesa_available()) continue;
      CHECK(b.at("state") == "crashed");
      CHECK(b.at("signal") == 11);  // SIGSEGV
      CHECK(b.at("step") == "making a GL 3.3 core context");
    } else {
      CHECK(b.at("state") == "fails");
      CHECK(b.at("reason") == "eglInitialize failed: EGL_NOT_INITIALIZED");
    }
  }
  CHECK(r.at("auto").at("backend").is_null());
  CHECK(mentions(r.at("hints"), "GALLIUM_DRIVER=bogus"));

  const Run text = diagnose({"GALLIUM_DRIVER=bogus"}, "--diagnose");
  INFO(text.out);
  CHECK(text.exit_code == 5);
  CHECK(line_of(text.out, "egl-surfaceless ").find("fails: eglInitialize failed") !=
        std::string::npos);
  if (hg::osmesa_available())
    CHECK(line_of(text.out, "osmesa ").find("crashed (signal 11, SIGSEGV) while making") !=
          std::string::npos);
  CHECK(!line_of(text.out, "auto finds no backend").empty());
}

// glvnd pointed at no vendor file: EGL has no driver and offers no client extension.
TEST_CASE("diagnose: a missing EGL vendor file fails both EGL backends, OSMesa still works") {
  int code = -1;
  const hg::json::Value r = report({"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent"}, &code);
  CHECK(code == (hg::osmesa_available() ? 0 : 5));
  CHECK(r.at("egl_vendor_files") ==
        hg::json::parse(R"([{"path": "/nonexistent", "exists": false}])"));
  CHECK(r.at("egl").at("client_extensions").empty());
  CHECK(entry(r, "egl-device")
            .at("reason")
            .get<std::string>()
            .find("EGL_EXT_device_enumeration (or EGL_EXT_device_base) is missing") !=
        std::string::npos);
  CHECK(entry(r, "egl-surfaceless").at("reason") ==
        "EGL client extension EGL_MESA_platform_surfaceless is missing");
  if (hg::osmesa_available()) {
    CHECK(entry(r, "osmesa").at("state") == "works");
    CHECK(r.at("auto").at("backend") == "osmesa");
  }
  CHECK(mentions(r.at("hints"), "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent"));
}

// No backend uses the default display, so an X server that is gone breaks none of them;
// the diagnosis still says the default display fails, for the programs that use it.
TEST_CASE(
    "diagnose: EGL_PLATFORM=x11 with a dead DISPLAY: the backends work, not the default") {
  int code = -1;
  const hg::json::Value r = report({"EGL_PLATFORM=x11", "DISPLAY=:1937"}, &code);
  CHECK(code == 0);
  CHECK(r.at("environment").at("EGL_PLATFORM") == "x11");
  CHECK(r.at("environment").at("DISPLAY") == ":1937");
  for (const hg::json::Value& b : r.at("backends"))
    if (b.at("backend") != "osmesa" || hg::osmesa_available()) CHECK(b.at("state") == "works");
  CHECK(r.at("egl").at("default_display").at("state") == "fails");
  CHECK(mentions(r.at("hints"), "DISPLAY=:1937"));
}

// A TCP listener that never accepts: the kernel completes the connection, the X client
// sends its greeting and waits for an answer that does not come.
TEST_CASE("diagnose: an X server that never answers is a timeout, not a hang") {
  const int server = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  REQUIRE(server >= 0);
  int display = 100;  // DISPLAY=127.0.0.1:N is TCP port 6000 + N
  for (;; ++display) {
    REQUIRE(display < 200);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(uint16_t(6000 + display));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (bind(server, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) break;
  }
  REQUIRE(listen(server, 8) == 0);
  const auto start = std::chrono::steady_clock::now();
  int code = -1;
  const hg::json::Value r =
      report({"EGL_PLATFORM=x11", "DISPLAY=127.0.0.1:" + std::to_string(display)}, &code);
  const auto seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start);
  close(server);
  CHECK(code == 0);
  const hg::json::Value& shown = r.at("egl").at("default_display");
  CHECK(shown.at("state") == "timed out");
  CHECK(shown.at("step").get<std::string>().rfind("eglInitialize", 0) == 0);
  CHECK(seconds.count() < 20);  // its own limit is 5 s, and the backends do not wait for X
}

TEST_CASE("diagnose: with any other option it is refused, and writes nothing") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--diagnose", "--out", "x.png"},
        {"--diagnose=json", "--json", "x.json"},
        {"--frames", "2", "--diagnose"},
        {"--diagnose=xml"}}) {
    TempDir dir;
    std::vector<std::string> command = {lesson("01_translation")};
    command.insert(command.end(), args.begin(), args.end());
    const Run r = run(command, dir.path.string());
    INFO(args[0] << " " << (args.size() > 1 ? args[1] : "") << " -> " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    REQUIRE(r.err_lines().size() == 1);
    CHECK(r.err_lines()[0].rfind("01_translation: ", 0) == 0);
    CHECK(std::filesystem::is_empty(dir.path));
  }
}

TEST_CASE("diagnose: a closed or full stdout is one line on stderr and exit 3") {
  const Run closed = diagnose_into(nullptr), full = diagnose_into("/dev/full");
  CHECK(closed.exit_code == 3);
  REQUIRE(closed.err_lines().size() == 1);
  CHECK(closed.err_lines()[0] ==
        "01_translation: cannot write the diagnosis: stdout is closed");
  CHECK(full.exit_code == 3);
  REQUIRE(full.err_lines().size() == 1);
  CHECK(full.err_lines()[0] ==
        "01_translation: cannot write the diagnosis to stdout: No space left on device");
}

// Lesson::run answers --diagnose for every lesson; one more than 01_translation is run.
TEST_CASE("diagnose: every lesson lists --diagnose in --help and answers it") {
  const std::vector<std::string> names = hg::test::lesson_names();
  for (const std::string& name : names) {
    const Run help = run({lesson(name), "--help"});
    CHECK_MESSAGE(help.out.find("--diagnose") != std::string::npos, name);
  }
  const Run r = diagnose({}, "--diagnose=json", names.back());
  CHECK(r.exit_code == 0);
  CHECK(hg::json::parse(r.out).at("program") == names.back());
}

// Machines not at hand, as this machine's report edited to what they would report.
TEST_CASE("diagnose: a machine with no EGL device is told how to pass a GPU in") {
  hg::json::Value r = report({});
  r["egl"]["devices"] = hg::json::Value::array();
  hg::json::Value& device = r["backends"][0];
  device = hg::json::parse(R"({"backend": "egl-device", "state": "fails",
      "reason": "eglQueryDevicesEXT lists no device", "step": "making a GL 3.3 core context"})");
  r["auto"] = hg::json::parse(R"({"backend": "egl-surfaceless", "state": "works"})");
  const hg::json::Value hints = hg::diagnosis_hints(r);
  CHECK(mentions(hints, "EGL lists no device"));
  CHECK(mentions(hints, "docker run --gpus all"));
  CHECK(mentions(hints, "libegl-mesa0"));
}

TEST_CASE("diagnose: where OSMesa is not built in and EGL fails, the hint says so") {
  hg::json::Value r = report({"GALLIUM_DRIVER=bogus"});
  r["osmesa_built_in"] = false;
  r["backends"].back() = hg::json::parse(R"({"backend": "osmesa", "state": "fails",
      "reason": "not built in", "step": "making a GL 3.3 core context"})");
  const hg::json::Value hints = hg::diagnosis_hints(r);
  CHECK(mentions(hints, "Mesa 25.1"));
  CHECK(mentions(hints, "GALLIUM_DRIVER=bogus"));
}

// An NVIDIA driver listing EGL_EXT_device_base alone: offers_device_enumeration takes it
// (test_drivers.cpp), and a GPU device that works needs no advice.
TEST_CASE("diagnose: EGL with the device platform alone (NVIDIA) gets no vendor hint") {
  hg::json::Value r = report({});
  r["egl"]["client_extensions"] = hg::json::parse(
      R"(["EGL_EXT_device_base", "EGL_EXT_platform_base", "EGL_EXT_platform_device"])");
  r["egl"]["devices"] =
      hg::json::parse(R"([{"index": 0, "kind": "gpu", "extensions": ["EGL_EXT_device_drm"]}])");
  CHECK(hg::diagnosis_hints(r).empty());
}
