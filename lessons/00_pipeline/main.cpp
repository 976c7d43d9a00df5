// 00 Transzformációs csővezeték, homogén koordináták (Transform pipeline, homogeneous
//    coordinates)
//
// Slide: a vertex p = (x, y, z, 1) in object space (a direction: (x, y, z, 0)) goes
//   world:  M p            modellező transzformáció (M = T(t) Ry(φ) here)
//   eye:    V M p          nézeti transzformáció, V = R T(−e): "eltolás és elforgatás"
//   clip:   q = P V M p    vetület, q = (q_x, q_y, q_z, q_w), q_w ≠ 0 and ≠ 1
//   NDC:    q / q_w = (q_x/q_w, q_y/q_w, q_z/q_w, 1)   homogén (perspektív) osztás
//   window: x_w = x + (x_ndc + 1) w/2,  y_w = y + (y_ndc + 1) h/2,
//           z_w = (z_ndc + 1)/2       nézeti ablak, mélység-távolság (depth range [0, 1])
// Errata 4 and 5: P = −P_p, the slide's P_p with signed planes n = −N, f = −F negated: its
// last row (0, 0, −1, 0) gives w = −z_e > 0 in front of the camera; the printed one clips.
// The picture: p (orange) in six views, in the pipeline's order: the cube in object space;
// placed by M in the world, its frame M (e_i, 0) at M (0, 0, 0, 1) = t (directions turn,
// points move), the camera and its view volume; eye space, w = −z_e; clip space drawn as
// (x_c, y_c, w_c): P is linear, so the cube is still a box, the volume is the pyramid
// |x|, |y| ≤ w, and the divide slides q along its ray onto w = 1; NDC, the cube [−1, 1]³
// (left-handed); the camera's image in its viewport. Animation: φ from 30° to 390°.
// Left out on purpose: clipping itself (only flagged), the rasteriser, deriving P (07).
#include "draw/scene_axes.hpp"         // hg::frame_axes: M's frame in the world
#include "draw/scene_clip_volume.hpp"  // hg::clip_volume, in_clip_space: clip space, NDC
#include "draw/scene_dot.hpp"          // hg::dot: the vertex, a small sphere named beside it
#include "draw/space_cell.hpp"         // hg::space_cell, camera_cell: a space in its cell
#include "draw/volume.hpp"             // hg::volume, camera_in_world: view volumes
#include "lesson/lesson.hpp"           // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"  // slide::point, direction, homogeneous_divide, P_p, viewport, T, Ry

#include <cmath>
#include <numbers>

constexpr double deg = std::numbers::pi / 180;  // degrees → radians

int main(int argc, char** argv) {
  glm::dvec3 p{0.5, 0.5, 0.5};  // the vertex followed, object space: a corner of the cube
  hg::Lesson lesson(
      {.id = "00_pipeline",
       .title = {"Transform pipeline", "Transzformációs csővezeték"},
       .formula = {"q = P V M p,   p_ndc = q / q_w,   p_window = viewport(p_ndc)",
                   "q = P V M p,   homogén osztás: q / q_w,   nézeti ablak: ablak koordináták"},
       .summary = {"one vertex from object space to window coordinates",
                   "egy vertex az objektumtérből az ablakkoordinátákig"}});
  lesson.option("--point", "X,Y,Z", "the vertex p in object space", p, {-1, 1});

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    // M: object → world. The animation turns the model once about y.
    const double phi = (30 + 360 * frame.progress) * deg;
    const glm::dvec3 t{1.4, 0.5, -1.2};                 // the cube stands on the ground
    const glm::dmat4 M = slide::T(t) * slide::Ry(phi);  // POI slide: modellező transzformáció
    // V: world → eye, "eltolás és elforgatás": the camera at e to the origin, then its axes
    // (right, up, back: it looks down −z) onto x, y, z: they are the rows of R.
    const glm::dvec3 e{2.8, 1.6, 0.8}, centre{1.4, 0.45, -1.2};
    const glm::dvec3 back = glm::normalize(e - centre);
    const glm::dvec3 right = glm::normalize(glm::cross({0, 1, 0}, back)),
                     up = glm::cross(back, right);
    const glm::dmat4 R = slide::from_rows({{{right.x, right.y, right.z, 0},  //
                                            {up.x, up.y, up.z, 0},
                                            {back.x, back.y, back.z, 0},
                                            {0, 0, 0, 1}}});
    const glm::dmat4 V = R * slide::T(-e);  // POI slide: nézeti transzformáció
    // P: eye → clip, the frustum of fovy 40°, aspect 4:3, N = 0.6, F = 4.2 (errata 4, 5).
    const double N = 0.6, F = 4.2, aspect = 4.0 / 3.0;
    const slide::Frustum fr = slide::frustum_from_fovy(40 * deg, aspect, N);
    const glm::dmat4 P = slide::minus_P_p(fr.l, fr.r, fr.b, fr.t, -N, -F);  // POI slide: P_p

    // The vertex through the pipeline, step by step.
    const glm::dvec4 p_world = M * slide::point(p);  // POI slide: (x, y, z, 1)
    const glm::dvec4 p_eye = V * p_world;
    const glm::dvec4 q = P * p_eye;                         // clip: q_w = −z_e
    const glm::dvec4 p_ndc = slide::homogeneous_divide(q);  // POI slide: q / q_w
    // The same M on a point and on a direction: the origin moves, the x axis only turns.
    const glm::dvec4 o_world = M * slide::point({0, 0, 0});
    const glm::dvec4 x_world = M * slide::direction({1, 0, 0});  // POI slide: w = 0
    const bool inside =
        std::abs(p_ndc.x) <= 1 && std::abs(p_ndc.y) <= 1 && std::abs(p_ndc.z) <= 1;

    const hg::Mesh& cube = hg::mesh::cube();
    const glm::vec3 accent = hg::color::accent, muted = hg::color::muted;  // p; the volumes
    auto [object, world, eye, clip, ndc, window] = frame.grid<2, 3>();

    hg::space_cell(object, {"object space: p", "objektumtér: p"}, hg::corners(1.1),
                   {.from = {1.0, 0.75, 1.6}, .axes = 1.0});
    object.draw("cube (object space)", cube);
    hg::dot(object, "p (object space)", p, 0.06, accent, "p");

    hg::space_cell(world, {"world space: M p", "világtér: M p"},
                   hg::volume_framing(V, P, {e + 0.2, e - 0.2}),  // and the camera's body
                   {.from = {0.4, 1.0, 0.9}, .ground = 3, .axes = 0.9});
    world.draw("cube (world space)", cube, M);
    hg::frame_axes(world, M, 0.95);  // the object's frame: M (e_i, 0) at M (0, 0, 0, 1)
    hg::camera_in_world(world, "camera (world space)", V, P, muted, {"camera", "kamera"});
    hg::dot(world, "p (world space)", glm::dvec3(p_world), 0.06, accent, "M p");

    const glm::dmat4 I(1.0);  // eye space is the camera's own: its V is I
    hg::space_cell(eye, {"eye space: V M p", "kameratér: V M p"}, hg::volume_framing(I, P),
                   {.from = {1.6, 0.8, -0.4}, .axes = 0.5});
    eye.draw("cube (eye space)", cube, V * M);
    hg::volume(eye, I, P, muted);
    hg::dot(eye, "p (eye space)", glm::dvec3(p_eye), 0.06, accent);
    hg::w_in_eye_space(eye, glm::dvec3(p_eye), accent);  // w = −z_e, the vertex's depth

    // Clip space, (x_c, y_c, w_c): framed on the apex, the plane w = 1 and every place the
    // turning cube reaches (0.87 ≈ √3/2 about t); the pyramid's edges run on out of the view.
    hg::space_cell(clip, {"clip space: q = P V M p", "vágótér: q = P V M p"},
                   hg::clip_framing(P, V, t, 0.87),
                   {.from = {1, 0.45, 0.5}, .fovy_degrees = 25});
    hg::clip_volume(clip, N, muted);  // the pyramid, its sections w = N and w = 1
    clip.draw("cube (clip space)", frame.mesh(hg::in_clip_space(cube, P * V * M)));
    hg::divide_ray(clip, q, accent);  // q slides along its ray onto w = 1: q / q_w
    clip.label(hg::clip_as_drawn({-1, 1, 0, 1}), "w = 1");  // a corner of the plane

    // Normalised device coordinates, seen as the camera sees them.
    hg::space_cell(ndc, {"NDC: q / q_w", "normalizált eszköz koordináták"}, hg::corners(1.25),
                   {.from = {0.8, 0.7, 1.6}});
    hg::ndc_volume(ndc, muted);  // the cube [−1, 1]³, its axes over the cube drawn in it
    ndc.draw("cube (NDC)", frame.mesh(hg::in_ndc(cube, P * V * M)));
    hg::dot(ndc, "p (NDC)", hg::ndc_as_drawn(p_ndc), 0.08, accent, "p");

    hg::camera_cell(window, {"window: origin bottom-left", "ablak: origó bal lent"}, V, P,
                    aspect, muted, 2);  // window coordinates: the camera's image, its viewport
    window.draw("cube (window)", cube, M);
    const hg::Viewport& vp = window.camera.viewport;
    const glm::dvec3 p_window = slide::ndc_to_window(glm::dvec3(p_ndc), vp.x, vp.y, vp.width,
                                                     vp.height);  // POI slide: nézeti ablak
    const std::string px = hg::format_pixel(glm::dvec2(p_window));
    hg::dot(window, "p (window)", glm::dvec3(p_world), 0.035, accent, px);

    // The panel: M and P (V in the JSON), then p at every stage.
    const std::string phi_shown = hg::format_degrees(std::fmod(phi, 2 * std::numbers::pi), 0);
    frame.matrix("M", {"M = T(t) Ry(φ),  φ = " + phi_shown + ":"}, M);
    frame.value("V", hg::json::rows(V));
    frame.matrix(
        "P", {"P = −P_p, n = −N, f = −F (erratum 4):", "P = −P_p, n = −N, f = −F (4. hiba):"},
        P);
    frame.point("p_object", "p = ", p);
    frame.point("p_world", "M p = ", glm::dvec3(p_world));
    frame.point("p_eye", "V M p = ", glm::dvec3(p_eye));
    frame.vector("p_clip", "q = P V M p = ", q);
    const glm::vec3 flagged = inside ? hg::color::text : hg::color::x;  // red: clipped
    frame.point("p_ndc", "q / q_w = ", glm::dvec3(p_ndc), flagged);
    frame.note(hg::Text{"window ", "ablak "} + px + ", z = " + hg::format_entry(p_window.z) +
                   (inside ? hg::Text() : hg::Text{": clipped", ": levágva"}),
               flagged);
    frame.value("p_window", hg::json::vec(p_window));
    frame.values({{"viewport", {vp.x, vp.y, vp.width, vp.height}}, {"phi", phi / deg}});
    frame.note({"point, w = 1: moves", "pont, w = 1: elmozdul"});
    frame.vector("o_world", "M (0,0,0,1) = ", o_world);
    frame.note({"direction, w = 0: only turns", "irány, w = 0: csak fordul"});
    frame.vector("x_world", "M (1,0,0,0) = ", x_world);
  });
}
