// The palette every picture shares: calm colours that survive a projector.
// x red, y green, z blue, as the axes are drawn.
#pragma once

#include <glm/glm.hpp>

namespace hg::color {
inline constexpr glm::vec3 white{1.0f};  // the tint for meshes with their own colours
inline constexpr glm::vec3 background{0.965f, 0.960f, 0.945f};
inline constexpr glm::vec3 panel{0.905f, 0.900f, 0.885f};
inline constexpr glm::vec3 text{0.12f, 0.13f, 0.15f};
inline constexpr glm::vec3 muted{0.38f, 0.39f, 0.42f};
inline constexpr glm::vec3 grid{0.80f, 0.80f, 0.78f};
inline constexpr glm::vec3 x{0.84f, 0.23f, 0.20f};
inline constexpr glm::vec3 y{0.25f, 0.62f, 0.26f};
inline constexpr glm::vec3 z{0.22f, 0.42f, 0.80f};
inline constexpr glm::vec3 object{0.33f, 0.55f, 0.78f};
inline constexpr glm::vec3 accent{0.93f, 0.58f, 0.20f};
inline constexpr glm::vec3 ghost{0.55f, 0.56f, 0.60f};
}  // namespace hg::color
