// shell.cpp: a word quoted only where a shell needs it, and a command of such words.
#include "shell.hpp"

#include <cctype>
#include <string_view>

namespace gallery {

std::string shell_word(const std::string& word) {
  const std::string_view plain = "-_./,:=+@%";
  bool quote = word.empty();
  for (const unsigned char c : word)
    if (!std::isalnum(c) && plain.find(char(c)) == std::string_view::npos) quote = true;
  if (!quote) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string shell_line(const Value& words) {
  std::string line;
  for (const Value& word : words) line += (line.empty() ? "" : " ") + shell_word(word);
  return line;
}

}  // namespace gallery
