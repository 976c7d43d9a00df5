// The stock meshes: the airplane's own colours keep clear of the accent orange, which draws
// the way a point goes (02's arc of φ, 05's and 12's nose paths) beside it.
#include "draw/meshes.hpp"
#include "draw/palette.hpp"

#include <doctest/doctest.h>

#include <algorithm>

TEST_CASE("meshes: no part of the airplane is near the accent orange of its paths") {
  // 0.25: the distance (RGB in [0, 1]) below which the shaded fin read as the arc's orange.
  float nearest = 1e9f;
  for (const hg::Vertex& v : hg::mesh::airplane().vertices)
    nearest = std::min(nearest, glm::distance(v.color, hg::color::accent));
  CHECK(nearest > 0.25f);
}
