// camera_views.cpp: cameras from outside on the top row, through them on the bottom row.
#include "draw/camera_views.hpp"

#include "draw/shape_colonnade.hpp"  // camera_from_outside
#include "draw/volume.hpp"           // volume, volume_labels
#include "math/slides.hpp"           // view_volume

#include <algorithm>

namespace hg {

CameraViews outside_and_through(View& frame, const std::vector<ShownCamera>& cameras,
                                const CameraShow& how,
                                const std::function<void(View&, const std::string&)>& scene) {
  const bool together = !how.together.empty();
  auto rows = frame.rows(2);
  CameraViews views{rows[0].columns(together ? 1 : int(cameras.size())),
                    rows[1].columns(int(cameras.size()))};
  std::vector<glm::dvec3> framing;  // one for every view from outside
  for (const ShownCamera& c : cameras) {
    for (glm::vec3 e : cube_edges(slide::view_volume(c.V, c.P))) framing.push_back(e);
    framing.insert(framing.end(), how.around.begin(), how.around.end());
  }
  for (size_t i = 0; i < cameras.size(); ++i) {
    const ShownCamera& c = cameras[i];
    View& out = views.outside[std::min(i, views.outside.size() - 1)];
    const std::string outside = " (" + (together ? how.together : c.name) + ", outside)";
    if (i < views.outside.size()) {  // the first camera drawn in this view
      out.fit(framing, how.seen);
      out.heading(c.outside);
      scene(out, outside);
      volume_labels(out, c.V, c.P);
    }
    camera_from_outside(out, "camera: " + c.name + outside, c.V, c.colour * 0.8f);
    volume(out, c.V, c.P, c.colour, c.name + outside);

    View& in = views.through[i];
    in.through(c.V, c.P, how.aspect);
    in.heading(c.through);
    scene(in, " (" + c.name + ", camera)");
    in.border(c.colour);
  }
  return views;
}

void parallax(CameraViews& views, const std::vector<ShownCamera>& cameras, double aspect,
              const std::string& name, const Mesh& mesh) {
  for (size_t i = 0; i < cameras.size(); ++i)
    for (size_t j = 0; j < cameras.size(); ++j) {
      if (j == i) continue;
      View over = views.through[i].on_top();
      over.through(cameras[j].V, cameras[j].P, aspect);
      over.ghost(name + " (" + cameras[j].name + ", over " + cameras[i].name + ")", mesh,
                 glm::dmat4(1.0));
    }
}

}  // namespace hg
