// A window position as the notes and labels print it: whole pixels, "(412, 305)".
#pragma once

#include <glm/glm.hpp>

#include <string>

namespace hg {

// x and y rounded to whole pixels (printf's %.0f), in parentheses.
std::string format_pixel(glm::dvec2 p);

}  // namespace hg
