// scene_camera.cpp: the camera body a view volume hangs from.
#include "draw/scene_camera.hpp"

namespace hg::mesh {

const Mesh& camera_body() {
  static const Mesh body = [] {
    Mesh m;
    m.add_box({0, 0, 0.1f}, {0.09f, 0.08f, 0.1f}, glm::vec3(1));
    m.add_box({0, 0, -0.04f}, {0.045f, 0.045f, 0.04f}, glm::vec3(0.7f));
    m.finish();
    return m;
  }();
  return body;
}

}  // namespace hg::mesh
