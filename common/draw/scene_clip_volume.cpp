// scene_clip_volume.cpp: clip space and NDC as drawn, their view volumes, the steps between.
#include "draw/scene_clip_volume.hpp"

#include "draw/meshes.hpp"           // mesh::cube
#include "draw/scene_axes.hpp"       // reference_axes
#include "draw/scene_dot.hpp"        // dot
#include "draw/scene_mapped.hpp"     // mapped
#include "draw/scene_rectangle.hpp"  // rectangle_edges
#include "math/slides.hpp"           // point, direction, homogeneous_divide, S

namespace hg {

namespace {

// ndc_as_drawn as a matrix, S(1, 1, −1): the axes of either space, drawn as its points are.
const glm::dmat4 left_handed = slide::S(1, 1, -1);

}  // namespace

glm::dvec3 ndc_as_drawn(const glm::dvec4& p) { return {p.x, p.y, -p.z}; }

glm::dvec3 clip_as_drawn(const glm::dvec4& q) { return ndc_as_drawn({q.x, q.y, q.w, 1}); }

Mesh in_clip_space(const Mesh& mesh, const glm::dmat4& PVM) {
  return mapped(mesh, [&](glm::dvec3 c) { return clip_as_drawn(PVM * slide::point(c)); });
}

Mesh in_ndc(const Mesh& mesh, const glm::dmat4& PVM) {
  return mapped(mesh, [&](glm::dvec3 c) {
    return ndc_as_drawn(slide::homogeneous_divide(PVM * slide::point(c)));
  });
}

std::vector<glm::dvec3> clip_framing(const glm::dmat4& P, const glm::dmat4& V, glm::dvec3 at,
                                     double reach) {
  std::vector<glm::dvec3> seen = {{0, 0, 0.2}, {-1, -1, -1}, {1, 1, -1}};
  for (glm::dvec3 c : corners(reach))
    seen.push_back(clip_as_drawn(P * (V * slide::point(at) + slide::direction(c))));
  return seen;
}

void w_in_eye_space(View& eye, glm::dvec3 p_eye, glm::vec3 colour) {
  const glm::dvec3 depth{0, 0, p_eye.z};  // w = −z_e: the point's depth, drawn along −z
  eye.arrow("w = -z_e", {0, 0, 0}, depth, colour);
  eye.lines({glm::vec3(depth), glm::vec3(p_eye)}, glm::vec4(colour, 1));
  eye.label(0.5 * depth, "w = −z", colour);
}

void divide_ray(View& clip, const glm::dvec4& q, glm::vec3 colour) {
  clip.arrow("ray q -> q/w", {0, 0, 0}, clip_as_drawn(q), colour);
  dot(clip, "p (clip space)", clip_as_drawn(q), 0.08, colour, "q");
  dot(clip, "p/w (clip space)", clip_as_drawn(slide::homogeneous_divide(q)), 0.07, colour,
      "q / q_w");
}

void clip_volume(View& clip, double N, glm::vec3 colour) {
  reference_axes(clip, left_handed, 0.7, {"", "", "w"});  // x, y: the apex is busy
  const double reach = 3.2;                               // past the view's edges
  std::vector<glm::vec3> lines;
  for (glm::dvec2 c : {glm::dvec2(-1, -1), {1, -1}, {1, 1}, {-1, 1}})
    lines.insert(lines.end(), {{0, 0, 0}, glm::vec3(clip_as_drawn({c * reach, 0, reach}))});
  for (double w : {N, 1.0})
    for (glm::vec3 c : rectangle_edges(glm::dmat4(1.0), -w, w, -w, w, -w)) lines.push_back(c);
  clip.lines(lines, glm::vec4(colour, 1));
  clip.ghost("plane w = 1", mesh::cube(), slide::T(0, 0, -1) * slide::S(2, 2, 1e-3));
}

void ndc_volume(View& ndc, glm::vec3 colour) {
  View over = ndc.on_top();
  reference_axes(over, left_handed, 1.35, {"x", "y", "z"});
  ndc.lines(cube_edges(glm::dmat4(1.0)), glm::vec4(colour, 1));
}

}  // namespace hg
