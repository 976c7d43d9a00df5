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
#include "draw/scene_axes.hpp"         // hg::frame_axes, reference_axes: M's frame, NDC's axes
#include "draw/scene_camera.hpp"       // hg::mesh::camera_body: the camera in world space
#include "draw/scene_clip_volume.hpp"  // hg::clip_pyramid, clip_as_drawn: clip space drawn
#include "draw/scene_dot.hpp"          // hg::dot: the vertex, a small sphere named beside it
#include "draw/scene_mapped.hpp"       // hg::mapped: the cube with each vertex moved by a map
#include "draw/scene_pixel.hpp"        // hg::format_pixel: "(412, 305)"
#include "draw/volume.hpp"             // hg::volume: the camera's view volume from V and P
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
    // Each vertex of the cube to clip space (linear: still a box), and on to NDC, drawn
    // with z along −z as the camera looks (NDC is left-handed).
    const glm::dmat4 PVM = P * V * M;
    auto ndc_as_drawn = [](glm::dvec4 v) { return glm::dvec3(v.x, v.y, -v.z); };
    auto to_clip = [&](glm::dvec3 c) { return hg::clip_as_drawn(PVM * slide::point(c)); };
    auto to_ndc = [&](glm::dvec3 c) {  // each vertex divided by its own w
      return ndc_as_drawn(slide::homogeneous_divide(PVM * slide::point(c)));
    };

    const hg::Mesh& cube = hg::mesh::cube();
    const glm::vec3 accent = hg::color::accent, muted = hg::color::muted;  // p; the volumes
    const glm::dmat4 left_handed = slide::S(1, 1, -1);  // clip space's w and NDC's z, away
    std::vector<hg::View> views = frame.grid(2, 3);

    hg::View& object = views[0];  // object space
    object.heading({"object space: p", "objektumtér: p"});
    object.fit(hg::corners(glm::dvec3(-1.1), glm::dvec3(1.1)),
               {.from = {1.0, 0.75, 1.6}, .fovy_degrees = 30});
    object.axes(1.0);
    object.draw("cube (object space)", cube, glm::dmat4(1.0));
    hg::dot(object, "p (object space)", p, 0.06, accent, "p");

    hg::View& world = views[1];  // world space
    world.heading({"world space: M p", "világtér: M p"});
    std::vector<glm::dvec3> seen = {e + 0.2, e - 0.2, {-0.3, 0, -0.3}, {0.3, 1, 0.3}};
    for (glm::vec3 c : hg::cube_edges(slide::view_volume(V, P))) seen.push_back(c);
    world.fit(seen, {.from = {0.4, 1.0, 0.9}, .fovy_degrees = 30});
    world.ground(3);
    world.axes(0.9);
    world.draw("cube (world space)", cube, M);
    hg::frame_axes(world, M, 0.95);  // the object's frame: M (e_i, 0) at M (0, 0, 0, 1)
    world.draw("camera (world space)", hg::mesh::camera_body(), slide::rigid_inverse(V),
               hg::color::ghost);
    hg::volume(world, V, P, muted);
    world.label(e, {"camera", "kamera"});
    hg::dot(world, "p (world space)", glm::dvec3(p_world), 0.06, accent, "M p");

    hg::View& eye = views[2];  // eye space
    eye.heading({"eye space: V M p", "kameratér: V M p"});
    const std::vector<glm::vec3> eye_volume = hg::cube_edges(slide::inverse(P));
    eye.fit({eye_volume.begin(), eye_volume.end()},
            {.from = {1.6, 0.8, -0.4}, .fovy_degrees = 30});
    eye.axes(0.5);
    eye.draw("cube (eye space)", cube, V * M);
    eye.lines(eye_volume, glm::vec4(muted, 1));
    hg::dot(eye, "p (eye space)", glm::dvec3(p_eye), 0.06, accent);
    const glm::dvec3 depth{0, 0, p_eye.z};  // w = −z_e: the vertex's depth, drawn along −z
    eye.arrow("w = -z_e", {0, 0, 0}, depth, accent);
    eye.lines({glm::vec3(depth), glm::vec3(p_eye)}, glm::vec4(accent, 1));
    eye.label(0.5 * depth, "w = −z", accent);

    hg::View& clip = views[3];  // clip space, (x_c, y_c, w_c)
    clip.heading({"clip space: q = P V M p", "vágótér: q = P V M p"});
    // Framed on the apex, the plane w = 1 and every place the turning cube reaches; the
    // pyramid's edges run on out of the view.
    std::vector<glm::dvec3> clip_seen = {{0, 0, 0.2}, {-1, -1, -1}, {1, 1, -1}};
    for (glm::dvec3 c : hg::corners(glm::dvec3(-0.87), glm::dvec3(0.87)))
      clip_seen.push_back(hg::clip_as_drawn(P * (V * slide::point(t) + slide::direction(c))));
    clip.fit(clip_seen, {.from = {1, 0.45, 0.5}, .fovy_degrees = 25});
    hg::reference_axes(clip, left_handed, 0.7, {"", "", "w"});  // x, y: the apex is busy
    hg::clip_pyramid(clip, 3.2, {N, 1.0}, muted);               // sections: near plane, w = 1
    clip.ghost("plane w = 1", cube, slide::T(0, 0, -1) * slide::S(2, 2, 1e-3));
    clip.draw("cube (clip space)", frame.mesh(hg::mapped(cube, to_clip)), glm::dmat4(1.0));
    clip.arrow("ray q -> q/w", {0, 0, 0}, hg::clip_as_drawn(q), accent);  // the divide's ray
    hg::dot(clip, "p (clip space)", hg::clip_as_drawn(q), 0.08, accent, "q");
    hg::dot(clip, "p/w (clip space)", hg::clip_as_drawn(p_ndc), 0.07, accent, "q / q_w");
    clip.label(hg::clip_as_drawn({-1, 1, 0, 1}), "w = 1");  // a corner of the plane

    hg::View& ndc = views[4];  // normalised device coordinates, seen as the camera sees them
    ndc.heading({"NDC: q / q_w", "normalizált eszköz koordináták"});
    ndc.fit(hg::corners(glm::dvec3(-1.25), glm::dvec3(1.25)),
            {.from = {0.8, 0.7, 1.6}, .fovy_degrees = 30});
    hg::View ndc_over = ndc.on_top();  // the axes over the cube, whose z runs behind it
    hg::reference_axes(ndc_over, left_handed, 1.35, {"x", "y", "z"});
    ndc.lines(hg::cube_edges(glm::dmat4(1.0)), glm::vec4(muted, 1));
    ndc.draw("cube (NDC)", frame.mesh(hg::mapped(cube, to_ndc)), glm::dmat4(1.0));
    hg::dot(ndc, "p (NDC)", ndc_as_drawn(p_ndc), 0.08, accent, "p");

    hg::View& window = views[5];  // window coordinates: the camera's image in its viewport
    window.heading({"window: origin bottom-left", "ablak: origó bal lent"});
    window.through(V, P, aspect);
    window.border(muted);
    window.ground(2);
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
    frame.values({{"p_object", hg::json::vec(p)},
                  {"p_world", hg::json::vec(glm::dvec3(p_world))},
                  {"p_eye", hg::json::vec(glm::dvec3(p_eye))},
                  {"p_clip", hg::json::vec(q)},
                  {"p_ndc", hg::json::vec(glm::dvec3(p_ndc))},
                  {"p_window", hg::json::vec(p_window)},
                  {"viewport", {vp.x, vp.y, vp.width, vp.height}},
                  {"phi", phi / deg},
                  {"o_world", hg::json::vec(o_world)},
                  {"x_world", hg::json::vec(x_world)}});
    frame.note("p = " + hg::format_vector(slide::point(p)));
    frame.note("M p = " + hg::format_vector(p_world));
    frame.note("V M p = " + hg::format_vector(p_eye));
    frame.note("q = P V M p = " + hg::format_vector(q));
    const glm::vec3 flagged = inside ? hg::color::text : hg::color::x;  // red: clipped
    frame.note("q / q_w = " + hg::format_vector(p_ndc), flagged);
    frame.note(hg::Text{"window ", "ablak "} + px + ", z = " + hg::format_entry(p_window.z) +
                   (inside ? hg::Text() : hg::Text{": clipped", ": levágva"}),
               flagged);
    frame.note({"point, w = 1: moves", "pont, w = 1: elmozdul"});
    frame.note("M (0,0,0,1) = " + hg::format_vector(o_world));
    frame.note({"direction, w = 0: only turns", "irány, w = 0: csak fordul"});
    frame.note("M (1,0,0,0) = " + hg::format_vector(x_world));
  });
}
