// scene_axes.cpp: the axes of a frame M, and the reference axes with their names.
#include "draw/scene_axes.hpp"

#include "draw/palette.hpp"  // color::x, y, z

namespace hg {

namespace {

// Each axis' tip, origin M (0, 0, 0, 1) plus length · M (e_i, 0).
std::array<glm::dvec3, 3> tips(const glm::dmat4& M, double length) {
  const glm::dvec3 o(M[3]);
  return {o + length * glm::dvec3(M[0]), o + length * glm::dvec3(M[1]),
          o + length * glm::dvec3(M[2])};
}

const glm::vec3 colours[3] = {color::x, color::y, color::z};

}  // namespace

void frame_axes(View& view, const glm::dmat4& M, double length) {
  const std::array<glm::dvec3, 3> tip = tips(M, length);
  for (int i = 0; i < 3; ++i) view.arrow("", glm::dvec3(M[3]), tip[i], colours[i]);
}

void reference_axes(View& view, const glm::dmat4& M, double length,
                    const std::array<std::string, 3>& names) {
  if (view.plain()) return;  // like View::axes
  frame_axes(view, M, length);
  const std::array<glm::dvec3, 3> tip = tips(M, length);
  for (int i = 0; i < 3; ++i)
    if (!names[i].empty()) view.label(tip[i], names[i], colours[i]);
}

}  // namespace hg
