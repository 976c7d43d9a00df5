// The failures a user can cause, each with the exit code of docs/LESSON_CONTRACT.md.
#pragma once

#include <stdexcept>
#include <string>

namespace hg {

enum class Exit : int {
  ok = 0,
  usage = 2,       // unknown option, non-number, NaN/inf, out of range
  output = 3,      // an output cannot be written
  resource = 4,    // a shader, font, framebuffer or GL call failed
  no_context = 5,  // no GL context could be made
};

// A message as one line: a path, a value or a driver's log may hold line breaks.
inline std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

struct Error : std::runtime_error {
  Error(Exit exit_code, const std::string& what) : std::runtime_error(what), code(exit_code) {}
  Exit code;
};

struct UsageError : Error {
  explicit UsageError(const std::string& what) : Error(Exit::usage, what) {}
};
struct OutputError : Error {
  explicit OutputError(const std::string& what) : Error(Exit::output, what) {}
};
struct ResourceError : Error {
  explicit ResourceError(const std::string& what) : Error(Exit::resource, what) {}
};

}  // namespace hg
