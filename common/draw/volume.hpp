// A camera's view volume seen from outside, from its view V and projection P: the cube
// [−1, 1]³ of NDC pulled back into world space by V⁻¹ P⁻¹ (slide::view_volume), a box for
// P_o and a csonka gúla (frustum) for P_p, e.g.
//   hg::volume(view, V, P, hg::color::accent, "perspective");  // edges, near and far planes
//   hg::volume_labels(view, V, P);                               // "near", "far"
#pragma once

#include "base/text.hpp"
#include "draw/view.hpp"

#include <string>
#include <vector>

namespace hg {

// Its 12 edges in `colour` (drawn with --plain too, like View::lines); with a name, also
// its near and far planes, the cube's faces z = −1 and z = +1, as grey ghosts: the JSON's
// objects "near plane: NAME" and "far plane: NAME".
void volume(View& view, const glm::dmat4& V, const glm::dmat4& P, glm::vec3 colour,
            const std::string& name = "");

// What a view needs to keep the volume in sight (View::fit): its edges' ends (as View::lines
// draws them), after `also`, e.g. the camera's body.
std::vector<glm::dvec3> volume_framing(const glm::dmat4& V, const glm::dmat4& P,
                                       const std::vector<glm::dvec3>& also = {});

// The camera itself in the world, its volume hanging from it: its body (mesh::camera_body),
// a grey lesson object `name` at V⁻¹, its volume's edges in `colour`, and `label` beside
// the body (skipped with --plain, like View::label).
void camera_in_world(View& view, const std::string& name, const glm::dmat4& V,
                     const glm::dmat4& P, glm::vec3 colour, const Text& label);

// "near" and "far" beside the middle of the top edge of its near and far planes (skipped
// with --plain, like View::label).
void volume_labels(View& view, const glm::dmat4& V, const glm::dmat4& P);

}  // namespace hg
