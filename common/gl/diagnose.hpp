// diagnose.hpp: --diagnose, why headless GL does or does not work on this machine, from one
// command a user runs before a class or a CI job depends on it (README, "Troubleshooting").
//
// It renders nothing and writes no file. It reports the environment that steers EGL and
// Mesa, what EGL offers (client extensions, every device, the default display), and for
// each backend in the order `auto` tries them whether a 3.3 core context and a #version
// 330 core shader pair work, with the failing call and error, or the signal or timeout
// that ended it; then which backend `auto` would take, and what to install or set. Every
// driver call runs in a probe (context_probe.hpp): a driver that crashes or hangs is
// reported, never suffered.
//
// diagnose.cpp writes the report; it is gathered by diagnose_report.cpp (JSON) from the
// probes of diagnose_probe.cpp and the variables and files of diagnose_environment.cpp,
// put in words by diagnose_text.cpp (text_report.hpp lays it out) and ends with the hints
// of diagnose_hints.cpp.
#pragma once

#include "io/json.hpp"

#include <string>

namespace hg {

enum class DiagnoseFormat { text, json };  // --diagnose, --diagnose=json

// Probes, then prints the report on stdout. Returns 0 when some backend works, 5
// (Exit::no_context) when none does; OutputError when stdout cannot take the report.
int diagnose(const std::string& program, DiagnoseFormat format);

// What to install or set, for what a report (--diagnose=json) found: its "hints". Exposed
// for the tests, which feed it reports of machines not at hand (no EGL device, no OSMesa).
json::Value diagnosis_hints(const json::Value& report);

}  // namespace hg
