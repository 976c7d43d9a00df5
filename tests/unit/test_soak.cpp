// Soak: what a long run repeats (contexts made and destroyed, frames with meshes of their
// own) must not pile up GL objects or memory.
#include "draw/meshes.hpp"
#include "draw/renderer.hpp"
#include "gl/context.hpp"
#include "gl/gl.hpp"
#include "gl/offscreen.hpp"

#include <doctest/doctest.h>

#include <deque>
#include <fstream>

namespace {

// Resident memory of this process, kB (/proc/self/statm counts pages).
long resident_kb() {
  long pages = 0, resident = 0;
  std::ifstream("/proc/self/statm") >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// Buffer objects alive in the current context among the first `names` names.
int live_buffers(unsigned names = 4096) {
  int count = 0;
  for (GLuint name = 1; name <= names; ++name) count += glIsBuffer(name) ? 1 : 0;
  return count;
}

// A mesh of its own for frame k, as a lesson builds a growing path or a bent skin: its
// size changes with k. Its GPU copy must go with it when the frame ends.
hg::Mesh frame_mesh(int k) {
  hg::Mesh mesh;
  for (int i = 0; i <= k % 17; ++i)
    mesh.add_box({float(i), 0, 0}, {0.4f, 0.4f, 0.4f}, {0.5f, 0.5f, 0.5f});
  mesh.finish();
  return mesh;
}

}  // namespace

TEST_CASE("soak: 300 frames that each draw meshes of their own leave no GL buffer behind") {
  hg::GLContext context;
  hg::Offscreen target(64, 36, 0);
  hg::Renderer renderer;
  const hg::Camera camera = hg::look_at({5, 4, 7}, {0, 0, 0}, {0, 0, 64, 36});
  int after_first = 0;
  for (int k = 0; k < 300; ++k) {
    std::deque<hg::Mesh> meshes;  // a Frame's own meshes live as long as the frame
    meshes.push_back(frame_mesh(k));
    meshes.push_back(frame_mesh(k + 5));
    target.bind();
    for (const hg::Mesh& mesh : meshes)
      renderer.draw(mesh, glm::dmat4(1.0), camera, {1, 1, 1, 1});
    renderer.draw(hg::mesh::cube(), glm::dmat4(1.0), camera, {1, 1, 1, 1});
    target.read_rgb();
    if (k == 0) after_first = live_buffers();
  }
  CHECK(live_buffers() <= after_first);
}

TEST_CASE("soak: 40 contexts made and destroyed keep resident memory flat") {
  const auto cycle = [] {
    hg::GLContext context;
    hg::Offscreen target(64, 36, 0);
    hg::Renderer renderer;
    target.bind();
    renderer.draw(hg::mesh::cube(), glm::dmat4(1.0), hg::look_at({5, 4, 7}, {}, {0, 0, 64, 36}),
                  {1, 1, 1, 1});
    target.read_rgb();
  };
  for (int i = 0; i < 5; ++i) cycle();  // the driver's one-time set-up is done by now
  const long before = resident_kb();
  for (int i = 0; i < 35; ++i) cycle();
  const long growth = resident_kb() - before;
  INFO("resident memory grew by " << growth << " kB over 35 contexts");
  CHECK(growth < 8 * 1024);  // a leaked context (its llvmpipe state) is megabytes
}
