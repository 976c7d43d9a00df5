// shell.hpp: commands as a POSIX shell reads them back, for the page and for popen.
#pragma once

#include "io/json.hpp"

#include <string>

namespace gallery {

using hg::json::Value;

// A word as a POSIX shell reads it back: quoted only where it has to be.
std::string shell_word(const std::string& word);

// A command's words (a JSON list), each a shell_word, joined by spaces.
std::string shell_line(const Value& words);

}  // namespace gallery
