// diagnose_text.cpp: a --diagnose report as text: the verdict of each probe in words.
#include "gl/diagnose_text.hpp"

#include "gl/context_probe.hpp"    // signal_name, first_lines
#include "gl/diagnose_report.hpp"  // queried, entry_name
#include "gl/text_report.hpp"      // TextReport

#include <string>

namespace hg {

namespace {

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

}  // namespace

std::string text_form(const json::Value& report) {
  TextReport text;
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

}  // namespace hg
