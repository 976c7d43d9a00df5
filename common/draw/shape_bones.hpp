// The bones of a skeleton, drawn over everything else (an x-ray: the bones through their
// skin): bone i is an arrow along the x axis of its frame B_i, from its joint to the next,
// stopping short of both joints so that each bone reads apart.
#pragma once

#include "draw/view.hpp"
#include "math/blending.hpp"  // slide::Bone

#include <string>
#include <vector>

namespace hg {

struct BoneLook {
  std::string name;  // the bone's name in the JSON: "bone i NAME" and the suffix
  double length;     // from its joint to the next, along the x axis of B_i
  glm::vec3 colour;
};

// One arrow per bone, each a lesson object named "bone i NAME" + suffix.
void draw_bones(View& view, const std::vector<slide::Bone>& bones,
                const std::vector<BoneLook>& looks, const std::string& suffix = "");

}  // namespace hg
