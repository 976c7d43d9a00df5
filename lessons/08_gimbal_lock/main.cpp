// 08 Euler-transzformáció, gimbal lock, paraméterek kinyerése
//    (Euler transform, gimbal lock, extracting the parameters)
//
// Slide: E(h, p, r) = Rz(r) Rx(p) Ry(h)     head h about y first, then pitch p, then roll r
//        extraction (errata 6-9): h = atan2(-f20, f22), p = asin(f21), r = atan2(-f01, f11)
//        cos p = 0 (gimbal lock):  h = 0,  r = atan2(f10, f00)
//        E(h, ±90°, r) = Rz(r ± h) Rx(±90°): only r ± h is left (errata 7, 8, 10)
// The picture: the airplane (nose -z, wings x, fin +y) sits in three nested gimbal rings.
// Read E from the left: the OUTER ring turns about the fixed world z by r (model Rz(r)),
// it carries the MIDDLE ring, turning about its x by p (Rz(r) Rx(p)), which carries the
// INNER ring, turning about its y by h (Rz(r) Rx(p) Ry(h) = E); the airplane rides the
// inner ring, so it is drawn with E. Each ring lies in the plane of its own pins and the
// pins it holds (the inner ring: its y pins and the nose axis z), so at p = ±90° the outer
// and middle rings are coplanar and the inner ring's pins (h) line up with the outer ones
// (r): both turn the airplane about world z. Ring colours are the axis colours: r blue (z),
// p red (x), h green (y); the orange tube is the path of the nose so far. The panel shows
// the angles, E, the angles extracted back from E, and the lock branch in orange.
// Animation (p stays --p): the first half turns h from 0 to --h (inner ring), the second
// half r from 0 to --r (outer ring). At p = ±90° both halves swing the nose along the same
// circle about world z: the freedom about the third axis is lost. With --p 0 they differ.
// Left out on purpose: other Euler orders, interpolating Euler angles (lesson 12 slerp).
#include "lesson.hpp"  // hg::Lesson, hg::Frame: options, drawing, images, JSON
#include "slides.hpp"  // slide::E, slide::Rz, slide::Rx, slide::extract_euler

#include <cmath>
#include <cstdio>

namespace {

// A gimbal ring: a torus of radius R in the plane of the unit axes `pivot` and `other`
// (object space), with two pins along ±pivot out to `pin_to`, where the parent holds it.
hg::Mesh gimbal_ring(float R, int pivot, int other, float pin_to) {
  const float rho = 0.045f, pin = 0.03f;  // tube and pin radius, scene units
  const glm::vec3 a(pivot == 0, pivot == 1, pivot == 2), b(other == 0, other == 1, other == 2);
  const glm::vec3 n = glm::cross(a, b);
  hg::Mesh ring;
  const int segments = 120, sides = 14;
  auto vertex = [&](int i, int j) {
    const float theta = 2 * glm::pi<float>() * float(i) / segments;
    const float phi = 2 * glm::pi<float>() * float(j) / sides;
    const glm::vec3 u = std::cos(theta) * a + std::sin(theta) * b;  // radial direction
    const glm::vec3 normal = std::cos(phi) * u + std::sin(phi) * n;
    return hg::Vertex{R * u + rho * normal, normal};
  };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      ring.add_triangle(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      ring.add_triangle(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    }
  hg::Mesh pins;  // add_tube runs along +y: turn its y onto the pivot by a cyclic swap
  pins.add_tube(R, pin_to, pin, pin, glm::vec3(1.0f), 12);
  pins.add_tube(-pin_to, -R, pin, pin, glm::vec3(1.0f), 12);
  for (hg::Vertex v : pins.vertices) {
    for (glm::vec3* w : {&v.position, &v.normal})
      *w = pivot == 0   ? glm::vec3(w->y, w->z, w->x)
           : pivot == 2 ? glm::vec3(w->z, w->x, w->y)
                        : *w;
    ring.vertices.push_back(v);
  }
  ring.finish();
  return ring;
}

// The ring's letter beside the point of the ring (radius R in the plane of a, b, drawn
// with M) that lies farthest along `side` on screen, pushed outwards off the tube.
void name_ring(hg::Frame& f, const glm::dmat4& M, double R, glm::dvec3 a, glm::dvec3 b,
               glm::dvec2 side, const char* text, glm::vec3 colour) {
  glm::dvec3 best{0.0};
  double most = -1e9;
  for (int k = 0; k < 64; ++k) {
    const double theta = 2 * glm::pi<double>() * k / 64;
    const glm::dvec4 q = M * glm::dvec4(R * (std::cos(theta) * a + std::sin(theta) * b), 1);
    const glm::dvec4 clip = f.camera.projection * f.camera.view * q;
    const double along = glm::dot(glm::dvec2(clip) / clip.w, side);
    if (along > most) most = along, best = glm::dvec3(q);
  }
  f.label(best * (1 + 0.28 / R), text, colour);
}

}  // namespace

int main(int argc, char** argv) {
  // Defaults in the lock, so the first picture shows it; -180 and 180 are both accepted.
  double h = 40;  // head, about y, degrees, in [-180, 180]
  double p = 90;  // pitch, about x, degrees, in [-90, 90]; ±90 is the gimbal lock
  double r = 30;  // roll, about z, degrees, in [-180, 180]

  const std::string formula =
      "E(h, p, r) = Rz(r) Rx(p) Ry(h);   p = ±90°:  E = Rz(r ± h) Rx(±90°)";
  hg::Lesson lesson(
      {.id = "08_gimbal_lock",
       .title = {"Euler transform, gimbal lock", "Euler-transzformáció, gimbal lock"},
       .formula = {formula, formula},
       .summary = "an airplane in three gimbal rings: E(h, p, r) and its lock"});
  lesson.option("--h", "DEG", "head h, about y, applied first", h, {-180, 180});
  lesson.option("--p", "DEG", "pitch p, about x; ±90 locks the gimbal", p, {-90, 90});
  lesson.option("--r", "DEG", "roll r, about z, applied last", r, {-180, 180});

  // Radii: inner ring clears the airplane (half span 0.95); pins reach the parent ring.
  const hg::Mesh ring_r = gimbal_ring(1.85f, 2, 0, 2.25f);  // outer: pins z, holds x pins
  const hg::Mesh ring_p = gimbal_ring(1.55f, 0, 1, 1.85f);  // middle: pins x, holds y pins
  const hg::Mesh ring_h = gimbal_ring(1.25f, 1, 2, 1.55f);  // inner: pins y, holds the plane

  return lesson.run(argc, argv, [&](hg::Frame& f) {
    // Animation: h turns in the first half, r in the second; a still shows the end.
    const double u = std::min(2 * f.t, 1.0), v = std::max(2 * f.t - 1, 0.0);
    const double h_now = glm::radians(u * h), p_now = glm::radians(p);
    const double r_now = glm::radians(v * r);
    const glm::dmat4 E = slide::E(h_now, p_now, r_now);  // POI slide: E = Rz(r) Rx(p) Ry(h)
    const slide::Euler found = slide::extract_euler(E);  // POI slide: h, p, r from f_ij
    // The rings read E from the left: each carries the next.
    const glm::dmat4 outer = slide::Rz(r_now), middle = outer * slide::Rx(p_now);

    // From above the left front, so no ring is seen edge-on; --plain has no title to avoid.
    const bool plain = f.options.plain;
    f.camera =
        hg::look_at({-3.4, 5.0, 7.6}, {-0.1, plain ? 0.1 : 0.5, 0}, f.scene(), plain ? 28 : 37);
    f.axes(2.4);
    f.draw("outer ring r (about z)", ring_r, outer, hg::color::z);
    f.draw("middle ring p (about x)", ring_p, middle, hg::color::x);
    f.draw("inner ring h (about y)", ring_h, E, hg::color::y);
    f.draw("airplane", hg::mesh::airplane(), E, hg::color::white);

    // The nose's path so far: the nose tip under E(s h, p, 0), then under E(h, p, s r).
    std::vector<glm::vec3> path_h, path_r;
    const glm::dvec3 nose{0, 0, -1.08};  // just ahead of the nose
    for (int k = 0; k <= 48; ++k) {
      const double s = k / 48.0, h_s = glm::radians(s * u * h), r_s = glm::radians(s * v * r);
      path_h.push_back(glm::vec3(slide::transform_point(slide::E(h_s, p_now, 0), nose)));
      path_r.push_back(glm::vec3(slide::transform_point(slide::E(h_now, p_now, r_s), nose)));
    }
    hg::Mesh path;
    if (u > 0) path.add_path(path_h, 0.032f, hg::color::accent);
    if (v > 0) path.add_path(path_r, 0.032f, hg::color::accent);
    if (!path.vertices.empty())
      f.draw("nose path", f.mesh(std::move(path)), glm::dmat4(1.0), hg::color::white);

    const glm::dvec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    name_ring(f, outer, 1.85, z, x, {-1, -0.3}, "r", hg::color::z);
    name_ring(f, middle, 1.55, x, y, {0.3, -1}, "p", hg::color::x);
    name_ring(f, E, 1.25, y, z, {1, 0.4}, "h", hg::color::y);

    const std::string turning = "  ◀";  // marks the ring the animation turns now
    const bool turning_h = f.animated && f.t <= 0.5, turning_r = f.animated && f.t > 0.5;
    f.note(f.tr({"outer ring (z): ", "külső gyűrű (z): "}) +
               "r = " + hg::format_degrees(r_now, 1) + (turning_r ? turning : ""),
           hg::color::z);
    f.note(f.tr({"middle ring (x): ", "középső gyűrű (x): "}) +
               "p = " + hg::format_degrees(p_now, 1),
           hg::color::x);
    f.note(f.tr({"inner ring (y): ", "belső gyűrű (y): "}) +
               "h = " + hg::format_degrees(h_now, 1) + (turning_h ? turning : ""),
           hg::color::y);
    f.note("");
    f.matrix("E", {"E(h, p, r) =", "E(h, p, r) ="}, E);
    f.value("extracted", hg::json::Value::array({glm::degrees(found.h), glm::degrees(found.p),
                                                 glm::degrees(found.r)}));
    f.value("gimbal_lock", found.gimbal_lock);
    f.note(f.tr({"extracted from E:", "E-ből kinyerve:"}));
    f.note("h = " + hg::format_degrees(found.h, 1) + "  p = " + hg::format_degrees(found.p, 1) +
           "  r = " + hg::format_degrees(found.r, 1));
    if (found.gimbal_lock) {
      const int sin_p = found.p > 0 ? 1 : -1;
      // POI slide: E(h, ±π/2, r) = Rz(r ± h) Rx(±π/2), only r ± h is left (errata 7, 8)
      f.value("E_gimbal_lock", hg::json::rows(slide::E_gimbal_lock(h_now, r_now, sin_p)));
      f.note("gimbal lock: cos p = 0", hg::color::accent);
      f.note("h := 0,  r = atan2(f10, f00)", hg::color::accent);
      f.note(sin_p > 0 ? "E = Rz(r + h) Rx(90°)" : "E = Rz(r − h) Rx(−90°)", hg::color::accent);
      f.note(f.tr({"h and r both turn about world z", "h és r is a világ z tengelye körül"}),
             hg::color::accent);
    } else {
      char cos_p[48];
      std::snprintf(cos_p, sizeof cos_p, "cos p = %.3g ≠ 0", std::cos(found.p));
      f.note(cos_p, hg::color::muted);
    }
  });
}
