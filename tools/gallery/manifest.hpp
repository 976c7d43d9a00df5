// manifest.hpp: the gallery's lessons, as the manifest and each lesson's --about=json give
// them: the pictures with the commands that made them, the titles, formula and summary.
#pragma once

#include "base/text.hpp"  // Text, English and Hungarian
#include "io/json.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace gallery {

namespace fs = std::filesystem;
using hg::Text;
using hg::json::Value;

// One picture on the page: its file (relative to the page), its size in pixels, and the
// command that made it.
struct Picture {
  std::string file, command;
  int width = 0, height = 0;
};

struct Variant {
  std::string name, options;  // "02_rotation.pivot", "--axis z --pivot 1.8,1,0"
  Text words;  // what it shows: "a mirror: one negative factor" / "tükrözés: ..."
  Picture still, still_hu;  // captioned in English, in Hungarian
};

struct LessonEntry {
  std::string id;  // "01_translation"
  Text title, formula, summary;
  Picture still, still_hu, animation, animation_hu;  // each captioned in its page's language
  std::vector<Variant> variants;
};

// Every lesson of the manifest, in its order, each picture there and readable: the
// manifest's pictures are relative to `dir`, its commands to `root`. ResourceError if a
// picture or a lesson's --about=json fails.
std::vector<LessonEntry> read_lessons(const Value& manifest, const fs::path& root,
                                      const fs::path& dir);

}  // namespace gallery
