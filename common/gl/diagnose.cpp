#include "gl/diagnose.hpp"

#include "base/error.hpp"
#include "gl/context_backends.hpp"  // each backend's own maker, run inside a probe
#include "gl/context_probe.hpp"
#include "gl/gl.hpp"
#include "gl/offscreen.hpp"  // max_samples, max_renderbuffer_size
#include "io/json.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

namespace hg {

namespace {

// A context and a shader pair take well under a second on llvmpipe; a driver that has not
// answered in this time will not.
constexpr std::chrono::seconds probe_timeout{20};
// An X server answers in milliseconds, and the default display is only reported, not used.
constexpr std::chrono::seconds default_display_timeout{5};

// The variables that choose the EGL vendor, the platform and Mesa's driver: always shown.
constexpr const char* steering[] = {"EGL_PLATFORM", "GALLIUM_DRIVER", "LIBGL_ALWAYS_SOFTWARE",
                                    "__EGL_VENDOR_LIBRARY_FILENAMES", "DISPLAY"};
// Shown where set: each changes what glvnd or Mesa loads, offers or says.
constexpr const char* overrides[] = {"__EGL_VENDOR_LIBRARY_DIRS", "MESA_LOADER_DRIVER_OVERRIDE",
                                     "MESA_GL_VERSION_OVERRIDE", "MESA_GLSL_VERSION_OVERRIDE",
                                     "EGL_LOG_LEVEL"};
// Where glvnd looks for EGL vendor files when no variable says otherwise.
constexpr const char* default_vendor_dirs =
    "/etc/glvnd/egl_vendor.d:/usr/share/glvnd/egl_vendor.d";
constexpr const char* mesa_vendor_file = "/usr/share/glvnd/egl_vendor.d/50_mesa.json";

// Text from a driver or the environment as printable ASCII, other bytes as \xNN (line
// breaks too, unless kept): the report stays one item a line and valid JSON whatever a
// driver returns.
std::string printable(std::string_view text, bool keep_lines = false) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte >= 0x20 && byte < 0x7f) || (keep_lines && c == '\n')) {
      out += c;
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    }
  }
  return out;
}

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  for (size_t start = 0; start <= text.size();) {
    const size_t end = std::min(text.find(separator, start), text.size());
    if (end > start) parts.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

json::Value words(const std::string& list) {
  json::Value array = json::Value::array();
  for (const std::string& word : split(list, ' ')) array.push_back(printable(word));
  return array;
}

// What a probe reported as a number, or the text where it is not one.
json::Value number_or_text(const std::string& text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc() && end == text.data() + text.size()) return value;
  return printable(text);
}

std::string egl_string(EGLDisplay display, EGLint name) {
  const char* text = eglQueryString(display, name);
  return text ? text : "";
}

// In a probe: what EGL offers before any display: its client extensions, and every
// device with its extensions and DRM files.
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

// In a probe: eglGetDisplay(EGL_DEFAULT_DISPLAY), the display EGL_PLATFORM and DISPLAY
// choose. No backend uses it (docs/HEADLESS.md); many other programs do.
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

std::string gl_string(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text ? text : "";
}

// In a probe: what a lesson's first steps do on `backend`, through the backend's own code.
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

// "works", "fails", "crashed" or "timed out".
std::string state(const Probe& probe) {
  switch (probe.end) {
    case Probe::End::finished: return "works";
    case Probe::End::crashed: return "crashed";
    case Probe::End::timed_out: return "timed out";
    default: return "fails";
  }
}

// A probe's end as JSON: its state, and where it did not work, why and at which step.
json::Value outcome(const Probe& probe, const std::string& backend = "") {
  json::Value result = json::Value::object({{"state", state(probe)}});
  if (probe.ok()) return result;
  std::string reason = probe.why();
  if (!backend.empty() && reason.rfind(backend + ": ", 0) == 0)
    reason.erase(0, backend.size() + 2);  // the report names the backend already
  result["reason"] = printable(reason);
  result["step"] = printable(probe.step);
  if (probe.end == Probe::End::crashed) result["signal"] = probe.signal;
  if (probe.end == Probe::End::timed_out) result["timeout_s"] = probe.timeout.count();
  return result;
}

std::optional<std::string> env(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

json::Value environment() {
  json::Value variables = json::Value::object();
  for (const char* name : steering) {
    const auto value = env(name);
    variables[name] = value ? json::Value(printable(*value)) : json::Value(nullptr);
  }
  for (const char* name : overrides)
    if (const auto value = env(name)) variables[name] = printable(*value);
  return variables;
}

// The EGL vendor files glvnd reads: those __EGL_VENDOR_LIBRARY_FILENAMES names, else the
// *.json files in __EGL_VENDOR_LIBRARY_DIRS or in glvnd's own folders.
json::Value vendor_files() {
  namespace fs = std::filesystem;
  json::Value files = json::Value::array();
  std::error_code error;
  if (const auto named = env("__EGL_VENDOR_LIBRARY_FILENAMES")) {
    for (const std::string& path : split(*named, ':'))
      files.push_back(json::Value::object(
          {{"path", printable(path)}, {"exists", fs::is_regular_file(path, error)}}));
    return files;
  }
  for (const std::string& dir :
       split(env("__EGL_VENDOR_LIBRARY_DIRS").value_or(default_vendor_dirs), ':')) {
    std::vector<std::string> found;
    for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error))
      if (it->path().extension() == ".json") found.push_back(it->path().string());
    std::sort(found.begin(), found.end());  // glvnd's order: by name
    for (const std::string& path : found)
      files.push_back(json::Value::object({{"path", printable(path)}, {"exists", true}}));
  }
  return files;
}

// How many devices the EGL probe listed, as many as make_egl_device looks at.
int device_count(const Probe& egl) {
  return egl.has("devices") ? std::clamp(std::atoi(egl.value("devices").c_str()), 0, 16) : 0;
}

// EGL before any backend: client extensions, devices, the default display.
json::Value egl_section(const Probe& egl, const Probe& default_display) {
  json::Value section = outcome(egl);
  section["client_version"] = printable(egl.value("client_version"));
  if (egl.has("client_extensions"))
    section["client_extensions"] = words(egl.value("client_extensions"));
  else if (egl.has("client_extensions_error"))
    section["client_extensions_error"] =
        "eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS) failed: " +
        egl.value("client_extensions_error");
  if (egl.has("devices_error"))
    section["devices_error"] = printable(egl.value("devices_error"));
  json::Value devices = json::Value::array();
  for (int i = 0; i < device_count(egl); ++i) {
    const std::string key = "device." + std::to_string(i) + ".";
    const std::string extensions = egl.value(key + "extensions");
    const char* kind = !egl.has(key + "extensions")                               ? "unknown"
                       : has_word(extensions.c_str(), "EGL_MESA_device_software") ? "software"
                                                                                  : "gpu";
    json::Value device =
        json::Value::object({{"index", i}, {"kind", kind}, {"extensions", words(extensions)}});
    for (const char* file : {"drm_device_file", "drm_render_node_file"})
      if (egl.has(key + file)) device[file] = printable(egl.value(key + file));
    devices.push_back(std::move(device));
  }
  if (egl.has("devices")) section["devices"] = std::move(devices);
  json::Value display = outcome(default_display);
  if (default_display.ok())
    display["egl"] = printable(default_display.value("egl_vendor") + " " +
                               default_display.value("egl_version"));
  section["default_display"] = std::move(display);
  return section;
}

// The GL and EGL values of a backend entry, by the names GL and EGL give them.
constexpr std::pair<const char*, const char*> queried[] = {
    {"gl_renderer", "GL_RENDERER"},
    {"gl_version", "GL_VERSION"},
    {"glsl_version", "GL_SHADING_LANGUAGE_VERSION"},
    {"gl_max_samples", "GL_MAX_SAMPLES"},
    {"gl_max_renderbuffer_size", "GL_MAX_RENDERBUFFER_SIZE"},
    {"egl_vendor", "EGL_VENDOR"},
    {"egl_version", "EGL_VERSION"}};

json::Value backend_entry(const std::string& name, std::optional<int> device,
                          const Probe& probe) {
  json::Value entry = json::Value::object({{"backend", name}});
  if (device) entry["device"] = *device;
  entry.update(outcome(probe, name));
  for (const auto& [key, gl_name] : queried) {
    if (!probe.has(key)) continue;
    const bool limit = std::string_view(key).rfind("gl_max_", 0) == 0;
    entry[key] =
        limit ? number_or_text(probe.value(key)) : json::Value(printable(probe.value(key)));
  }
  if (probe.has("display_extensions"))
    entry["display_extensions"] = words(probe.value("display_extensions"));
  if (!probe.output.empty())
    entry["driver_output"] = printable(probe.output, /*keep_lines=*/true);
  return entry;
}

// Every backend in auto's order (context.cpp): each EGL device, EGL surfaceless, OSMesa.
json::Value probe_backends(const Probe& egl, std::vector<Probe>& probes) {
  std::vector<std::pair<std::string, std::optional<int>>> order;
  for (int i = 0; i < device_count(egl); ++i) order.emplace_back("egl-device", i);
  if (device_count(egl) == 0) order.emplace_back("egl-device", std::nullopt);  // its error
  order.emplace_back("egl-surfaceless", std::nullopt);
  order.emplace_back("osmesa", std::nullopt);
  json::Value backends = json::Value::array();
  for (const auto& [name, device] : order) {
    const Backend backend = *parse_backend(name);
    probes.push_back(run_probe(
        [backend, device = device](ProbeReport& report) {
          try_backend(report, backend, device);
        },
        probe_timeout));
    backends.push_back(backend_entry(name, device, probes.back()));
  }
  return backends;
}

// Where auto would stop (GLContext): at the first backend whose context is made; or at an
// EGL one whose driver crashes or hangs, which a real run does not survive (only OSMesa is
// tried in a probe first). Null where every backend fails cleanly.
json::Value auto_choice(const json::Value& backends, const std::vector<Probe>& probes) {
  for (size_t i = 0; i < probes.size(); ++i) {
    const json::Value& entry = backends[i];
    const bool osmesa = entry.at("backend") == "osmesa";
    const Probe::End end = probes[i].end;
    const bool fatal =
        end == Probe::End::crashed || end == Probe::End::timed_out || end == Probe::End::exited;
    if (probes[i].ok() || (!osmesa && (probes[i].has("context") || fatal))) {
      json::Value choice = json::Value::object({{"backend", entry.at("backend")}});
      if (entry.contains("device")) choice["device"] = entry.at("device");
      choice["state"] = entry.at("state");
      return choice;
    }
  }
  return json::Value::object({{"backend", nullptr}});
}

bool any_works(const json::Value& backends) {
  return std::any_of(backends.begin(), backends.end(),
                     [](const json::Value& b) { return b.at("state") == "works"; });
}

// "egl-device (device 0)"
std::string entry_name(const json::Value& entry) {
  std::string name = entry.at("backend").get<std::string>();
  if (entry.contains("device") && entry.at("device").is_number())
    name += " (device " + std::to_string(entry.at("device").get<int>()) + ")";
  return name;
}

json::Value diagnosis(const std::string& program) {
  const Probe egl = run_probe(query_egl, probe_timeout);
  const Probe default_display = run_probe(query_default_display, default_display_timeout);
  std::vector<Probe> probes;
  json::Value report = json::Value::object({{"program", program}});
  report["environment"] = environment();
  report["osmesa_built_in"] = osmesa_available();
  report["egl_vendor_files"] = vendor_files();
  report["egl"] = egl_section(egl, default_display);
  report["backends"] = probe_backends(egl, probes);
  report["auto"] = auto_choice(report["backends"], probes);
  report["hints"] = diagnosis_hints(report);
  return report;
}

// Text: a heading per section, then "name   value" lines; long lists wrap under the value.
class Text {
 public:
  void heading(const std::string& text) { out_ += (out_.empty() ? "" : "\n") + text + "\n"; }
  void line(int indent, const std::string& name, const std::string& value) {
    std::string start = std::string(size_t(indent), ' ') + name;
    start.resize(std::max(start.size() + 2, value_column), ' ');
    wrapped(start, value, value_column);
  }
  void item(const std::string& text) { wrapped("  - ", text, 4); }  // a hint
  const std::string& str() const { return out_; }

 private:
  static constexpr size_t value_column = 34, width = 96;

  // `start`, then the words of `text`, wrapped at `width` under column `hang`.
  void wrapped(const std::string& start, const std::string& text, size_t hang) {
    out_ += start;
    size_t column = start.size();
    bool first = true;
    for (const std::string& word : split(text, ' ')) {
      if (!first && column + 1 + word.size() > width) {
        out_ += "\n" + std::string(hang, ' ');
        column = hang;
      } else if (!first) {
        out_ += ' ';
        ++column;
      }
      out_ += word;
      column += word.size();
      first = false;
    }
    out_ += "\n";
  }
  std::string out_;
};

std::string joined(const json::Value& words) {
  std::string text;
  for (const json::Value& word : words)
    text += (text.empty() ? "" : " ") + word.get<std::string>();
  return text;
}

// "works", "fails: eglInitialize failed: EGL_NOT_INITIALIZED", "crashed (signal 11,
// SIGSEGV) while making ...", "timed out (no answer in 20 s) while making ...".
std::string verdict(const json::Value& outcome) {
  const std::string state = outcome.at("state");
  if (state == "works") return state;
  const std::string step = outcome.at("step");
  if (state == "crashed") {
    const int signal = outcome.at("signal");
    return "crashed (signal " + std::to_string(signal) + ", " + signal_name(signal) +
           ") while " + step;
  }
  if (state == "timed out")
    return "timed out (no answer in " + outcome.at("timeout_s").dump() + " s) while " + step;
  return "fails: " + outcome.at("reason").get<std::string>();
}

std::string text_form(const json::Value& report) {
  Text text;
  text.heading(report.at("program").get<std::string>() +
               " --diagnose: which headless GL backend works here, and why the others do not");

  text.heading("environment");
  for (const auto& [name, value] : report.at("environment").items())
    text.line(2, name, value.is_null() ? "(unset)" : value.get<std::string>());
  std::string files;
  for (const json::Value& file : report.at("egl_vendor_files"))
    files += (files.empty() ? "" : " ") + file.at("path").get<std::string>() +
             (file.at("exists") == true ? "" : " (missing)");
  text.line(2, "EGL vendor files", files.empty() ? "none found" : files);

  const json::Value& egl = report.at("egl");
  const std::string version = egl.at("client_version");
  text.heading(version.empty() ? "EGL" : "EGL " + version);
  if (egl.at("state") != "works") text.line(2, "query", verdict(egl));
  if (egl.contains("client_extensions"))
    text.line(
        2, "client extensions",
        egl.at("client_extensions").empty() ? "none" : joined(egl.at("client_extensions")));
  if (egl.contains("client_extensions_error"))
    text.line(2, "client extensions", egl.at("client_extensions_error").get<std::string>());
  if (egl.contains("devices_error"))
    text.line(2, "devices", egl.at("devices_error").get<std::string>());
  if (egl.contains("devices") && egl.at("devices").empty())
    text.line(2, "devices", "none (eglQueryDevicesEXT lists no device)");
  for (const json::Value& device : egl.value("devices", json::Value::array())) {
    const std::string kind = device.at("kind");
    text.line(2, "device " + device.at("index").dump(),
              kind == "software" ? "software (EGL_MESA_device_software)"
              : kind == "gpu"    ? "GPU (no EGL_MESA_device_software)"
                                 : "unknown (eglQueryDeviceStringEXT is missing)");
    text.line(4, "extensions", joined(device.at("extensions")));
    for (const char* file : {"drm_device_file", "drm_render_node_file"})
      if (device.contains(file)) text.line(4, file, device.at(file).get<std::string>());
  }
  const json::Value& display = egl.at("default_display");
  text.line(
      2, "default display",
      verdict(display) +
          (display.contains("egl") ? " (" + display.at("egl").get<std::string>() + ")" : "") +
          " (homogen does not use it)");

  text.heading("backends, in the order auto tries them");
  for (const json::Value& entry : report.at("backends")) {
    text.line(2, entry_name(entry), verdict(entry));
    for (const auto& [key, gl_name] : queried) {
      if (!entry.contains(key)) continue;
      const json::Value& value = entry.at(key);
      text.line(4, gl_name, value.is_string() ? value.get<std::string>() : value.dump());
    }
    if (entry.contains("display_extensions"))
      text.line(4, "display extensions", joined(entry.at("display_extensions")));
    if (entry.at("state") != "works" && entry.contains("driver_output"))
      text.line(4, "the driver said",
                first_lines(entry.at("driver_output").get<std::string>()));
  }

  const json::Value& choice = report.at("auto");
  text.heading(choice.at("backend").is_null()
                   ? "auto finds no backend: a lesson exits 5"
                   : "auto picks " + entry_name(choice) +
                         (choice.at("state") == "works"
                              ? ""
                              : ", which " + choice.at("state").get<std::string>()));
  if (!report.at("hints").empty()) {
    text.heading("what to do");
    for (const json::Value& hint : report.at("hints")) text.item(hint.get<std::string>());
  }
  return text.str();
}

// Writes all of `text` on stdout, or says why not: a closed stdout, a full disk.
void write_stdout(const std::string& text) {
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = write(STDOUT_FILENO, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      throw OutputError(std::string("cannot write the diagnosis to stdout: ") +
                        (n < 0 ? std::strerror(errno) : "nothing was written"));
    done += size_t(n);
  }
  // A file on a full disk may take the bytes and fail later: flushed here, where it is told.
  struct stat file {};
  if (fstat(STDOUT_FILENO, &file) == 0 && S_ISREG(file.st_mode) && fsync(STDOUT_FILENO) != 0 &&
      errno != EINVAL)
    throw OutputError(std::string("cannot write the diagnosis to stdout: ") +
                      std::strerror(errno));
}

}  // namespace

json::Value diagnosis_hints(const json::Value& report) {
  json::Value said = json::Value::array();
  const json::Value& backends = report.at("backends");
  const json::Value& egl = report.at("egl");
  const bool all_work = std::all_of(backends.begin(), backends.end(), [](const json::Value& b) {
    return b.at("state") == "works";
  });
  const json::Value& variables = report.at("environment");
  const auto set = [&](const char* name) {
    return variables.contains(name) && variables.at(name).is_string();
  };
  const auto value = [&](const char* name) { return variables.at(name).get<std::string>(); };

  if (set("GALLIUM_DRIVER") && !all_work)
    said.push_back("GALLIUM_DRIVER=" + value("GALLIUM_DRIVER") +
                   " makes Mesa load that driver only, and a backend fails: unset it (Mesa "
                   "then picks the GPU's driver or llvmpipe), or name one Mesa has: llvmpipe, "
                   "softpipe");
  for (const char* name : {"MESA_LOADER_DRIVER_OVERRIDE", "MESA_GL_VERSION_OVERRIDE",
                           "MESA_GLSL_VERSION_OVERRIDE"})
    if (set(name) && !all_work)
      said.push_back(std::string(name) + "=" + value(name) +
                     " is set and a backend fails: unset it");

  const json::Value no_words = json::Value::array();
  const json::Value& client =
      egl.contains("client_extensions") ? egl.at("client_extensions") : no_words;
  const auto offers = [&](const char* name) {
    return std::find(client.begin(), client.end(), name) != client.end();
  };
  const bool headless_egl =
      offers("EGL_EXT_platform_device") || offers("EGL_MESA_platform_surfaceless");
  const json::Value& files = report.at("egl_vendor_files");
  if (!headless_egl) {
    if (set("__EGL_VENDOR_LIBRARY_FILENAMES"))
      said.push_back(
          "__EGL_VENDOR_LIBRARY_FILENAMES=" + value("__EGL_VENDOR_LIBRARY_FILENAMES") +
          " makes glvnd load only the EGL vendors it names, and none offers a "
          "headless platform: unset it, or name " +
          std::string(mesa_vendor_file));
    else if (files.empty())
      said.push_back(
          "glvnd finds no EGL vendor file, so EGL has no driver: install "
          "libegl-mesa0 (Mesa's EGL, " +
          std::string(mesa_vendor_file) + ")");
    else
      said.push_back(
          "no EGL vendor offers EGL_EXT_platform_device or "
          "EGL_MESA_platform_surfaceless: install libegl-mesa0 (Mesa's EGL)");
  } else if (egl.contains("devices") && egl.at("devices").empty()) {
    said.push_back(
        "EGL lists no device: its vendor sees no GPU (in a container, pass the GPU in: "
        "docker run --gpus all with the NVIDIA Container Toolkit, or --device /dev/dri), "
        "and Mesa's EGL, which lists a software device, is not installed (libegl-mesa0)");
  }

  if (set("DISPLAY") && egl.at("default_display").at("state") != "works")
    said.push_back("DISPLAY=" + value("DISPLAY") +
                   ": the default EGL display does not initialise (no X server answers "
                   "there?); homogen never uses it, programs that do fail: unset DISPLAY, or "
                   "set EGL_PLATFORM=surfaceless");

  const json::Value& choice = report.at("auto");
  if (!choice.at("backend").is_null() && choice.at("state") != "works")
    for (const json::Value& entry : backends)
      if (entry.at("state") == "works") {
        said.push_back(
            "auto stops at " + entry_name(choice) + ", which " +
            (choice.at("state") == "fails" ? "fails in a lesson"
                                           : choice.at("state").get<std::string>()) +
            ", but " + entry_name(entry) + " works: pass --backend " +
            entry.at("backend").get<std::string>() +
            (entry.contains("device") ? " --device " + entry.at("device").dump() : ""));
        break;
      }

  if (report.at("osmesa_built_in") == false && !any_works(backends))
    said.push_back(
        "OSMesa is not built in (Mesa 25.1 removed it), so one of the EGL "
        "backends must work; on an older Mesa, install libosmesa6-dev and rebuild "
        "homogen to have OSMesa as the fallback");
  if (said.empty() && !any_works(backends))
    said.push_back("no backend works: see README.md, Troubleshooting");
  return said;
}

int diagnose(const std::string& program, DiagnoseFormat format) {
  // Checked first: a probe's pipe would otherwise take a closed stdout's descriptor.
  const int mode = fcntl(STDOUT_FILENO, F_GETFL);
  if (mode < 0) throw OutputError("cannot write the diagnosis: stdout is closed");
  if ((mode & O_ACCMODE) == O_RDONLY)
    throw OutputError("cannot write the diagnosis: stdout is open for reading only");
  const json::Value report = diagnosis(program);
  write_stdout(format == DiagnoseFormat::json ? json::dump(report) : text_form(report));
  return any_works(report.at("backends")) ? int(Exit::ok) : int(Exit::no_context);
}

}  // namespace hg
