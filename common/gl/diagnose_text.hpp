// diagnose_text.hpp: the report of --diagnose as text, for a person (--diagnose).
#pragma once

#include "io/json.hpp"

#include <string>

namespace hg {

// The report (diagnose_report.hpp) as a heading per section and a line per finding, then
// auto's choice and what to do.
std::string text_form(const json::Value& report);

}  // namespace hg
