// diagnose_report.cpp: the probes of --diagnose run, and what they found as its JSON report.
#include "gl/diagnose_report.hpp"

#include "base/split.hpp"               // the words of a driver's list
#include "gl/context.hpp"               // osmesa_available
#include "gl/context_backends.hpp"      // has_word
#include "gl/diagnose.hpp"              // diagnosis_hints
#include "gl/diagnose_environment.hpp"  // environment, vendor_files
#include "gl/diagnose_probe.hpp"        // query_egl, query_default_display, try_backend

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <vector>

namespace hg {

namespace {

// A context and a shader pair take well under a second on llvmpipe; a driver that has not
// answered in this time will not.
constexpr std::chrono::seconds probe_timeout{20};
// An X server answers in milliseconds, and the default display is only reported, not used.
constexpr std::chrono::seconds default_display_timeout{5};

json::Value words(const std::string& list) {
  json::Value array = json::Value::array();
  for (const std::string_view word : split(list, ' '))
    if (!word.empty()) array.push_back(printable(std::string(word)));
  return array;
}

// What a probe reported as a number, or the text where it is not one.
json::Value number_or_text(const std::string& text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error == std::errc() && end == text.data() + text.size()) return value;
  return printable(text);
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

}  // namespace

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

std::string printable(std::string_view text, bool keep_lines) {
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

bool any_works(const json::Value& backends) {
  return std::any_of(backends.begin(), backends.end(),
                     [](const json::Value& b) { return b.at("state") == "works"; });
}

std::string entry_name(const json::Value& entry) {
  std::string name = entry.at("backend").get<std::string>();
  if (entry.contains("device") && entry.at("device").is_number())
    name += " (device " + std::to_string(entry.at("device").get<int>()) + ")";
  return name;
}

}  // namespace hg
