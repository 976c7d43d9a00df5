// pages.hpp: the gallery's HTML, a page per language over the lessons, and its style sheet.
#pragma once

#include "manifest.hpp"  // LessonEntry

#include <string>
#include <vector>

namespace gallery {

// Where the repository's files are, seen from the page: source and reading guide.
struct Links {
  std::string root;  // "..": DIR to the repository root
  bool guide;        // docs/lessons.md is there (the English page links it)
  bool guide_hu;     // docs/lessons.hu.md is there (the Hungarian page links it)
};

// The page in `lang` ("en" or "hu"): a header with the contents, a section per lesson with
// its pictures, commands and links, and the arrow keys' script.
std::string page(const std::vector<LessonEntry>& lessons, const std::string& lang,
                 const Links& links);

// For a projector: large dark type on a light page; the still and the animation each as
// wide as the screen (side by side from 1800 px), the variants two by two.
extern const char* const style;

}  // namespace gallery
