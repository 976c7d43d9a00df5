// diagnose_hints.cpp: what to install or set, for what a --diagnose report found.
#include "gl/diagnose.hpp"

#include "gl/diagnose_environment.hpp"  // mesa_vendor_file
#include "gl/diagnose_report.hpp"       // any_works, entry_name

#include <algorithm>
#include <string>

namespace hg {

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

}  // namespace hg
