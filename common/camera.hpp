// Where a view is drawn and from where: the viewport, view and projection of a camera.
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace hg {

// Where a view is drawn: GL viewport, origin bottom-left, as glViewport takes it.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

struct Camera {
  glm::dmat4 view{1.0};        // world -> eye
  glm::dmat4 projection{1.0};  // eye -> clip
  Viewport viewport;
  glm::dvec3 eye() const;  // the camera position in world space
};

// A perspective camera at `eye` looking at `center`, +y up, vertical field of view fovy.
Camera look_at(glm::dvec3 eye, glm::dvec3 center, Viewport viewport, double fovy_degrees = 32);

// A camera looking at `points` from direction `from` (default: the lessons' three-quarter
// view from +x, +y, +z), with `up` up in its image, just far enough back that every point
// fits inside 90% of its view: for options that carry objects far from the origin. The
// top `top_margin` pixels are kept clear (for captions) with an asymmetric frustum.
Camera look_at_points(const std::vector<glm::dvec3>& points, Viewport viewport,
                      glm::dvec3 from = {4.6, 3.35, 7.6}, glm::dvec3 up = {0, 1, 0},
                      double fovy_degrees = 32, int top_margin = 0);

}  // namespace hg
