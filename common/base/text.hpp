// A caption in the two languages of the course: English and Hungarian. A caption the same
// in both (a formula, a number) is written once.
#pragma once

#include <string>
#include <utility>

namespace hg {

struct Text {
  std::string en, hu;

  Text() = default;
  Text(std::string both) : en(both), hu(std::move(both)) {}  // NOLINT: implicit on purpose
  Text(const char* both) : Text(std::string(both)) {}        // NOLINT
  Text(std::string english, std::string hungarian)
      : en(std::move(english)), hu(std::move(hungarian)) {}

  // The caption in --lang's language: "en" or "hu".
  const std::string& in(const std::string& lang) const { return lang == "hu" ? hu : en; }
};

// Joins language by language; a string joins both: Text{"outer ring: ", "külső gyűrű: "}
// + "r = 30°".
inline Text operator+(Text text, const Text& tail) {
  text.en += tail.en, text.hu += tail.hu;
  return text;
}
inline Text operator+(Text text, const std::string& tail) {
  text.en += tail, text.hu += tail;
  return text;
}
inline Text operator+(Text text, const char* tail) {
  return std::move(text) + std::string(tail);
}
inline Text operator+(const std::string& head, Text text) {
  text.en = head + text.en, text.hu = head + text.hu;
  return text;
}

inline Text operator+(const char* head, Text text) {
  return std::string(head) + std::move(text);
}

}  // namespace hg
