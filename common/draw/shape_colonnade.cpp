// shape_colonnade.cpp: two rows of columns on a floor, and a camera to look down them.
#include "draw/shape_colonnade.hpp"

#include "math/slides.hpp"  // rigid_inverse, Rx

#include <numbers>

namespace hg {

namespace mesh {

const Mesh& colonnade() {
  static const Mesh built = [] {
    Mesh m;
    for (float x : {-1.4f, 1.4f})
      for (float k : {0.0f, 1.0f, 2.0f, 3.0f, 4.0f})
        m.add_box({x, 0.5f, -1.6f - 2.2f * k}, {0.25f, 0.5f, 0.25f}, glm::vec3(1));
    m.finish();
    return m;
  }();
  return built;
}

const Mesh& colonnade_floor() {
  static const Mesh built = [] {
    Mesh m;
    m.add_box({0, -0.03f, -6.0f}, {2.1f, 0.03f, 5.4f}, glm::vec3(1));
    m.finish();
    return m;
  }();
  return built;
}

}  // namespace mesh

namespace {

// A box body and its lens along +y: turned by Rx(−π/2) when drawn, to look down −z.
const Mesh& outside_camera() {
  static const Mesh built = [] {
    Mesh m;
    m.add_box({0, -0.5f, 0}, {0.5f, 0.6f, 0.36f}, glm::vec3(1));
    m.add_tube(0.1f, 0.9f, 0.16f, 0.4f, glm::vec3(1));
    m.finish();
    return m;
  }();
  return built;
}

}  // namespace

void colonnade(View& view, const std::string& which) {
  view.draw("columns" + which, mesh::colonnade(), glm::dmat4(1.0));
  view.draw("floor" + which, mesh::colonnade_floor(), glm::dmat4(1.0), {0.80f, 0.80f, 0.78f});
}

void camera_from_outside(View& view, const std::string& name, const glm::dmat4& V,
                         glm::vec3 colour) {
  view.draw(name, outside_camera(), slide::rigid_inverse(V) * slide::Rx(-std::numbers::pi / 2),
            colour);
}

}  // namespace hg
