// diagnose_environment.cpp: the environment and the EGL vendor files of a --diagnose report.
#include "gl/diagnose_environment.hpp"

#include "base/split.hpp"
#include "gl/diagnose_report.hpp"  // printable

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hg {

namespace {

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

std::optional<std::string> env(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

}  // namespace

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

json::Value vendor_files() {
  namespace fs = std::filesystem;
  json::Value files = json::Value::array();
  std::error_code error;
  if (const auto named = env("__EGL_VENDOR_LIBRARY_FILENAMES")) {
    for (const std::string_view part : split(*named, ':')) {
      if (part.empty()) continue;
      const std::string path(part);
      files.push_back(json::Value::object(
          {{"path", printable(path)}, {"exists", fs::is_regular_file(path, error)}}));
    }
    return files;
  }
  const std::string dirs = env("__EGL_VENDOR_LIBRARY_DIRS").value_or(default_vendor_dirs);
  for (const std::string_view part : split(dirs, ':')) {
    if (part.empty()) continue;
    const std::string dir(part);
    std::vector<std::string> found;
    for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error))
      if (it->path().extension() == ".json") found.push_back(it->path().string());
    std::sort(found.begin(), found.end());  // glvnd's order: by name
    for (const std::string& path : found)
      files.push_back(json::Value::object({{"path", printable(path)}, {"exists", true}}));
  }
  return files;
}

}  // namespace hg
