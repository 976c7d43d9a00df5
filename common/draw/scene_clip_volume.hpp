// Clip space and NDC as the picture draws them, each with its third axis along −z, away
// from the viewer as the camera looks: NDC as (x, y, z), left-handed; clip space as
// (x_c, y_c, w_c), where P has taken the frustum to the pyramid |x_c|, |y_c| ≤ w_c (before
// the divide). Points and meshes taken into either space, the view volume in each, and
// the steps between: the w = −z_e that P gives an eye-space point, the divide's ray.
#pragma once

#include "draw/mesh.hpp"
#include "draw/view.hpp"

#include <vector>

namespace hg {

// A point of NDC p = (x, y, z, 1) where the picture draws it: (x, y, −z).
glm::dvec3 ndc_as_drawn(const glm::dvec4& p);
// A point of clip space q = (x_c, y_c, z_c, w_c) drawn as NDC is, with w_c in z's place:
// (x_c, y_c, −w_c).
glm::dvec3 clip_as_drawn(const glm::dvec4& q);

// Each vertex c of `mesh` taken to clip space, PVM (c, 1), where clip_as_drawn draws it (P
// is linear: a box stays a box); and on to NDC, each divided by its own w (ndc_as_drawn).
Mesh in_clip_space(const Mesh& mesh, const glm::dmat4& PVM);
Mesh in_ndc(const Mesh& mesh, const glm::dmat4& PVM);

// What a view of clip space keeps in sight: the apex (and a little behind it), the plane
// w = 1, and the box of half-size `reach` about the world point `at` taken to clip space
// (P (V (at, 1) + (c, 0)) for each corner c): everywhere an object of that size about `at`
// reaches as it turns.
std::vector<glm::dvec3> clip_framing(const glm::dmat4& P, const glm::dmat4& V, glm::dvec3 at,
                                     double reach);

// In eye space, the clip coordinate w = −z_e that P gives a point p_eye: an arrow "w =
// -z_e" from the eye along −z to the point's depth, a line across to the point, and "w = −z"
// beside the arrow's middle, all in `colour`.
void w_in_eye_space(View& eye, glm::dvec3 p_eye, glm::vec3 colour);

// The homogeneous divide in clip space, q slid along its ray from the apex onto the plane
// w = 1: the ray, an arrow "ray q -> q/w", and the lesson objects "p (clip space)" at q
// and "p/w (clip space)" at q / q_w, dots named "q" and "q / q_w", all in `colour`.
void divide_ray(View& clip, const glm::dvec4& q, glm::vec3 colour);

// The view volume as clip space has it: the pyramid |x_c|, |y_c| ≤ w_c from the apex out
// of the view (drawn with --plain too, like View::lines) with its sections at the near
// plane w = N and at w = 1, the plane of the divide, a grey ghost "plane w = 1"; and the
// axes, w named (skipped with --plain).
void clip_volume(View& clip, double N, glm::vec3 colour);
// The view volume in NDC: the cube [−1, 1]³'s edges (drawn with --plain too) and NDC's
// axes x, y, z over everything, z away (skipped with --plain): an object inside the cube
// would hide z.
void ndc_volume(View& ndc, glm::vec3 colour);

}  // namespace hg
