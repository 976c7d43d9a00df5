#include "camera.hpp"

#include "slides.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace hg {

glm::dvec3 Camera::eye() const { return glm::dvec3(glm::inverse(view)[3]); }

Camera look_at(glm::dvec3 eye, glm::dvec3 center, Viewport viewport, double fovy_degrees) {
  const double aspect = double(viewport.width) / double(viewport.height);
  return {glm::lookAt(eye, center, glm::dvec3(0, 1, 0)),
          glm::perspective(glm::radians(fovy_degrees), aspect, 0.1, 100.0), viewport};
}

Camera look_at_points(const std::vector<glm::dvec3>& points, Viewport viewport, glm::dvec3 from,
                      glm::dvec3 up, double fovy_degrees, int top_margin) {
  glm::dvec3 lo = points.front(), hi = points.front();
  for (const glm::dvec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::dvec3 center = (lo + hi) / 2.0;
  // The points are fitted into the viewport below the margin, with vertical field fovy.
  const double height = viewport.height - top_margin;
  const double tan_half = std::tan(glm::radians(fovy_degrees) / 2);
  const double ty = 0.9 * tan_half, tx = ty * viewport.width / height;
  // In the camera's axes a point at (x, y, z) from the centre is in view once the camera
  // is back by distance - z >= |x|/tx and >= |y|/ty.
  const glm::dmat4 turn = glm::lookAt(glm::dvec3(0), -from, up);
  double distance = 0;
  for (const glm::dvec3& p : points) {
    const glm::dvec3 e(turn * glm::dvec4(p - center, 0));
    distance = std::max(distance, e.z + std::max(std::abs(e.x) / tx, std::abs(e.y) / ty));
  }
  // The frustum of the fitted part, its top raised over the margin: r = -l, t != -b.
  const double N = distance / 50, F = 4 * distance;
  const double b = -N * tan_half, r = N * tan_half * viewport.width / height;
  const double t = b + 2 * N * tan_half * viewport.height / height;
  return {glm::lookAt(center + distance * glm::normalize(from), center, up),
          slide::P_p_gl(-r, r, b, t, N, F), viewport};
}

}  // namespace hg
