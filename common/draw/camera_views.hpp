// Cameras of the slides seen two ways, to compare projections: from outside, each camera's
// body and view volume V⁻¹P⁻¹ in the scene (views on the top row, framed alike, so that the
// volumes' sizes compare); and through it, the scene as its V and P show it (views on the
// bottom row), e.g.
//   const hg::CameraViews views = hg::outside_and_through(
//       frame, {{"perspective", V, P_p, hg::color::accent, {"the frustum"}, {"through P_p"}}},
//       {.seen = {.from = {1, 0.6, 0.45}}, .around = {eye + 1.2, eye - 1.2}, .aspect = 4.0 / 3},
//       hg::colonnade);
#pragma once

#include "base/text.hpp"
#include "draw/camera.hpp"  // Fit
#include "draw/view.hpp"

#include <functional>
#include <string>
#include <vector>

namespace hg {

struct ShownCamera {
  std::string name;       // "perspective", "left eye": in its objects' names
  glm::dmat4 V, P;        // its view and projection
  glm::vec3 colour;       // its volume's edges and the border of its screen
  Text outside, through;  // the headings of its two views
};

struct CameraShow {
  Fit seen;                        // where the views from outside look from
  std::vector<glm::dvec3> around;  // kept in those views besides the volumes (the bodies)
  double aspect;                   // width/height of the cameras' screens
  std::string together;  // not empty: one view from outside for all, so named ("stereo")
};

struct CameraViews {
  std::vector<View> outside, through;  // top row; bottom row, one per camera
};

// `scene` draws the scene into a view, its objects' names ending in the suffix it is
// given: " (NAME, outside)" (" (TOGETHER, outside)") and " (NAME, camera)". From outside
// also: "camera: NAME ..." (the body, in the camera's colour darkened), the volume's edges,
// near and far planes, and their names.
CameraViews outside_and_through(View& frame, const std::vector<ShownCamera>& cameras,
                                const CameraShow& how,
                                const std::function<void(View&, const std::string&)>& scene);

// Each view through a camera also shows `mesh` (in world space) as every other camera sees
// it, a grey ghost over everything, "NAME (OTHER, over THIS)": how far it shifts between
// the eyes of a stereo pair is their parallax.
void parallax(CameraViews& views, const std::vector<ShownCamera>& cameras, double aspect,
              const std::string& name, const Mesh& mesh);

}  // namespace hg
