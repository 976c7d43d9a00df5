// shape_bones.cpp: bones drawn as arrows along their frames, over the skin.
#include "draw/shape_bones.hpp"

#include "math/homogeneous.hpp"  // transform_point

namespace hg {

void draw_bones(View& view, const std::vector<slide::Bone>& bones,
                const std::vector<BoneLook>& looks, const std::string& suffix) {
  constexpr double short_of = 0.12;  // how far each arrow stops short of a joint
  for (size_t i = 0; i < bones.size(); ++i)
    view.on_top().arrow("bone " + std::to_string(i) + " " + looks[i].name + suffix,
                        slide::transform_point(bones[i].B, {short_of, 0, 0}),
                        slide::transform_point(bones[i].B, {looks[i].length - short_of, 0, 0}),
                        looks[i].colour);
}

}  // namespace hg
