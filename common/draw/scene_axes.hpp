// The axes of a frame, as arrows in the axes' colours (x red, y green, z blue): a space's
// own reference axes where one points another way than View::axes draws them (NDC is
// left-handed: its z along −z), or an object's frame placed in the world.
#pragma once

#include "draw/view.hpp"

#include <array>
#include <string>

namespace hg {

// Arrows from the frame's origin M (0, 0, 0, 1) to M (0, 0, 0, 1) + length · M (e_i, 0), one
// per axis i, drawn in every picture (--plain too): the object's frame that M places.
void frame_axes(View& view, const glm::dmat4& M, double length);

// The same as a reference frame, like View::axes: skipped with --plain, each axis named
// beside its tip by names[i] (an empty name leaves it unnamed), e.g.
//   hg::reference_axes(ndc, slide::S(1, 1, -1), 1.35, {"x", "y", "z"});  // z away
void reference_axes(View& view, const glm::dmat4& M, double length,
                    const std::array<std::string, 3>& names);

}  // namespace hg
