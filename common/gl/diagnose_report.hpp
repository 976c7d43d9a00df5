// diagnose_report.hpp: the report of --diagnose as JSON (--diagnose=json): the environment,
// what EGL offers, every backend in the order auto tries them, auto's choice and the hints.
#pragma once

#include "io/json.hpp"

#include <string>
#include <string_view>
#include <utility>

namespace hg {

// Probes, and gathers what the probes found into the report.
json::Value diagnosis(const std::string& program);

// Text from a driver or the environment as printable ASCII, other bytes as \xNN (line
// breaks too, unless kept): the report stays one item a line and valid JSON whatever a
// driver returns.
std::string printable(std::string_view text, bool keep_lines = false);

// The GL and EGL values of a backend entry, by the names GL and EGL give them.
inline constexpr std::pair<const char*, const char*> queried[] = {
    {"gl_renderer", "GL_RENDERER"},
    {"gl_version", "GL_VERSION"},
    {"glsl_version", "GL_SHADING_LANGUAGE_VERSION"},
    {"gl_max_samples", "GL_MAX_SAMPLES"},
    {"gl_max_renderbuffer_size", "GL_MAX_RENDERBUFFER_SIZE"},
    {"egl_vendor", "EGL_VENDOR"},
    {"egl_version", "EGL_VERSION"}};

// Whether a backend of the report's "backends" works.
bool any_works(const json::Value& backends);

// "egl-device (device 0)"
std::string entry_name(const json::Value& entry);

}  // namespace hg
