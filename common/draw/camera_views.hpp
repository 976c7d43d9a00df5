// Cameras of the slides seen two ways, to compare projections: from outside, each camera's
// body and view volume V⁻¹P⁻¹ in the scene (views on the top row, framed alike, so that the
// volumes' sizes compare); and through it, the scene as its V and P show it (views on the
// bottom row), e.g.
//   const hg::CameraViews views = hg::outside_and_through(
//       frame, {{"perspective", V, P_p, hg::color::accent, {"the frustum"}, {"through P_p"}}},
//       {.around = {eye + 1.2, eye - 1.2}, .aspect = 4.0 / 3},
//       hg::colonnade);
// A stereo pair is two eyes E apart on the x axis of the camera V between them, looking
// down −z along parallel axes, each through an asymmetric frustum onto the one screen they
// share at distance D (slide::stereo_frustum): stereo_eye makes each a camera to show,
// stereo_views shows the pair.
#pragma once

#include "base/text.hpp"
#include "draw/camera.hpp"  // Fit
#include "draw/mesh.hpp"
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
  // Where the views from outside look from: from the right, above and behind the cameras.
  Fit seen{.from = {1, 0.6, 0.45}, .fovy_degrees = 30};
  std::vector<glm::dvec3> around;  // kept in those views besides the volumes (the bodies)
  double aspect;                   // width/height of the cameras' screens
  std::string together{};  // not empty: one view from outside for all, so named (stereo)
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

struct SharedScreen {
  glm::dmat4 V;   // the view between the eyes (each eye's: T(∓E/2, 0, 0) V)
  double D;       // its distance in front of the eyes (the convergence)
  double phi;     // the vertical field of view it spans: D tan(φ/2) above and below
  double aspect;  // its width/height
};

// The eye on `side` (−1 the left, +1 the right) with its view V_e and projection P_e:
// "left eye" in x's red or "right eye" in z's blue, its heading naming the other's grey.
ShownCamera stereo_eye(int side, const glm::dmat4& V_e, const glm::dmat4& P_e);

// outside_and_through with the eyes in one view from outside ("stereo"), which looks down
// from above them (screen.V's up) with their forward to the right, at how.seen's field of
// view; in it the screen they share, "shared screen"; and in each eye's view `mesh` as the
// other eye sees it (parallax, objects named after `name`).
CameraViews stereo_views(View& frame, const std::vector<ShownCamera>& eyes,
                         const SharedScreen& screen, const CameraShow& how,
                         const std::function<void(View&, const std::string&)>& scene,
                         const std::string& name, const Mesh& mesh);

}  // namespace hg
