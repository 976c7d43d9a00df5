// diagnose_environment.hpp: what steers EGL and Mesa before any driver call, as --diagnose
// reports it: the variables that choose the vendor, the platform and the driver, and the
// EGL vendor files glvnd reads.
#pragma once

#include "io/json.hpp"

namespace hg {

// The variables that steer EGL and Mesa, each null where unset, then those that override
// what they load where they are set: {"EGL_PLATFORM": "surfaceless", "DISPLAY": null, ...}.
json::Value environment();

// The EGL vendor files glvnd reads: those __EGL_VENDOR_LIBRARY_FILENAMES names, else the
// *.json files in __EGL_VENDOR_LIBRARY_DIRS or in glvnd's own folders.
json::Value vendor_files();

// The vendor file of Mesa's EGL, which the hints name.
inline constexpr const char* mesa_vendor_file = "/usr/share/glvnd/egl_vendor.d/50_mesa.json";

}  // namespace hg
