// Uploads: a mesh carries its GPU copy, so a change must reach the GPU without the
// renderer hashing vertices, and a mesh that outlives its renderer and context (as the
// stock meshes, function-local statics, do) must be uploaded afresh by the next one.
#include "draw/meshes.hpp"
#include "draw/renderer.hpp"
#include "gl/context.hpp"
#include "gl/offscreen.hpp"

#include <doctest/doctest.h>

namespace {

// The red of the centre pixel with `mesh` drawn black at the origin, seen from +z.
float centre_red(hg::Renderer& renderer, const hg::Mesh& mesh) {
  hg::Offscreen target(32, 32, 0);
  target.bind();
  renderer.clear();
  const hg::Camera camera = hg::look_at({0, 0, 5}, {0, 0, 0}, {0, 0, 32, 32});
  renderer.draw(mesh, glm::dmat4(1.0), camera, {0, 0, 0, 1});
  return target.read_rgb().at(16, 16)[0] / 255.0f;
}

}  // namespace

TEST_CASE("uploads: a mesh changed after its first draw is drawn as changed") {
  hg::GLContext context;
  hg::Renderer renderer;
  hg::Mesh mesh;
  mesh.add_box({3, 0, 0}, glm::vec3(0.5f), glm::vec3(1.0f));  // outside the view (±1.4)
  mesh.finish();
  CHECK(centre_red(renderer, mesh) > 0.9f);                   // the background, 0.965
  mesh.add_box({0, 0, 0}, glm::vec3(0.5f), glm::vec3(1.0f));  // now over the centre
  mesh.finish();
  CHECK(centre_red(renderer, mesh) < 0.1f);  // black: the tint is 0
}

TEST_CASE("uploads: a stock mesh drawn in a second context is uploaded there anew") {
  for (int run = 0; run < 2; ++run) {  // the first context's names are gone in the second
    hg::GLContext context;
    hg::Renderer renderer;
    CHECK(centre_red(renderer, hg::mesh::cube()) < 0.1f);
  }
}
