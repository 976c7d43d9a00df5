// A skin for vertex blending: the tube of a two-bone limb (an arm, a leg) with the weight
// of the second bone in every vertex, coloured by that weight, and its bounds once the
// bones have moved it (u = Σ w_i B_i M_i⁻¹ p, as the skinning vertex shader does).
#pragma once

#include "draw/mesh.hpp"
#include "math/blending.hpp"  // slide::Bone, blend

#include <array>
#include <functional>
#include <vector>

namespace hg::shape {

// The limb in the bind pose along +x: from the first joint at x = 0 over the second at
// l_0 to the end at l_0 + l_1. Rings along x, denser near the joint, the radius tapering
// from 0.32 to 0.24. w_1(x) is the weight of bone 1 at x (w_0 = 1 − w_1, in the vertex's
// weights), blue (color::object) at w_1 = 0 to orange (color::accent) at 1. Four seams
// show a twist: light in front (+z) and below, dark on top (+y) and behind. `banded`
// (a rigid skin) takes each band's weight at its middle, so where the weight jumps the
// tube splits, and both cut ends get a cap.
Mesh skin_tube(double l_0, double l_1, const std::function<double(double x)>& w_1, bool banded);

// The min and max corners of a two-bone skin as drawn: every vertex through
// u = Σ w_i B_i M_i⁻¹ p with w_0 = 1 − w_1 (the JSON's bounds of the bent limb).
std::array<glm::dvec3, 2> posed_bounds(const Mesh& skin, const std::vector<slide::Bone>& bones);

}  // namespace hg::shape
