// diagnose_probe.hpp: the driver calls of --diagnose, each run in a probe
// (context_probe.hpp) that reports them step by step: what EGL offers before any display,
// the default display, and a lesson's first steps on each backend.
#pragma once

#include "gl/backend.hpp"        // Backend
#include "gl/context_probe.hpp"  // ProbeReport

#include <optional>

namespace hg {

// In a probe: what EGL offers before any display: its client extensions, and every
// device with its extensions and DRM files.
void query_egl(ProbeReport& report);

// In a probe: eglGetDisplay(EGL_DEFAULT_DISPLAY), the display EGL_PLATFORM and DISPLAY
// choose. No backend uses it (docs/HEADLESS.md); many other programs do.
void query_default_display(ProbeReport& report);

// In a probe: what a lesson's first steps do on `backend`, through the backend's own code.
void try_backend(ProbeReport& report, Backend backend, std::optional<int> device);

}  // namespace hg
