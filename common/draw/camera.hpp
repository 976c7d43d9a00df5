// Where a view is drawn and from where: the viewport, view and projection of a camera, and
// the two ways the lessons point one: at a centre, or at a set of points that must fit.
#pragma once

#include "draw/layout.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace hg {

struct Camera {
  glm::dmat4 view{1.0};        // world -> eye
  glm::dmat4 projection{1.0};  // eye -> clip
  Viewport viewport;
  glm::dvec3 eye() const;  // the camera position in world space
};

// Both cameras below draw into the whole viewport but frame their subject in the part
// below its top `top_margin` pixels (kept for captions): the field of view fovy spans that
// part, and the frustum's top is raised over the margin (r = −l, t ≠ −b).

// A perspective camera at `eye` looking at `center`, `up` up in its image.
Camera look_at(glm::dvec3 eye, glm::dvec3 center, Viewport viewport, int top_margin = 0,
               double fovy_degrees = 32, glm::dvec3 up = {0, 1, 0});

// How fit() places its camera.
struct Fit {
  glm::dvec3 from{4.6, 3.35, 7.6};  // direction from the points to the camera
  glm::dvec3 up{0, 1, 0};           // up in the image
  double fovy_degrees = 32;         // how strong the perspective is: the distance it needs
  double fill = 0.9;                // the points' image fills this fraction of the view
};

// A camera looking at the centre of `points` from direction how.from, as far back as a
// field of view fovy needs to see them all, its frustum's window then shifted and sized
// (r ≠ −l, t ≠ −b) so that the points' image is centred and fills the view. Every point
// that must be seen is passed (e.g. the corners of a box): for options
// that carry objects far from the origin, and for views that keep one framing through an
// animation.
Camera fit(const std::vector<glm::dvec3>& points, Viewport viewport, int top_margin = 0,
           const Fit& how = {});

// The eight corners of the box from lo to hi: what fit() needs to keep a box in view.
std::vector<glm::dvec3> corners(glm::dvec3 lo, glm::dvec3 hi);
// Those of the cube [−half, half]³ about the origin.
inline std::vector<glm::dvec3> corners(double half) {
  return corners(glm::dvec3(-half), glm::dvec3(half));
}

}  // namespace hg
