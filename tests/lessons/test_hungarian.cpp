// The Hungarian images are Hungarian: a lesson's still, its animation's first frame and
// each of its variants (lessons/variants.cmake) rendered with --lang hu and with --lang en,
// and no caption of the Hungarian image (title, formula, heading, label, panel line) is the
// English text unless it is language-free, like a formula: no word of three letters or
// more but the symbols and names both languages write alike (max, det, Goldman, slerp, …;
// in an identifier such as q_w or p_ndc each part counts as a word; an option, --phi, is
// free).
// One CTest entry per lesson (HOMOGEN_LESSON names it; HOMOGEN_VARIANTS lists its variants'
// options, one set per "|", words split at spaces).
#include "../support/lesson.hpp"
#include "../support/panel.hpp"  // boxes, captioned

#include <cctype>
#include <set>
#include <sstream>

using namespace hg::test;

namespace {

// Words both languages write alike: function names, the slides' symbols, proper names,
// the slides' own "gimbal lock", and a shader's uniform named as in the code.
const std::set<std::string> language_free = {
    "max",  "det",     "adj",   "sign",   "diag",  "tr",      "atan2", "asin",   "acos", "atan",
    "cos",  "sin",     "tan",   "slerp",  "squad", "Goldman", "nlerp", "lerp",   "exp",  "log",
    "Gram", "Schmidt", "Euler", "gimbal", "lock",  "NaN",     "inf",   "u_bones"};

// The words of three ASCII letters or more in `text` that are not language-free; an
// identifier (letters joined by "_") is free as a whole or else word by word, and a
// command-line option ("--phi") is free.
std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> found;
  const auto check = [&found](const std::string& word) {
    if (word.size() >= 3 && !language_free.count(word)) found.push_back(word);
  };
  std::string token;
  for (size_t k = 0; k <= text.size(); ++k) {
    const char c = k < text.size() ? text[k] : ' ';
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      token += c;
      continue;
    }
    const bool option =
        k >= token.size() + 2 && text.compare(k - token.size() - 2, 2, "--") == 0;
    if (!option && !language_free.count(token)) {
      std::stringstream parts(token);
      for (std::string part; std::getline(parts, part, '_');) check(part);
    }
    token.clear();
  }
  return found;
}

// The option sets of HOMOGEN_VARIANTS: "--s -1,1,1|--axis z --pivot 1.8,1,0".
std::vector<std::vector<std::string>> variants() {
  std::vector<std::vector<std::string>> sets;
  const char* list = std::getenv("HOMOGEN_VARIANTS");
  std::stringstream all(list ? list : "");
  for (std::string one; std::getline(all, one, '|');) {
    std::stringstream words(one);
    std::vector<std::string> args;
    for (std::string word; words >> word;) args.push_back(word);
    if (!args.empty()) sets.push_back(args);
  }
  return sets;
}

}  // namespace

TEST_CASE("hungarian: no caption of a Hungarian image is the English text") {
  const char* name = std::getenv("HOMOGEN_LESSON");
  REQUIRE_MESSAGE(name, "HOMOGEN_LESSON names the lesson");
  std::vector<std::vector<std::string>> sets = {{}, {"--progress", "0"}};
  for (const std::vector<std::string>& v : variants()) sets.push_back(v);
  for (const std::vector<std::string>& args : sets) {
    std::string shown;
    for (const std::string& a : args) shown += " " + a;
    INFO(name << shown << " --lang hu");
    std::vector<std::string> en = args, hu = args;
    en.insert(en.end(), {"--samples", "0", "--lang", "en"});
    hu.insert(hu.end(), {"--samples", "0", "--lang", "hu"});
    std::set<std::string> english;
    for (const hg::TextBox& box : boxes(captioned(name, "1280x720", en).at("frames").at(0)))
      english.insert(box.text);
    for (const hg::TextBox& box : boxes(captioned(name, "1280x720", hu).at("frames").at(0))) {
      if (box.kind == "entry" || !english.count(box.text)) continue;
      const std::vector<std::string> words = words_of(box.text);
      std::string list;
      for (const std::string& w : words) list += " " + w;
      CHECK_MESSAGE(words.empty(), box.kind << " \"" << box.text
                                            << "\" is the English text (words:" << list << ")");
    }
  }
}

TEST_CASE("hungarian: the live window's control of every option has a Hungarian label") {
  // --about=json names each lesson option's control in both languages (the live window
  // shows the one of the captions' language): the Hungarian is not the English, unless the
  // English is language-free ("s_x, s_y, s_z"; a symbol and an option are).
  const char* name = std::getenv("HOMOGEN_LESSON");
  REQUIRE_MESSAGE(name, "HOMOGEN_LESSON names the lesson");
  const Run r = run({lesson(name), "--about=json"});
  REQUIRE_MESSAGE(r.exit_code == 0, r.err);
  const hg::json::Value options = hg::json::parse(r.out).at("options");
  CHECK_FALSE(options.empty());
  for (const hg::json::Value& option : options) {
    const std::string en = option.at("label").at("en").get<std::string>();
    const std::string hu = option.at("label").at("hu").get<std::string>();
    INFO(name << " " << option.at("name").get<std::string>() << ": \"" << en << "\"");
    CHECK_FALSE(hu.empty());
    if (hu == en) CHECK_MESSAGE(words_of(en).empty(), "no Hungarian label (control_words.cpp)");
  }
}
