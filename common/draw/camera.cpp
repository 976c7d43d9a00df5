// camera.cpp: cameras: look_at and fit, framing below the caption band.
#include "draw/camera.hpp"

#include "math/slides.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace hg {

namespace {

// The perspective projection of fovy over the viewport below the margin, extended upwards
// over the margin; N and F bracket the subject at `distance`.
glm::dmat4 projection(Viewport viewport, int top_margin, double fovy_degrees, double distance) {
  const double height = viewport.height - top_margin;  // the part the subject is framed in
  const double tan_half = std::tan(glm::radians(fovy_degrees) / 2);
  const double N = distance / 50, F = 4 * distance + 20;
  const double b = -N * tan_half, r = N * tan_half * viewport.width / height;
  const double t = b + 2 * N * tan_half * viewport.height / height;
  return slide::P_p_gl(-r, r, b, t, N, F);
}

}  // namespace

glm::dvec3 Camera::eye() const { return glm::dvec3(glm::inverse(view)[3]); }

Camera look_at(glm::dvec3 eye, glm::dvec3 center, Viewport viewport, int top_margin,
               double fovy_degrees, glm::dvec3 up) {
  return {glm::lookAt(eye, center, up),
          projection(viewport, top_margin, fovy_degrees, glm::length(center - eye)), viewport};
}

std::vector<glm::dvec3> corners(glm::dvec3 lo, glm::dvec3 hi) {
  std::vector<glm::dvec3> points;
  for (int c = 0; c < 8; ++c)
    points.push_back({c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z});
  return points;
}

Camera fit(const std::vector<glm::dvec3>& points, Viewport viewport, int top_margin,
           const Fit& how) {
  glm::dvec3 lo = points.front(), hi = points.front();
  for (const glm::dvec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::dvec3 center = (lo + hi) / 2.0;
  // The points are fitted into the viewport below the margin, of this aspect.
  const double aspect = double(viewport.width) / (viewport.height - top_margin);
  const double ty = how.fill * std::tan(glm::radians(how.fovy_degrees) / 2), tx = ty * aspect;
  // First the distance: in the camera's axes a point at (x, y, z) from the centre is in
  // view of fovy once the camera is back by distance - z >= |x|/tx and >= |y|/ty.
  const glm::dmat4 turn = glm::lookAt(glm::dvec3(0), -how.from, how.up);
  double distance = 0;
  for (const glm::dvec3& p : points) {
    const glm::dvec3 e(turn * glm::dvec4(p - center, 0));
    distance = std::max(distance, e.z + std::max(std::abs(e.x) / tx, std::abs(e.y) / ty));
  }
  const glm::dvec3 eye = center + distance * glm::normalize(how.from);
  const glm::dmat4 V = glm::lookAt(eye, center, how.up);
  // Then the frustum's window, shifted and sized so that the points' image is centred
  // and fills `fill` of the view: their extent on the plane at distance 1 from the eye.
  glm::dvec2 image_lo(1e300), image_hi(-1e300);
  for (const glm::dvec3& p : points) {
    const glm::dvec3 e(V * glm::dvec4(p, 1));
    image_lo = glm::min(image_lo, glm::dvec2(e) / -e.z);
    image_hi = glm::max(image_hi, glm::dvec2(e) / -e.z);
  }
  const glm::dvec2 mid = (image_lo + image_hi) / 2.0, half = (image_hi - image_lo) / 2.0;
  const double h = std::max(half.y, half.x / aspect) / how.fill;  // half height of the window
  // The window below the margin at the near plane, its top raised over the margin.
  const double N = distance / 50, F = 4 * distance + 20;
  const double l = N * (mid.x - h * aspect), r = N * (mid.x + h * aspect);
  const double b = N * (mid.y - h);
  const double t = b + 2 * N * h * viewport.height / (viewport.height - top_margin);
  return {V, slide::P_p_gl(l, r, b, t, N, F), viewport};
}

}  // namespace hg
