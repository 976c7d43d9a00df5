// What the math tests share: the tolerance of exact identities, random inputs, close().
#pragma once

#include "../support/close.hpp"
#include "math/slides.hpp"

#include <numbers>
#include <random>

namespace slide::test {

constexpr double pi = std::numbers::pi;
constexpr double exact = 1e-12;  // identities that hold exactly, up to double rounding

// A random unit quaternion: a random axis and an angle in (−π, π).
inline Quat random_unit(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const vec3 axis{U(rng), U(rng), U(rng)};
  const double angle = pi * U(rng);
  return quat_from_axis_angle(axis, angle);
}

}  // namespace slide::test
