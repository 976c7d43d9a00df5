// shape_letter_f.cpp: the letter F that shows a mirror: cream front, grey back.
#include "draw/shape_letter_f.hpp"

#include "draw/palette.hpp"

#include <cmath>
#include <vector>

namespace hg::shape {

Mesh letter_f(glm::vec3 body) {
  Mesh m;
  const glm::vec3 parts[3][2] = {{{0.5f, 0.9f, 0.5f}, {0.2f, 0.9f, 0.2f}},       // stem
                                 {{1.1f, 1.6f, 0.5f}, {0.4f, 0.2f, 0.2f}},       // top bar
                                 {{0.975f, 0.9f, 0.5f}, {0.275f, 0.2f, 0.2f}}};  // middle
  for (const auto& [centre, half] : parts) {
    m.add_box(centre, half, body);
    const glm::vec3 paint(half.x, half.y, 0.006f);  // thin coats on the two big faces
    m.add_box(centre + glm::vec3(0, 0, half.z + 0.006f), paint, letter_front);
    m.add_box(centre - glm::vec3(0, 0, half.z + 0.006f), paint, letter_back);
  }
  // The winding arrow on the front of the stem: 300° counter-clockwise seen from +z.
  const glm::vec3 c{0.5f, 0.4f, 0.72f};
  const float r = 0.13f, end = glm::radians(300.0f);
  std::vector<glm::vec3> way;
  for (int k = 0; k <= 40; ++k) {
    const float a = end * float(k) / 40;
    way.push_back(c + r * glm::vec3(std::cos(a), std::sin(a), 0));
  }
  constexpr glm::vec3 accent = color::accent;
  m.add_path(way, 0.016f, accent);
  const glm::vec3 tip = c + r * glm::vec3(std::cos(end + 0.45f), std::sin(end + 0.45f), 0);
  const glm::vec3 out(std::cos(end), std::sin(end), 0);  // across the arrow's end
  const glm::vec3 z{0, 0, 0.02f};
  m.add_triangle({way.back() + 0.07f * out + z, {}, accent}, {tip + z, {}, accent},
                 {way.back() - 0.07f * out + z, {}, accent});
  m.finish();
  return m;
}

}  // namespace hg::shape
