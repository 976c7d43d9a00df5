// Which headless GL context to make: the values of --backend (docs/LESSON_CONTRACT.md).
// Its own header so that the command line can name a backend without the context.
#pragma once

#include <optional>
#include <string_view>

namespace hg {

enum class Backend { automatic, egl, egl_device, egl_surfaceless, osmesa };

// Parses "auto", "egl", "egl-device", "egl-surfaceless", "osmesa"; nullopt otherwise.
inline std::optional<Backend> parse_backend(std::string_view name) {
  if (name == "auto") return Backend::automatic;
  if (name == "egl") return Backend::egl;
  if (name == "egl-device") return Backend::egl_device;
  if (name == "egl-surfaceless") return Backend::egl_surfaceless;
  if (name == "osmesa") return Backend::osmesa;
  return std::nullopt;
}

}  // namespace hg
