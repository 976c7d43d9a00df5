// scene_pixel.cpp: a pixel position as the panel prints it.
#include "draw/scene_pixel.hpp"

#include <cstdio>  // std::snprintf

namespace hg {

std::string format_pixel(glm::dvec2 p) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.0f, %.0f)", p.x, p.y);
  return text;
}

}  // namespace hg
