// meshes.cpp: the stock meshes: cube, arrow, airplane, sphere, built once.
#include "draw/meshes.hpp"

#include "draw/palette.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace hg::mesh {

const Mesh& cube() {
  static const Mesh m = [] {
    Mesh cube;
    cube.add_box({0, 0, 0}, glm::vec3(0.5f), glm::vec3(1.0f));
    cube.finish();
    return cube;
  }();
  return m;
}

const Mesh& arrow() {
  static const Mesh m = [] {
    Mesh arrow;
    arrow.add_tube(0.0f, 0.78f, 0.035f, 0.035f, glm::vec3(1.0f), 16);
    arrow.add_tube(0.78f, 1.0f, 0.085f, 0.0f, glm::vec3(1.0f), 24);
    arrow.finish();
    return arrow;
  }();
  return m;
}

const Mesh& airplane() {
  static const Mesh m = [] {
    const glm::vec3 body{0.33f, 0.55f, 0.78f}, wing{0.92f, 0.92f, 0.90f};
    // The fin slate, not orange: the accent draws the ways the airplane goes beside it.
    const glm::vec3 fin{0.30f, 0.34f, 0.42f}, nose{0.84f, 0.23f, 0.20f};
    Mesh plane;
    plane.add_box({0, 0, 0.05f}, {0.14f, 0.14f, 0.75f}, body);       // fuselage along z
    plane.add_box({0, 0, -0.82f}, {0.09f, 0.09f, 0.08f}, nose);      // red nose at -z
    plane.add_box({0, 0.0f, -0.05f}, {0.95f, 0.035f, 0.22f}, wing);  // wings along x
    plane.add_box({0, 0.0f, 0.68f}, {0.38f, 0.03f, 0.11f}, wing);    // tail plane
    plane.add_box({0, 0.30f, 0.70f}, {0.03f, 0.18f, 0.11f}, fin);    // fin up +y
    plane.finish();
    return plane;
  }();
  return m;
}

const Mesh& sphere() {
  static const Mesh m = [] {
    Mesh s;
    const int rings = 24, segments = 48;
    auto point = [&](int i, int j) {
      const double theta = glm::pi<double>() * i / rings,
                   phi = 2 * glm::pi<double>() * j / segments;
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      return Vertex{p, p, glm::vec3(1.0f)};
    };
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < segments; ++j) {
        if (i > 0) s.add_triangle(point(i, j), point(i + 1, j), point(i, j + 1));
        if (i < rings - 1)
          s.add_triangle(point(i, j + 1), point(i + 1, j), point(i + 1, j + 1));
      }
    s.finish();
    return s;
  }();
  return m;
}

}  // namespace hg::mesh
