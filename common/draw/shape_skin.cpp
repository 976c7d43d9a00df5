// shape_skin.cpp: a two-bone limb's skin tube, coloured by weight, and its posed bounds.
#include "draw/shape_skin.hpp"

#include "draw/palette.hpp"

#include <glm/gtc/constants.hpp>  // pi

#include <cmath>

namespace hg::shape {

Mesh skin_tube(double l_0, double l_1, const std::function<double(double x)>& w_1,
               bool banded) {
  constexpr int bands = 41, sides = 28;  // odd: no ring lies exactly on the joint
  auto ring_x = [&](int k) {
    const double u = 2.0 * k / bands - 1.0;  // -1 first joint, 0 second, +1 the end
    return l_0 + (u < 0 ? l_0 : l_1) * std::copysign(std::pow(std::abs(u), 1.6), u);
  };
  // Side j of a ring spans the angles a(j)..a(j + 1). Sides 0, 1 (the front, +z) and 7, 8
  // (below) are light, 14, 15 (behind) and 21, 22 (the top, +y) dark; a half turn swaps
  // light and dark on the sides the camera sees.
  auto a = [](int j) { return glm::pi<double>() * (0.5 + 2.0 * (j - 1) / sides); };
  auto vertex = [&](double x, double angle, double w, int j, glm::vec3 cap_normal) {
    const float r = float(0.32 - 0.025 * x);
    glm::vec3 colour = glm::mix(color::object, color::accent, float(w));
    if (j == 0 || j == 1 || j == 7 || j == 8) colour = glm::mix(colour, glm::vec3(1.0f), 0.6f);
    if (j == 14 || j == 15 || j == 21 || j == 22) colour = glm::mix(colour, color::text, 0.45f);
    const glm::vec3 radial(0.0f, float(std::cos(angle)), float(std::sin(angle)));
    return Vertex{glm::vec3(float(x), 0, 0) + r * radial,
                  cap_normal == glm::vec3(0.0f) ? radial : cap_normal, colour,
                  glm::vec4(float(1 - w), float(w), 0, 0)};  // w_0, w_1
  };
  Mesh mesh;
  auto cap = [&](double x, double w, float side) {
    const glm::vec3 n(side, 0, 0);
    Vertex centre = vertex(x, 0, w, -1, n);
    centre.position = glm::vec3(float(x), 0, 0);
    for (int j = 0; j < sides; ++j)
      mesh.add_triangle(centre, vertex(x, a(j), w, -1, n), vertex(x, a(j + 1), w, -1, n));
  };
  for (int k = 0; k < bands; ++k) {
    const double x0 = ring_x(k), x1 = ring_x(k + 1);
    const double w0 = banded ? w_1((x0 + x1) / 2) : w_1(x0);
    const double w1 = banded ? w0 : w_1(x1);
    for (int j = 0; j < sides; ++j) {
      const Vertex p00 = vertex(x0, a(j), w0, j, {}), p10 = vertex(x1, a(j), w1, j, {});
      const Vertex p01 = vertex(x0, a(j + 1), w0, j, {});
      const Vertex p11 = vertex(x1, a(j + 1), w1, j, {});
      mesh.add_triangle(p00, p10, p11);
      mesh.add_triangle(p00, p11, p01);
    }
    const double w_next = banded && k + 1 < bands ? w_1((x1 + ring_x(k + 2)) / 2) : w1;
    if (w_next != w1) {  // the banded skin's cut at the joint: close both pieces
      cap(x1, w1, 1.0f);
      cap(x1, w_next, -1.0f);
    }
  }
  cap(0.0, w_1(0.0), -1.0f);
  cap(l_0 + l_1, w_1(l_0 + l_1), 1.0f);
  mesh.finish();
  return mesh;
}

std::array<glm::dvec3, 2> posed_bounds(const Mesh& skin,
                                       const std::vector<slide::Bone>& bones) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const Vertex& v : skin.vertices) {
    const glm::dvec3 u = slide::blend(bones, {1.0 - v.weights[1], v.weights[1]}, v.position);
    lo = glm::min(lo, u), hi = glm::max(hi, u);
  }
  return {lo, hi};
}

}  // namespace hg::shape
