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
// The picture: six views of the one vertex p (orange), in the pipeline's order. Object
// space: the cube and its own axes. World space: the cube placed by M, its frame's axes
// M (e_i, 0) (directions: turned, not moved) at M (0, 0, 0, 1) = t (a point: moved), the
// camera and its view volume. Eye space: the same with the camera at the origin looking
// down −z; the orange segment is w = −z_e. Clip space, drawn as (x_c, y_c, w_c) with w_c
// along −z and z_c left out: P is linear, so the cube is still a box; the view volume is
// the pyramid |x|, |y| ≤ w; the divide slides q along its ray from the origin onto the
// plane w = 1. NDC: the cube [−1, 1]³, the box now in perspective (every vertex divided
// by its own w), seen as the camera sees it (NDC, normalizált eszköz koordináták, is
// left-handed: z grows away from the camera). Window: the camera's image in its
// viewport; p_window is where p is drawn there.
// Animation: the model turns once about y (φ from 30° to 390°): in object space p stays
// put, in every other space it moves, and its w grows and shrinks with the distance.
// Left out on purpose: clipping itself (a vertex outside the volume is only flagged), the
// rasteriser, and the derivation of P (lesson 07).
// Errata: P is the slide's frustum matrix P_p with signed planes n = −N, f = −F and last
// row (0, 0, −1, 0) (errata 4 and 5): w = −z_e > 0 in front of the camera; the printed
// last row (0, 0, 1, 0) gives w < 0 and every vertex clipped.
#include "lesson/lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "math/slides.hpp"  // slide::point, direction, homogeneous_divide, P_p, viewport, T, Ry

#include <cmath>
#include <cstdio>  // std::snprintf: the pixel label
#include <numbers>

namespace {

constexpr double deg = std::numbers::pi / 180;  // degrees → radians

// The camera's body, its lens towards −z (eye space: it looks down −z).
const hg::Mesh& camera_body() {
  static const hg::Mesh body = [] {
    hg::Mesh m;
    m.add_box({0, 0, 0.1f}, {0.09f, 0.08f, 0.1f}, glm::vec3(1));
    m.add_box({0, 0, -0.04f}, {0.045f, 0.045f, 0.04f}, glm::vec3(0.7f));
    m.finish();
    return m;
  }();
  return body;
}

// A mesh with every vertex moved by `map` (faces stay flat: `map` is projective).
template <class Map>
hg::Mesh mapped(const hg::Mesh& mesh, Map map) {
  hg::Mesh out;
  for (size_t i = 0; i + 2 < mesh.vertices.size(); i += 3) {
    hg::Vertex v[3] = {mesh.vertices[i], mesh.vertices[i + 1], mesh.vertices[i + 2]};
    for (hg::Vertex& x : v) x.position = glm::vec3(map(glm::dvec3(x.position))), x.normal = {};
    out.add_triangle(v[0], v[1], v[2]);  // normals from the winding
  }
  out.finish();
  return out;
}

// Clip space drawn as (x_c, y_c, w_c), and NDC as (x, y, z), with w_c and z_ndc along −z:
// away from the viewer, as the camera looks (NDC is left-handed).
glm::dvec3 shown(const glm::dvec4& q) { return {q.x, q.y, -q.w}; }
glm::dvec3 shown_ndc(const glm::dvec3& p) { return {p.x, p.y, -p.z}; }

// A space's frame: three axes of `length`, the third along −z; `names` as many of x, y,
// third as are labelled, from the third back (clip space names only w: its apex is busy).
void frame_axes(hg::View& view, double length, const char* third, int names = 3) {
  if (view.plain()) return;  // like View::axes
  const glm::dvec3 tips[3] = {{length, 0, 0}, {0, length, 0}, {0, 0, -length}};
  const glm::vec3 colours[3] = {hg::color::x, hg::color::y, hg::color::z};
  const char* name[3] = {"x", "y", third};
  for (int i = 0; i < 3; ++i) {
    view.arrow("", {0, 0, 0}, tips[i], colours[i]);
    if (i >= 3 - names) view.label(tips[i], name[i], colours[i]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  glm::dvec3 p{0.5, 0.5, 0.5};  // the vertex followed, object space: a corner of the cube

  hg::Lesson lesson(
      {.id = "00_pipeline",
       .title = {"Transform pipeline", "Transzformációs csővezeték"},
       .formula = {"q = P V M p,   p_ndc = q / q_w,   p_window = viewport(p_ndc)"},
       .summary = "one vertex from object space to window coordinates"});
  lesson.option("--point", "X,Y,Z", "the vertex p in object space", p, {-1, 1});

  return lesson.run(argc, argv, [&](hg::Frame& frame) {
    // M: object → world. The animation turns the model once about y.
    const double phi = (30 + 360 * frame.progress) * deg;
    const glm::dvec3 t{1.4, 0.5, -1.2};                 // the cube stands on the ground
    const glm::dmat4 M = slide::T(t) * slide::Ry(phi);  // POI slide: modellező transzformáció
    // V: world → eye, "eltolás és elforgatás": the camera at e to the origin, then its
    // axes u, v, w (w pointing back, the camera looks down −z) onto x, y, z (rows of R).
    const glm::dvec3 e{2.8, 1.6, 0.8}, centre{1.4, 0.45, -1.2};
    const glm::dvec3 w = glm::normalize(e - centre),
                     u = glm::normalize(glm::cross({0, 1, 0}, w));
    const glm::dvec3 v = glm::cross(w, u);
    const glm::dmat4 R = slide::from_rows({{{u.x, u.y, u.z, 0},  //
                                            {v.x, v.y, v.z, 0},
                                            {w.x, w.y, w.z, 0},
                                            {0, 0, 0, 1}}});
    const glm::dmat4 V = R * slide::T(-e);  // POI slide: nézeti transzformáció
    // P: eye → clip, the frustum of fovy 40°, aspect 4:3, N = 0.6, F = 4.2 (errata 4, 5).
    const double N = 0.6, F = 4.2, aspect = 4.0 / 3.0;
    const slide::Frustum fr = slide::frustum_from_fovy(40 * deg, aspect, N);
    const glm::dmat4 P = slide::P_p(fr.l, fr.r, fr.b, fr.t, -N, -F);  // POI slide: P_p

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

    const glm::dmat4 to_eye = slide::inverse(P);                   // NDC → eye: the volume
    const glm::dmat4 to_world = slide::rigid_inverse(V) * to_eye;  // NDC → world
    const hg::Mesh& cube = hg::mesh::cube();
    auto marker = [](glm::dvec3 at, double r) { return slide::T(at) * slide::S(r, r, r); };
    const glm::vec4 volume(hg::color::muted, 1);

    std::vector<hg::View> views = frame.grid(2, 3);

    hg::View& object = views[0];  // object space
    object.heading({"object space: p", "objektumtér: p"});
    object.fit(hg::corners(glm::dvec3(-1.1), glm::dvec3(1.1)),
               {.from = {1.0, 0.75, 1.6}, .fovy_degrees = 30});
    object.axes(1.0);
    object.draw("cube (object space)", cube, glm::dmat4(1.0));
    object.draw("p (object space)", hg::mesh::sphere(), marker(p, 0.06), hg::color::accent);
    object.label(p, "p", hg::color::accent);

    hg::View& world = views[1];  // world space
    world.heading({"world space: M p", "világtér: M p"});
    std::vector<glm::dvec3> seen = {e + 0.2, e - 0.2, {-0.3, 0, -0.3}, {0.3, 1, 0.3}};
    for (glm::vec3 c : hg::cube_edges(to_world)) seen.push_back(c);
    world.fit(seen, {.from = {0.4, 1.0, 0.9}, .fovy_degrees = 30});
    world.ground(3);
    world.axes(0.9);
    world.draw("cube (world space)", cube, M);
    const glm::vec3 colours[3] = {hg::color::x, hg::color::y, hg::color::z};
    for (int i = 0; i < 3; ++i)  // the object's frame: M (e_i, 0) at M (0, 0, 0, 1)
      world.arrow("", glm::dvec3(o_world), glm::dvec3(o_world + 0.95 * M[i]), colours[i]);
    world.draw("camera (world space)", camera_body(), slide::rigid_inverse(V),
               hg::color::ghost);
    world.lines(hg::cube_edges(to_world), volume);
    world.draw("p (world space)", hg::mesh::sphere(), marker(p_world, 0.06), hg::color::accent);
    world.label(e, {"camera", "kamera"});
    world.label(glm::dvec3(p_world), "M p", hg::color::accent);

    hg::View& eye = views[2];  // eye space
    eye.heading({"eye space: V M p", "kameratér: V M p"});
    const std::vector<glm::vec3> eye_volume = hg::cube_edges(to_eye);
    eye.fit({eye_volume.begin(), eye_volume.end()},
            {.from = {1.6, 0.8, -0.4}, .fovy_degrees = 30});
    eye.axes(0.5);
    eye.draw("cube (eye space)", cube, V * M);
    eye.lines(eye_volume, volume);
    eye.draw("p (eye space)", hg::mesh::sphere(), marker(p_eye, 0.06), hg::color::accent);
    eye.arrow("w = -z_e", {0, 0, 0}, {0, 0, p_eye.z}, hg::color::accent);  // the depth
    eye.lines({{0, 0, float(p_eye.z)}, glm::vec3(p_eye)}, glm::vec4(hg::color::accent, 1));
    eye.label({0, -0.6, p_eye.z * 0.6}, "w = −z", hg::color::accent);

    hg::View& clip = views[3];  // clip space, (x_c, y_c, w_c)
    clip.heading({"clip space: q = P V M p", "vágási koordináták: q"});
    const double w_max = 3.2;  // the pyramid drawn up to here
    std::vector<glm::vec3> pyramid;
    for (glm::dvec2 c : {glm::dvec2(-1, -1), {1, -1}, {1, 1}, {-1, 1}})
      pyramid.insert(pyramid.end(), {{0, 0, 0}, glm::vec3(shown({c * w_max, 0, w_max}))});
    for (double wq : {N, 1.0})  // the near plane (w = N) and the plane of the divide (w = 1)
      for (glm::dvec2 c :
           {glm::dvec2(-1, -1), {1, -1}, {1, -1}, {1, 1}, {1, 1}, {-1, 1}, {-1, 1}, {-1, -1}})
        pyramid.push_back(glm::vec3(shown({c * wq, 0, wq})));
    // Framed on the apex, the plane w = 1 and every place the turning cube reaches; the
    // pyramid's edges run on out of the view.
    std::vector<glm::dvec3> clip_seen = {{0, 0, 0.2}, {-1, -1, -1}, {1, 1, -1}};
    for (glm::dvec3 c : hg::corners(glm::dvec3(-0.87), glm::dvec3(0.87)))
      clip_seen.push_back(shown(P * (V * slide::point(t) + slide::direction(c))));
    clip.fit(clip_seen, {.from = {1, 0.45, 0.5}, .fovy_degrees = 25});
    frame_axes(clip, 0.7, "w", 1);
    clip.lines(pyramid, volume);
    clip.ghost("plane w = 1", cube, slide::T(0, 0, -1) * slide::S(2, 2, 1e-3));
    // Each vertex of the cube to clip space (linear: still a box), and on to NDC.
    const glm::dmat4 PVM = P * V * M;
    auto to_clip = [&](glm::dvec3 c) { return shown(PVM * slide::point(c)); };
    auto to_ndc = [&](glm::dvec3 c) {
      return shown_ndc(slide::homogeneous_divide(PVM * slide::point(c)));  // by its own w
    };
    clip.draw("cube (clip space)", frame.mesh(mapped(cube, to_clip)), glm::dmat4(1.0));
    clip.arrow("ray q -> q/w", {0, 0, 0}, shown(q), hg::color::accent);  // the divide's ray
    clip.draw("p (clip space)", hg::mesh::sphere(), marker(shown(q), 0.08), hg::color::accent);
    clip.draw("p/w (clip space)", hg::mesh::sphere(), marker(shown(p_ndc), 0.07),
              hg::color::accent);
    clip.label(shown(q), "q", hg::color::accent);
    clip.label(shown(p_ndc), "q / q_w", hg::color::accent);
    clip.label({-1, 1.1, -1}, "w = 1");

    hg::View& ndc = views[4];     // normalised device coordinates, seen as the camera sees them
    ndc.heading("NDC: q / q_w");  // normalizált eszköz koordináták
    ndc.fit(hg::corners(glm::dvec3(-1.25), glm::dvec3(1.25)),
            {.from = {0.8, 0.7, 1.6}, .fovy_degrees = 30});
    frame_axes(ndc, 1.35, "z");
    ndc.lines(hg::cube_edges(glm::dmat4(1.0)), volume);
    ndc.draw("cube (NDC)", frame.mesh(mapped(cube, to_ndc)), glm::dmat4(1.0));
    const glm::dvec3 ndc_at = shown_ndc(p_ndc);
    ndc.draw("p (NDC)", hg::mesh::sphere(), marker(ndc_at, 0.08), hg::color::accent);
    ndc.label(ndc_at, "p", hg::color::accent);

    hg::View& window = views[5];  // window coordinates: the camera's image in its viewport
    window.heading({"window: viewport", "ablak koordináták"});
    window.through(V, P, aspect);
    window.border(hg::color::muted);
    window.ground(2);
    window.draw("cube (window)", cube, M);
    window.draw("p (window)", hg::mesh::sphere(), marker(p_world, 0.035), hg::color::accent);
    const hg::Viewport& vp = window.camera.viewport;
    const glm::dvec3 p_window = slide::ndc_to_window(glm::dvec3(p_ndc), vp.x, vp.y, vp.width,
                                                     vp.height);  // POI slide: nézeti ablak
    char px[64];
    std::snprintf(px, sizeof px, "(%.0f, %.0f)", p_window.x, p_window.y);
    window.label(glm::dvec3(p_world), px, hg::color::accent);

    // The panel: M and P (V in the JSON), then p at every stage.
    frame.matrix("M",
                 {"M = T(t) Ry(φ),  φ = " +
                  hg::format_degrees(std::fmod(phi, 2 * std::numbers::pi), 0) + ":"},
                 M);
    frame.value("V", hg::json::rows(V));
    frame.matrix("P", {"P = P_p, n = −N, f = −F:", "P = P_p, n = −N, f = −F:"}, P);
    frame.value("p_object", hg::json::vec(p));
    frame.value("p_world", hg::json::vec(glm::dvec3(p_world)));
    frame.value("p_eye", hg::json::vec(glm::dvec3(p_eye)));
    frame.value("p_clip", hg::json::vec(q));
    frame.value("p_ndc", hg::json::vec(glm::dvec3(p_ndc)));
    frame.value("p_window", hg::json::vec(p_window));
    frame.value("viewport", hg::json::Value::array({vp.x, vp.y, vp.width, vp.height}));
    frame.value("phi", phi / deg);
    frame.value("o_world", hg::json::vec(o_world));
    frame.value("x_world", hg::json::vec(x_world));
    frame.note("p = " + hg::format_vector(slide::point(p)));
    frame.note("M p = " + hg::format_vector(p_world));
    frame.note("V M p = " + hg::format_vector(p_eye));
    frame.note("q = P V M p = " + hg::format_vector(q));
    frame.note("q / q_w = " + hg::format_vector(p_ndc),
               inside ? hg::color::text : hg::color::x);
    frame.note(hg::Text{"window ", "ablak "} + px + ", z = " + hg::format_entry(p_window.z) +
                   (inside ? hg::Text() : hg::Text{": clipped", ": levágva"}),
               inside ? hg::color::text : hg::color::x);
    frame.note({"point, w = 1: moves", "pont, w = 1: elmozdul"});
    frame.note("M (0,0,0,1) = " + hg::format_vector(o_world));
    frame.note({"direction, w = 0: only turns", "irány, w = 0: csak fordul"});
    frame.note("M (1,0,0,0) = " + hg::format_vector(x_world));
  });
}
