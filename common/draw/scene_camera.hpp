// A camera's body, to show a camera of the slides in the world it looks at: drawn with the
// model matrix V⁻¹ it stands where the view V puts the eye, its lens down −z.
#pragma once

#include "draw/mesh.hpp"

namespace hg::mesh {

// A small box (0.18 × 0.16 × 0.2, behind the eye) and its lens (0.09 × 0.09 × 0.08, in
// front of it along −z, darker), in eye space: built once, on first use.
const Mesh& camera_body();

}  // namespace hg::mesh
