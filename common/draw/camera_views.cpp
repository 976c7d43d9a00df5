// camera_views.cpp: cameras from outside on the top row, through them on the bottom row;
// a stereo pair so shown.
#include "draw/camera_views.hpp"

#include "draw/scene_rectangle.hpp"  // rectangle: the screen a stereo pair shares
#include "draw/shape_colonnade.hpp"  // camera_from_outside
#include "draw/volume.hpp"           // volume, volume_labels
#include "math/slides.hpp"           // view_volume, rigid_inverse, transform_direction

#include <algorithm>
#include <cmath>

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

ShownCamera stereo_eye(int side, const glm::dmat4& V_e, const glm::dmat4& P_e) {
  const bool left = side < 0;
  return {left ? "left eye" : "right eye",
          V_e,
          P_e,
          left ? color::x : color::z,
          Text("stereo: two asymmetric frusta", "sztereó: két aszimmetrikus csonka gúla"),
          left ? Text("left eye (grey: the right eye's)", "bal szem (szürke: a jobb szemé)")
               : Text("right eye (grey: the left eye's)", "jobb szem (szürke: a bal szemé)")};
}

CameraViews stereo_views(View& frame, const std::vector<ShownCamera>& eyes,
                         const SharedScreen& screen, const CameraShow& how,
                         const std::function<void(View&, const std::string&)>& scene,
                         const std::string& name, const Mesh& mesh) {
  const glm::dmat4 V_inv = slide::rigid_inverse(screen.V);
  CameraShow above = how;  // down the eyes' up, their left up in the image
  above.seen = {.from = slide::transform_direction(V_inv, {0, 1, 0}),
                .up = slide::transform_direction(V_inv, {-1, 0, 0}),
                .fovy_degrees = how.seen.fovy_degrees};
  above.together = "stereo";
  CameraViews views = outside_and_through(frame, eyes, above, scene);
  const double h = screen.D * std::tan(screen.phi / 2), a = screen.aspect * h;
  rectangle(views.outside[0], V_inv, -a, a, -h, h, -screen.D, color::accent,
            {"shared screen", "közös ernyő"});
  parallax(views, eyes, how.aspect, name, mesh);
  return views;
}

}  // namespace hg
